// The one top-down build loop of the CPU builders (after madmann91/bvh v2's
// TopDownSahBuilder::build, whose builders differ only in try_split): a
// stack of tasks, one per node of the BuildTree. A builder's try_split
// (const Task&, BuildNode& node, uint32_t node_index) sets the node's box and
// either returns the two child tasks, or nothing: the node becomes a leaf
// over the task's range (task.first, task.count). Children are allocated in pairs and the left one
// is built first, so every builder lays out its nodes the same way.
#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "bvh/bvh.hpp"

namespace vkrt::detail {

template <typename Task>
using ChildTasks = std::optional<std::pair<Task, Task>>;

// Builds the subtree of `root` into `nodes`, its root at nodes[root_node]
// (which must exist).
template <typename Task, typename TrySplit>
void build_top_down(std::vector<BuildNode>& nodes, uint32_t root_node, const Task& root, TrySplit&& try_split) {
  struct Item {
    uint32_t node;
    Task task;
  };
  std::vector<Item> stack{{root_node, root}};
  while (!stack.empty()) {
    const Item item = stack.back();
    stack.pop_back();
    ChildTasks<Task> children = try_split(item.task, nodes[item.node], item.node);
    if (!children) {
      nodes[item.node].first = item.task.first;
      nodes[item.node].count = item.task.count;
      continue;
    }
    const uint32_t left = static_cast<uint32_t>(nodes.size());
    nodes.resize(left + 2);
    nodes[item.node].left = left;
    nodes[item.node].right = left + 1;
    stack.push_back({left + 1, std::move(children->second)});
    stack.push_back({left, std::move(children->first)});
  }
}

}  // namespace vkrt::detail
