// SPDX-License-Identifier: GPL-3.0-or-later
// The vector walk expands a vertex with no data-dependent branch: its neighbours
// are measured in eight lanes, the walked edges' samples and the newly reached
// vertices are packed into place (compress), and the stamps written by scatter. A
// depth-first walk is a chain (the next vertex is the last one stacked), so without
// branches to predict the processor could not run ahead; the two meshes' walks are
// independent, and taking turns keeps two chains in flight. Every lane computes
// what the plain walk computes, in the same order (no FMA contraction, see
// CMakeLists.txt), so the samples are the same to the bit.
#include "window_walk.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>

#include "avx512_warnings.h"
#define MESHQA_X86_KERNELS 1
#endif

namespace meshqa {
namespace {

constexpr std::size_t kLanes = 8;

// The vector walk marks a vertex's reached neighbours all at once, so a neighbour
// listed twice would be stacked twice.
bool lists_a_neighbour_twice(const SurfaceGraph& graph) {
  std::vector<std::uint32_t> row;
  for (std::size_t v = 0; v < graph.vertex_count(); ++v) {
    row.assign(graph.neighbour.begin() + graph.first[v], graph.neighbour.begin() + graph.first[v + 1]);
    std::sort(row.begin(), row.end());
    if (std::adjacent_find(row.begin(), row.end()) != row.end()) return true;
  }
  return false;
}

bool processor_has_lanes() {
#ifdef MESHQA_X86_KERNELS
  static const bool lanes =
      __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") && __builtin_cpu_supports("avx512dq");
  return lanes;
#else
  return false;
#endif
}

// One sample per walked edge, as MEPP: the end vertex when it is inside the ball,
// else the point where the edge leaves the ball, with the curvature interpolated.
void collect_plain(const WindowMesh& mesh, std::uint32_t v, double radius, WalkBuffers& buffers, WindowSamples& out) {
  const SurfaceGraph& graph = mesh.graph();
  const std::vector<double>& field = mesh.field();
  SamplePoints& at = out.at;
  out.value.clear();
  at.x.clear(), at.y.clear(), at.z.clear();
  auto add = [&](double value, double x, double y, double z) {
    out.value.push_back(value);
    at.x.push_back(x), at.y.push_back(y), at.z.push_back(z);
  };
  walk_ball(graph, v, radius, EdgeRule::MeppOutward, buffers, [&](const WalkedEdge& e) {
    if (e.reached) {
      const double* q = graph.position(e.to);
      add(field[e.to], q[0], q[1], q[2]);
      return;
    }
    const double t = e.fraction;
    const double* p = graph.position(e.from);
    add((1 - t) * field[e.from] + t * field[e.to], p[0] + t * e.edge[0], p[1] + t * e.edge[1], p[2] + t * e.edge[2]);
  });
}

#ifdef MESHQA_X86_KERNELS

// One window walk of the vector code.
struct LaneWalk {
  const WindowMesh* mesh = nullptr;
  std::uint32_t* seen = nullptr;
  std::uint32_t* stack = nullptr;
  WindowSamples* out = nullptr;
  std::size_t top = 0;   // entries on the stack
  std::size_t size = 0;  // samples written
  std::uint32_t stamp = 0, centre = 0;
  double o[3] = {0, 0, 0};
  double r2 = 0;
};

LaneWalk start(const WindowMesh& mesh, WindowWalker::Buffers& buffers, WindowSamples& out, std::uint32_t centre,
               double radius) {
  LaneWalk w;
  w.mesh = &mesh;
  w.stamp = buffers.begin(mesh.graph().vertex_count());
  w.seen = buffers.seen.data();
  w.stack = buffers.stack.data();
  w.out = &out;
  const double* o = w.mesh->graph().position(centre);
  w.o[0] = o[0], w.o[1] = o[1], w.o[2] = o[2];
  w.r2 = radius * radius;
  w.centre = centre;
  w.seen[centre] = w.stamp;
  w.stack[0] = centre;
  w.top = 1;
  w.size = 0;
  // Room for every sample the arrays held before, unwritten (see SampleArray).
  const std::size_t room = std::max<std::size_t>(out.value.capacity(), 64);
  out.value.resize(room), out.at.x.resize(room), out.at.y.resize(room), out.at.z.resize(room);
  return w;
}

void finish(LaneWalk& w) {
  WindowSamples& out = *w.out;
  out.value.resize(w.size), out.at.x.resize(w.size), out.at.y.resize(w.size), out.at.z.resize(w.size);
}

void make_room(WindowSamples& out, std::size_t size) {
  const std::size_t room = 2 * size;
  out.value.resize(room), out.at.x.resize(room), out.at.y.resize(room), out.at.z.resize(room);
}

#define MESHQA_LANES __attribute__((target("avx512f,avx512vl,avx512dq")))

MESHQA_AVX512_WARNINGS_OFF

// Pops a vertex and walks its edges: the lanes' part of walk_ball and collect_plain.
MESHQA_LANES __attribute__((always_inline)) inline void expand(LaneWalk& w) {
  const WindowMesh& mesh = *w.mesh;
  const SurfaceGraph& graph = mesh.graph();
  const std::uint32_t v = w.stack[--w.top];
  const double* p = graph.position(v);
  const double rel[3] = {p[0] - w.o[0], p[1] - w.o[1], p[2] - w.o[2]};
  const __m512d zero = _mm512_setzero_pd(), one = _mm512_set1_pd(1.0), two = _mm512_set1_pd(2.0),
                four = _mm512_set1_pd(4.0);
  const __m512d px = _mm512_set1_pd(p[0]), py = _mm512_set1_pd(p[1]), pz = _mm512_set1_pd(p[2]);
  const __m512d ox = _mm512_set1_pd(w.o[0]), oy = _mm512_set1_pd(w.o[1]), oz = _mm512_set1_pd(w.o[2]);
  const __m512d rx = _mm512_set1_pd(rel[0]), ry = _mm512_set1_pd(rel[1]), rz = _mm512_set1_pd(rel[2]);
  const __m512d r2 = _mm512_set1_pd(w.r2);
  const __m512d c = _mm512_set1_pd(detail::dot3(rel, rel) - w.r2);  // sphere_exit's constant term
  const __m512d from_value = _mm512_set1_pd(mesh.field()[v]);
  const __m256i stamp = _mm256_set1_epi32(static_cast<int>(w.stamp));
  // Every edge of the centre is walked; beyond it only the outward ones.
  const __mmask8 every = static_cast<__mmask8>(-static_cast<int>(v == w.centre));
  for (std::uint32_t chunk = graph.first[v], end = graph.first[v + 1]; chunk < end; chunk += kLanes) {
    const std::uint32_t count = std::min<std::uint32_t>(end - chunk, kLanes);
    const __mmask8 lanes = static_cast<__mmask8>((1u << count) - 1);
    const __m512d qx = _mm512_maskz_loadu_pd(lanes, mesh.slot_x() + chunk);
    const __m512d qy = _mm512_maskz_loadu_pd(lanes, mesh.slot_y() + chunk);
    const __m512d qz = _mm512_maskz_loadu_pd(lanes, mesh.slot_z() + chunk);
    const __m512d ex = _mm512_sub_pd(qx, px), ey = _mm512_sub_pd(qy, py), ez = _mm512_sub_pd(qz, pz);
    const __m512d e_rel =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ex, rx), _mm512_mul_pd(ey, ry)), _mm512_mul_pd(ez, rz));
    const __mmask8 walked = lanes & (every | _mm512_cmp_pd_mask(e_rel, zero, _CMP_GT_OQ));
    const __m512d tx = _mm512_sub_pd(qx, ox), ty = _mm512_sub_pd(qy, oy), tz = _mm512_sub_pd(qz, oz);
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(tx, tx), _mm512_mul_pd(ty, ty)), _mm512_mul_pd(tz, tz));
    const __mmask8 reached = _mm512_mask_cmp_pd_mask(walked, d2, r2, _CMP_LE_OQ);
    const __mmask8 clipped = walked & static_cast<__mmask8>(~reached);
    // detail::sphere_exit in every lane.
    const __m512d a = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ex, ex), _mm512_mul_pd(ey, ey)), _mm512_mul_pd(ez, ez));
    const __m512d b = _mm512_mul_pd(two, e_rel);
    const __m512d delta = _mm512_sub_pd(_mm512_mul_pd(b, b), _mm512_mul_pd(_mm512_mul_pd(four, a), c));
    const __m512d root = _mm512_sqrt_pd(_mm512_maskz_mov_pd(_mm512_cmp_pd_mask(delta, zero, _CMP_GT_OQ), delta));
    __m512d t = _mm512_div_pd(_mm512_sub_pd(root, b), _mm512_mul_pd(two, a));
    t = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(t, zero, _CMP_GE_OQ), t);
    t = _mm512_mask_mov_pd(one, _mm512_cmp_pd_mask(t, one, _CMP_LT_OQ), t);
    // The samples: the neighbour where it is reached, else the clipped point.
    const __m512d to_value = _mm512_maskz_loadu_pd(lanes, mesh.slot_value() + chunk);
    const __m512d value = _mm512_mask_mov_pd(
        to_value, clipped, _mm512_add_pd(_mm512_mul_pd(_mm512_sub_pd(one, t), from_value), _mm512_mul_pd(t, to_value)));
    const __m512d sx = _mm512_mask_mov_pd(qx, clipped, _mm512_add_pd(px, _mm512_mul_pd(t, ex)));
    const __m512d sy = _mm512_mask_mov_pd(qy, clipped, _mm512_add_pd(py, _mm512_mul_pd(t, ey)));
    const __m512d sz = _mm512_mask_mov_pd(qz, clipped, _mm512_add_pd(pz, _mm512_mul_pd(t, ez)));
    WindowSamples& out = *w.out;
    if (out.value.size() < w.size + kLanes) make_room(out, w.size + kLanes);
    const std::size_t at = w.size;
    _mm512_storeu_pd(out.value.data() + at, _mm512_maskz_compress_pd(walked, value));
    _mm512_storeu_pd(out.at.x.data() + at, _mm512_maskz_compress_pd(walked, sx));
    _mm512_storeu_pd(out.at.y.data() + at, _mm512_maskz_compress_pd(walked, sy));
    _mm512_storeu_pd(out.at.z.data() + at, _mm512_maskz_compress_pd(walked, sz));
    w.size = at + static_cast<std::size_t>(__builtin_popcount(walked));
    // Stack the reached neighbours not seen before, in slot order, and stamp them.
    const __m256i to = _mm256_maskz_loadu_epi32(lanes, graph.neighbour.data() + chunk);
    const __m256i seen = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), reached, to, w.seen, 4);
    const __mmask8 first = reached & _mm256_cmpneq_epi32_mask(seen, stamp);
    _mm256_storeu_si256(reinterpret_cast<__m256i*>(w.stack + w.top), _mm256_maskz_compress_epi32(first, to));
    w.top += static_cast<std::size_t>(__builtin_popcount(first));
    _mm256_mask_i32scatter_epi32(w.seen, first, to, stamp, 4);
  }
}

MESHQA_LANES void walk_two(LaneWalk& a, LaneWalk& b) {
  while (a.top != 0 && b.top != 0) {
    expand(a);
    expand(b);
  }
  while (a.top != 0) expand(a);
  while (b.top != 0) expand(b);
}

MESHQA_AVX512_WARNINGS_ON

#endif

}  // namespace

WindowMesh::WindowMesh(const SurfaceGraph& graph, const std::vector<double>& field, Kernel kernel)
    : graph_(graph), field_(field) {
  // The lanes index the stamps with signed 32-bit offsets.
  constexpr std::size_t kLaneIndexLimit = std::size_t{1} << 31;
  if (kernel != Kernel::Widest || !processor_has_lanes() || graph.vertex_count() >= kLaneIndexLimit ||
      lists_a_neighbour_twice(graph))
    return;
  vectorised_ = true;
  const std::size_t slots = graph.neighbour.size();
  slot_x_.resize(slots), slot_y_.resize(slots), slot_z_.resize(slots), slot_value_.resize(slots);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots, 1 << 14), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      const std::uint32_t w = graph.neighbour[s];
      const double* q = graph.position(w);
      slot_x_[s] = q[0], slot_y_[s] = q[1], slot_z_[s] = q[2], slot_value_[s] = field[w];
    }
  });
}

std::uint32_t WindowWalker::Buffers::begin(std::size_t n) {
  if (seen.size() != n || epoch == UINT32_MAX) {
    seen.assign(n, 0);
    stack.assign(n + kLanes, 0);
    epoch = 0;
  }
  return ++epoch;
}

void WindowWalker::collect(const WindowMesh& a, const WindowMesh& b, std::uint32_t centre, double radius,
                           WindowSamples& out_a, WindowSamples& out_b) {
#ifdef MESHQA_X86_KERNELS
  if (a.vectorised() && b.vectorised()) {
    LaneWalk walk_a = start(a, vector_a_, out_a, centre, radius);
    LaneWalk walk_b = start(b, vector_b_, out_b, centre, radius);
    walk_two(walk_a, walk_b);
    finish(walk_a);
    finish(walk_b);
    return;
  }
#endif
  collect_plain(a, centre, radius, plain_, out_a);
  collect_plain(b, centre, radius, plain_, out_b);
}

}  // namespace meshqa
