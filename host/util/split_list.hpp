// The items of a comma-separated option value ("a,b,,c" → a, b, c).
#pragma once
#include <sstream>
#include <string>
#include <vector>

namespace vkrt {

inline std::vector<std::string> split_list(const std::string& list) {
  std::vector<std::string> out;
  std::stringstream in(list);
  for (std::string item; std::getline(in, item, ',');)
    if (!item.empty()) out.push_back(item);
  return out;
}

}  // namespace vkrt
