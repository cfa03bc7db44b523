// SPDX-License-Identifier: GPL-3.0-or-later
// Whether an edge is walked, and whether it stays in the ball, are as good as random,
// so the walk takes every neighbour of a vertex without a branch and keeps the
// walked ones by advancing the write position (with AVX-512, eight neighbours at a
// time, kept by compressing the lanes). The edges that leave the ball are clipped
// afterwards, in one pass, so that the square root and division are paid only for
// them.
#include "window_samples.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define MESHQA_X86_KERNELS 1
#endif

namespace meshqa {
namespace {

using Exit = WindowSampler::Exit;
constexpr std::size_t kLanes = 8;  // neighbours per step of the AVX-512 walk

// What a walk writes, each array with room for the neighbours of the vertex being
// expanded and a vector's overrun.
struct Output {
  WindowSamples* samples = nullptr;
  std::vector<Exit>* exits = nullptr;
  std::vector<std::uint32_t>* stack = nullptr;
  std::size_t n = 0, exit_count = 0, top = 0;

  void make_room(std::size_t degree) {
    const std::size_t room = degree + kLanes;
    if (samples->size() < n + room) samples->resize(2 * (n + room));
    if (exits->size() < exit_count + room) exits->resize(2 * (exit_count + room));
    if (stack->size() < top + room) stack->resize(2 * (top + room));
  }
};

// The ball and the walk's stamp.
struct Ball {
  const SurfaceGraph* graph = nullptr;
  const double* field = nullptr;
  const NeighbourCopy* copy = nullptr;  // null for the plain walk
  std::uint32_t centre = 0;
  double r2 = 0;
  std::uint32_t stamp = 0;
  std::uint32_t* seen = nullptr;
};

void walk_scalar(const Ball& ball, Output& out) {
  const SurfaceGraph& graph = *ball.graph;
  const double* o = graph.position(ball.centre);
  while (out.top != 0) {
    const std::uint32_t v = (*out.stack)[--out.top];
    const double* p = graph.position(v);
    const double rel[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    const std::uint32_t begin = graph.first[v], end = graph.first[v + 1];
    out.make_room(end - begin);
    double *x = out.samples->at.x.data(), *y = out.samples->at.y.data(), *z = out.samples->at.z.data();
    double* value = out.samples->value.data();
    Exit* exit = out.exits->data();
    std::uint32_t* stack = out.stack->data();
    std::size_t n = out.n, exits = out.exit_count, top = out.top;
    const bool every_edge = v == ball.centre;
    for (std::uint32_t slot = begin; slot != end; ++slot) {
      const std::uint32_t w = graph.neighbour[slot];
      const double* q = graph.position(w);
      const double e[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
      const double to_centre[3] = {q[0] - o[0], q[1] - o[1], q[2] - o[2]};
      const bool walked = every_edge | (detail::dot3(e, rel) > 0.0);
      const bool reached = detail::dot3(to_centre, to_centre) <= ball.r2;
      x[n] = q[0], y[n] = q[1], z[n] = q[2], value[n] = ball.field[w];
      exit[exits] = {static_cast<std::uint32_t>(n), v, w};
      exits += walked & !reached;
      n += walked;
      const bool enters = walked & reached;
      const bool fresh = enters & (ball.seen[w] != ball.stamp);
      ball.seen[w] = enters ? ball.stamp : ball.seen[w];
      stack[top] = w;
      top += fresh;
    }
    out.n = n, out.exit_count = exits, out.top = top;
  }
}

#ifdef MESHQA_X86_KERNELS

// The same steps as walk_scalar on eight neighbours at a time, with the same
// operations in the same order, so the same bits. (GCC 12's AVX-512 intrinsics start
// from an undefined register and warn about it.)
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
// Pops one vertex of a walk and samples its neighbours.
__attribute__((target("avx512f"), always_inline)) inline void expand_avx512(const Ball& ball, Output& out) {
  const SurfaceGraph& graph = *ball.graph;
  const NeighbourCopy& copy = *ball.copy;
  const double* o = graph.position(ball.centre);
  const std::uint32_t v = (*out.stack)[--out.top];
  const double* p = graph.position(v);
  const double rel[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
  const __m512d ox = _mm512_set1_pd(o[0]), oy = _mm512_set1_pd(o[1]), oz = _mm512_set1_pd(o[2]);
  const __m512d r2 = _mm512_set1_pd(ball.r2), zero = _mm512_setzero_pd();
  const __m512d px = _mm512_set1_pd(p[0]), py = _mm512_set1_pd(p[1]), pz = _mm512_set1_pd(p[2]);
  const __m512d rx = _mm512_set1_pd(rel[0]), ry = _mm512_set1_pd(rel[1]), rz = _mm512_set1_pd(rel[2]);
  const std::uint32_t begin = graph.first[v], end = graph.first[v + 1];
  out.make_room(end - begin);
  double *x = out.samples->at.x.data(), *y = out.samples->at.y.data(), *z = out.samples->at.z.data();
  double* value = out.samples->value.data();
  const bool every_edge = v == ball.centre;
  for (std::uint32_t chunk = begin; chunk < end; chunk += kLanes) {
    const unsigned count = std::min<unsigned>(kLanes, end - chunk);
    const __mmask8 lanes = static_cast<__mmask8>((1u << count) - 1);
    const std::uint32_t* neighbour = &graph.neighbour[chunk];
    const __m512d qx = _mm512_maskz_loadu_pd(lanes, &copy.x[chunk]);
    const __m512d qy = _mm512_maskz_loadu_pd(lanes, &copy.y[chunk]);
    const __m512d qz = _mm512_maskz_loadu_pd(lanes, &copy.z[chunk]);
    const __m512d ex = _mm512_sub_pd(qx, px), ey = _mm512_sub_pd(qy, py), ez = _mm512_sub_pd(qz, pz);
    const __m512d outward =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ex, rx), _mm512_mul_pd(ey, ry)), _mm512_mul_pd(ez, rz));
    const __mmask8 walked = every_edge ? lanes : _mm512_mask_cmp_pd_mask(lanes, outward, zero, _CMP_GT_OQ);
    const __m512d cx = _mm512_sub_pd(qx, ox), cy = _mm512_sub_pd(qy, oy), cz = _mm512_sub_pd(qz, oz);
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(cx, cx), _mm512_mul_pd(cy, cy)), _mm512_mul_pd(cz, cz));
    const __mmask8 reached = _mm512_mask_cmp_pd_mask(walked, d2, r2, _CMP_LE_OQ);
    const __m512d f = _mm512_maskz_loadu_pd(walked, &copy.field[chunk]);
    const std::size_t n = out.n;
    _mm512_storeu_pd(x + n, _mm512_maskz_compress_pd(walked, qx));
    _mm512_storeu_pd(y + n, _mm512_maskz_compress_pd(walked, qy));
    _mm512_storeu_pd(z + n, _mm512_maskz_compress_pd(walked, qz));
    _mm512_storeu_pd(value + n, _mm512_maskz_compress_pd(walked, f));
    for (unsigned leaving = walked & ~reached & 0xffu; leaving != 0; leaving &= leaving - 1) {
      const unsigned j = static_cast<unsigned>(__builtin_ctz(leaving));
      const auto rank = static_cast<std::uint32_t>(__builtin_popcount(walked & ((1u << j) - 1)));
      (*out.exits)[out.exit_count++] = {static_cast<std::uint32_t>(n) + rank, v, neighbour[j]};
    }
    out.n = n + static_cast<std::size_t>(__builtin_popcount(walked));
    // One lane at a time, as walk_scalar, since lanes may hold the same neighbour
    // twice (a repaired mesh can).
    for (unsigned enters = reached; enters != 0; enters &= enters - 1) {
      const std::uint32_t to = neighbour[__builtin_ctz(enters)];
      const bool fresh = ball.seen[to] != ball.stamp;
      ball.seen[to] = ball.stamp;
      (*out.stack)[out.top] = to;
      out.top += fresh;
    }
  }
}

// The walks a vertex at a time each in turn: each walk is a chain of dependent
// loads and compares (the next vertex is the last one stacked), so one walk's waits
// overlap the others' work.
__attribute__((target("avx512f"))) void walk_avx512(const Ball* balls, Output* outs, int count) {
  for (bool busy = true; busy;) {
    busy = false;
    for (int k = 0; k < count; ++k)
      if (outs[k].top != 0) {
        expand_avx512(balls[k], outs[k]);
        busy = true;
      }
  }
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

#endif

// The samples of the edges that leave the ball, where they leave it, as walk_ball
// clips them.
void clip_exits(const Ball& ball, Output& walk) {
  WindowSamples& out = *walk.samples;
  out.resize(walk.n);
  const SurfaceGraph& graph = *ball.graph;
  const double* o = graph.position(ball.centre);
  double *x = out.at.x.data(), *y = out.at.y.data(), *z = out.at.z.data(), *value = out.value.data();
  for (std::size_t k = 0; k < walk.exit_count; ++k) {
    const Exit& c = (*walk.exits)[k];
    const double *p = graph.position(c.from), *q = graph.position(c.to);
    const double e[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double rel[3] = {p[0] - o[0], p[1] - o[1], p[2] - o[2]};
    const double t = detail::sphere_exit(rel, e, ball.r2);
    const std::size_t i = c.sample;
    value[i] = (1 - t) * ball.field[c.from] + t * ball.field[c.to];
    x[i] = p[0] + t * e[0], y[i] = p[1] + t * e[1], z[i] = p[2] + t * e[2];
  }
}

bool use_avx512(WindowSampler::Kernel kernel) {
#ifdef MESHQA_X86_KERNELS
  static const bool avx512 = __builtin_cpu_supports("avx512f");
  return kernel == WindowSampler::Kernel::Widest && avx512;
#else
  (void)kernel;
  return false;
#endif
}

}  // namespace

NeighbourCopy copy_neighbours(const SurfaceGraph& graph, const std::vector<double>& field) {
  NeighbourCopy copy;
  const std::size_t slots = graph.neighbour.size();
  copy.x.resize(slots), copy.y.resize(slots), copy.z.resize(slots), copy.field.resize(slots);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, slots, 4096), [&](const tbb::blocked_range<std::size_t>& r) {
    for (std::size_t s = r.begin(); s != r.end(); ++s) {
      const std::uint32_t w = graph.neighbour[s];
      const double* q = graph.position(w);
      copy.x[s] = q[0], copy.y[s] = q[1], copy.z[s] = q[2], copy.field[s] = field[w];
    }
  });
  return copy;
}

void WindowSampler::sample(const WindowQuery* queries, int count, double radius) {
  if (count > kMaxWindows) {
    sample(queries, kMaxWindows, radius);
    sample(queries + kMaxWindows, count - kMaxWindows, radius);
    return;
  }
  Ball balls[kMaxWindows];
  Output walks[kMaxWindows];
  bool vector_lanes = true;
  for (int k = 0; k < count; ++k) {
    const WindowQuery& q = queries[k];
    WalkBuffers& buffers = walks_[k];
    Ball& ball = balls[k];
    ball = {q.graph,
            q.field->data(),
            q.neighbours,
            q.centre,
            radius * radius,
            buffers.begin(q.graph->vertex_count()),
            buffers.stamp().data()};
    Output& walk = walks[k];
    walk.samples = q.out, walk.exits = &exits_[k], walk.stack = &buffers.stack();
    walk.make_room(0);
    ball.seen[q.centre] = ball.stamp;
    (*walk.stack)[walk.top++] = q.centre;
    vector_lanes = vector_lanes && q.neighbours != nullptr && use_avx512(kernel_);
  }
#ifdef MESHQA_X86_KERNELS
  if (vector_lanes)
    walk_avx512(balls, walks, count);
  else
#endif
    for (int k = 0; k < count; ++k) walk_scalar(balls[k], walks[k]);
  for (int k = 0; k < count; ++k) clip_exits(balls[k], walks[k]);
}

}  // namespace meshqa
