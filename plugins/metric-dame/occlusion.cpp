// SPDX-License-Identifier: GPL-3.0-or-later
#include "occlusion.h"

#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <stdexcept>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#include "avx512_warnings.h"
#define MESHQA_AVX_LANES 1
#endif

#include "meshqa/mesh.h"

namespace meshqa {
namespace {

using Vec3 = OcclusionTester::Vec3;

constexpr std::uint32_t kLeafSize = 8;
// Subtrees of more faces than this are built on two threads at once.
constexpr std::uint32_t kParallelBuild = 4096;
constexpr int kBins = 16;  // candidate split planes per axis and node, plus one
// Deeper than this, nodes are split at the median, so that no input, however
// lopsided, makes the tree deeper than kSahDepth + log2(faces) levels.
constexpr int kSahDepth = 48;
// The traversal keeps up to three pending siblings per level.
constexpr int kStackSize = 3 * (kSahDepth + 64) + 1;

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 coords(const Point& p) { return {p.x(), p.y(), p.z()}; }

}  // namespace

void OcclusionTester::Box::add(const Vec3& p) {
  for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
}

void OcclusionTester::Box::add(const Triangle& t) {
  add(t.a);
  add(Vec3{t.a[0] + t.ab[0], t.a[1] + t.ab[1], t.a[2] + t.ab[2]});
  add(Vec3{t.a[0] + t.ac[0], t.a[1] + t.ac[1], t.a[2] + t.ac[2]});
}

void OcclusionTester::Box::merge(const Box& other) {
  if (!(other.hi[0] >= other.lo[0])) return;  // empty
  add(other.lo);
  add(other.hi);
}

double OcclusionTester::Box::area() const {
  if (!(hi[0] >= lo[0])) return 0;  // empty
  const double x = hi[0] - lo[0], y = hi[1] - lo[1], z = hi[2] - lo[2];
  return x * y + y * z + z * x;
}

OcclusionTester::OcclusionTester(const Mesh& mesh, Kernel kernel, bool parallel) {
  const std::uint32_t n = static_cast<std::uint32_t>(mesh.number_of_faces());
  std::vector<Triangle> by_face(n);
  std::vector<Vec3> centroids(n);
  for (Face f : mesh.faces()) {
    const Halfedge h = mesh.halfedge(f);
    const Vec3 a = coords(mesh.point(mesh.source(h)));
    const Vec3 b = coords(mesh.point(mesh.target(h)));
    const Vec3 c = coords(mesh.point(mesh.target(mesh.next(h))));
    by_face[f.idx()] = {a, sub(b, a), sub(c, a), static_cast<std::uint32_t>(f.idx())};
    for (int k = 0; k < 3; ++k) centroids[f.idx()][k] = (a[k] + b[k] + c[k]) / 3.0;
  }
  std::vector<std::uint32_t> ids(n);
  for (std::uint32_t i = 0; i < n; ++i) ids[i] = i;
  quads_.reserve(n / kQuad + n / kLeafSize + 1);
  nodes_.reserve(n / kLeafSize + 1);
  nodes_.emplace_back();  // the root; without faces it has no children
  // The bounds of each face, once: the build merges them at every level.
  std::vector<Box> bounds(n);
  for (std::uint32_t i = 0; i < n; ++i) bounds[i].add(by_face[i]);
  if (n > 0) lay_out(*draft(ids, 0, n, centroids, bounds, 0, parallel), 0, ids, by_face);
  nodes_.shrink_to_fit();
#ifdef MESHQA_AVX_LANES
  vector_ = kernel == Kernel::Widest && __builtin_cpu_supports("avx");
  wide_ = vector_ && __builtin_cpu_supports("avx512f");
#else
  vector_ = wide_ = false;
  (void)kernel;
#endif
}

// A node of the tree while it is built: subtrees are built at once on different
// threads, each on its own range of ids, and then laid out depth first, so the
// layout is the same as a build on one thread.
struct OcclusionTester::Draft {
  Box bounds;
  std::uint32_t begin = 0, end = 0;
  std::unique_ptr<Draft> left, right;  // none for a leaf
};

std::unique_ptr<OcclusionTester::Draft> OcclusionTester::draft(std::vector<std::uint32_t>& ids, std::uint32_t begin,
                                                               std::uint32_t end, const std::vector<Vec3>& centroids,
                                                               const std::vector<Box>& bounds, int depth,
                                                               bool parallel) {
  auto node = std::make_unique<Draft>();
  node->begin = begin;
  node->end = end;
  if (end - begin <= kLeafSize) {
    for (std::uint32_t i = begin; i < end; ++i) node->bounds.merge(bounds[ids[i]]);
    return node;
  }
  Box centres;
  for (std::uint32_t i = begin; i < end; ++i) centres.add(centroids[ids[i]]);
  const std::uint32_t middle = split(ids, begin, end, centroids, bounds, centres, depth < kSahDepth);
  auto left = [&] { node->left = draft(ids, begin, middle, centroids, bounds, depth + 1, parallel); };
  auto right = [&] { node->right = draft(ids, middle, end, centroids, bounds, depth + 1, parallel); };
  if (parallel && end - begin > kParallelBuild) {
    tbb::parallel_invoke(left, right);
  } else {
    left();
    right();
  }
  // The union of the children's boxes is the union of the faces' boxes, exactly.
  node->bounds = node->left->bounds;
  node->bounds.merge(node->right->bounds);
  return node;
}

// Node `node` takes the draft's children, and in place of the inner child with the
// largest box its two children, until it has four or only leaves; the subtrees
// below are laid out depth first, so that leaf order follows the tree. A draft
// that is a leaf (a mesh of a few faces) becomes the root's only child.
void OcclusionTester::lay_out(const Draft& draft, std::uint32_t node, const std::vector<std::uint32_t>& ids,
                              const std::vector<Triangle>& by_face) {
  std::vector<const Draft*> children;
  if (draft.left)
    children = {draft.left.get(), draft.right.get()};
  else
    children = {&draft};
  while (children.size() < static_cast<std::size_t>(kChildren)) {
    int widest = -1;
    for (int c = 0; c < static_cast<int>(children.size()); ++c)
      if (children[c]->left && (widest < 0 || children[c]->bounds.area() > children[widest]->bounds.area())) widest = c;
    if (widest < 0) break;
    const Draft* split = children[widest];
    children[widest] = split->left.get();
    children.insert(children.begin() + widest + 1, split->right.get());
  }
  nodes_[node].children = static_cast<int>(children.size());
  for (int c = 0; c < static_cast<int>(children.size()); ++c) {
    const Draft& child = *children[c];
    for (int k = 0; k < 3; ++k) nodes_[node].lo[k][c] = child.bounds.lo[k], nodes_[node].hi[k][c] = child.bounds.hi[k];
    if (!child.left) {
      const std::uint32_t faces = child.end - child.begin;
      nodes_[node].first[c] = static_cast<std::uint32_t>(quads_.size());
      nodes_[node].count[c] = (faces + kQuad - 1) / kQuad;
      for (std::uint32_t i = 0; i < faces; ++i) {
        if (i % kQuad == 0) quads_.emplace_back();
        const Triangle& t = by_face[ids[child.begin + i]];
        Quad& quad = quads_.back();
        const int lane = static_cast<int>(i % kQuad);
        for (int k = 0; k < 3; ++k) quad.a[k][lane] = t.a[k], quad.ab[k][lane] = t.ab[k], quad.ac[k][lane] = t.ac[k];
        quad.face[lane] = t.face;
      }
      continue;
    }
    const auto below = static_cast<std::uint32_t>(nodes_.size());
    nodes_.emplace_back();
    nodes_[node].first[c] = below;
    lay_out(child, below, ids, by_face);
  }
}

OcclusionTester::Triangle OcclusionTester::Quad::triangle(int lane) const {
  return {{a[0][lane], a[1][lane], a[2][lane]},
          {ab[0][lane], ab[1][lane], ab[2][lane]},
          {ac[0][lane], ac[1][lane], ac[2][lane]},
          face[lane]};
}

// Where to split ids[begin, end): with `by_area`, the plane, among kBins − 1 per
// axis across the centroids, that minimises the surface-area heuristic (the
// expected number of triangle tests of a ray crossing the node); else, or if no
// plane separates anything, the median along the longest axis. Any split gives the
// same answers, only faster or slower: a ray is blocked if any triangle meets it.
std::uint32_t OcclusionTester::split(std::vector<std::uint32_t>& ids, std::uint32_t begin, std::uint32_t end,
                                     const std::vector<Vec3>& centroids, const std::vector<Box>& bounds,
                                     const Box& centres, bool by_area) {
  auto bin_of = [&](std::uint32_t id, int axis) {
    const double extent = centres.hi[axis] - centres.lo[axis];
    const int bin = static_cast<int>((centroids[id][axis] - centres.lo[axis]) / extent * kBins);
    return std::min(std::max(bin, 0), kBins - 1);
  };
  double best_cost = std::numeric_limits<double>::infinity();
  int best_axis = -1, best_plane = 0;
  for (int axis = 0; axis < 3 && by_area; ++axis) {
    if (!(centres.hi[axis] - centres.lo[axis] > 0)) continue;
    Box boxes[kBins];
    std::uint32_t counts[kBins] = {};
    for (std::uint32_t i = begin; i < end; ++i) {
      const int b = bin_of(ids[i], axis);
      boxes[b].merge(bounds[ids[i]]);
      ++counts[b];
    }
    double right_area[kBins] = {};
    Box right;
    std::uint32_t right_count[kBins] = {}, count = 0;
    for (int b = kBins - 1; b > 0; --b) {
      right.merge(boxes[b]);
      count += counts[b];
      right_area[b] = right.area();
      right_count[b] = count;
    }
    Box left;
    std::uint32_t left_count = 0;
    for (int plane = 1; plane < kBins; ++plane) {  // bins below `plane` go left
      left.merge(boxes[plane - 1]);
      left_count += counts[plane - 1];
      if (left_count == 0 || right_count[plane] == 0) continue;
      const double cost = left.area() * left_count + right_area[plane] * right_count[plane];
      if (cost < best_cost) best_cost = cost, best_axis = axis, best_plane = plane;
    }
  }
  if (best_axis >= 0) {
    const auto first_right = std::stable_partition(
        ids.begin() + begin, ids.begin() + end, [&](std::uint32_t id) { return bin_of(id, best_axis) < best_plane; });
    return static_cast<std::uint32_t>(first_right - ids.begin());
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (centres.hi[k] - centres.lo[k] > centres.hi[axis] - centres.lo[axis]) axis = k;
  const std::uint32_t middle = begin + (end - begin) / 2;
  // Ties broken by face index, so the tree is the same on every run.
  std::nth_element(ids.begin() + begin, ids.begin() + middle, ids.begin() + end, [&](std::uint32_t x, std::uint32_t y) {
    const double cx = centroids[x][axis], cy = centroids[y][axis];
    return cx < cy || (cx == cy && x < y);
  });
  return middle;
}

// The rays of a packet as coordinate arrays, zero past `count`; 1/direction per
// axis, where a huge number of either sign stands in for a zero component, which
// keeps 0·∞ out of the slab test.
struct OcclusionTester::Packet {
  Vec3 origin;
  alignas(32) double direction[3][kPacket] = {};
  alignas(32) double inverse[3][kPacket] = {};

  Packet(const Vec3& from, const Vec3* directions, int count) : origin(from) {
    for (int r = 0; r < count; ++r)
      for (int k = 0; k < 3; ++k) {
        const double d = directions[r][k];
        direction[k][r] = d;
        inverse[k][r] = std::abs(d) > 1e-300 ? 1.0 / d : std::copysign(std::numeric_limits<double>::max(), d);
      }
  }
};

// Which of `rays` enter the box for some t > 0 (slab test), and which meet the
// triangle, by Möller–Trumbore (barycentric coordinates and distance along the
// ray); the terms that do not depend on the direction are computed once.
struct OcclusionTester::ScalarLanes {
  static std::uint64_t entering(const Node& node, int child, const Packet& packet, std::uint64_t rays) {
    const Vec3 lo = sub({node.lo[0][child], node.lo[1][child], node.lo[2][child]}, packet.origin);
    const Vec3 hi = sub({node.hi[0][child], node.hi[1][child], node.hi[2][child]}, packet.origin);
    std::uint64_t out = 0;
    for (; rays; rays &= rays - 1) {
      const int r = __builtin_ctzll(rays);
      double near = 0, far = std::numeric_limits<double>::infinity();
      for (int k = 0; k < 3; ++k) {
        const double t1 = lo[k] * packet.inverse[k][r], t2 = hi[k] * packet.inverse[k][r];
        near = std::max(near, std::min(t1, t2));
        far = std::min(far, std::max(t1, t2));
      }
      out |= static_cast<std::uint64_t>(near <= far) << r;
    }
    return out;
  }

  static void entering_children(const Node& node, const Packet& packet, std::uint64_t rays, std::uint64_t* out) {
    for (int c = 0; c < node.children; ++c) out[c] = entering(node, c, packet, rays);
  }

  // The rays that meet a triangle of the leaf's quads, other than face `skip`.
  static std::uint64_t leaf(const Quad* quads, std::uint32_t count, std::uint32_t skip, const Packet& packet,
                            std::uint64_t rays) {
    std::uint64_t hit = 0;
    for (std::uint32_t i = 0; i < count && rays; ++i)
      for (int lane = 0; lane < kQuad && rays; ++lane) {
        if (quads[i].face[lane] == skip || quads[i].face[lane] == kNoFace) continue;
        const std::uint64_t now = hits(quads[i].triangle(lane), packet, rays);
        hit |= now;
        rays &= ~now;
      }
    return hit;
  }

  static std::uint64_t hits(const Triangle& t, const Packet& packet, std::uint64_t rays) {
    const Vec3 s = sub(packet.origin, t.a);
    const Vec3 q = cross(s, t.ab);
    const double along = dot(t.ac, q);
    std::uint64_t hit = 0;
    for (; rays; rays &= rays - 1) {
      const int r = __builtin_ctzll(rays);
      const Vec3 direction{packet.direction[0][r], packet.direction[1][r], packet.direction[2][r]};
      const Vec3 p = cross(direction, t.ac);
      const double det = dot(t.ab, p);
      if (det == 0) continue;  // the ray runs parallel to the face
      const double inverse = 1.0 / det;
      const double u = dot(s, p) * inverse;
      if (u < 0 || u > 1) continue;
      const double v = dot(direction, q) * inverse;
      if (v < 0 || u + v > 1) continue;
      if (along * inverse > 0) hit |= std::uint64_t{1} << r;
    }
    return hit;
  }
};

#ifdef MESHQA_AVX_LANES
// ScalarLanes' operations, lane by lane in the same order; the comparisons are the
// negations the scalar code's `continue`s take, NaN included (unordered compares).
// Both tests take one ray at a time, against a node's four children or a quad's
// four triangles in the lanes: past the first levels the rays of a packet fan out,
// and lanes holding four rays were mostly idle.
struct OcclusionTester::AvxLanes {
  // Which rays enter each child, with ScalarLanes::entering's operations per
  // child. Once the rays fan out, a node is entered by a few rays in different
  // groups of four, which a test of a child against a group ran with idle lanes.
  __attribute__((target("avx"))) static void entering_children(const Node& node, const Packet& packet,
                                                               std::uint64_t rays, std::uint64_t* out) {
    __m256d lo[3], hi[3];
    for (int k = 0; k < 3; ++k) {
      const __m256d origin = _mm256_set1_pd(packet.origin[k]);
      lo[k] = _mm256_sub_pd(_mm256_load_pd(node.lo[k]), origin);
      hi[k] = _mm256_sub_pd(_mm256_load_pd(node.hi[k]), origin);
    }
    const int children = (1 << node.children) - 1;
    std::uint64_t e0 = 0, e1 = 0, e2 = 0, e3 = 0;
    for (; rays != 0; rays &= rays - 1) {
      const int r = __builtin_ctzll(rays);
      __m256d near = _mm256_setzero_pd(), far = _mm256_set1_pd(std::numeric_limits<double>::infinity());
      for (int k = 0; k < 3; ++k) {
        const __m256d inverse = _mm256_broadcast_sd(&packet.inverse[k][r]);
        const __m256d t1 = _mm256_mul_pd(lo[k], inverse), t2 = _mm256_mul_pd(hi[k], inverse);
        near = _mm256_max_pd(_mm256_min_pd(t2, t1), near);  // std::max(near, std::min(t1, t2))
        far = _mm256_min_pd(_mm256_max_pd(t2, t1), far);    // std::min(far, std::max(t1, t2))
      }
      const auto inside =
          static_cast<std::uint64_t>(_mm256_movemask_pd(_mm256_cmp_pd(near, far, _CMP_LE_OQ)) & children);
      e0 |= (inside & 1) << r;
      e1 |= ((inside >> 1) & 1) << r;
      e2 |= ((inside >> 2) & 1) << r;
      e3 |= (inside >> 3) << r;
    }
    out[0] = e0, out[1] = e1, out[2] = e2, out[3] = e3;
  }

  // w·(x, y, z), the three products summed left to right as dot() does.
  __attribute__((target("avx"))) static __m256d dot(const __m256d* w, __m256d x, __m256d y, __m256d z) {
    return _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(w[0], x), _mm256_mul_pd(w[1], y)), _mm256_mul_pd(w[2], z));
  }

  // a × b, term by term as cross() computes it.
  __attribute__((target("avx"))) static void cross(const __m256d* a, const __m256d* b, __m256d* out) {
    out[0] = _mm256_sub_pd(_mm256_mul_pd(a[1], b[2]), _mm256_mul_pd(a[2], b[1]));
    out[1] = _mm256_sub_pd(_mm256_mul_pd(a[2], b[0]), _mm256_mul_pd(a[0], b[2]));
    out[2] = _mm256_sub_pd(_mm256_mul_pd(a[0], b[1]), _mm256_mul_pd(a[1], b[0]));
  }

  // ScalarLanes::leaf, a ray at a time against the four triangles of a quad in the
  // lanes: the terms that do not depend on the ray are computed once per quad.
  __attribute__((target("avx"))) static std::uint64_t leaf(const Quad* quads, std::uint32_t count, std::uint32_t skip,
                                                           const Packet& packet, std::uint64_t rays) {
    const __m256d zero = _mm256_setzero_pd(), one = _mm256_set1_pd(1.0);
    std::uint64_t hit = 0;
    for (std::uint32_t i = 0; i < count && rays; ++i) {
      const Quad& t = quads[i];
      __m256d ab[3], ac[3], sv[3];
      for (int k = 0; k < 3; ++k) {
        ab[k] = _mm256_load_pd(t.ab[k]);
        ac[k] = _mm256_load_pd(t.ac[k]);
        sv[k] = _mm256_sub_pd(_mm256_set1_pd(packet.origin[k]), _mm256_load_pd(t.a[k]));  // origin − a
      }
      __m256d qv[3];
      cross(sv, ab, qv);
      const __m256d along = dot(ac, qv[0], qv[1], qv[2]);
      int lanes = 0;
      for (int lane = 0; lane < kQuad; ++lane) lanes |= (t.face[lane] != skip) << lane;
      for (std::uint64_t left = rays; left != 0; left &= left - 1) {
        const int r = __builtin_ctzll(left);
        const __m256d d[3] = {_mm256_broadcast_sd(&packet.direction[0][r]),
                              _mm256_broadcast_sd(&packet.direction[1][r]),
                              _mm256_broadcast_sd(&packet.direction[2][r])};
        // p = direction × ac; det = ab·p, u = s·p / det, v = direction·q / det.
        __m256d p[3];
        cross(d, ac, p);
        const __m256d det = dot(ab, p[0], p[1], p[2]);
        const __m256d inverse = _mm256_div_pd(one, det);
        const __m256d u = _mm256_mul_pd(dot(sv, p[0], p[1], p[2]), inverse);
        const __m256d v = _mm256_mul_pd(dot(d, qv[0], qv[1], qv[2]), inverse);
        __m256d ok = _mm256_cmp_pd(det, zero, _CMP_NEQ_UQ);
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(u, zero, _CMP_NLT_UQ));
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(u, one, _CMP_NGT_UQ));
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(v, zero, _CMP_NLT_UQ));
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_add_pd(u, v), one, _CMP_NGT_UQ));
        ok = _mm256_and_pd(ok, _mm256_cmp_pd(_mm256_mul_pd(along, inverse), zero, _CMP_GT_OQ));
        hit |= static_cast<std::uint64_t>((_mm256_movemask_pd(ok) & lanes) != 0) << r;
      }
      rays &= ~hit;
    }
    return hit;
  }
};

// The AVX tests, except that the triangles of two quads at a time are tested in
// eight lanes (a leaf of eight faces is two quads).
MESHQA_AVX512_WARNINGS_OFF
struct OcclusionTester::Avx512Lanes {
  __attribute__((target("avx512f"))) static void entering_children(const Node& node, const Packet& packet,
                                                                   std::uint64_t rays, std::uint64_t* out) {
    AvxLanes::entering_children(node, packet, rays, out);
  }

  __attribute__((target("avx512f"))) static __m512d dot(const __m512d* w, __m512d x, __m512d y, __m512d z) {
    return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(w[0], x), _mm512_mul_pd(w[1], y)), _mm512_mul_pd(w[2], z));
  }

  __attribute__((target("avx512f"))) static void cross(const __m512d* a, const __m512d* b, __m512d* out) {
    out[0] = _mm512_sub_pd(_mm512_mul_pd(a[1], b[2]), _mm512_mul_pd(a[2], b[1]));
    out[1] = _mm512_sub_pd(_mm512_mul_pd(a[2], b[0]), _mm512_mul_pd(a[0], b[2]));
    out[2] = _mm512_sub_pd(_mm512_mul_pd(a[0], b[1]), _mm512_mul_pd(a[1], b[0]));
  }

  // Quads i and i + 1 of a coordinate array in the low and high lanes.
  __attribute__((target("avx512f"))) static __m512d pair(const double (&low)[kQuad], const double (&high)[kQuad]) {
    return _mm512_insertf64x4(_mm512_castpd256_pd512(_mm256_load_pd(low)), _mm256_load_pd(high), 1);
  }

  __attribute__((target("avx512f"))) static std::uint64_t leaf(const Quad* quads, std::uint32_t count,
                                                               std::uint32_t skip, const Packet& packet,
                                                               std::uint64_t rays) {
    const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0);
    std::uint64_t hit = 0;
    std::uint32_t i = 0;
    for (; i + 1 < count && rays; i += 2) {
      const Quad &low = quads[i], &high = quads[i + 1];
      __m512d ab[3], ac[3], sv[3];
      for (int k = 0; k < 3; ++k) {
        ab[k] = pair(low.ab[k], high.ab[k]);
        ac[k] = pair(low.ac[k], high.ac[k]);
        sv[k] = _mm512_sub_pd(_mm512_set1_pd(packet.origin[k]), pair(low.a[k], high.a[k]));  // origin − a
      }
      __m512d qv[3];
      cross(sv, ab, qv);
      const __m512d along = dot(ac, qv[0], qv[1], qv[2]);
      unsigned lanes = 0;
      for (int lane = 0; lane < kQuad; ++lane)
        lanes |= static_cast<unsigned>(low.face[lane] != skip) << lane | static_cast<unsigned>(high.face[lane] != skip)
                                                                             << (lane + kQuad);
      for (std::uint64_t left = rays; left != 0; left &= left - 1) {
        const int r = __builtin_ctzll(left);
        const __m512d d[3] = {_mm512_set1_pd(packet.direction[0][r]), _mm512_set1_pd(packet.direction[1][r]),
                              _mm512_set1_pd(packet.direction[2][r])};
        __m512d p[3];
        cross(d, ac, p);
        const __m512d det = dot(ab, p[0], p[1], p[2]);
        const __m512d inverse = _mm512_div_pd(one, det);
        const __m512d u = _mm512_mul_pd(dot(sv, p[0], p[1], p[2]), inverse);
        const __m512d v = _mm512_mul_pd(dot(d, qv[0], qv[1], qv[2]), inverse);
        __mmask8 ok = _mm512_mask_cmp_pd_mask(static_cast<__mmask8>(lanes), det, zero, _CMP_NEQ_UQ);
        ok = _mm512_mask_cmp_pd_mask(ok, u, zero, _CMP_NLT_UQ);
        ok = _mm512_mask_cmp_pd_mask(ok, u, one, _CMP_NGT_UQ);
        ok = _mm512_mask_cmp_pd_mask(ok, v, zero, _CMP_NLT_UQ);
        ok = _mm512_mask_cmp_pd_mask(ok, _mm512_add_pd(u, v), one, _CMP_NGT_UQ);
        ok = _mm512_mask_cmp_pd_mask(ok, _mm512_mul_pd(along, inverse), zero, _CMP_GT_OQ);
        hit |= static_cast<std::uint64_t>(ok != 0) << r;
      }
      rays &= ~hit;
    }
    if (i < count && rays) hit |= AvxLanes::leaf(quads + i, count - i, skip, packet, rays);
    return hit;
  }
};
MESHQA_AVX512_WARNINGS_ON
#endif

std::vector<std::uint32_t> OcclusionTester::faces_in_leaf_order() const {
  std::vector<std::uint32_t> faces;
  faces.reserve(kQuad * quads_.size());
  for (const Quad& quad : quads_)
    for (std::uint32_t face : quad.face)
      if (face != kNoFace) faces.push_back(face);
  return faces;
}

bool OcclusionTester::blocked(const Vec3& origin, const Vec3& direction, std::uint32_t skip) const {
  return blocked_rays(origin, &direction, 1, skip) != 0;
}

std::uint64_t OcclusionTester::blocked_rays(const Vec3& origin, const Vec3* directions, int count,
                                            std::uint32_t skip) const {
  if (count < 1 || count > kPacket) throw std::invalid_argument("OcclusionTester: 1 to 64 rays per packet");
  if (quads_.empty()) return 0;
  const Packet packet(origin, directions, count);
  const std::uint64_t all = count == kPacket ? ~std::uint64_t{0} : (std::uint64_t{1} << count) - 1;
#ifdef MESHQA_AVX_LANES
  if (wide_) return traverse_avx512(packet, all, skip);
  if (vector_) return traverse_avx(packet, all, skip);
#endif
  return traverse<ScalarLanes>(packet, all, skip);
}

// What a stacked child's visit will read first: its node, or its first quad.
void OcclusionTester::prefetch_child(const Node& node, int child) const {
  __builtin_prefetch(node.count[child] == 0 ? static_cast<const void*>(&nodes_[node.first[child]])
                                            : static_cast<const void*>(&quads_[node.first[child]]));
}

// Always inlined, so that in traverse_avx the lanes' AVX tests inline too: called
// across the change of target, each test paid a call and a vzeroupper.
template <class Lanes>
inline __attribute__((always_inline)) std::uint64_t OcclusionTester::traverse(const Packet& packet, std::uint64_t all,
                                                                              std::uint32_t skip) const {
  std::uint64_t blocked = 0;
  struct Pending {
    std::uint32_t first, count;  // as Node's, for the child
    std::uint64_t rays;
  };
  Pending stack[kStackSize];
  int top = 0;
  stack[top++] = {0, 0, all};  // the root
  while (top > 0) {
    const Pending pending = stack[--top];
    std::uint64_t rays = pending.rays & ~blocked;
    if (!rays) continue;
    if (pending.count == 0) {
      // The children that rays enter, stacked so that the first is visited first;
      // what they will read is asked for from memory now, to overlap the waits.
      const Node& node = nodes_[pending.first];
      std::uint64_t entering[kChildren];
      Lanes::entering_children(node, packet, rays, entering);
      for (int c = node.children - 1; c >= 0; --c)
        if (const std::uint64_t entered = entering[c]) {
          prefetch_child(node, c);
          stack[top++] = {node.first[c], node.count[c], entered};
        }
      continue;
    }
    blocked |= Lanes::leaf(&quads_[pending.first], pending.count, skip, packet, rays);
    if (blocked == all) break;
  }
  return blocked;
}

#ifdef MESHQA_AVX_LANES
__attribute__((target("avx"))) std::uint64_t OcclusionTester::traverse_avx(const Packet& packet, std::uint64_t all,
                                                                           std::uint32_t skip) const {
  return traverse<AvxLanes>(packet, all, skip);
}

MESHQA_AVX512_WARNINGS_OFF
__attribute__((target("avx512f"))) std::uint64_t OcclusionTester::traverse_avx512(const Packet& packet,
                                                                                  std::uint64_t all,
                                                                                  std::uint32_t skip) const {
  return traverse<Avx512Lanes>(packet, all, skip);
}
MESHQA_AVX512_WARNINGS_ON
#endif

}  // namespace meshqa
