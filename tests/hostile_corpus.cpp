// The hostile corpus (hostile_corpus.hpp): a valid one-triangle document
// (Doc, gltf_doc.hpp), as .gltf and as .glb, and one defect per case. The
// expected messages are the loader's (host/scene/gltf_*.cpp, and
// tinygltf's where it reports first).
#include "hostile_corpus.hpp"

#include <array>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <system_error>
#include <tuple>

#include "gltf_doc.hpp"

namespace vkrt::test {
namespace {

using loader_test::Doc;
using loader_test::json;
using loader_test::kTri;
using loader_test::vec3;

// ---- bytes --------------------------------------------------------------

std::string u32le(uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[size_t(i)] = char(v >> (8 * i));
  return s;
}

std::string u32be(uint32_t v) {
  std::string s(4, '\0');
  for (int i = 0; i < 4; ++i) s[size_t(i)] = char(v >> (8 * (3 - i)));
  return s;
}

void put_u32le(std::string& s, size_t at, uint32_t v) { s.replace(at, 4, u32le(v)); }

// glTF 2.0 §4.4 "Binary glTF Layout": the header (magic, version 2, total
// length), the JSON chunk padded with spaces, the BIN chunk padded with zeros.
std::string glb(const json& j, std::string bin) {
  std::string text = j.dump();
  while (text.size() % 4) text += ' ';
  while (bin.size() % 4) bin += '\0';
  std::string out = "glTF" + u32le(2) + u32le(0) + u32le(uint32_t(text.size())) + "JSON" + text;
  if (!bin.empty()) out += u32le(uint32_t(bin.size())) + std::string("BIN\0", 4) + bin;
  put_u32le(out, 8, uint32_t(out.size()));
  return out;
}

// The base document: one triangle, indexed (u16), on one root node.
// Accessor 0 is POSITION (buffer view 0, 36 bytes), accessor 1 the indices
// (view 1, 6 bytes); the buffer has 42 bytes.
Doc base_doc() {
  Doc d;
  const int pos = d.positions(kTri);
  const int idx = d.indices(std::vector<uint16_t>{0, 1, 2});
  d.triangle_mesh(pos, idx);
  return d;
}

// The base document as a .glb: its buffer is the BIN chunk.
std::string glb_of(const Doc& d) {
  json j = d.j;
  j["buffers"] = {{{"byteLength", d.bin.size()}}};
  return glb(j, d.bin);
}

// The document's JSON with its buffer (a data: URI), as a json to edit.
json gltf_json(const Doc& d) { return json::parse(d.text()); }

// CRC-32 (ISO 3309, as PNG uses it) of a chunk's type and data.
uint32_t crc32(const std::string& bytes) {
  uint32_t c = 0xFFFFFFFFu;
  for (unsigned char b : bytes) {
    c ^= b;
    for (int k = 0; k < 8; ++k) c = c & 1 ? 0xEDB88320u ^ (c >> 1) : c >> 1;
  }
  return c ^ 0xFFFFFFFFu;
}

std::string png_chunk(const std::string& type, const std::string& data) {
  return u32be(uint32_t(data.size())) + type + data + u32be(crc32(type + data));
}

std::string png_bytes(uint32_t width, uint32_t height, const std::string& zlib) {
  const std::string ihdr = u32be(width) + u32be(height) + std::string("\x08\x06\x00\x00\x00", 5);
  return "\x89PNG\r\n\x1a\n" + png_chunk("IHDR", ihdr) + png_chunk("IDAT", zlib) + png_chunk("IEND", "");
}

// A PNG whose header declares width x height RGBA8 pixels, followed by a
// few bytes of (not enough) image data: decoders that trust the header
// allocate width * height * 4 bytes before they find out.
std::string png_declaring(uint32_t width, uint32_t height) {
  return png_bytes(width, height, std::string("\x78\x9c\x63\x60\x00\x00\x00\x02\x00\x01", 10));  // zlib of one zero
}

// A zlib stream of `bytes` zeros in one dynamic-Huffman deflate block
// (RFC 1951 §3.2.7) that codes each 258-byte copy in 2 bits: a literal 0,
// then (length 258, distance 1) repeated, then the end of the block.
std::string zlib_zeros_impl(uint64_t bytes) {
  std::string out = "\x78\x01";
  uint64_t bits = 0;
  int nbits = 0;
  auto put = [&](uint32_t value, int n) {  // LSB first
    bits |= uint64_t(value) << nbits;
    nbits += n;
    while (nbits >= 8) {
      out += char(bits & 0xFF);
      bits >>= 8;
      nbits -= 8;
    }
  };
  auto put_code = [&](uint32_t code, int n) {  // Huffman codes go MSB first
    for (int i = n - 1; i >= 0; --i) put((code >> i) & 1, 1);
  };
  put(1, 1);   // BFINAL
  put(2, 2);   // BTYPE 10: dynamic
  put(29, 5);  // HLIT: 286 literal/length codes
  put(0, 5);   // HDIST: 1 distance code
  put(14, 4);  // HCLEN: 18 code length codes, up to the one for length 1
  // Code length code lengths in RFC order 16 17 18 0 8 7 9 6 10 5 11 4 12 3 13 2 14 1:
  // 18 -> 1 bit (code 0), 1 -> 2 bits (10), 2 -> 2 bits (11).
  const int order[18] = {16, 17, 18, 0, 8, 7, 9, 6, 10, 5, 11, 4, 12, 3, 13, 2, 14, 1};
  for (int s : order) put(s == 18 ? 1 : s == 1 || s == 2 ? 2 : 0, 3);
  auto zeros = [&](int n) {  // runs of zero lengths with code 18 (11 to 138, 7 extra bits)
    while (n > 0) {
      const int run = std::min(n, 138);
      put_code(0, 1);
      put(uint32_t(run - 11), 7);
      n -= run;
    }
  };
  // Literal/length lengths: 0 -> 2, 1..255 -> 0, 256 -> 2, 257..284 -> 0, 285 -> 1; distance 0 -> 1.
  put_code(3, 2);  // symbol 2: length 2 (for literal 0)
  zeros(255);
  put_code(3, 2);  // 256: 2
  zeros(28);
  put_code(2, 2);  // 285: 1
  put_code(2, 2);  // distance code 0: 1
  // Canonical codes: 285 -> 0; literal 0 -> 10; 256 -> 11; distance 0 -> 0.
  put_code(2, 2);  // the first zero
  for (uint64_t left = bytes - 1; left >= 258; left -= 258) put(0, 2);  // 285 then distance 0, both "0"
  put_code(3, 2);  // end of block
  if (nbits) put(0, 8 - nbits);
  const uint64_t emitted = 1 + (bytes - 1) / 258 * 258;
  const uint32_t adler = uint32_t((emitted % 65521) << 16 | 1);  // a = 1, b = the count of zeros
  out += u32be(adler);
  return out;
}


// A baseline JPEG whose frame header declares width x height (16 bits
// each), with no scan data.
std::string jpeg_declaring(uint16_t width, uint16_t height) {
  std::string sof = "\xFF\xC0";
  sof += std::string("\x00\x0B\x08", 3);
  sof += char(height >> 8);
  sof += char(height & 0xFF);
  sof += char(width >> 8);
  sof += char(width & 0xFF);
  sof += std::string("\x01\x01\x11\x00", 4);
  return std::string("\xFF\xD8", 2) + sof + std::string("\xFF\xD9", 2);
}

std::string data_uri(const std::string& mime, const std::string& bytes) {
  return "data:" + mime + ";base64," + loader_test::base64(bytes);
}

// ---- cases --------------------------------------------------------------

HostileCase invalid(std::string name, std::vector<HostileFile> files, std::string error) {
  HostileCase c;
  c.name = std::move(name);
  c.files = std::move(files);
  c.error = std::move(error);
  return c;
}

HostileCase valid(std::string name, std::vector<HostileFile> files, std::string warning = "") {
  HostileCase c;
  c.name = std::move(name);
  c.files = std::move(files);
  c.valid = true;
  c.warning = std::move(warning);
  return c;
}

HostileCase gltf_case(std::string name, const json& j, std::string error) {
  return invalid(std::move(name), {{"scene.gltf", j.dump()}}, std::move(error));
}

// The base document with `edit` applied to its JSON (buffer as a data URI).
template <class Edit>
HostileCase edited(std::string name, std::string error, Edit edit) {
  json j = gltf_json(base_doc());
  edit(j);
  return gltf_case(std::move(name), j, std::move(error));
}

// ---- binary glTF: the container ------------------------------------------

void add_glb_cases(std::vector<HostileCase>& out) {
  const std::string good = glb_of(base_doc());
  uint32_t json_length = 0;
  std::memcpy(&json_length, good.data() + 12, 4);
  const size_t j_end = 20 + json_length;           // the end of the JSON chunk
  const size_t bin_size = good.size() - j_end - 8;  // the BIN chunk's data
  out.push_back(valid("glb_valid", {{"scene.glb", good}}));

  // Cut at every chunk boundary (and inside each part), the header's length
  // left as it was: the file is shorter than it says.
  const std::vector<std::pair<std::string, size_t>> cuts = {
      {"inside_magic", 2},         {"after_magic", 4},          {"after_version", 8},
      {"after_header", 12},        {"after_json_length", 16},   {"after_json_type", 20},
      {"inside_json", 20 + json_length / 2}, {"after_json", j_end}, {"after_bin_length", j_end + 4},
      {"after_bin_type", j_end + 8}, {"inside_bin", j_end + 8 + bin_size / 2}, {"last_byte", good.size() - 1}};
  out.push_back(invalid("glb_truncated_empty", {{"scene.glb", ""}}, "the file is empty"));
  for (const auto& [where, at] : cuts)
    out.push_back(invalid("glb_truncated_" + where, {{"scene.glb", good.substr(0, at)}},
                          at < 4 ? "lacks the 'glTF' magic" : "truncated binary glTF"));
  // The same cuts with the header's length made to agree: then the chunk
  // that the cut falls in is found to run past the end.
  const std::vector<std::tuple<std::string, size_t, std::string>> patched = {
      {"after_header", 12, "no JSON chunk"},
      {"after_json_length", 16, "chunk 0's 8-byte header at byte 12 is cut off"},
      {"after_json_type", 20, "JSON chunk of " + std::to_string(json_length) + " bytes"},
      {"inside_json", 20 + json_length / 2, "JSON chunk of " + std::to_string(json_length) + " bytes"},
      {"after_json", j_end, "GLB with empty BIN chunk"},  // a valid container whose buffer has no BIN chunk
      {"after_bin_length", j_end + 4, "chunk 1's 8-byte header at byte " + std::to_string(j_end) + " is cut off"},
      {"after_bin_type", j_end + 8, "BIN chunk of " + std::to_string(bin_size) + " bytes"},
      {"inside_bin", j_end + 8 + bin_size / 2, "BIN chunk of " + std::to_string(bin_size) + " bytes"},
      {"last_byte", good.size() - 1, "BIN chunk of " + std::to_string(bin_size) + " bytes"}};
  for (const auto& [where, at, message] : patched) {
    std::string bytes = good.substr(0, at);
    put_u32le(bytes, 8, uint32_t(at));
    out.push_back(invalid("glb_cut_" + where + "_length_agrees", {{"scene.glb", bytes}}, message));
  }

  std::string magic = good;
  magic[3] = 'f';
  out.push_back(invalid("glb_bad_magic", {{"scene.glb", magic}}, "lacks the 'glTF' magic"));
  for (uint32_t version : {1u, 3u, 0xFFFFFFFFu}) {
    std::string v = good;
    put_u32le(v, 4, version);
    out.push_back(invalid("glb_version_" + std::to_string(version), {{"scene.glb", v}},
                          "binary glTF version " + std::to_string(version) + ", expected 2"));
  }
  std::string longer = good;  // the header claims more than the file has
  put_u32le(longer, 8, uint32_t(good.size() + 1000));
  out.push_back(invalid("glb_length_beyond_file", {{"scene.glb", longer}}, "truncated binary glTF"));
  std::string shorter = good;  // ... or less
  put_u32le(shorter, 8, uint32_t(good.size() - 4));
  out.push_back(invalid("glb_length_below_file", {{"scene.glb", shorter}}, "its header says"));
  for (uint32_t length : {uint32_t(good.size()), 0x7FFFFFF0u, 0xFFFFFFFCu}) {
    std::string j = good;
    put_u32le(j, 12, length);
    out.push_back(invalid("glb_json_chunk_length_" + std::to_string(length), {{"scene.glb", j}},
                          "JSON chunk of " + std::to_string(length) + " bytes"));
  }
  // BIN chunk lengths past the end: by 4 (only its header's 8 bytes would
  // cover it: tinygltf 2.7 compares the data's end without its header), and far.
  for (uint32_t extra : {4u, 8u, 0x40000000u}) {
    std::string b = good;
    put_u32le(b, j_end, uint32_t(bin_size + extra));
    out.push_back(invalid("glb_bin_chunk_length_plus_" + std::to_string(extra), {{"scene.glb", b}},
                          "BIN chunk of " + std::to_string(bin_size + extra) + " bytes"));
  }
  // ... and with the buffer as long as that chunk says: tinygltf 2.7 would
  // copy 8 bytes from past the end of the file (a heap over-read).
  {
    Doc d = base_doc();
    json j = d.j;
    j["buffers"] = {{{"byteLength", 52}}};
    std::string over = glb(j, d.bin);
    put_u32le(over, over.size() - 44 - 8, 52);  // the BIN chunk's length: its 44 bytes and 8 more
    out.push_back(invalid("glb_bin_chunk_8_past_the_end_read_in_full", {{"scene.glb", over}},
                          "BIN chunk of 52 bytes"));
  }
  std::string json_type = good;
  json_type.replace(16, 4, "JSOX");
  out.push_back(invalid("glb_first_chunk_not_json", {{"scene.glb", json_type}}, "first chunk is of type 'JSOX'"));
  std::string zero_json = "glTF" + u32le(2) + u32le(20) + u32le(0) + "JSON";
  out.push_back(invalid("glb_json_chunk_empty", {{"scene.glb", zero_json}}, "JSON chunk is empty"));
  std::string bin_type = good;
  bin_type.replace(j_end + 4, 4, std::string("XYZ\0", 4));
  out.push_back(invalid("glb_second_chunk_not_bin", {{"scene.glb", bin_type}}, "second chunk is of type"));
  std::string odd_bin = good.substr(0, good.size() - 2);  // BIN data not a multiple of 4
  put_u32le(odd_bin, 8, uint32_t(odd_bin.size()));
  put_u32le(odd_bin, j_end, uint32_t(bin_size - 2));
  out.push_back(invalid("glb_bin_chunk_unaligned", {{"scene.glb", odd_bin}}, "not a multiple of 4"));
  // The JSON chunk holds something that is not JSON.
  std::string garbage = good;
  for (size_t i = 20; i < j_end; ++i) garbage[i] = char(0x80 + i % 64);
  out.push_back(invalid("glb_json_chunk_garbage", {{"scene.glb", garbage}}, "invalid binary glTF"));
  // A buffer longer than the BIN chunk.
  Doc d = base_doc();
  json j = d.j;
  j["buffers"] = {{{"byteLength", 1u << 30}}};
  out.push_back(invalid("glb_buffer_beyond_bin_chunk", {{"scene.glb", glb(j, d.bin)}}, "byteLength"));
  // The name says .gltf, the bytes are binary: read as binary.
  out.push_back(valid("glb_named_gltf", {{"scene.gltf", good}}));
}

// ---- JSON -------------------------------------------------------------------

void add_json_cases(std::vector<HostileCase>& out) {
  const std::string text = base_doc().text();
  out.push_back(valid("gltf_valid", {{"scene.gltf", text}}));
  out.push_back(invalid("json_truncated", {{"scene.gltf", text.substr(0, text.size() / 2)}}, "parse error"));
  out.push_back(invalid("json_trailing_comma", {{"scene.gltf", text.substr(0, text.size() - 1) + ",}"}},
                        "parse error"));
  out.push_back(invalid("json_missing_quote", {{"scene.gltf", R"({"asset": {"version: "2.0"}})"}}, "parse error"));
  std::string noise;
  for (int i = 0; i < 256; ++i) noise += char((i * 167 + 13) & 0xFF);
  out.push_back(invalid("json_binary_noise", {{"scene.gltf", noise}}, "parse error"));
  out.push_back(invalid("json_top_level_array", {{"scene.gltf", "[1, 2, 3]"}}, "its JSON is not an object"));
  out.push_back(invalid("json_no_asset", {{"scene.gltf", R"({"nodes": []})"}}, "asset"));
  out.push_back(invalid("json_gltf_version_1", {{"scene.gltf", R"({"asset": {"version": "1.0"}})"}},
                        "glTF version '1.0'"));
  // NaN and Infinity are not JSON; a number beyond double is.
  json nan_doc = gltf_json(base_doc());
  nan_doc["nodes"][0]["translation"] = {1, 2, 3};
  std::string with_nan = nan_doc.dump();
  const std::string three = "[1,2,3]";
  out.push_back(invalid("json_nan_literal", {{"scene.gltf", std::string(with_nan).replace(with_nan.find(three), 7, "[NaN,2,3]")}},
                        "parse error"));
  out.push_back(invalid("json_infinity_literal",
                        {{"scene.gltf", std::string(with_nan).replace(with_nan.find(three), 7, "[Infinity,2,3]")}},
                        "parse error"));
  out.push_back(invalid("json_number_beyond_double",
                        {{"scene.gltf", std::string(with_nan).replace(with_nan.find(three), 7, "[1e400,2,3]")}},
                        "number"));
  // Deep nesting in an extras value: 100000 arrays (JSON parsers that recurse overflow the stack).
  std::string deep = text.substr(0, text.size() - 1) + ",\"extras\":" + std::string(100000, '[') +
                     std::string(100000, ']') + "}";
  out.push_back(invalid("json_nested_100000_deep", {{"scene.gltf", deep}}, "nested"));
}

// ---- accessors, buffer views, indices, types --------------------------------

void add_accessor_cases(std::vector<HostileCase>& out) {
  out.push_back(edited("accessor_count_beyond_view", "reads bytes [0, 480) beyond its buffer view of 36 bytes",
                       [](json& j) { j["accessors"][0]["count"] = 40; }));
  out.push_back(edited("accessor_offset_beyond_view", "beyond its buffer view of 36 bytes",
                       [](json& j) { j["accessors"][0]["byteOffset"] = 1000; }));
  out.push_back(edited("view_offset_beyond_buffer", "beyond buffer 0",
                       [](json& j) { j["bufferViews"][0]["byteOffset"] = 40; }));
  out.push_back(edited("view_length_beyond_buffer", "spans bytes [0, 1000000000) beyond buffer 0 of 42 bytes",
                       [](json& j) { j["bufferViews"][0]["byteLength"] = 1000000000; }));
  out.push_back(edited("view_offset_2_63", "beyond buffer 0",
                       [](json& j) { j["bufferViews"][0]["byteOffset"] = uint64_t(1) << 63; }));
  out.push_back(edited("stride_below_element", "has byteStride 4, less than the 12-byte elements",
                       [](json& j) { j["bufferViews"][0]["byteStride"] = 4; }));
  out.push_back(edited("stride_not_multiple_of_4", "byteStride",
                       [](json& j) { j["bufferViews"][0]["byteStride"] = 13; }));
  out.push_back(edited("index_beyond_vertex_count", "element 2 is index 7, beyond the vertex count 3", [](json& j) {
    Doc d;
    const int pos = d.positions(kTri);
    d.triangle_mesh(pos, d.indices(std::vector<uint16_t>{0, 1, 7}));
    j = gltf_json(d);
  }));
  out.push_back(edited("index_u32_max", "is index 4294967295, beyond the vertex count 3", [](json& j) {
    Doc d;
    const int pos = d.positions(kTri);
    d.triangle_mesh(pos, d.indices(std::vector<uint32_t>{0, 0xFFFFFFFFu, 2}));
    j = gltf_json(d);
  }));
  out.push_back(edited("float_indices", "wrong type: SCALAR of FLOAT, expected SCALAR of UNSIGNED_BYTE", [](json& j) {
    Doc d;
    const int pos = d.positions(kTri);
    const std::vector<float> ids = {0, 1, 2};
    d.triangle_mesh(pos, d.accessor(d.view(ids), loader_test::kFloat, 3, "SCALAR"));
    j = gltf_json(d);
  }));
  out.push_back(edited("indices_vec3", "wrong type: VEC3 of UNSIGNED_SHORT, expected SCALAR",
                       [](json& j) { j["accessors"][1]["type"] = "VEC3"; j["accessors"][1]["count"] = 1; }));
  out.push_back(edited("position_unsigned_short", "wrong type: VEC3 of UNSIGNED_SHORT, expected VEC3 of FLOAT",
                       [](json& j) { j["accessors"][0]["componentType"] = loader_test::kUShort; }));
  out.push_back(edited("position_vec2", "wrong type: VEC2 of FLOAT, expected VEC3 of FLOAT",
                       [](json& j) { j["accessors"][0]["type"] = "VEC2"; }));
  out.push_back(edited("position_bad_component_type", "componentType",
                       [](json& j) { j["accessors"][0]["componentType"] = 9999; }));
  out.push_back(edited("position_missing_accessor", "missing accessor 42 (POSITION of mesh 0 primitive 0)",
                       [](json& j) { j["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 42; }));
  out.push_back(edited("view_missing_buffer", "missing buffer 3",
                       [](json& j) { j["bufferViews"][0]["buffer"] = 3; }));
  out.push_back(edited("missing_material", "refers to missing material 7",
                       [](json& j) { j["meshes"][0]["primitives"][0]["material"] = 7; }));
  out.push_back(edited("bad_primitive_mode", "has mode 9",
                       [](json& j) { j["meshes"][0]["primitives"][0]["mode"] = 9; }));
}

// ---- counts the bytes cannot back ---------------------------------------------

void add_count_cases(std::vector<HostileCase>& out) {
  for (uint64_t count : {uint64_t(1) << 31, uint64_t(1) << 32, ~uint64_t(0) >> 1})
    out.push_back(edited("position_count_" + std::to_string(count), "beyond its buffer view of 36 bytes",
                         [&](json& j) { j["accessors"][0]["count"] = count; }));
  out.push_back(edited("index_count_2_31", "beyond its buffer view of 6 bytes",
                       [](json& j) { j["accessors"][1]["count"] = uint64_t(1) << 31; }));
  out.push_back(edited("count_2_31_without_view", "elements without a buffer view", [](json& j) {
    j["accessors"][0].erase("bufferView");
    j["accessors"][0]["count"] = uint64_t(1) << 31;
  }));
  out.push_back(edited("count_2_24_without_view", "elements without a buffer view", [](json& j) {
    j["accessors"][0].erase("bufferView");
    j["accessors"][0]["count"] = uint64_t(1) << 24;
  }));
  out.push_back(edited("sparse_count_2_31", "sparse count of 2147483648", [](json& j) {
    j["accessors"][0]["sparse"] = {{"count", uint64_t(1) << 31},
                                   {"indices", {{"bufferView", 1}, {"componentType", loader_test::kUShort}}},
                                   {"values", {{"bufferView", 0}}}};
  }));
  out.push_back(edited("sparse_indices_beyond_view", "sparse indices reads bytes [0, 1000) beyond its buffer view of 6 bytes", [](json& j) {
    j["accessors"][0].erase("bufferView");
    j["accessors"][0]["count"] = 1000;
    j["accessors"][0]["sparse"] = {{"count", 1000},
                                   {"indices", {{"bufferView", 1}, {"componentType", loader_test::kUByte}}},
                                   {"values", {{"bufferView", 0}}}};
  }));
  // 2^31 bytes claimed by a 42-byte data URI, and by a 42-byte file.
  out.push_back(edited("buffer_length_2_31_data_uri", "holds 42 bytes where the buffer's byteLength says 2147483648",
                       [](json& j) { j["buffers"][0]["byteLength"] = uint64_t(1) << 31; }));
  Doc d = base_doc();
  json ext = gltf_json(d);
  ext["buffers"][0] = {{"uri", "data.bin"}, {"byteLength", uint64_t(1) << 31}};
  out.push_back(invalid("buffer_length_2_31_file", {{"scene.gltf", ext.dump()}, {"data.bin", d.bin}}, "data.bin"));
  // Instances multiply triangles: 4096 nodes of one mesh whose 2^17
  // triangles reuse 3 vertices (u8 indices: 393 KB of file) would be 2^29 triangles.
  Doc big;
  const int pos = big.positions(kTri);
  std::vector<uint8_t> ids(3 << 17);
  for (size_t i = 0; i < ids.size(); ++i) ids[i] = uint8_t(i % 3);
  big.triangle_mesh(pos, big.indices(ids));
  json nodes = json::array(), roots = json::array();
  for (int i = 0; i < 4096; ++i) {
    nodes.push_back({{"mesh", 0}});
    roots.push_back(i);
  }
  big.j["nodes"] = nodes;
  big.j["scenes"] = {{{"nodes", roots}}};
  json bj = big.j;
  bj["buffers"] = {{{"byteLength", big.bin.size()}}};
  out.push_back(invalid("instances_2_29_triangles", {{"scene.glb", glb(bj, big.bin)}},
                        "536870912 triangles"));
}

// ---- the node hierarchy --------------------------------------------------------

void add_node_cases(std::vector<HostileCase>& out) {
  out.push_back(edited("node_self_cycle", "node 0 is reached twice",
                       [](json& j) { j["nodes"][0]["children"] = {0}; }));
  out.push_back(edited("node_cycle_of_3", "is reached twice", [](json& j) {
    j["nodes"][0]["children"] = {1};
    j["nodes"][1] = {{"children", {2}}};
    j["nodes"][2] = {{"children", {0}}, {"mesh", 0}};
  }));
  out.push_back(edited("node_cycle_without_scene", "node 0 is in a cycle (node 0 -> node 1 -> node 0)", [](json& j) {
    j.erase("scenes");  // every node is a child: no roots, nothing drawn, unless the cycle is found
    j["nodes"][0]["children"] = {1};
    j["nodes"][1] = {{"children", {0}}, {"mesh", 0}};
  }));
  out.push_back(edited("node_shared_child", "node 2 is reached twice", [](json& j) {
    j["nodes"] = {{{"children", {2}}}, {{"children", {2}}}, {{"mesh", 0}}};
    j["scenes"][0]["nodes"] = {0, 1};
  }));
  out.push_back(edited("node_missing_child", "refers to missing node 99",
                       [](json& j) { j["nodes"][0]["children"] = {99}; }));
  out.push_back(edited("node_negative_child", "node",
                       [](json& j) { j["nodes"][0]["children"] = {-1}; }));
  out.push_back(edited("scene_missing_node", "refers to missing node 5",
                       [](json& j) { j["scenes"][0]["nodes"] = {5}; }));
  out.push_back(edited("default_scene_missing", "the default scene 3 does not exist",
                       [](json& j) { j["scene"] = 3; }));
  out.push_back(edited("node_matrix_of_5", "has a matrix of 5 numbers, expected 16",
                       [](json& j) { j["nodes"][0]["matrix"] = {1, 0, 0, 0, 1}; }));
  // A chain of 20000 nodes, each a child of the one before, each drawing
  // the triangle a little further along: valid, and must render.
  Doc d = base_doc();
  json nodes = json::array();
  for (int i = 0; i < 20000; ++i) {
    json n = {{"mesh", 0}, {"translation", {0.0, 0.0, -1e-4}}};
    if (i + 1 < 20000) n["children"] = {i + 1};
    nodes.push_back(n);
  }
  d.j["nodes"] = nodes;
  d.j["scenes"] = {{{"nodes", {0}}}};
  out.push_back(valid("hierarchy_20000_deep", {{"scene.glb", glb_of(d)}}));
  // Transforms beyond float: the triangles are dropped, and a scene with
  // nothing left to render is refused (--allow-empty renders it).
  Doc far = base_doc();
  far.j["nodes"][0]["scale"] = {1e300, 1e300, 1e300};
  out.push_back(invalid("scale_1e300", {{"scene.gltf", far.text()}},
                        "nothing to render: its only triangle has NaN, infinite or huge coordinates (dropped)"));
}

// ---- external files, URIs, links ------------------------------------------------

void add_uri_cases(std::vector<HostileCase>& out) {
  Doc d = base_doc();
  auto with_uri = [&](const std::string& uri) {
    json j = gltf_json(d);
    j["buffers"][0]["uri"] = uri;
    return j.dump();
  };
  out.push_back(valid("external_buffer", {{"scene.gltf", with_uri("data.bin")}, {"data.bin", d.bin}}));
  out.push_back(invalid("missing_external_buffer", {{"scene.gltf", with_uri("missing.bin")}}, "missing.bin"));
  out.push_back(invalid("external_buffer_too_short", {{"scene.gltf", with_uri("data.bin")}, {"data.bin", d.bin.substr(0, 20)}},
                        "data.bin"));
  out.push_back(invalid("external_buffer_is_folder", {{"scene.gltf", with_uri("folder")}, {"folder/x", ""}}, "folder"));
  // Base64 that is not base64.
  const std::string payload = loader_test::base64(d.bin);
  std::string bad = payload;
  bad[5] = '!';
  bad[6] = '*';
  out.push_back(invalid("base64_bad_characters", {{"scene.gltf", with_uri("data:application/octet-stream;base64," + bad)}},
                        "not base64"));
  std::string padded = payload;
  padded[4] = '=';
  out.push_back(invalid("base64_padding_inside", {{"scene.gltf", with_uri("data:application/octet-stream;base64," + padded)}},
                        "not base64"));
  out.push_back(invalid("base64_length_not_multiple_of_4",
                        {{"scene.gltf", with_uri("data:application/octet-stream;base64," + payload.substr(1))}},
                        "not a multiple of 4"));
  out.push_back(invalid("data_uri_not_base64", {{"scene.gltf", with_uri("data:application/octet-stream,AAAA")}},
                        "is a data URI that is not base64"));
  out.push_back(invalid("data_uri_without_comma", {{"scene.gltf", with_uri("data:application/octet-stream;base64")}},
                        "without a ','"));
  // Extensions.
  json req = gltf_json(d);
  req["extensionsUsed"] = {"KHR_draco_mesh_compression"};
  req["extensionsRequired"] = {"KHR_draco_mesh_compression"};
  out.push_back(gltf_case("required_extension_draco", req,
                          "requires the glTF extension KHR_draco_mesh_compression, which vkrt does not implement"));
  req["extensionsUsed"] = {"EXT_meshopt_compression"};
  req["extensionsRequired"] = {"EXT_meshopt_compression"};
  out.push_back(gltf_case("required_extension_meshopt", req, "requires the glTF extension EXT_meshopt_compression"));
  // Paths that leave the folder: the scene is in scene/, the file beside it.
  auto escaping = [&](const std::string& name, const std::string& uri, const std::string& error) {
    out.push_back(invalid(name, {{"scene/scene.gltf", with_uri(uri)}, {"outside.bin", d.bin}}, error));
  };
  escaping("uri_parent", "../outside.bin", "buffer 0's URI '../outside.bin' resolves outside the scene's folder");
  escaping("uri_parent_via_sub", "sub/../../outside.bin", "resolves outside the scene's folder");
  escaping("uri_percent_encoded_parent", "%2E%2E/outside.bin", "resolves outside the scene's folder");
  escaping("uri_absolute", "/etc/passwd", "buffer 0's URI '/etc/passwd' is an absolute path");
  escaping("uri_file_scheme", "file:///etc/passwd", "uses the URI scheme 'file:'");
  escaping("uri_http_scheme", "http://example.com/x.bin", "uses the URI scheme 'http:'");
  escaping("uri_empty", "", "buffer 0's URI");
  HostileCase link_file = invalid("symlink_file_out_of_folder", {{"scene.gltf", with_uri("link.bin")}},
                                  "buffer 0's URI 'link.bin' resolves outside the scene's folder");
  link_file.symlinks = {{"link.bin", "/etc/passwd"}};
  out.push_back(link_file);
  HostileCase link_dir = invalid("symlink_folder_out_of_folder", {{"scene.gltf", with_uri("root/etc/passwd")}},
                                 "resolves outside the scene's folder");
  link_dir.symlinks = {{"root", "/"}};
  out.push_back(link_dir);
  HostileCase link_up = invalid("symlink_relative_up", {{"scene/scene.gltf", with_uri("up/outside.bin")}, {"outside.bin", d.bin}},
                                "resolves outside the scene's folder");
  link_up.symlinks = {{"scene/up", ".."}};
  out.push_back(link_up);
  // An image URI that leaves the folder.
  Doc t = base_doc();
  t.j["meshes"][0]["primitives"][0]["material"] = 0;
  t.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  t.j["textures"] = {{{"source", 0}}};
  t.j["images"] = {{{"uri", "../secret.png"}}};
  out.push_back(invalid("image_uri_outside", {{"scene/scene.gltf", t.text()}, {"secret.png", png_declaring(1, 1)}},
                        "image 0's URI '../secret.png' resolves outside the scene's folder"));
}

// ---- textures ------------------------------------------------------------------------

// The base triangle with a base colour texture whose image is `image` (a
// json image object), with texture coordinates.
Doc textured(const json& image) {
  Doc d = base_doc();
  json& prim = d.j["meshes"][0]["primitives"][0];
  prim["material"] = 0;
  prim["attributes"]["TEXCOORD_0"] = d.vec2s({{0, 0}, {1, 0}, {0, 1}});
  d.j["materials"] = {{{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}}}};
  d.j["textures"] = {{{"source", 0}}};
  d.j["images"] = json::array({image});
  return d;
}

void add_texture_cases(std::vector<HostileCase>& out) {
  out.push_back(valid("texture_png", {{"scene.gltf", textured({{"uri", loader_test::kPng2x1}}).text()}}));
  out.push_back(valid("texture_garbage", {{"scene.gltf", textured({{"uri", loader_test::kNotAnImage}}).text()}},
                      "image 0 (texture 0) cannot be decoded"));
  out.push_back(valid("texture_garbage_file", {{"scene.gltf", textured({{"uri", "garbage.png"}}).text()},
                                               {"garbage.png", std::string(4096, '\x5a')}},
                      "image 0 (texture 0) cannot be decoded"));
  out.push_back(valid("texture_missing_file", {{"scene.gltf", textured({{"uri", "missing.png"}}).text()}},
                      "could not be read from 'missing.png'"));
  // PNG and JPEG headers that declare more pixels than the file holds.
  const std::string limit = "at most 16384 pixels a side";
  out.push_back(valid("texture_png_100000x100000",
                      {{"scene.gltf", textured({{"uri", data_uri("image/png", png_declaring(100000, 100000))}}).text()}},
                      "declares 100000x100000 pixels"));
  out.push_back(valid("texture_png_100000x100000_file",
                      {{"scene.gltf", textured({{"uri", "huge.png"}}).text()}, {"huge.png", png_declaring(100000, 100000)}},
                      limit));
  out.push_back(valid("texture_png_16384x16384",
                      {{"scene.gltf", textured({{"uri", data_uri("image/png", png_declaring(16384, 16384))}}).text()}},
                      "declares 16384x16384 pixels"));
  out.push_back(valid("texture_png_2_31_wide",
                      {{"scene.gltf", textured({{"uri", data_uri("image/png", png_declaring(1u << 31, 1))}}).text()}},
                      "image 0 (texture 0)"));
  out.push_back(valid("texture_png_truncated",
                      {{"scene.gltf", textured({{"uri", data_uri("image/png", png_declaring(64, 64))}}).text()}},
                      "image 0 (texture 0) cannot be decoded"));
  // One pixel declared, 1 GiB of zeros in 1 MB of zlib: stb_image would grow its buffer to 2 GiB.
  out.push_back(valid("texture_png_zip_bomb_1_GiB",
                      {{"scene.gltf", textured({{"uri", "bomb.png"}}).text()},
                       {"bomb.png", png_bytes(1, 1, zlib_zeros_impl(uint64_t(1) << 30))}},
                      "image 0 (texture 0) cannot be decoded (PNG and JPEG are supported): outofmem"));
  out.push_back(valid("texture_jpeg_65535x65535",
                      {{"scene.gltf", textured({{"uri", data_uri("image/jpeg", jpeg_declaring(65535, 65535))}}).text()}},
                      "declares 65535x65535 pixels"));
  // The image in a buffer view: garbage, and a view beyond the buffer (an error: the file is malformed).
  Doc view = textured({{"bufferView", 0}, {"mimeType", "image/png"}});
  out.push_back(valid("texture_buffer_view_garbage", {{"scene.gltf", view.text()}},
                      "image 0 (texture 0) cannot be decoded"));
  Doc beyond = textured({{"bufferView", 3}, {"mimeType", "image/png"}});
  beyond.push("bufferViews", {{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 1u << 30}});
  out.push_back(invalid("texture_buffer_view_beyond_buffer", {{"scene.gltf", beyond.text()}}, "beyond buffer 0"));
  Doc missing = textured({{"uri", loader_test::kPng2x1}});
  missing.j["textures"][0]["source"] = 9;
  out.push_back(invalid("texture_missing_image", {{"scene.gltf", missing.text()}}, "refers to missing image 9"));
}

}  // namespace

std::string png_file(uint32_t width, uint32_t height, const std::string& zlib) { return png_bytes(width, height, zlib); }

std::string zlib_zeros(uint64_t bytes) { return zlib_zeros_impl(bytes); }

// ---- EXT_mesh_gpu_instancing and animations (issue 23) ---------------------

void add_instancing_and_animation_cases(std::vector<HostileCase>& out) {
  // Three instances of the triangle (accessor 2: their translations): renders.
  Doc d = base_doc();
  const int t = d.positions({{0, 0, 0}, {2, 0, 0}, {0, 2, 0}});
  d.j["nodes"][0]["extensions"] = {{"EXT_mesh_gpu_instancing", {{"attributes", {{"TRANSLATION", t}}}}}};
  d.j["extensionsUsed"] = json::array({"EXT_mesh_gpu_instancing"});
  out.push_back(valid("instancing_three", {{"scene.gltf", d.text()}}));
  json many = gltf_json(d);
  many["accessors"][t]["count"] = uint64_t(1) << 31;
  out.push_back(gltf_case("instancing_2_31_instances", many, "instances of 1 triangles, more than vkrt's limit"));
  // Scales read from the POSITION accessor (3 values for 3 instances): the
  // first instance has scale 0, a degenerate triangle, and the others draw.
  json zero = gltf_json(d);
  zero["nodes"][0]["extensions"]["EXT_mesh_gpu_instancing"]["attributes"]["SCALE"] = 0;
  out.push_back(valid("instancing_zero_scale", {{"scene.gltf", zero.dump()}}));
  // An animation over the node (the render shows the nodes as they are and says so).
  Doc a = base_doc();
  const std::vector<float> times = {0.0f, 1.0f};
  const int in = a.accessor(a.view(times), loader_test::kFloat, 2, "SCALAR");
  const int outv = a.positions({{0, 0, 0}, {1, 0, 0}});
  a.j["animations"] = json::array({{{"samplers", json::array({{{"input", in}, {"output", outv}}})},
                                    {"channels", json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
  out.push_back(valid("animation_translation", {{"scene.gltf", a.text()}}, "1 animation: not played"));
}

std::vector<HostileCase> hostile_corpus() {
  std::vector<HostileCase> out;
  add_glb_cases(out);
  add_json_cases(out);
  add_accessor_cases(out);
  add_count_cases(out);
  add_node_cases(out);
  add_uri_cases(out);
  add_texture_cases(out);
  add_instancing_and_animation_cases(out);
  return out;
}

void write_hostile_case(const HostileCase& c, const std::filesystem::path& folder) {
  namespace fs = std::filesystem;
  fs::create_directories(folder);
  for (const HostileFile& f : c.files) {
    const fs::path path = folder / f.path;
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(f.bytes.data(), std::streamsize(f.bytes.size()));
    if (!out) throw std::runtime_error("cannot write " + path.string());
  }
  for (const auto& [link, target] : c.symlinks) {
    const fs::path path = folder / link;
    if (path.has_parent_path()) fs::create_directories(path.parent_path());
    std::error_code ec;
    fs::remove(path, ec);
    fs::create_symlink(target, path);
  }
}

}  // namespace vkrt::test
