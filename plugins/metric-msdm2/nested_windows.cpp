// SPDX-License-Identifier: GPL-3.0-or-later
// The vector code works in two passes. The walk, a chain in which the next vertex
// is the last one stacked, expands a vertex with no data-dependent branch: it
// writes the vertex's samples into its windows in place, measures its neighbours in
// eight lanes, and packs (compress) the edges that leave each window, with the
// places of their samples in the gap after the vertex's, and the newly stacked
// vertices; the stamps are scattered. Two centres' walks take turns to keep two
// chains in flight. Then the edges' samples are computed eight at a time from
// gathered rows, out of the chain, and scattered into the gaps. Every lane computes
// what the plain walk computes, in the same order (no FMA contraction, see
// CMakeLists.txt), so the samples are the same to the bit.
#include "nested_windows.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "x86_lanes.h"

namespace meshqa {
namespace {

constexpr std::size_t kLanes = 8;
constexpr int kMaxLaneBalls = 32;

double squared_distance3(const double* a, const double* b) {
  const double d[3] = {a[0] - b[0], a[1] - b[1], a[2] - b[2]};
  return d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
}

void clear(Msdm2Window& w) { w.own.clear(), w.own_d2.clear(), w.matched.clear(), w.matched_d2.clear(); }

void add(Msdm2Window& w, double own, double own_d2, double matched, double matched_d2) {
  w.own.push_back(own), w.own_d2.push_back(own_d2), w.matched.push_back(matched), w.matched_d2.push_back(matched_d2);
}

// The plain walk: the centre, every vertex reached, and every edge point where the
// walk leaves a window (both fields and both points interpolated linearly along the
// edge there).
void collect_plain(const WindowSource& source, std::uint32_t v, NestedWalkBuffers& buffers,
                   std::vector<Msdm2Window>& windows) {
  const SurfaceGraph& graph = source.graph();
  const WindowFields& fields = source.fields();
  const std::vector<double>& radii = source.radii();
  const int count = static_cast<int>(radii.size());
  windows.resize(radii.size());
  for (Msdm2Window& w : windows) clear(w);
  const double* centre = graph.position(v);
  const double* centre_match = WindowFields::match(fields.row(v));
  auto on_vertex = [&](std::uint32_t u, int level) {
    const double* row = fields.row(u);
    const double d1 = squared_distance3(graph.position(u), centre);
    const double d2 = squared_distance3(WindowFields::match(row), centre_match);
    for (int k = level; k < count; ++k)
      add(windows[k], WindowFields::own(row, k), d1, WindowFields::matched(row, k), d2);
  };
  auto on_edge = [&](const NestedEdge& e) {
    if (e.from_ball == e.to_ball) return;
    const double* p = graph.position(e.from);
    const double* from = fields.row(e.from);
    const double* to = fields.row(e.to);
    const double* q = WindowFields::match(from);
    const double* q_to = WindowFields::match(to);
    for (int k = e.from_ball; k < e.to_ball; ++k) {
      const double t = exit_fraction(e, radii[k] * radii[k]);
      const double point[3] = {p[0] + t * e.edge[0], p[1] + t * e.edge[1], p[2] + t * e.edge[2]};
      const double match[3] = {q[0] + t * (q_to[0] - q[0]), q[1] + t * (q_to[1] - q[1]), q[2] + t * (q_to[2] - q[2])};
      add(windows[k], (1 - t) * WindowFields::own(from, k) + t * WindowFields::own(to, k),
          squared_distance3(point, centre), (1 - t) * WindowFields::matched(from, k) + t * WindowFields::matched(to, k),
          squared_distance3(match, centre_match));
    }
  };
  walk_nested_balls(graph, v, radii.data(), count, EdgeRule::MeppOutward, buffers, on_vertex, on_edge);
}

}  // namespace

// One walk's scratch: per vertex the stamp of the last walk that reached it; a stack
// per ball, each with room for every vertex and one full vector store past it; and
// each window's edges that leave it.
//
// walk_nested_balls stacks a vertex again when a smaller ball reaches it later, and
// skips the stale entry. That never happens: a vertex reached from ball k goes to
// ball max(k, m), m the smallest ball holding it, and the balls are walked in
// ascending order, so the first time it is reached gives its smallest ball. The
// vector walk therefore stacks a vertex the first time only (the tests compare
// both walks).
struct NestedWindowWalker::LaneBuffers {
  IndexArray seen, stacks;
  std::vector<IndexArray> from, to, at;  // per window: an edge from → to, and its sample's place
  std::uint32_t stamp = 0;
  std::size_t stack_room = 0;

  // Starts a walk over n vertices and `balls` balls; returns its stamp.
  std::uint32_t begin(std::size_t n, int balls) {
    if (seen.size() != n || stamp == UINT32_MAX) {
      seen.assign(n, 0);
      stamp = 0;
    }
    stack_room = n + kLanes;
    const std::size_t stack_size = stack_room * static_cast<std::size_t>(balls);
    if (stacks.size() < stack_size) stacks.resize(stack_size);
    const auto windows = static_cast<std::size_t>(balls);
    from.resize(windows), to.resize(windows), at.resize(windows);
    return ++stamp;
  }
};

NestedWindowWalker::NestedWindowWalker()
    : first_(std::make_unique<LaneBuffers>()), second_(std::make_unique<LaneBuffers>()) {}
NestedWindowWalker::~NestedWindowWalker() = default;

namespace {

#ifdef MESHQA_X86_KERNELS

using LaneBuffers = NestedWindowWalker::LaneBuffers;

void resize_window(Msdm2Window& w, std::size_t size) {
  w.own.resize(size), w.own_d2.resize(size), w.matched.resize(size), w.matched_d2.resize(size);
}

// One ball of a walk of the vector code and its window. The walk writes the
// window's vertex samples in place and leaves a gap after each for its edges,
// which edge_samples fills.
struct LaneBall {
  double r2 = 0;
  std::uint32_t* stack = nullptr;
  std::size_t top = 0;
  double *own = nullptr, *own_d2 = nullptr, *matched = nullptr, *matched_d2 = nullptr;  // the samples
  std::uint32_t *from = nullptr, *to = nullptr, *at = nullptr;  // the edges, and their samples' places
  std::size_t samples = 0, edges = 0;
  std::size_t room = 0;  // size of the sample and edge arrays
};

struct LaneWalk {
  const WindowSource* source = nullptr;
  LaneBuffers* buffers = nullptr;
  std::vector<Msdm2Window>* windows = nullptr;
  std::uint32_t* seen = nullptr;
  std::uint32_t stamp = 0;
  std::uint32_t centre = 0;
  int count = 0;  // balls
  int ball = 0;   // the ball whose stack is being walked
  double o[3] = {0, 0, 0};
  double centre_match[3] = {0, 0, 0};
  LaneBall balls[kMaxLaneBalls];
};

// Ball k's sample and edge arrays, all of at least `size` elements (unwritten).
__attribute__((noinline)) void grow(LaneWalk& w, int k, std::size_t size) {
  const auto window = static_cast<std::size_t>(k);
  Msdm2Window& out = (*w.windows)[window];
  resize_window(out, size);
  LaneBuffers& buffers = *w.buffers;
  buffers.from[window].resize(size), buffers.to[window].resize(size), buffers.at[window].resize(size);
  LaneBall& ball = w.balls[k];
  ball.own = out.own.data(), ball.own_d2 = out.own_d2.data();
  ball.matched = out.matched.data(), ball.matched_d2 = out.matched_d2.data();
  ball.from = buffers.from[window].data(), ball.to = buffers.to[window].data(), ball.at = buffers.at[window].data();
  ball.room = size;
}

LaneWalk start(const WindowSource& source, LaneBuffers& buffers, std::uint32_t centre,
               std::vector<Msdm2Window>& windows) {
  LaneWalk w;
  w.source = &source;
  w.buffers = &buffers;
  w.windows = &windows;
  w.count = static_cast<int>(source.radii().size());
  w.stamp = buffers.begin(source.graph().vertex_count(), w.count);
  w.seen = buffers.seen.data();
  w.centre = centre;
  const double* o = source.graph().position(centre);
  w.o[0] = o[0], w.o[1] = o[1], w.o[2] = o[2];
  const double* m = WindowFields::match(source.fields().row(centre));
  w.centre_match[0] = m[0], w.centre_match[1] = m[1], w.centre_match[2] = m[2];
  windows.resize(static_cast<std::size_t>(w.count));
  for (int k = 0; k < w.count; ++k) {
    const double radius = source.radii()[static_cast<std::size_t>(k)];
    LaneBall& ball = w.balls[k];
    ball.r2 = radius * radius;
    ball.stack = buffers.stacks.data() + buffers.stack_room * static_cast<std::size_t>(k);
    // Room for what the arrays held before, unwritten (see SampleArray).
    grow(w, k, std::max<std::size_t>(windows[static_cast<std::size_t>(k)].own.capacity(), 64));
  }
  w.seen[centre] = w.stamp;
  w.balls[0].stack[0] = centre;
  w.balls[0].top = 1;
  return w;
}

MESHQA_AVX512_WARNINGS_OFF

// Expands vertex v of ball k: the plain walk's on_vertex, then its edges measured
// eight at a time. An edge whose far end lies beyond window j's sphere (j ≥ k) is
// an edge of window j; a far end inside the largest ball is stacked on its smallest
// ball from k on, unless this walk has reached it before.
MESHQA_LANES __attribute__((always_inline)) inline void expand(LaneWalk& w, std::uint32_t v, int k) {
  const SurfaceGraph& graph = w.source->graph();
  const SlotPositions& slots = w.source->slots();
  const std::uint32_t first = graph.first[v], end = graph.first[v + 1];
  const double* p = graph.position(v);
  const double* row = w.source->fields().row(v);
  const double d1 = squared_distance3(p, w.o), d2_match = squared_distance3(WindowFields::match(row), w.centre_match);
  for (int j = k; j < w.count; ++j) {
    LaneBall& ball = w.balls[j];
    const std::size_t need = ball.samples + 1 + (end - first) + kLanes;  // every edge adds a sample too
    if (ball.room < need) grow(w, j, 2 * need);
    const std::size_t at = ball.samples++;
    ball.own[at] = WindowFields::own(row, j), ball.own_d2[at] = d1;
    ball.matched[at] = WindowFields::matched(row, j), ball.matched_d2[at] = d2_match;
  }
  const double rel[3] = {p[0] - w.o[0], p[1] - w.o[1], p[2] - w.o[2]};
  const __m512d px = _mm512_set1_pd(p[0]), py = _mm512_set1_pd(p[1]), pz = _mm512_set1_pd(p[2]);
  const __m512d rx = _mm512_set1_pd(rel[0]), ry = _mm512_set1_pd(rel[1]), rz = _mm512_set1_pd(rel[2]);
  const __m512d ox = _mm512_set1_pd(w.o[0]), oy = _mm512_set1_pd(w.o[1]), oz = _mm512_set1_pd(w.o[2]);
  const __mmask8 every = static_cast<__mmask8>(-static_cast<int>(v == w.centre));
  const __m256i from = _mm256_set1_epi32(static_cast<int>(v));
  const __m256i one = _mm256_set1_epi32(1), stamp = _mm256_set1_epi32(static_cast<int>(w.stamp));
  const __m256i level = _mm256_set1_epi32(k), rank = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
  for (std::uint32_t chunk = first; chunk < end; chunk += kLanes) {
    const std::uint32_t n = std::min<std::uint32_t>(end - chunk, kLanes);
    const auto lanes = static_cast<__mmask8>((1u << n) - 1);
    const __m512d qx = _mm512_maskz_loadu_pd(lanes, slots.x.data() + chunk);
    const __m512d qy = _mm512_maskz_loadu_pd(lanes, slots.y.data() + chunk);
    const __m512d qz = _mm512_maskz_loadu_pd(lanes, slots.z.data() + chunk);
    const __m512d ex = _mm512_sub_pd(qx, px), ey = _mm512_sub_pd(qy, py), ez = _mm512_sub_pd(qz, pz);
    const __m512d e_rel =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ex, rx), _mm512_mul_pd(ey, ry)), _mm512_mul_pd(ez, rz));
    const __mmask8 walked = lanes & (every | _mm512_cmp_pd_mask(e_rel, _mm512_setzero_pd(), _CMP_GT_OQ));
    const __m512d tx = _mm512_sub_pd(qx, ox), ty = _mm512_sub_pd(qy, oy), tz = _mm512_sub_pd(qz, oz);
    const __m512d d2 =
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(tx, tx), _mm512_mul_pd(ty, ty)), _mm512_mul_pd(tz, tz));
    const __m256i to = _mm256_maskz_loadu_epi32(lanes, graph.neighbour.data() + chunk);
    // The balls that do not hold the far end: those below its smallest ball (the
    // radii ascend), which is the one it is stacked on if that is k or above.
    __m256i beyond = _mm256_setzero_si256();
    for (int b = 0; b < w.count; ++b)
      beyond = _mm256_mask_add_epi32(beyond, _mm512_cmp_pd_mask(d2, _mm512_set1_pd(w.balls[b].r2), _CMP_NLE_UQ), beyond,
                                     one);
    for (int j = k; j < w.count; ++j) {
      LaneBall& ball = w.balls[j];
      const __mmask8 leaves = walked & _mm512_cmp_pd_mask(d2, _mm512_set1_pd(ball.r2), _CMP_NLE_UQ);
      const std::size_t e = ball.edges;
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(ball.from + e), from);
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(ball.to + e), _mm256_maskz_compress_epi32(leaves, to));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(ball.at + e),
                          _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(ball.samples)), rank));
      const auto added = static_cast<std::size_t>(__builtin_popcount(leaves));
      ball.edges = e + added, ball.samples += added;
    }
    const __mmask8 reached = walked & _mm512_cmp_pd_mask(d2, _mm512_set1_pd(w.balls[w.count - 1].r2), _CMP_LE_OQ);
    const __m256i target = _mm256_max_epu32(beyond, level);
    // Every neighbour's stamp, not only the reached ones': the gather then waits only
    // for the neighbours' indices, not for their distances.
    const __m256i seen = _mm256_i32gather_epi32(reinterpret_cast<const int*>(w.seen), to, 4);
    const __mmask8 stacked = reached & _mm256_cmpneq_epi32_mask(seen, stamp);
    for (int j = k; j < w.count; ++j) {
      const __mmask8 on_j = stacked & _mm256_cmpeq_epi32_mask(target, _mm256_set1_epi32(j));
      LaneBall& ball = w.balls[j];
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(ball.stack + ball.top), _mm256_maskz_compress_epi32(on_j, to));
      ball.top += static_cast<std::size_t>(__builtin_popcount(on_j));
    }
    _mm256_mask_i32scatter_epi32(w.seen, stacked, to, stamp, 4);
  }
}

// Pops and expands the next vertex; false when the walk is done. The stacks are
// walked ball by ball, as walk_nested_balls does.
MESHQA_LANES __attribute__((always_inline)) inline bool step(LaneWalk& w) {
  while (w.balls[w.ball].top == 0)
    if (++w.ball == w.count) return false;
  const int k = w.ball;
  LaneBall& ball = w.balls[k];
  const std::uint32_t v = ball.stack[--ball.top];
  expand(w, v, k);
  return true;
}

MESHQA_LANES void walk_two(LaneWalk& a, LaneWalk& b) {
  bool a_on = true, b_on = true;
  while (a_on && b_on) {
    a_on = step(a);
    b_on = step(b);
  }
  while (a_on) a_on = step(a);
  while (b_on) b_on = step(b);
}

MESHQA_LANES void walk_one(LaneWalk& a) {
  while (step(a)) {
  }
}

MESHQA_LANES __attribute__((always_inline)) inline __m512d squared_distance(__m512d x, __m512d y, __m512d z, __m512d cx,
                                                                            __m512d cy, __m512d cz) {
  const __m512d dx = _mm512_sub_pd(x, cx), dy = _mm512_sub_pd(y, cy), dz = _mm512_sub_pd(z, cz);
  return _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
}

// Interpolation along the edges, at their parts t, of a column of the window rows
// (gathered at the rows' offsets of both ends).
struct Along {
  __m512d t;
  __m256i from, to;  // row offsets
  // (1 − t)·a + t·b, as the plain walk interpolates the fields.
  MESHQA_LANES __attribute__((always_inline)) __m512d value(const double* column) const {
    const __m512d a = _mm512_i32gather_pd(from, column, 8), b = _mm512_i32gather_pd(to, column, 8);
    return _mm512_add_pd(_mm512_mul_pd(_mm512_sub_pd(_mm512_set1_pd(1.0), t), a), _mm512_mul_pd(t, b));
  }
  // a + t·(b − a), as it interpolates the matched points.
  MESHQA_LANES __attribute__((always_inline)) __m512d point(const double* column) const {
    const __m512d a = _mm512_i32gather_pd(from, column, 8), b = _mm512_i32gather_pd(to, column, 8);
    return _mm512_add_pd(a, _mm512_mul_pd(t, _mm512_sub_pd(b, a)));
  }
};

// Fills the gaps of window k with the samples of its edges, the plain walk's
// on_edge, eight at a time.
MESHQA_LANES void edge_samples(const LaneWalk& w, int k) {
  const SurfaceGraph& graph = w.source->graph();
  const WindowFields& fields = w.source->fields();
  const LaneBall& ball = w.balls[k];
  const std::size_t n = ball.edges;
  const std::uint32_t *from = ball.from, *to = ball.to, *at = ball.at;
  const double* xyz = graph.xyz.data();
  const double* rows = fields.data();
  const double* own_column = rows + WindowFields::own_column(k);
  const double* matched_column = rows + WindowFields::matched_column(k);
  const __m512d ox = _mm512_set1_pd(w.o[0]), oy = _mm512_set1_pd(w.o[1]), oz = _mm512_set1_pd(w.o[2]);
  const __m512d mx = _mm512_set1_pd(w.centre_match[0]), my = _mm512_set1_pd(w.centre_match[1]),
                mz = _mm512_set1_pd(w.centre_match[2]);
  const __m512d two = _mm512_set1_pd(2.0), r2 = _mm512_set1_pd(ball.r2);
  const __m256i three = _mm256_set1_epi32(3), stride = _mm256_set1_epi32(static_cast<int>(fields.stride()));
  for (std::size_t i = 0; i < n; i += kLanes) {
    const auto lanes = static_cast<__mmask8>((1u << std::min<std::size_t>(n - i, kLanes)) - 1);
    const __m256i f = _mm256_maskz_loadu_epi32(lanes, from + i), t = _mm256_maskz_loadu_epi32(lanes, to + i);
    const __m256i place = _mm256_maskz_loadu_epi32(lanes, at + i);
    const __m256i f3 = _mm256_mullo_epi32(f, three), t3 = _mm256_mullo_epi32(t, three);
    const __m512d px = _mm512_i32gather_pd(f3, xyz, 8), py = _mm512_i32gather_pd(f3, xyz + 1, 8),
                  pz = _mm512_i32gather_pd(f3, xyz + 2, 8);
    const __m512d qx = _mm512_i32gather_pd(t3, xyz, 8), qy = _mm512_i32gather_pd(t3, xyz + 1, 8),
                  qz = _mm512_i32gather_pd(t3, xyz + 2, 8);
    const __m512d ex = _mm512_sub_pd(qx, px), ey = _mm512_sub_pd(qy, py), ez = _mm512_sub_pd(qz, pz);
    const __m512d rx = _mm512_sub_pd(px, ox), ry = _mm512_sub_pd(py, oy), rz = _mm512_sub_pd(pz, oz);
    // detail::sphere_exit.
    const __m512d a = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ex, ex), _mm512_mul_pd(ey, ey)), _mm512_mul_pd(ez, ez));
    const __m512d b = _mm512_mul_pd(
        two, _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ex, rx), _mm512_mul_pd(ey, ry)), _mm512_mul_pd(ez, rz)));
    const __m512d c = _mm512_sub_pd(
        _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(rx, rx), _mm512_mul_pd(ry, ry)), _mm512_mul_pd(rz, rz)), r2);
    const __m512d part = sphere_exit_lanes(a, b, c);
    const Along along{part, _mm256_mullo_epi32(f, stride), _mm256_mullo_epi32(t, stride)};
    const __m512d sx = _mm512_add_pd(px, _mm512_mul_pd(part, ex)), sy = _mm512_add_pd(py, _mm512_mul_pd(part, ey)),
                  sz = _mm512_add_pd(pz, _mm512_mul_pd(part, ez));
    _mm512_mask_i32scatter_pd(ball.own, lanes, place, along.value(own_column), 8);
    _mm512_mask_i32scatter_pd(ball.own_d2, lanes, place, squared_distance(sx, sy, sz, ox, oy, oz), 8);
    _mm512_mask_i32scatter_pd(ball.matched, lanes, place, along.value(matched_column), 8);
    _mm512_mask_i32scatter_pd(
        ball.matched_d2, lanes, place,
        squared_distance(along.point(rows), along.point(rows + 1), along.point(rows + 2), mx, my, mz), 8);
  }
}

MESHQA_AVX512_WARNINGS_ON

// The edges' samples of every window, then each window cut to its samples.
void finish(const LaneWalk& w) {
  for (int k = 0; k < w.count; ++k) {
    edge_samples(w, k);
    resize_window((*w.windows)[static_cast<std::size_t>(k)], w.balls[k].samples);
  }
}

#endif

}  // namespace

WindowSource::WindowSource(const SurfaceGraph& graph, const WindowFields& fields, std::vector<double> radii,
                           Kernel kernel)
    : graph_(graph), fields_(fields), radii_(std::move(radii)) {
  // The gathers index the rows with signed 32-bit offsets.
  constexpr std::size_t kLaneIndexLimit = std::size_t{1} << 31;
  const std::size_t widest_row = std::max<std::size_t>(3, fields.stride());
  if (kernel != Kernel::Widest || !processor_has_avx512_lanes() || radii_.empty() ||
      radii_.size() > static_cast<std::size_t>(kMaxLaneBalls) || graph.vertex_count() >= kLaneIndexLimit / widest_row ||
      lists_a_neighbour_twice(graph))
    return;
  vectorised_ = true;
  slots_ = slot_positions(graph);
}

void NestedWindowWalker::collect(const WindowSource& source, std::uint32_t centre, std::vector<Msdm2Window>& windows) {
#ifdef MESHQA_X86_KERNELS
  if (source.vectorised()) {
    LaneWalk a = start(source, *first_, centre, windows);
    walk_one(a);
    finish(a);
    return;
  }
#endif
  collect_plain(source, centre, plain_, windows);
}

void NestedWindowWalker::collect(const WindowSource& source, std::uint32_t first, std::uint32_t second,
                                 std::vector<Msdm2Window>& first_windows, std::vector<Msdm2Window>& second_windows) {
#ifdef MESHQA_X86_KERNELS
  if (source.vectorised()) {
    LaneWalk a = start(source, *first_, first, first_windows), b = start(source, *second_, second, second_windows);
    walk_two(a, b);
    finish(a);
    finish(b);
    return;
  }
#endif
  collect_plain(source, first, plain_, first_windows);
  collect_plain(source, second, plain_, second_windows);
}

}  // namespace meshqa
