// A bounding-circle hierarchy over obstacles (the broad phase of the collision queries): each
// node holds a circle that contains the enclosing circles of every obstacle below it, so a
// query that proves a node's circle harmless (a motion that never comes near it, a
// configuration whose margin to it is already larger than the best found) skips the whole
// subtree. Built in O(n log n) from the obstacles' enclosing circles; storage is supplied by
// the caller (fixed-size Buffers for firmware), nothing is allocated here.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "scara_planner/types.hpp"

namespace scara_planner {
namespace detail {

struct BoundingNode {
  CircleObstacle bound;     ///< contains every obstacle's enclosing circle below this node
  std::uint32_t first = 0;  ///< leaf: first index into the item order; inner: left child
  std::uint32_t count = 0;  ///< leaf: number of items (> 0); inner: 0 (right child = left + 1)
};

/// The smallest-radius circle about the centre of the items' bounding box that contains every
/// item circle (items: indices into circles).
inline CircleObstacle enclose(const CircleObstacle* circles, const std::uint32_t* items, std::size_t n) {
  double lo_x = circles[items[0]].x, hi_x = lo_x, lo_y = circles[items[0]].y, hi_y = lo_y;
  for (std::size_t i = 1; i < n; ++i) {
    const CircleObstacle& c = circles[items[i]];
    lo_x = std::min(lo_x, c.x - c.radius);
    hi_x = std::max(hi_x, c.x + c.radius);
    lo_y = std::min(lo_y, c.y - c.radius);
    hi_y = std::max(hi_y, c.y + c.radius);
  }
  const CircleObstacle& c0 = circles[items[0]];
  lo_x = std::min(lo_x, c0.x - c0.radius);
  hi_x = std::max(hi_x, c0.x + c0.radius);
  lo_y = std::min(lo_y, c0.y - c0.radius);
  hi_y = std::max(hi_y, c0.y + c0.radius);
  const double cx = 0.5 * (lo_x + hi_x), cy = 0.5 * (lo_y + hi_y);
  double r = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const CircleObstacle& c = circles[items[i]];
    r = std::max(r, std::hypot(c.x - cx, c.y - cy) + c.radius);
  }
  // Rounding of the sums must never leave a child outside.
  return CircleObstacle{cx, cy, r * (1.0 + 1e-12) + 1e-12};
}

constexpr std::size_t kLeafSize = 4;
/// Maps with at most this many obstacles scan them all: the hierarchy would not pay.
constexpr std::size_t kBroadPhaseThreshold = 16;

/// Builds the hierarchy over items[0, n) (reordered in place) into nodes (capacity >= 2 n);
/// returns the number of nodes (0 for n = 0). Splits at the median of the wider extent.
inline std::size_t buildBoundingTree(const CircleObstacle* circles, std::uint32_t* items, std::size_t n,
                                     BoundingNode* nodes) {
  if (n == 0) return 0;
  struct Job {
    std::uint32_t node, first, count;
  };
  Job stack[64];
  int top = 0;
  std::size_t used = 1;
  stack[top++] = Job{0, 0, static_cast<std::uint32_t>(n)};
  while (top > 0) {
    const Job j = stack[--top];
    BoundingNode& node = nodes[j.node];
    std::uint32_t* it = items + j.first;
    node.bound = enclose(circles, it, j.count);
    if (j.count <= kLeafSize || top + 2 > 64) {
      node.first = j.first;
      node.count = j.count;
      continue;
    }
    double lo_x = circles[it[0]].x, hi_x = lo_x, lo_y = circles[it[0]].y, hi_y = lo_y;
    for (std::uint32_t i = 1; i < j.count; ++i) {
      lo_x = std::min(lo_x, circles[it[i]].x);
      hi_x = std::max(hi_x, circles[it[i]].x);
      lo_y = std::min(lo_y, circles[it[i]].y);
      hi_y = std::max(hi_y, circles[it[i]].y);
    }
    const bool by_x = hi_x - lo_x >= hi_y - lo_y;
    const std::uint32_t half = j.count / 2;
    std::nth_element(it, it + half, it + j.count, [&](std::uint32_t a, std::uint32_t b) {
      return by_x ? circles[a].x < circles[b].x : circles[a].y < circles[b].y;
    });
    const std::uint32_t left = static_cast<std::uint32_t>(used);
    used += 2;
    node.first = left;
    node.count = 0;
    stack[top++] = Job{left, j.first, half};
    stack[top++] = Job{left + 1, j.first + half, j.count - half};
  }
  return used;
}

/// Depth-first visit: descend(node bound) decides whether a node's subtree may matter;
/// leaf(item) is called for every item of a leaf reached and returns false to stop the visit.
template <typename Descend, typename Leaf>
void visitBoundingTree(const BoundingNode* nodes, std::size_t n_nodes, const std::uint32_t* items,
                       Descend&& descend, Leaf&& leaf) {
  if (n_nodes == 0) return;
  std::uint32_t stack[64];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const BoundingNode& node = nodes[stack[--top]];
    if (!descend(node.bound)) continue;
    if (node.count > 0) {
      for (std::uint32_t i = 0; i < node.count; ++i)
        if (!leaf(items[node.first + i])) return;
      continue;
    }
    stack[top++] = node.first + 1;
    stack[top++] = node.first;
  }
}

}  // namespace detail
}  // namespace scara_planner
