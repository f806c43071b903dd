// What a glTF file may make vkrt read: its external URIs (buffers and
// images) must stay inside the file's folder, and its data URIs must hold
// what the file says, before anything is read or decoded. vkrt renders
// files other people made: a buffer URI "../../etc/passwd" or "/etc/passwd"
// must not turn another file's bytes into vertices. Also the extensions a
// file requires (glTF 2.0 §3.12: a loader that lacks one must refuse it).
// Not a public header: the loader's (gltf_loader.cpp).
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "scene/gltf_internal.hpp"

namespace vkrt::gltf {

struct UriPolicy {
  std::filesystem::path folder;  // the scene file's folder (made canonical); empty: no folder (a text scene)
  bool allow_external = false;   // --allow-external-paths: any path the URI names
};

// A relative URI's path with its %XX escapes decoded (as tinygltf resolves them).
std::string percent_decoded(const std::string& uri);

// True when `path`, with '..' and symbolic links resolved, lies strictly
// inside `folder` (canonical). Also used for the files an OBJ names.
bool path_inside_folder(const std::filesystem::path& folder, const std::filesystem::path& path);

// The JSON of a .gltf file or of a .glb's JSON chunk; null when it does
// not parse (tinygltf then reports why, with its own message).
nlohmann::json document_json(const std::string& bytes);

// Checks every buffer and image URI of `doc` for `file` (throws
// vkrt::Error naming the file, the buffer or image and the URI):
//   data: URIs of buffers must encode byteLength bytes (from the encoded
//   length, before decoding); other schemes (file:, http:, ...) are refused;
//   paths (percent-decoded) must be relative and, with '..' and symbolic
//   links resolved, inside the folder, unless policy.allow_external.
void check_uris(const nlohmann::json& doc, const std::string& file, const UriPolicy& policy);

// Refuses a file that lists in extensionsRequired an extension vkrt does
// not implement; returns those only in extensionsUsed (ignored, for the log).
std::vector<std::string> check_extensions(const nlohmann::json& doc, const std::string& file);

// tinygltf's file callbacks under the policy: only files inside the folder
// exist or can be read (tinygltf would also look in the working directory),
// `~` and environment variables are not expanded, nothing is written.
tinygltf::FsCallbacks confined_file_callbacks(const UriPolicy* policy);

}  // namespace vkrt::gltf
