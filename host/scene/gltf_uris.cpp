#include "scene/gltf_uris.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>

namespace vkrt::gltf {

namespace {

namespace fs = std::filesystem;

// The extensions the loader implements (scene/gltf_loader.hpp); a file that
// requires any other is refused.
const std::vector<std::string>& supported_extensions() {
  static const std::vector<std::string> supported = {
      "EXT_mesh_gpu_instancing", "KHR_lights_punctual", "KHR_materials_emissive_strength", "KHR_mesh_quantization",
      "KHR_texture_transform"};
  return supported;
}

// The scheme of a URI ("data", "file", "http", ...), or "" for a path.
std::string scheme(const std::string& uri) {
  size_t colon = uri.find(':');
  if (colon == std::string::npos || colon == 0) return "";
  for (size_t i = 0; i < colon; ++i) {
    char c = uri[i];
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '-' || c == '.')) return "";
  }
  return uri.substr(0, colon);
}

bool inside(const fs::path& folder, const fs::path& path) {
  std::error_code ec;
  fs::path resolved = fs::weakly_canonical(path, ec);
  if (ec) return false;
  auto f = folder.begin(), p = resolved.begin();
  for (; f != folder.end(); ++f, ++p)
    if (p == resolved.end() || *f != *p) return false;
  return p != resolved.end();  // strictly below the folder
}

// Bytes a base64 payload of `n` characters (ending in `padding` '=') decodes to.
uint64_t base64_bytes(uint64_t n, int padding) { return n / 4 * 3 - uint64_t(padding); }

void check_data_uri(const std::string& uri, const nlohmann::json& buffer, const std::string& what) {
  size_t comma = uri.find(',');
  if (comma == std::string::npos) throw Error(what + " is a data URI without a ',' before its data");
  if (uri.substr(0, comma).find(";base64") == std::string::npos) throw Error(what + " is a data URI that is not base64");
  uint64_t n = uri.size() - comma - 1;
  int padding = n >= 1 && uri[uri.size() - 1] == '=' ? (n >= 2 && uri[uri.size() - 2] == '=' ? 2 : 1) : 0;
  if (n % 4 != 0) throw Error(what + " holds base64 of " + std::to_string(n) + " characters, not a multiple of 4");
  // RFC 4648 §4: the alphabet, with '=' only as the last one or two
  // characters (tinygltf's decoder stops at anything else, silently short).
  for (uint64_t i = 0; i < n - uint64_t(padding); ++i) {
    const unsigned char c = static_cast<unsigned char>(uri[comma + 1 + i]);
    if (!(std::isalnum(c) || c == '+' || c == '/'))
      throw Error(what + " holds a character that is not base64 (code " + std::to_string(int(c)) +
                  ") at position " + std::to_string(i) + " of its data");
  }
  if (!buffer.contains("byteLength") || !buffer["byteLength"].is_number_unsigned()) return;  // tinygltf reports it
  uint64_t expected = buffer["byteLength"].get<uint64_t>(), holds = base64_bytes(n, padding);
  // glTF: the data may be padded at the end, never shorter than byteLength.
  if (holds < expected || holds > expected + 3)
    throw Error(what + " holds " + std::to_string(holds) + " bytes where the buffer's byteLength says " +
                std::to_string(expected));
}

void check_one(const std::string& uri, const nlohmann::json& object, const std::string& what, bool is_buffer,
               const UriPolicy& policy) {
  std::string s = scheme(uri);
  if (s == "data") {
    if (is_buffer) check_data_uri(uri, object, what);
    return;
  }
  if (!s.empty()) throw Error(what + " uses the URI scheme '" + s + ":', which vkrt does not read (relative paths and data: URIs)");
  if (policy.allow_external) return;
  const std::string path = percent_decoded(uri);
  const char* hint = " (refused; --allow-external-paths reads it)";
  if (path.empty()) throw Error(what + " is empty");
  if (fs::path(path).is_absolute()) throw Error(what + " is an absolute path" + hint);
  if (policy.folder.empty()) throw Error(what + " names a file, but the scene has no folder" + hint);
  if (!inside(policy.folder, policy.folder / path))
    throw Error(what + " resolves outside the scene's folder " + policy.folder.string() + hint);
}

}  // namespace

std::string percent_decoded(const std::string& uri) {
  std::string out;
  for (size_t i = 0; i < uri.size(); ++i) {
    if (uri[i] == '%' && i + 2 < uri.size() && std::isxdigit(static_cast<unsigned char>(uri[i + 1])) &&
        std::isxdigit(static_cast<unsigned char>(uri[i + 2]))) {
      out += char(std::stoi(uri.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += uri[i];
    }
  }
  return out;
}

bool path_inside_folder(const std::filesystem::path& folder, const std::filesystem::path& path) {
  return inside(folder, path);
}

nlohmann::json document_json(const std::string& bytes) {
  // .glb: 12-byte header, then the JSON chunk (length, type "JSON", data).
  if (bytes.size() >= 20 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
    uint32_t length = 0;
    std::memcpy(&length, bytes.data() + 12, 4);
    if (std::memcmp(bytes.data() + 16, "JSON", 4) != 0 || uint64_t(length) > bytes.size() - 20) return nullptr;
    return nlohmann::json::parse(bytes.begin() + 20, bytes.begin() + 20 + length, nullptr, false);
  }
  nlohmann::json doc = nlohmann::json::parse(bytes, nullptr, false);
  return doc.is_discarded() ? nlohmann::json() : doc;
}

void check_uris(const nlohmann::json& doc, const std::string& file, const UriPolicy& policy) {
  if (!doc.is_object()) return;
  for (const char* kind : {"buffers", "images"}) {
    if (!doc.contains(kind) || !doc[kind].is_array()) continue;
    const nlohmann::json& list = doc[kind];
    for (size_t i = 0; i < list.size(); ++i) {
      if (!list[i].is_object() || !list[i].contains("uri") || !list[i]["uri"].is_string()) continue;
      const std::string uri = list[i]["uri"].get<std::string>();
      std::string shown = uri.size() > 80 ? uri.substr(0, 80) + "..." : uri;
      std::string what = std::string(kind).substr(0, std::strlen(kind) - 1) + " " + std::to_string(i) + "'s URI '" +
                         shown + "'";
      try {
        check_one(uri, list[i], what, std::strcmp(kind, "buffers") == 0, policy);
      } catch (const Error& e) {
        throw Error(file + ": " + e.what());
      }
    }
  }
}

std::vector<std::string> check_extensions(const nlohmann::json& doc, const std::string& file) {
  std::vector<std::string> ignored;
  if (!doc.is_object()) return ignored;
  auto names = [&](const char* key) {
    std::vector<std::string> out;
    if (doc.contains(key) && doc[key].is_array())
      for (const auto& e : doc[key])
        if (e.is_string()) out.push_back(e.get<std::string>());
    return out;
  };
  const auto& supported = supported_extensions();
  auto known = [&](const std::string& e) { return std::find(supported.begin(), supported.end(), e) != supported.end(); };
  std::vector<std::string> required = names("extensionsRequired");
  for (const std::string& e : required)
    if (!known(e))
      throw Error(file + ": requires the glTF extension " + e +
                  ", which vkrt does not implement (a loader without a required extension must not load the asset)");
  for (const std::string& e : names("extensionsUsed"))
    if (!known(e) && std::find(required.begin(), required.end(), e) == required.end()) ignored.push_back(e);
  return ignored;
}

namespace {

bool allowed(const UriPolicy* policy, const std::string& path) {
  return policy->allow_external || (!policy->folder.empty() && inside(policy->folder, path));
}

// tinygltf joins the folder and the URI as folder + "/" + uri, also for an
// absolute URI (which only --allow-external-paths lets through): undo that.
std::string opened_path(const UriPolicy* policy, const std::string& path) {
  const std::string joined = policy->folder.string() + "//";
  if (policy->allow_external && !policy->folder.empty() && path.rfind(joined, 0) == 0)
    return path.substr(joined.size() - 1);
  return path;
}

bool confined_exists(const std::string& joined, void* user) {
  const auto* policy = static_cast<const UriPolicy*>(user);
  std::string path = opened_path(policy, joined);
  std::error_code ec;
  return allowed(policy, path) && fs::is_regular_file(path, ec);
}

std::string unexpanded(const std::string& path, void*) { return path; }

bool confined_read(std::vector<unsigned char>* out, std::string* err, const std::string& joined, void* user) {
  const auto* policy = static_cast<const UriPolicy*>(user);
  std::string path = opened_path(policy, joined);
  if (!allowed(policy, path)) {
    if (err) *err += "refused to read " + path + ": outside the scene's folder\n";
    return false;
  }
  std::ifstream f(path, std::ios::binary);
  if (!f) {
    if (err) *err += "cannot read " + path + ": " + std::strerror(errno) + "\n";
    return false;
  }
  out->assign(std::istreambuf_iterator<char>(f), {});
  return !f.bad();
}

bool no_write(std::string* err, const std::string& path, const std::vector<unsigned char>&, void*) {
  if (err) *err += "vkrt does not write " + path + "\n";
  return false;
}

}  // namespace

tinygltf::FsCallbacks confined_file_callbacks(const UriPolicy* policy) {
  tinygltf::FsCallbacks fs{};
  fs.FileExists = confined_exists;
  fs.ExpandFilePath = unexpanded;
  fs.ReadWholeFile = confined_read;
  fs.WriteWholeFile = no_write;
  fs.user_data = const_cast<UriPolicy*>(policy);
  return fs;
}

}  // namespace vkrt::gltf
