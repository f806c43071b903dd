// What a file's first bytes say it is, for the error of a reader that was
// handed another format (a PNG renamed .obj): the common formats by their
// signatures, and whether the bytes are text at all.
#pragma once
#include <string>

namespace vkrt {

// "a PNG image", "a JPEG image", "a binary glTF (.glb)", "a PLY file", ...
// by the first bytes' signature; "" when none matches.
std::string known_file_kind(const std::string& bytes);

// True when the first 64 KiB hold a NUL byte, or more than 1 in 20 of them
// are control bytes other than tab, line feed, form feed and carriage
// return: no text format (OBJ, MTL, a PLY header) looks like that.
bool looks_binary(const std::string& bytes);

// " (its first bytes are a PNG image)" or " (binary data)" or "".
std::string file_kind_hint(const std::string& bytes);

}  // namespace vkrt
