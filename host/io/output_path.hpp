// File names as every command treats them: extensions compared without
// case, and output files checked (their folder made) before any work.
#pragma once
#include <cstddef>
#include <functional>
#include <string>

namespace vkrt {

// The extension with its dot, in lower case: "a/B.PNG" -> ".png"; "" when
// the file name has none (a dot in a folder name does not count).
std::string lowercase_extension(const std::string& path);

// Makes PATH's folder (and its parents) and checks that PATH can be
// written, so that a command fails before its work, not after it. Throws
// vkrt::Error naming PATH and the system's reason ("cannot write
// /proc/a.png: No such file or directory"). A file that did not exist is
// not left behind.
void prepare_output_file(const std::string& path);

// Writes PATH atomically: `write` writes a temporary file beside it (same
// folder: ".NAME.vkrt-PID.tmp"), which is then renamed to PATH, so a crash, a
// full disk or a failed write never leaves a partial file under PATH (the
// temporary is removed when `write` throws). Throws vkrt::Error naming PATH
// and the system's reason when the rename fails.
void write_atomically(const std::string& path, const std::function<void(const std::string& temporary)>& write);

// `bytes` bytes at `data` as the whole of PATH, written atomically, with
// every write and the close checked: a full disk (ENOSPC, or EFBIG past
// RLIMIT_FSIZE) is an Error "cannot write PATH: No space left on device"
// and leaves nothing. The image and binary writers encode in memory and
// write through this.
void write_file(const std::string& path, const void* data, size_t bytes);
// `text` as the whole of PATH, the same way.
void write_text_file(const std::string& path, const std::string& text);

// Removes the folders prepare_output_file made that are still empty
// (deepest first), for a command that failed after preparing its outputs.
void remove_empty_output_folders();

}  // namespace vkrt
