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
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "curvature.h"
#include "meshqa/progress.h"
#include "x86_lanes.h"

namespace meshqa {
namespace {

constexpr std::size_t kLanes = 8;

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

// One walk of the vector code: the stack and stamps, and where its edges go
// (samples of a window, or the sums of a curvature tensor).
struct LaneWalk {
  const WindowMesh* mesh = nullptr;
  std::uint32_t* seen = nullptr;
  std::uint32_t* stack = nullptr;
  std::size_t top = 0;  // entries on the stack
  std::uint32_t stamp = 0, centre = 0;
  double o[3] = {0, 0, 0};
  double r2 = 0;
  WindowSamples* out = nullptr;  // the samples, and how many are written
  std::size_t size = 0;
  TensorSum sum;  // the curvature tensor's sums
};

LaneWalk start(const WindowMesh& mesh, WindowWalker::Buffers& buffers, std::uint32_t centre, double radius) {
  LaneWalk w;
  w.mesh = &mesh;
  w.stamp = buffers.begin(mesh.graph().vertex_count());
  w.seen = buffers.seen.data();
  w.stack = buffers.stack.data();
  const double* o = mesh.graph().position(centre);
  w.o[0] = o[0], w.o[1] = o[1], w.o[2] = o[2];
  w.r2 = radius * radius;
  w.centre = centre;
  w.seen[centre] = w.stamp;
  w.stack[0] = centre;
  w.top = 1;
  return w;
}

void resize_samples(WindowSamples& out, std::size_t size) {
  out.value.resize(size), out.at.x.resize(size), out.at.y.resize(size), out.at.z.resize(size);
}

LaneWalk start_window(const WindowMesh& mesh, WindowWalker::Buffers& buffers, WindowSamples& out, std::uint32_t centre,
                      double radius) {
  LaneWalk w = start(mesh, buffers, centre, radius);
  w.out = &out;
  // Room for every sample the arrays held before, unwritten (see SampleArray).
  resize_samples(out, std::max<std::size_t>(out.value.capacity(), 64));
  return w;
}

MESHQA_AVX512_WARNINGS_OFF

// What the plain walk computes of the edges of one group of slots of the vertex
// being expanded.
struct LaneEdges {
  __mmask8 lanes, walked, reached, clipped;
  __m512d qx, qy, qz;  // the neighbours
  __m512d ex, ey, ez;  // the edges
  __m512d t;           // the part of each edge inside the ball (detail::sphere_exit where clipped)
};

struct LaneVertex {
  std::uint32_t v;
  __m512d px, py, pz, rx, ry, rz, c;  // p(v), p(v) − o, sphere_exit's constant term
  __mmask8 every;                     // the centre walks every edge, beyond it only the outward ones
};

MESHQA_LANES __attribute__((always_inline)) inline LaneVertex pop(LaneWalk& w) {
  LaneVertex u;
  u.v = w.stack[--w.top];
  const double* p = w.mesh->graph().position(u.v);
  const double rel[3] = {p[0] - w.o[0], p[1] - w.o[1], p[2] - w.o[2]};
  u.px = _mm512_set1_pd(p[0]), u.py = _mm512_set1_pd(p[1]), u.pz = _mm512_set1_pd(p[2]);
  u.rx = _mm512_set1_pd(rel[0]), u.ry = _mm512_set1_pd(rel[1]), u.rz = _mm512_set1_pd(rel[2]);
  u.c = _mm512_set1_pd(detail::dot3(rel, rel) - w.r2);
  u.every = static_cast<__mmask8>(-static_cast<int>(u.v == w.centre));
  return u;
}

MESHQA_LANES __attribute__((always_inline)) inline LaneEdges measure(const LaneWalk& w, const LaneVertex& u,
                                                                     std::uint32_t chunk, std::uint32_t end) {
  const WindowMesh& mesh = *w.mesh;
  const __m512d zero = _mm512_setzero_pd();
  LaneEdges e;
  const std::uint32_t count = std::min<std::uint32_t>(end - chunk, kLanes);
  e.lanes = static_cast<__mmask8>((1u << count) - 1);
  e.qx = _mm512_maskz_loadu_pd(e.lanes, mesh.slots().x.data() + chunk);
  e.qy = _mm512_maskz_loadu_pd(e.lanes, mesh.slots().y.data() + chunk);
  e.qz = _mm512_maskz_loadu_pd(e.lanes, mesh.slots().z.data() + chunk);
  e.ex = _mm512_sub_pd(e.qx, u.px), e.ey = _mm512_sub_pd(e.qy, u.py), e.ez = _mm512_sub_pd(e.qz, u.pz);
  const __m512d e_rel =
      _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(e.ex, u.rx), _mm512_mul_pd(e.ey, u.ry)), _mm512_mul_pd(e.ez, u.rz));
  e.walked = e.lanes & (u.every | _mm512_cmp_pd_mask(e_rel, zero, _CMP_GT_OQ));
  const __m512d tx = _mm512_sub_pd(e.qx, _mm512_set1_pd(w.o[0]));
  const __m512d ty = _mm512_sub_pd(e.qy, _mm512_set1_pd(w.o[1]));
  const __m512d tz = _mm512_sub_pd(e.qz, _mm512_set1_pd(w.o[2]));
  const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(tx, tx), _mm512_mul_pd(ty, ty)), _mm512_mul_pd(tz, tz));
  e.reached = _mm512_mask_cmp_pd_mask(e.walked, d2, _mm512_set1_pd(w.r2), _CMP_LE_OQ);
  e.clipped = e.walked & static_cast<__mmask8>(~e.reached);
  // detail::sphere_exit in every lane, 1 where the edge is reached.
  const __m512d a =
      _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(e.ex, e.ex), _mm512_mul_pd(e.ey, e.ey)), _mm512_mul_pd(e.ez, e.ez));
  const __m512d t = sphere_exit_lanes(a, _mm512_mul_pd(_mm512_set1_pd(2.0), e_rel), u.c);
  e.t = _mm512_mask_mov_pd(_mm512_set1_pd(1.0), e.clipped, t);
  return e;
}

// Stacks the reached neighbours not seen before, in slot order, and stamps them.
MESHQA_LANES __attribute__((always_inline)) inline void push_reached(LaneWalk& w, const LaneEdges& e,
                                                                     std::uint32_t chunk) {
  const __m256i stamp = _mm256_set1_epi32(static_cast<int>(w.stamp));
  const __m256i to = _mm256_maskz_loadu_epi32(e.lanes, w.mesh->graph().neighbour.data() + chunk);
  const __m256i seen = _mm256_mmask_i32gather_epi32(_mm256_setzero_si256(), e.reached, to, w.seen, 4);
  const __mmask8 first = e.reached & _mm256_cmpneq_epi32_mask(seen, stamp);
  _mm256_storeu_si256(reinterpret_cast<__m256i*>(w.stack + w.top), _mm256_maskz_compress_epi32(first, to));
  w.top += static_cast<std::size_t>(__builtin_popcount(first));
  _mm256_mask_i32scatter_epi32(w.seen, first, to, stamp, 4);
}

// Expands the vertex on top of the stack, one sample per walked edge: the lanes'
// part of walk_ball and collect_plain.
MESHQA_LANES __attribute__((always_inline)) inline void expand_window(LaneWalk& w) {
  const LaneVertex u = pop(w);
  const WindowMesh& mesh = *w.mesh;
  const __m512d one = _mm512_set1_pd(1.0);
  const __m512d from_value = _mm512_set1_pd(mesh.field()[u.v]);
  for (std::uint32_t chunk = mesh.graph().first[u.v], end = mesh.graph().first[u.v + 1]; chunk < end; chunk += kLanes) {
    const LaneEdges e = measure(w, u, chunk, end);
    // The neighbour where it is reached, else the clipped point.
    const __m512d to_value = _mm512_maskz_loadu_pd(e.lanes, mesh.slot_value() + chunk);
    const __m512d value = _mm512_mask_mov_pd(
        to_value, e.clipped,
        _mm512_add_pd(_mm512_mul_pd(_mm512_sub_pd(one, e.t), from_value), _mm512_mul_pd(e.t, to_value)));
    const __m512d sx = _mm512_mask_mov_pd(e.qx, e.clipped, _mm512_add_pd(u.px, _mm512_mul_pd(e.t, e.ex)));
    const __m512d sy = _mm512_mask_mov_pd(e.qy, e.clipped, _mm512_add_pd(u.py, _mm512_mul_pd(e.t, e.ey)));
    const __m512d sz = _mm512_mask_mov_pd(e.qz, e.clipped, _mm512_add_pd(u.pz, _mm512_mul_pd(e.t, e.ez)));
    WindowSamples& out = *w.out;
    if (out.value.size() < w.size + kLanes) resize_samples(out, 2 * (w.size + kLanes));
    const std::size_t at = w.size;
    _mm512_storeu_pd(out.value.data() + at, _mm512_maskz_compress_pd(e.walked, value));
    _mm512_storeu_pd(out.at.x.data() + at, _mm512_maskz_compress_pd(e.walked, sx));
    _mm512_storeu_pd(out.at.y.data() + at, _mm512_maskz_compress_pd(e.walked, sy));
    _mm512_storeu_pd(out.at.z.data() + at, _mm512_maskz_compress_pd(e.walked, sz));
    w.size = at + static_cast<std::size_t>(__builtin_popcount(e.walked));
    push_reached(w, e, chunk);
  }
}

// The same, adding each walked edge to the curvature tensor (TensorSum::add): the
// terms in lanes, then summed in slot order. The terms of the edges not added are
// packed behind as +0, which leaves a sum that starts at +0 unchanged.
MESHQA_LANES __attribute__((always_inline)) inline void expand_tensor(LaneWalk& w) {
  const LaneVertex u = pop(w);
  const WindowMesh& mesh = *w.mesh;
  const __m512d zero = _mm512_setzero_pd();
  for (std::uint32_t chunk = mesh.graph().first[u.v], end = mesh.graph().first[u.v + 1]; chunk < end; chunk += kLanes) {
    const LaneEdges e = measure(w, u, chunk, end);
    const __m512d weight = _mm512_maskz_loadu_pd(e.lanes, mesh.graph().tensor_weight.data() + chunk);
    const __m512d c = _mm512_mul_pd(weight, e.t);
    const __mmask8 added = e.walked & _mm512_cmp_pd_mask(c, zero, _CMP_NEQ_UQ);
    const __m512d sx = _mm512_mul_pd(c, e.ex), sy = _mm512_mul_pd(c, e.ey), sz = _mm512_mul_pd(c, e.ez);
    alignas(64) double term[6][kLanes];
    _mm512_store_pd(term[0], _mm512_maskz_compress_pd(added, _mm512_mul_pd(sx, e.ex)));
    _mm512_store_pd(term[1], _mm512_maskz_compress_pd(added, _mm512_mul_pd(sx, e.ey)));
    _mm512_store_pd(term[2], _mm512_maskz_compress_pd(added, _mm512_mul_pd(sx, e.ez)));
    _mm512_store_pd(term[3], _mm512_maskz_compress_pd(added, _mm512_mul_pd(sy, e.ey)));
    _mm512_store_pd(term[4], _mm512_maskz_compress_pd(added, _mm512_mul_pd(sy, e.ez)));
    _mm512_store_pd(term[5], _mm512_maskz_compress_pd(added, _mm512_mul_pd(sz, e.ez)));
    TensorSum& sum = w.sum;
    for (std::size_t l = 0; l < kLanes; ++l) {
      sum.xx += term[0][l], sum.xy += term[1][l], sum.xz += term[2][l];
      sum.yy += term[3][l], sum.yz += term[4][l], sum.zz += term[5][l];
    }
    push_reached(w, e, chunk);
  }
}

// Two walks taking turns, one vertex each, then whichever is left.
template <class Expand>
MESHQA_LANES __attribute__((always_inline)) inline void walk_two(LaneWalk& a, LaneWalk& b, Expand expand) {
  while (a.top != 0 && b.top != 0) {
    expand(a);
    expand(b);
  }
  while (a.top != 0) expand(a);
  while (b.top != 0) expand(b);
}

struct ExpandWindow {
  MESHQA_LANES __attribute__((always_inline)) void operator()(LaneWalk& w) const { expand_window(w); }
};

struct ExpandTensor {
  MESHQA_LANES __attribute__((always_inline)) void operator()(LaneWalk& w) const { expand_tensor(w); }
};

MESHQA_LANES void walk_two_windows(LaneWalk& a, LaneWalk& b) { walk_two(a, b, ExpandWindow{}); }

MESHQA_LANES void walk_two_tensors(LaneWalk& a, LaneWalk& b) { walk_two(a, b, ExpandTensor{}); }

MESHQA_AVX512_WARNINGS_ON

#endif

}  // namespace

WindowMesh::WindowMesh(const SurfaceGraph& graph, Kernel kernel) : graph_(graph) {
  // The lanes index the stamps with signed 32-bit offsets.
  constexpr std::size_t kLaneIndexLimit = std::size_t{1} << 31;
  if (kernel != Kernel::Widest || !processor_has_avx512_lanes() || graph.vertex_count() >= kLaneIndexLimit ||
      lists_a_neighbour_twice(graph))
    return;
  vectorised_ = true;
  slots_ = slot_positions(graph);
}

void WindowMesh::set_field(const std::vector<double>& field) {
  field_ = &field;
  if (!vectorised_) return;
  slot_value_.resize(graph_.neighbour.size());
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slot_value_.size(), 1 << 14),
                    [&](const tbb::blocked_range<std::size_t>& r) {
                      for (std::size_t s = r.begin(); s != r.end(); ++s) slot_value_[s] = field[graph_.neighbour[s]];
                    });
}

std::pair<std::vector<double>, std::vector<double>> mean_absolute_curvature_of_both(const WindowMesh& a,
                                                                                    const WindowMesh& b, double radius,
                                                                                    Progress& progress) {
#ifdef MESHQA_X86_KERNELS
  if (a.vectorised() && b.vectorised() && radius > 0 && std::isfinite(radius)) {
    const std::size_t n = a.graph().vertex_count();
    std::pair<std::vector<double>, std::vector<double>> out{std::vector<double>(n), std::vector<double>(n)};
    struct Scratch {
      WindowWalker::Buffers a, b;
      TensorBlock tensors_a, tensors_b;
    };
    tbb::enumerable_thread_specific<Scratch> scratch;
    WorkCounter counter(progress, n);
    const double area = TensorSum::disc_area(radius);
    tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& r) {
      Scratch& local = scratch.local();
      local.tensors_a.resize(r.size()), local.tensors_b.resize(r.size());
      for (std::size_t v = r.begin(); v != r.end(); ++v) {
        const auto centre = static_cast<std::uint32_t>(v);
        LaneWalk walk_a = start(a, local.a, centre, radius), walk_b = start(b, local.b, centre, radius);
        walk_two_tensors(walk_a, walk_b);
        local.tensors_a.set(v - r.begin(), walk_a.sum, area), local.tensors_b.set(v - r.begin(), walk_b.sum, area);
      }
      local.tensors_a.mean_absolute(r.size(), out.first.data() + r.begin());
      local.tensors_b.mean_absolute(r.size(), out.second.data() + r.begin());
      counter.add(r.size());
    });
    return out;
  }
#endif
  return {mean_absolute_curvature(a.graph(), radius, EdgeRule::MeppOutward, progress),
          mean_absolute_curvature(b.graph(), radius, EdgeRule::MeppOutward, progress)};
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
    LaneWalk walk_a = start_window(a, vector_a_, out_a, centre, radius);
    LaneWalk walk_b = start_window(b, vector_b_, out_b, centre, radius);
    walk_two_windows(walk_a, walk_b);
    resize_samples(out_a, walk_a.size);
    resize_samples(out_b, walk_b.size);
    return;
  }
#endif
  collect_plain(a, centre, radius, plain_, out_a);
  collect_plain(b, centre, radius, plain_, out_b);
}

}  // namespace meshqa
