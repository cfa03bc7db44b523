// SPDX-License-Identifier: GPL-3.0-or-later
#include "closest_point_tree.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "closest_on_triangle.h"
#include "meshqa/error.h"
#include "surface_graph.h"
#include "x86_lanes.h"

namespace meshqa {
namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

// The float nearest x on either side, by the bits and without branches: whether a
// conversion rounded up or down is a coin toss, and a branch on it was most of the
// build's time.
std::uint32_t bits_of(float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof f);
  return bits;
}
float float_of(std::uint32_t bits) {
  float f = 0;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}
constexpr std::uint32_t kSign = 0x80000000u;
float float_below(double x) {
  const auto f = static_cast<float>(x);
  const std::uint32_t bits = bits_of(f);
  // Positive: one less; negative or zero: one more in magnitude, negative.
  const std::uint32_t down = static_cast<std::int32_t>(bits) > 0 ? bits - 1 : (bits | kSign) + 1;
  return float_of(double{f} > x ? down : bits);
}
float float_above(double x) {
  const auto f = static_cast<float>(x);
  const std::uint32_t bits = bits_of(f);
  const std::uint32_t magnitude = bits & ~kSign;
  // Negative: one less in magnitude; positive or zero: one more, positive.
  const std::uint32_t up = (bits & kSign) != 0 && magnitude != 0 ? bits - 1 : magnitude + 1;
  return float_of(double{f} < x ? up : bits);
}

// Boxes are opened up to a hair beyond the best distance so far: a box whose
// computed distance rounds just above a triangle's that it holds is still opened,
// and every exactly tied triangle is met whatever the order of the search.
double opening_bound(double best) { return best + best * 0x1p-40; }

}  // namespace

struct ClosestPointTree::Box {
  double lo[3] = {kInfinity, kInfinity, kInfinity};
  double hi[3] = {-kInfinity, -kInfinity, -kInfinity};
  void add(const Box& b) {
    for (int axis = 0; axis < 3; ++axis)
      lo[axis] = std::min(lo[axis], b.lo[axis]), hi[axis] = std::max(hi[axis], b.hi[axis]);
  }
};

// Splits the sorted faces top down. A node takes a range and splits it in two where
// the leading bit of the codes changes (in the middle where all codes are equal),
// then splits the largest of its parts again, until it has eight parts or none of
// more than eight faces; a part of one face is a triangle child, a larger one a
// node (which, of at most eight faces, holds them as triangle children). Each
// split settles at least one more bit of the 63, or halves a range of equal codes,
// so no path is longer than 63 + 32 nodes.
struct ClosestPointTree::Builder {
  const std::vector<std::uint64_t>& keys;  // ascending
  const std::vector<Triangle>& triangles;
  const std::vector<PlainPoint>& points;
  std::vector<Node>& nodes;
  const double* origin;
  double margin;

  struct Range {
    std::uint32_t begin, end;
    std::uint32_t size() const { return end - begin; }
  };

  std::uint32_t split(const Range& r) const {
    const std::uint64_t first = keys[r.begin], last = keys[r.end - 1];
    if (first == last) return r.begin + r.size() / 2;
    const int bit = 63 - __builtin_clzll(first ^ last);
    const auto begin = keys.begin() + r.begin, end = keys.begin() + r.end;
    return static_cast<std::uint32_t>(
        std::partition_point(begin, end, [bit](std::uint64_t k) { return ((k >> bit) & 1) == 0; }) - keys.begin());
  }

  Box triangle_box(std::uint32_t t) const {
    Box box;
    for (const std::uint32_t c : triangles[t])
      for (int axis = 0; axis < 3; ++axis)
        box.lo[axis] = std::min(box.lo[axis], points[c][axis]), box.hi[axis] = std::max(box.hi[axis], points[c][axis]);
    return box;
  }

  // Fills node `at` with the parts of `range`; returns their box.
  Box build(std::uint32_t at, Range range) {
    Range parts[kWidth] = {range};
    int count = 1;
    // At most eight faces: one child each. Else parts of more than eight are split,
    // the largest first, into up to eight parts.
    const std::uint32_t smallest_split = range.size() <= kWidth ? 2 : kWidth + 1;
    while (count < kWidth) {
      int largest = 0;
      for (int k = 1; k < count; ++k)
        if (parts[k].size() > parts[largest].size()) largest = k;
      if (parts[largest].size() < smallest_split) break;
      const std::uint32_t middle = split(parts[largest]);
      for (int k = count; k > largest + 1; --k) parts[k] = parts[k - 1];
      parts[largest + 1] = {middle, parts[largest].end};
      parts[largest].end = middle;
      ++count;
    }
    Box boxes[kWidth];
    std::uint32_t child[kWidth];
    std::uint8_t triangle = 0;
    for (int k = 0; k < count; ++k) {
      if (parts[k].size() == 1) {
        child[k] = parts[k].begin;
        boxes[k] = triangle_box(parts[k].begin);
        triangle = static_cast<std::uint8_t>(triangle | (1u << k));
        continue;
      }
      child[k] = static_cast<std::uint32_t>(nodes.size());
      nodes.emplace_back();
      boxes[k] = build(child[k], parts[k]);
    }
    Node& node = nodes[at];  // after the children: they may have moved the nodes
    Box all;
    for (int k = 0; k < kWidth; ++k) {
      for (int axis = 0; axis < 3; ++axis) {
        node.lo[axis][k] = float_below(boxes[k].lo[axis] - origin[axis] - margin);
        node.hi[axis][k] = float_above(boxes[k].hi[axis] - origin[axis] + margin);
      }
      node.child[k] = k < count ? child[k] : 0;
      all.add(boxes[k]);
    }
    node.valid = static_cast<std::uint8_t>((1u << count) - 1);
    node.triangle = triangle;
    return all;
  }
};

ClosestPointTree::ClosestPointTree(const Mesh& mesh, Kernel kernel)
    : lanes_(kernel == Kernel::Widest && processor_has_avx512_lanes()) {
  const std::vector<Face> faces(mesh.faces().begin(), mesh.faces().end());
  if (faces.size() >= kNone)
    throw PreconditionError("a search tree indexes at most " + std::to_string(kNone - 1) + " faces (got " +
                            std::to_string(faces.size()) + ")");
  if (faces.empty()) return;
  // The faces' order first, then their triangles in that order.
  const MortonGrid grid(mesh);
  std::vector<std::uint64_t> keys(faces.size());
  tbb::parallel_for(
      tbb::blocked_range<std::size_t>(0, faces.size(), 4096), [&](const tbb::blocked_range<std::size_t>& r) {
        for (std::size_t i = r.begin(); i != r.end(); ++i) {
          const Halfedge h = mesh.halfedge(faces[i]);
          const Point& a = mesh.point(mesh.target(h));
          const Point& b = mesh.point(mesh.target(mesh.next(h)));
          const Point& c = mesh.point(mesh.source(h));
          keys[i] =
              grid.key(Point((a.x() + b.x() + c.x()) / 3, (a.y() + b.y() + c.y()) / 3, (a.z() + b.z() + c.z()) / 3));
        }
      });
  const std::vector<std::uint32_t> order = order_by_key(keys);
  faces_.resize(faces.size());
  triangles_.resize(faces.size());
  std::vector<std::uint64_t> sorted(faces.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, faces.size(), 4096),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t i = r.begin(); i != r.end(); ++i) {
                        const Face f = faces[order[i]];
                        const Halfedge h = mesh.halfedge(f);
                        faces_[i] = f;
                        triangles_[i] = {static_cast<std::uint32_t>(mesh.target(h).idx()),
                                         static_cast<std::uint32_t>(mesh.target(mesh.next(h)).idx()),
                                         static_cast<std::uint32_t>(mesh.source(h).idx())};
                        sorted[i] = keys[order[i]];
                      }
                    });
  // The origin: the lower corner of every point. The margin is many times the
  // rounding of a coordinate's offset from it, for points no farther out than these.
  points_.resize(mesh.number_of_vertices() + mesh.number_of_removed_vertices());
  double largest = 0;
  for (double& o : origin_) o = kInfinity;
  for (const Vertex v : mesh.vertices()) {
    const PlainPoint p = plain_point(mesh.point(v));
    points_[v.idx()] = p;
    for (int axis = 0; axis < 3; ++axis)
      origin_[axis] = std::min(origin_[axis], p[axis]), largest = std::max(largest, std::abs(p[axis]));
  }
  nodes_.reserve(faces.size() / 4 + 1);
  nodes_.emplace_back();
  Builder{sorted, triangles_, points_, nodes_, origin_, largest * 0x1p-46}.build(
      0, {0, static_cast<std::uint32_t>(faces.size())});
}

namespace {

// A node waiting in the search, with its box's distance.
struct Pending {
  double distance;
  std::uint32_t node;
};

// The open children, nearest first: places 0..count-1 of `order`.
inline int nearest_first(const double* distance, unsigned open, int* order) {
  int count = 0;
  for (; open != 0; open &= open - 1) {
    const int k = __builtin_ctz(open);
    int at = count++;
    for (; at > 0 && distance[order[at - 1]] > distance[k]; --at) order[at] = order[at - 1];
    order[at] = k;
  }
  return count;
}

}  // namespace

// The squared distances from q to the boxes of a node's children, one at a time.
// Returns the children among `valid` whose boxes lie within `bound`.
struct ClosestPointTree::ScalarBoxes {
  unsigned operator()(const Node& node, const double* q, double bound, unsigned valid, double* out) const {
    unsigned open = 0;
    for (int k = 0; k < kWidth; ++k) {
      out[k] = box_distance(node, k, q);
      open |= static_cast<unsigned>(out[k] <= bound) << k;
    }
    return open & valid;
  }

  // The axes added in order, as the lanes add them.
  static double box_distance(const Node& node, int k, const double* q) {
    double d = 0;
    for (int axis = 0; axis < 3; ++axis) {
      const double below = double{node.lo[axis][k]} - q[axis], above = q[axis] - double{node.hi[axis][k]};
      const double out = std::max(std::max(below, above), 0.0);
      d += out * out;
    }
    return d;
  }
};

// The search, for either way of measuring boxes: inlined into each caller, so that
// the lanes' version is compiled for their instructions.
template <class Measure>
__attribute__((always_inline)) inline ClosestPointTree::Closest ClosestPointTree::search(const PlainPoint& query,
                                                                                         std::uint32_t hint,
                                                                                         const Measure& measure) const {
  Closest best;
  best.squared = kInfinity;
  if (triangles_.empty()) return best;
  auto consider = [&](std::uint32_t t) {
    const Triangle& tri = triangles_[t];
    double c[3];
    const double d = closest_on_triangle(query, points_[tri[0]], points_[tri[1]], points_[tri[2]], c);
    if (d < best.squared || (d == best.squared && t < best.triangle)) best = {PlainPoint(c[0], c[1], c[2]), t, d};
  };
  if (hint < triangles_.size()) consider(hint);
  const double q[3] = {query.x() - origin_[0], query.y() - origin_[1], query.z() - origin_[2]};
  // Depth first, nearest child first: at most seven siblings wait per node of the
  // path, no longer than 95 nodes (see Builder).
  constexpr int kStack = 1024;
  Pending stack[kStack];
  int top = 0;
  stack[top++] = {0.0, 0};
  alignas(64) double distance[kWidth];
  int order[kWidth], below[kWidth];
  while (top > 0) {
    const Pending at = stack[--top];
    double bound = opening_bound(best.squared);
    if (at.distance > bound) continue;
    const Node& node = nodes_[at.node];
    const int n = nearest_first(distance, measure(node, q, bound, node.valid, distance), order);
    // Triangles now, nearest first; nodes stacked so that the nearest comes next.
    int nodes = 0;
    for (int i = 0; i < n && distance[order[i]] <= bound; ++i) {
      const int k = order[i];
      if ((node.triangle >> k) & 1) {
        consider(node.child[k]);
        bound = opening_bound(best.squared);
      } else {
        below[nodes++] = k;
      }
    }
    for (int i = nodes - 1; i >= 0; --i) stack[top++] = {distance[below[i]], node.child[below[i]]};
  }
  return best;
}

#ifdef MESHQA_X86_KERNELS
MESHQA_AVX512_WARNINGS_OFF

// The same eight at a time, with the same operations in the same order.
struct ClosestPointTree::LaneBoxes {
  // Not forced inline: that would be tried inside search before search itself is
  // inlined into search_in_lanes, across the change of target.
  MESHQA_LANES unsigned operator()(const Node& node, const double* q, double bound, unsigned valid, double* out) const {
    const __m512d zero = _mm512_setzero_pd();
    __m512d sum = zero;
    for (int axis = 0; axis < 3; ++axis) {
      const __m512d v = _mm512_set1_pd(q[axis]);
      const __m512d below = _mm512_sub_pd(_mm512_cvtps_pd(_mm256_load_ps(node.lo[axis])), v);
      const __m512d above = _mm512_sub_pd(v, _mm512_cvtps_pd(_mm256_load_ps(node.hi[axis])));
      const __m512d gap = _mm512_max_pd(_mm512_max_pd(below, above), zero);
      sum = _mm512_add_pd(sum, _mm512_mul_pd(gap, gap));
    }
    _mm512_store_pd(out, sum);
    return _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(valid), sum, _mm512_set1_pd(bound), _CMP_LE_OQ);
  }
};

MESHQA_LANES ClosestPointTree::Closest ClosestPointTree::search_in_lanes(const PlainPoint& query,
                                                                         std::uint32_t hint) const {
  return search(query, hint, LaneBoxes{});
}

MESHQA_AVX512_WARNINGS_ON
#else
ClosestPointTree::Closest ClosestPointTree::search_in_lanes(const PlainPoint& query, std::uint32_t hint) const {
  return search(query, hint, ScalarBoxes{});
}
#endif

ClosestPointTree::Closest ClosestPointTree::closest(const PlainPoint& query, std::uint32_t hint) const {
  return lanes_ ? search_in_lanes(query, hint) : search(query, hint, ScalarBoxes{});
}

}  // namespace meshqa
