// The little-endian binary formats of docs/formats.md: rays (32-byte
// records), hits (16-byte records), triangles (36-byte records).
#pragma once
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "ray.h"

namespace vkrt {

std::vector<gpu::Ray> read_rays(const std::string& path);
void write_rays(const std::string& path, std::span<const gpu::Ray> rays);
std::vector<gpu::Hit> read_hits(const std::string& path);
void write_hits(const std::string& path, std::span<const gpu::Hit> hits);
// 3 positions per triangle, written as float32 x, y, z for v0, v1, v2.
void write_triangles(const std::string& path, std::span<const glm::vec3> positions);
std::vector<glm::vec3> read_triangles(const std::string& path);

}  // namespace vkrt
