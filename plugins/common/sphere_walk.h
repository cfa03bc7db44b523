// SPDX-License-Identifier: GPL-3.0-or-later
// The neighbourhood walk of the MEPP curvature and MSDM code: from a centre vertex,
// follow edges depth-first while they stay inside the ball of a given radius; an
// edge that leaves the ball is clipped at the sphere and not followed further.
//
// Which edges are walked (EdgeRule): MEPP and MEPP2 take every edge of the centre,
// and from any other reached vertex v only the edges that point away from the
// centre, (p(w) − p(v))·(p(v) − o) > 0; edges roughly tangent to the sphere around
// the centre are skipped, so the curvature tensor over those edges comes out about
// 10–20 % low. The complete rule walks every edge of every reached vertex (each edge
// between two reached vertices is then seen from both ends). A reached vertex is
// expanded once. The visitor sees the walked edges in the order MEPP's stack-based
// walk produces them, which the order-sensitive covariance of MSDM relies on.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "surface_graph.h"

namespace meshqa {

enum class EdgeRule {
  MeppOutward,  // MEPP / MEPP2: beyond the centre, only edges pointing away from it
  Complete,     // every edge of every reached vertex
};

// Per-thread scratch of the walk: a visited stamp per vertex (so nothing is
// cleared between walks) and the stack. Reuse one per thread.
class WalkBuffers {
 public:
  // Starts a new walk over a graph of n vertices; returns the stamp of this walk.
  std::uint32_t begin(std::size_t n) {
    if (stamp_.size() != n || epoch_ == UINT32_MAX) {
      stamp_.assign(n, 0);
      epoch_ = 0;
    }
    stack_.clear();
    return ++epoch_;
  }
  std::vector<std::uint32_t>& stamp() { return stamp_; }
  std::vector<std::uint32_t>& stack() { return stack_; }

 private:
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint32_t> stack_;
  std::uint32_t epoch_ = 0;
};

// One walked edge, from a reached vertex towards a neighbour.
struct WalkedEdge {
  std::uint32_t from = 0;
  std::uint32_t to = 0;
  std::uint32_t slot = 0;      // index into SurfaceGraph::neighbour / tensor_weight
  double edge[3] = {0, 0, 0};  // p(to) − p(from)
  // Part of the edge inside the ball, measured from `from`: 1 when `to` is inside
  // (then `to` is reached), else the parameter where the edge meets the sphere.
  double fraction = 1;
  bool reached = true;
  bool first_visit = false;  // `to` was reached by this edge for the first time
};

namespace detail {

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// Larger root t of ‖rel + t·e‖ = r, for p(from) inside the ball (so t ≥ 0); kept
// below 1 because the caller has established that p(to) lies outside.
inline double sphere_exit(const double* rel, const double* e, double r2) {
  const double a = dot3(e, e);
  const double b = 2.0 * dot3(e, rel);
  const double c = dot3(rel, rel) - r2;
  const double delta = b * b - 4.0 * a * c;
  double t = (-b + std::sqrt(delta > 0 ? delta : 0.0)) / (2.0 * a);
  if (!(t >= 0)) t = 0;
  return t < 1 ? t : 1;
}

}  // namespace detail

// Walks the ball of `radius` around `centre` and calls visit(const WalkedEdge&) for
// every walked edge.
template <class Visitor>
void walk_ball(const SurfaceGraph& graph, std::uint32_t centre, double radius, EdgeRule rule, WalkBuffers& buffers,
               Visitor&& visit) {
  const bool outward_only = rule == EdgeRule::MeppOutward;
  const std::uint32_t stamp = buffers.begin(graph.vertex_count());
  std::vector<std::uint32_t>& seen = buffers.stamp();
  std::vector<std::uint32_t>& stack = buffers.stack();
  const double* o = graph.position(centre);
  const double r2 = radius * radius;
  seen[centre] = stamp;
  stack.push_back(centre);
  WalkedEdge step;
  while (!stack.empty()) {
    const std::uint32_t v = stack.back();
    stack.pop_back();
    const double* p = graph.position(v);
    const double rel[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    for (std::uint32_t s = graph.first[v], end = graph.first[v + 1]; s != end; ++s) {
      const std::uint32_t w = graph.neighbour[s];
      const double* q = graph.position(w);
      step.edge[0] = q[0] - p[0];
      step.edge[1] = q[1] - p[1];
      step.edge[2] = q[2] - p[2];
      if (outward_only && v != centre && !(detail::dot3(step.edge, rel) > 0.0)) continue;
      const double to_centre[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
      step.from = v;
      step.to = w;
      step.slot = s;
      // Inside test on the end point rather than on the root: the same set
      // mathematically (p(v) is inside), and it needs no square root.
      step.reached = detail::dot3(to_centre, to_centre) <= r2;
      step.first_visit = false;
      if (step.reached) {
        step.fraction = 1;
        if (seen[w] != stamp) {
          seen[w] = stamp;
          stack.push_back(w);
          step.first_visit = true;
        }
      } else {
        step.fraction = detail::sphere_exit(rel, step.edge, r2);
      }
      visit(static_cast<const WalkedEdge&>(step));
    }
  }
}

// Scratch of the nested walk: per vertex a stamp and the smallest ball reaching it,
// and one stack per ball.
class NestedWalkBuffers {
 public:
  std::uint32_t begin(std::size_t n, int balls) {
    if (stamp_.size() != n || epoch_ == UINT32_MAX) {
      stamp_.assign(n, 0);
      level_.assign(n, 0);
      epoch_ = 0;
    }
    stacks_.resize(static_cast<std::size_t>(balls));
    for (auto& stack : stacks_) stack.clear();
    return ++epoch_;
  }
  std::vector<std::uint32_t>& stamp() { return stamp_; }
  std::vector<std::uint8_t>& level() { return level_; }
  std::vector<std::uint32_t>& stack(int ball) { return stacks_[static_cast<std::size_t>(ball)]; }

 private:
  std::vector<std::uint32_t> stamp_;
  std::vector<std::uint8_t> level_;
  std::vector<std::vector<std::uint32_t>> stacks_;
  std::uint32_t epoch_ = 0;
};

// One walked edge of the nested walk.
struct NestedEdge {
  std::uint32_t from = 0, to = 0, slot = 0;
  double edge[3] = {0, 0, 0};  // p(to) − p(from)
  double rel[3] = {0, 0, 0};   // p(from) − o
  int from_ball = 0;           // smallest ball whose walk reaches `from`
  int to_ball = 0;             // smallest ball from from_ball on containing `to` (the count if none)
};

// Part of a walked edge inside the ball of squared radius r2, for a ball that does
// not contain the edge's end.
inline double exit_fraction(const NestedEdge& e, double r2) { return detail::sphere_exit(e.rel, e.edge, r2); }

// The walks of walk_ball for several nested balls (radii ascending, at most 255) at
// once: every edge is walked once instead of once per ball. A vertex belongs to the
// walk of ball k from the smallest ball whose walk reaches it on (its level); the
// walks are expanded level by level, so a level is final when its vertex is expanded.
//   on_vertex(v, level)       once per reached vertex, the centre first (level 0);
//   on_edge(const NestedEdge&) per walked edge: it belongs to the walks of balls
//                              from_ball .. count-1, and leaves balls
//                              from_ball .. to_ball-1 (clipped there).
template <class OnVertex, class OnEdge>
void walk_nested_balls(const SurfaceGraph& graph, std::uint32_t centre, const double* radii, int count, EdgeRule rule,
                       NestedWalkBuffers& buffers, OnVertex&& on_vertex, OnEdge&& on_edge) {
  const bool outward_only = rule == EdgeRule::MeppOutward;
  const std::uint32_t stamp = buffers.begin(graph.vertex_count(), count);
  std::vector<std::uint32_t>& seen = buffers.stamp();
  std::vector<std::uint8_t>& level = buffers.level();
  double r2[256];
  for (int k = 0; k < count; ++k) r2[k] = radii[k] * radii[k];
  const double* o = graph.position(centre);
  seen[centre] = stamp;
  level[centre] = 0;
  buffers.stack(0).push_back(centre);
  NestedEdge step;
  // The neighbours of a vertex are measured a chunk at a time without branches
  // (which edges point outward and which balls hold the far end are as good as
  // random), then the walked ones are visited in slot order.
  constexpr std::uint32_t kChunk = 32;
  double edge[kChunk][3];
  int inside[kChunk];
  for (int k = 0; k < count; ++k) {
    std::vector<std::uint32_t>& stack = buffers.stack(k);
    while (!stack.empty()) {
      const std::uint32_t v = stack.back();
      stack.pop_back();
      if (level[v] != k) continue;  // reached by a smaller ball since it was stacked
      on_vertex(v, k);
      const double* p = graph.position(v);
      step.rel[0] = p[0] - o[0], step.rel[1] = p[1] - o[1], step.rel[2] = p[2] - o[2];
      step.from = v;
      step.from_ball = k;
      const bool every_edge = !outward_only || v == centre;
      for (std::uint32_t chunk = graph.first[v], end = graph.first[v + 1]; chunk < end; chunk += kChunk) {
        const std::uint32_t size = end - chunk < kChunk ? end - chunk : kChunk;
        std::uint32_t walked = 0;
        for (std::uint32_t j = 0; j < size; ++j) {
          const double* q = graph.position(graph.neighbour[chunk + j]);
          double* e = edge[j];
          e[0] = q[0] - p[0], e[1] = q[1] - p[1], e[2] = q[2] - p[2];
          const bool outward = every_edge | (detail::dot3(e, step.rel) > 0.0);
          const double to_centre[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
          const double d2 = detail::dot3(to_centre, to_centre);
          // The balls that do not hold the far end are those below its smallest one.
          int in = k;
          for (int b = k; b < count; ++b) in += !(d2 <= r2[b]);
          inside[j] = in;
          walked |= static_cast<std::uint32_t>(outward) << j;
        }
        for (; walked != 0; walked &= walked - 1) {
          const int j = __builtin_ctz(walked);
          const std::uint32_t s = chunk + static_cast<std::uint32_t>(j);
          const std::uint32_t w = graph.neighbour[s];
          step.edge[0] = edge[j][0], step.edge[1] = edge[j][1], step.edge[2] = edge[j][2];
          step.to = w;
          step.slot = s;
          step.to_ball = inside[j];
          on_edge(static_cast<const NestedEdge&>(step));
          if (inside[j] == count) continue;
          if (seen[w] != stamp || inside[j] < level[w]) {
            seen[w] = stamp;
            level[w] = static_cast<std::uint8_t>(inside[j]);
            buffers.stack(inside[j]).push_back(w);
          }
        }
      }
    }
  }
}

}  // namespace meshqa
