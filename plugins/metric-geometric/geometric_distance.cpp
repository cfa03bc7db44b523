// SPDX-License-Identifier: GPL-3.0-or-later
#include "geometric_distance.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <string>

#include "face_triangles.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/parallel.h"
#include "meshqa/progress.h"
#include "nearest_first.h"
#include "plain_points.h"
#include "surface_graph.h"

namespace meshqa {
namespace {

// The search trees run in plain double arithmetic. With the mesh's kernel (exact
// predicates) every comparison of two distances that its interval filter cannot
// decide is redone with GMP numbers: a planar mesh measured against itself puts
// nearly every sample exactly on a face (ties at distance 0), and one vertex at
// 1e38 makes every interval useless, and each took minutes on the 1,197-vertex hand
// instead of a second. A tie only decides which of the closest faces is returned;
// the distance is the same. Each primitive keeps its triangle: a query reads it
// from the tree's own array instead of through the mesh's halfedges (a tenth of
// the time, for 72 bytes per face).
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<PlainKernel, FaceTriangle>>;

// Face samples are measured in chunks of this size: small enough to bound memory
// on huge meshes, large enough to keep every core busy.
constexpr std::size_t kChunk = 1 << 16;
constexpr std::size_t kGrain = 256;

template <class Body>
void for_each_index(std::size_t n, bool parallel, WorkCounter& counter, const Body& body) {
  meshqa::for_each_index(n, parallel, counter, body, kGrain);
}

// The maximum is refined until its upper bound is within this fraction of it.
constexpr double kMaxTolerance = 1e-4;
// Refinement limits, reached only by pathological inputs; the bound then says so.
constexpr int kMaxRounds = 40;
constexpr std::size_t kMaxSplit = std::size_t{1} << 16;        // pieces split per round
constexpr std::size_t kBatch = std::size_t{1} << 16;           // pieces assessed at once
constexpr std::size_t kMinSplitBudget = std::size_t{1} << 17;  // pieces split in all, plus one per face

void check_surface(const Mesh& mesh, const char* which) {
  if (mesh.number_of_faces() == 0)
    throw PreconditionError(std::string("Hausdorff distance: the ") + which + " mesh has no face");
  if (!is_triangle_mesh(mesh))
    throw PreconditionError(std::string("Hausdorff distance: the ") + which + " mesh has faces that are not triangles");
}

// Built by hand rather than with uniform_real_distribution, whose output differs
// between standard libraries: the same seed must give the same samples everywhere.
double uniform(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

// Distance from a point to the target surface and the target face that attains it.
struct Hit {
  double distance = 0;
  Face face;
};

Hit hit_of(const PlainPoint& query, const Tree::Point_and_primitive_id& closest) {
  return {std::sqrt(CGAL::squared_distance(query, closest.first)), closest.second};
}

Hit closest(const Tree& tree, const Point& p) {
  const PlainPoint query = plain_point(p);
  return hit_of(query, closest_point_nearest_first(tree, query));
}

// The same, starting from a target face known to be near (a neighbour's answer).
Hit closest_near(const Tree& tree, const Mesh& target, const Point& p, Face near) {
  const PlainPoint query = plain_point(p);
  const Tree::Point_and_primitive_id hint(plain_point(target.point(target.target(target.halfedge(near)))), near);
  return hit_of(query, closest_point_nearest_first(tree, query, hint));
}

// Queries point_of(0 .. n-1) block by block, each from the previous query's answer
// as its hint (so consecutive points should be close), and reports report(i, hit).
template <class PointOf, class Report>
void chained_queries(const Tree& tree, std::size_t n, bool parallel, WorkCounter& counter, const PointOf& point_of,
                     const Report& report) {
  meshqa::for_each_block(
      n, parallel, counter,
      [&](std::size_t begin, std::size_t end) {
        const PlainPoint first = plain_point(point_of(begin));
        auto hint = closest_point_nearest_first(tree, first);
        report(begin, hit_of(first, hint));
        for (std::size_t i = begin + 1; i < end; ++i) {
          const PlainPoint query = plain_point(point_of(i));
          hint = closest_point_nearest_first(tree, query, hint);
          report(i, hit_of(query, hint));
        }
      },
      kGrain);
}

// Runs a and b, at once when parallel.
template <class A, class B>
void both(bool parallel, const A& a, const B& b) {
  if (parallel) {
    tbb::parallel_invoke(a, b);
  } else {
    a();
    b();
  }
}

std::array<Point, 3> corners(const Mesh& mesh, Face f) {
  const Halfedge h = mesh.halfedge(f);
  return {mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h)))};
}

double face_area(const Mesh& mesh, Face f) {
  const auto [a, b, c] = corners(mesh, f);
  return std::sqrt(CGAL::squared_area(a, b, c));
}

double surface_area(const Mesh& mesh) {
  double area = 0;
  for (Face f : mesh.faces()) area += face_area(mesh, f);
  return area;
}

// Running extremes and sums. Values are fed in sample order, on one thread, so the
// sums do not depend on how the distances were spread over threads.
struct Accumulator {
  double min = std::numeric_limits<double>::infinity();
  double max = 0;
  double sum = 0;
  double sum_sq = 0;
  std::size_t count = 0;
  std::size_t face_count = 0;

  void add_extreme(double d) {
    min = std::min(min, d);
    max = std::max(max, d);
    ++count;
  }
  void add_face(double d) {
    add_extreme(d);
    sum += d;
    sum_sq += d * d;
    ++face_count;
  }
};

// The samples of one mesh measured against the other's surface.
struct Sampled {
  Accumulator acc;
  std::vector<Hit> vertex_hits;         // by vertex index
  std::vector<double> vertex_distance;  // in vertex order
};

// Every vertex, then params.samples points spread uniformly by area.
Sampled sample(const Mesh& mesh, const Tree& target, const SurfaceDistanceParams& params, Progress& progress) {
  Sampled out;
  WorkCounter counter(progress, mesh.number_of_vertices() + static_cast<std::size_t>(params.samples));

  std::vector<Vertex> vertices(mesh.vertices().begin(), mesh.vertices().end());
  out.vertex_hits.resize(mesh.num_vertices());
  std::vector<Vertex> by_place;
  for (std::uint32_t i : morton_vertex_order(mesh)) by_place.push_back(vertices[i]);
  // Along a space-filling curve, so that each vertex's hint is near.
  chained_queries(
      target, by_place.size(), params.parallel, counter, [&](std::size_t i) { return mesh.point(by_place[i]); },
      [&](std::size_t i, const Hit& hit) { out.vertex_hits[by_place[i].idx()] = hit; });
  out.vertex_distance.reserve(vertices.size());
  for (Vertex v : vertices) {
    const double d = out.vertex_hits[v.idx()].distance;
    out.vertex_distance.push_back(d);
    // Isolated vertices are no part of the surface: in the map, not in the statistics.
    if (!mesh.is_isolated(v)) out.acc.add_extreme(d);
  }

  // The samples of a chunk are measured along the Morton curve, each from the
  // previous one's answer, and added up in the order they were drawn.
  const MortonGrid grid(mesh);
  std::vector<Point> chunk;
  std::vector<std::pair<std::uint64_t, std::uint32_t>> along;
  std::vector<double> d;
  auto flush = [&] {
    along.clear();
    for (std::size_t i = 0; i < chunk.size(); ++i)
      along.emplace_back(grid.key(chunk[i]), static_cast<std::uint32_t>(i));
    std::sort(along.begin(), along.end());
    d.resize(chunk.size());
    chained_queries(
        target, chunk.size(), params.parallel, counter, [&](std::size_t i) { return chunk[along[i].second]; },
        [&](std::size_t i, const Hit& hit) { d[along[i].second] = hit.distance; });
    for (double x : d) out.acc.add_face(x);
    chunk.clear();
  };
  std::vector<double> area;
  double total = 0;
  for (Face f : mesh.faces()) {
    area.push_back(face_area(mesh, f));
    total += area.back();
  }
  // Systematic sampling: the faces are laid end to end on [0, samples) by area and
  // cut at u, u + 1, u + 2, ...; a face gets as many points as cuts fall on it. The
  // count is exact (the running area ends at the same sum as total) and every face
  // gets its share to within one point.
  std::mt19937_64 rng(params.seed);
  const double n = static_cast<double>(params.samples);
  const double offset = uniform(rng);
  double running = 0;
  double cuts_before = 0;
  std::size_t i = 0;
  for (Face f : mesh.faces()) {
    running += area[i++];
    const double cuts = std::floor(n * (running / total) + offset);
    const auto [a, b, c] = corners(mesh, f);
    for (auto k = static_cast<std::int64_t>(cuts_before); k < static_cast<std::int64_t>(cuts); ++k) {
      double u = uniform(rng);
      double v = uniform(rng);
      if (u + v > 1) {  // fold the far half of the parallelogram back onto the triangle
        u = 1 - u;
        v = 1 - v;
      }
      chunk.push_back(a + (b - a) * u + (c - a) * v);
      if (chunk.size() == kChunk) flush();
    }
    cuts_before = cuts;
  }
  flush();
  return out;
}

// A piece of a sampled face, with the distances of its corners.
struct Piece {
  std::array<Point, 3> p;
  std::array<Hit, 3> hit;
};

// Upper bounds on the distance from any point of a piece to the target surface.
// The distance to the surface changes no faster than the point moves; and the
// distance to one fixed target triangle is a convex function of the point, so over
// the piece it peaks at a corner.
double lipschitz_bound(const Piece& piece, const Point& from, double distance) {
  double far = 0;
  for (const Point& p : piece.p) far = std::max(far, CGAL::squared_distance(p, from));
  return distance + std::sqrt(far);
}

double convexity_bound(const Piece& piece, Face f, const Mesh& target) {
  const auto [a, b, c] = corners(target, f);
  double worst = 0, on[3];
  for (const Point& p : piece.p) worst = std::max(worst, closest_on_triangle(p, a, b, c, on));
  return std::sqrt(worst);
}

// From what the corners know already, without a new query.
double corner_bound(const Piece& piece, const Mesh& target) {
  double bound = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < 3; ++k) {
    bound = std::min(bound, lipschitz_bound(piece, piece.p[k], piece.hit[k].distance));
    bound = std::min(bound, convexity_bound(piece, piece.hit[k].face, target));
  }
  return bound;
}

struct Maximum {
  double value = 0;  // attained at a measured point
  double bound = 0;  // no point of the surface is farther
  bool converged = true;
};

// Branch and bound over the faces: a piece whose upper bound exceeds the largest
// distance measured so far (by more than the tolerance) is split in four, until no
// piece is left that could hide a larger distance.
class MaxRefiner {
 public:
  MaxRefiner(const Mesh& mesh, const Mesh& target_mesh, const Tree& target, double floor, bool parallel,
             Progress& progress)
      : mesh_(mesh),
        target_mesh_(target_mesh),
        target_(target),
        floor_(floor),
        parallel_(parallel),
        progress_(progress) {}

  Maximum run(const Sampled& sampled) {
    best_ = sampled.acc.max;
    std::vector<Candidate> doubtful;
    std::vector<Piece> batch;
    for (Face f : mesh_.faces()) {
      const Halfedge h = mesh_.halfedge(f);
      const auto& hits = sampled.vertex_hits;
      batch.push_back(
          {corners(mesh_, f),
           {hits[mesh_.source(h).idx()], hits[mesh_.target(h).idx()], hits[mesh_.target(mesh_.next(h)).idx()]}});
      // Faces are assessed in batches so that a huge mesh is never held as pieces.
      if (batch.size() == kBatch) assess(batch, doubtful);
      if (doubtful.size() > 4 * kMaxSplit) prune(doubtful);
    }
    assess(batch, doubtful);
    for (int round = 0; !doubtful.empty(); ++round) {
      prune(doubtful);  // the bounds were compared with a smaller best distance
      if (round == kMaxRounds) {
        for (const Candidate& c : doubtful) bound_ = std::max(bound_, c.bound);
        converged_ = false;
        break;
      }
      if (split_so_far_ + doubtful.size() > split_budget()) {
        // Overlapping or folded surfaces (a scan flattened onto a plane) can keep
        // most pieces doubtful down to rounding noise; stop, and say so in the bound.
        for (const Candidate& c : doubtful) bound_ = std::max(bound_, c.bound);
        converged_ = false;
        break;
      }
      split_so_far_ += doubtful.size();
      std::vector<Piece> children = split(doubtful);
      doubtful.clear();
      for (std::size_t begin = 0; begin < children.size(); begin += kBatch) {
        const auto first = children.begin() + static_cast<std::ptrdiff_t>(begin);
        batch.assign(first, first + static_cast<std::ptrdiff_t>(std::min(kBatch, children.size() - begin)));
        assess(batch, doubtful);
      }
    }
    return {best_, std::max(best_, bound_), converged_};
  }

 private:
  struct Candidate {
    Piece piece;
    double bound;
  };

  double tolerance() const { return kMaxTolerance * best_ + floor_; }

  // Pieces split in all rounds together. Ordinary pairs split a few thousand (the
  // armadillo and its Laplacian copy: 1,400 over 12 rounds); the budget scales with
  // the mesh so that the initial pass stays the larger part of the work.
  std::size_t split_budget() const { return kMinSplitBudget + mesh_.number_of_faces(); }

  // Bounds the pieces, raises the best distance, and appends the pieces that might
  // still hold a larger one to doubtful. A piece that its corners do not settle has
  // its centroid measured, for a closer bound. Empties pieces.
  void assess(std::vector<Piece>& pieces, std::vector<Candidate>& doubtful) {
    std::vector<double> at_g(pieces.size(), 0.0);
    std::vector<double> bound(pieces.size());
    const double settled = best_ + tolerance();
    WorkCounter counter(progress_, 0);
    for_each_index(pieces.size(), parallel_, counter, [&](std::size_t i) {
      const Piece& piece = pieces[i];
      bound[i] = corner_bound(piece, target_mesh_);
      if (bound[i] <= settled) return;
      const Point g = CGAL::centroid(piece.p[0], piece.p[1], piece.p[2]);
      const Hit hit = closest_near(target_, target_mesh_, g, piece.hit[0].face);
      at_g[i] = hit.distance;
      bound[i] =
          std::min({bound[i], lipschitz_bound(piece, g, hit.distance), convexity_bound(piece, hit.face, target_mesh_)});
    });
    for (double d : at_g) best_ = std::max(best_, d);
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      if (bound[i] > best_ + tolerance())
        doubtful.push_back({pieces[i], bound[i]});
      else
        bound_ = std::max(bound_, bound[i]);
    }
    pieces.clear();
  }

  // Drops the candidates that the best distance now settles, and keeps refining
  // only the ones with the largest bounds when there are too many (the others'
  // bounds stay in the reported upper bound).
  void prune(std::vector<Candidate>& doubtful) {
    auto settled = [&](const Candidate& c) { return c.bound <= best_ + tolerance(); };
    for (const Candidate& c : doubtful)
      if (settled(c)) bound_ = std::max(bound_, c.bound);
    doubtful.erase(std::remove_if(doubtful.begin(), doubtful.end(), settled), doubtful.end());
    if (doubtful.size() <= kMaxSplit) return;
    std::stable_sort(doubtful.begin(), doubtful.end(),
                     [](const Candidate& a, const Candidate& b) { return a.bound > b.bound; });
    for (std::size_t i = kMaxSplit; i < doubtful.size(); ++i) bound_ = std::max(bound_, doubtful[i].bound);
    doubtful.resize(kMaxSplit);
    converged_ = false;
  }

  // Four children per piece: three at the corners, one in the middle.
  std::vector<Piece> split(const std::vector<Candidate>& pieces) {
    std::vector<std::array<Point, 3>> mid(pieces.size());
    std::vector<std::array<Hit, 3>> mid_hit(pieces.size());
    WorkCounter counter(progress_, 0);
    for_each_index(pieces.size(), parallel_, counter, [&](std::size_t i) {
      const auto& p = pieces[i].piece.p;
      for (std::size_t k = 0; k < 3; ++k) {
        mid[i][k] = CGAL::midpoint(p[k], p[(k + 1) % 3]);
        mid_hit[i][k] = closest_near(target_, target_mesh_, mid[i][k], pieces[i].piece.hit[k].face);
      }
    });
    std::vector<Piece> children;
    children.reserve(4 * pieces.size());
    for (std::size_t i = 0; i < pieces.size(); ++i) {
      const Piece& q = pieces[i].piece;
      const auto& m = mid[i];
      const auto& mh = mid_hit[i];
      for (const Hit& h : mh) best_ = std::max(best_, h.distance);
      children.push_back({{q.p[0], m[0], m[2]}, {q.hit[0], mh[0], mh[2]}});
      children.push_back({{m[0], q.p[1], m[1]}, {mh[0], q.hit[1], mh[1]}});
      children.push_back({{m[2], m[1], q.p[2]}, {mh[2], mh[1], q.hit[2]}});
      children.push_back({{m[0], m[1], m[2]}, {mh[0], mh[1], mh[2]}});
    }
    return children;
  }

  const Mesh& mesh_;
  const Mesh& target_mesh_;
  const Tree& target_;
  double floor_;
  bool parallel_;
  Progress& progress_;
  double best_ = 0;
  double bound_ = 0;
  bool converged_ = true;
  std::size_t split_so_far_ = 0;
};

struct Direction {
  Accumulator acc;
  Maximum maximum;
};

Direction measure(const Mesh& mesh, const Mesh& target_mesh, const Tree& target, const SurfaceDistanceParams& params,
                  Progress& progress, std::vector<double>& vertex_distance) {
  Sampled sampled = sample(mesh, target, params, progress);
  Direction out;
  // Distances below this are rounding noise: without it, identical surfaces would
  // be refined forever.
  const double floor = 1e-12 * bbox_diagonal(mesh);
  out.maximum = MaxRefiner(mesh, target_mesh, target, floor, params.parallel, progress).run(sampled);
  out.acc = sampled.acc;
  vertex_distance = std::move(sampled.vertex_distance);
  return out;
}

DistanceStats stats_of(const Accumulator& a, const Maximum& maximum) {
  DistanceStats s;
  s.min = a.min;
  s.max = maximum.value;
  s.max_bound = maximum.bound;
  s.max_converged = maximum.converged;
  const double n = static_cast<double>(a.face_count);
  s.mean = a.sum / n;
  s.rms = std::sqrt(a.sum_sq / n);
  s.samples = a.count;
  s.face_samples = a.face_count;
  return s;
}

DistanceStats symmetric_stats(const Direction& a, const Direction& b) {
  Accumulator both;
  both.min = std::min(a.acc.min, b.acc.min);
  both.sum = a.acc.sum + b.acc.sum;
  both.sum_sq = a.acc.sum_sq + b.acc.sum_sq;
  both.count = a.acc.count + b.acc.count;
  both.face_count = a.acc.face_count + b.acc.face_count;
  const Maximum m{std::max(a.maximum.value, b.maximum.value), std::max(a.maximum.bound, b.maximum.bound),
                  a.maximum.converged && b.maximum.converged};
  return stats_of(both, m);
}

// Built up front: it is otherwise built lazily by the first query, which would
// serialise the parallel loop behind a lock. The queries go nearest box first
// (nearest_first.h) and need no k-d tree for a hint: building one took as long as
// the tree itself and saved nothing.
void prepare(Tree& tree, const Mesh& mesh) {
  for (const FaceTriangle& primitive : face_triangles(mesh, {mesh.faces().begin(), mesh.faces().end()}))
    tree.insert(primitive);
  tree.build();
  tree.do_not_accelerate_distance_queries();
}

double relative(double value, double diagonal) { return diagonal > 0 ? value / diagonal : 0.0; }

// The headline and the averages, absolute and relative to the reference's size; the
// texts say what the maximum is and what the averages are taken over.
void add_summary(MetricResult& r, const DistanceStats& s, double diagonal, const std::string& max_text,
                 const std::string& bound_text, const std::string& averaged_over) {
  const std::string unit = "mesh units";
  r.add("hausdorff", s.max, unit, max_text);
  r.add("hausdorff_relative", relative(s.max, diagonal), "", "hausdorff / reference bbox diagonal");
  r.add("hausdorff_bound", s.max_bound, unit, bound_text);
  r.add("mean", s.mean, unit, "mean distance " + averaged_over);
  r.add("rms", s.rms, unit, "RMS distance " + averaged_over);
  r.add("mean_relative", relative(s.mean, diagonal), "", "mean / reference bbox diagonal");
  r.add("rms_relative", relative(s.rms, diagonal), "", "rms / reference bbox diagonal");
}

void add_direction(MetricResult& r, const std::string& prefix, const std::string& what, const DistanceStats& s,
                   double diagonal) {
  const std::string unit = "mesh units";
  const std::string rel = " / reference bbox diagonal";
  r.add(prefix + "_max", s.max, unit, "largest distance " + what);
  r.add(prefix + "_mean", s.mean, unit, "mean distance " + what + " (area-weighted)");
  r.add(prefix + "_rms", s.rms, unit, "RMS distance " + what + " (area-weighted)");
  r.add(prefix + "_min", s.min, unit, "smallest sampled distance " + what);
  r.add(prefix + "_max_bound", s.max_bound, unit, "no point is farther " + what);
  r.add(prefix + "_max_relative", relative(s.max, diagonal), "", prefix + "_max" + rel);
  r.add(prefix + "_mean_relative", relative(s.mean, diagonal), "", prefix + "_mean" + rel);
  r.add(prefix + "_rms_relative", relative(s.rms, diagonal), "", prefix + "_rms" + rel);
  r.add(prefix + "_min_relative", relative(s.min, diagonal), "", prefix + "_min" + rel);
}

}  // namespace

std::int64_t default_face_samples(const Mesh& mesh) {
  return std::max<std::int64_t>(100000, 2 * static_cast<std::int64_t>(mesh.number_of_vertices()));
}

SurfaceDistance surface_distance(const Mesh& reference, const Mesh& distorted, const SurfaceDistanceParams& params,
                                 Progress& progress) {
  if (params.samples < 1) throw ParameterError("Hausdorff distance: the sample count must be at least 1");
  check_surface(reference, "reference");
  check_surface(distorted, "distorted");
  if (!(surface_area(reference) > 0)) throw PreconditionError("Hausdorff distance: the reference mesh has no area");
  if (!(surface_area(distorted) > 0)) throw PreconditionError("Hausdorff distance: the distorted mesh has no area");
  progress.check_cancel();

  SurfaceDistance out;
  out.bbox_diagonal = bbox_diagonal(reference);
  progress.set_stage("building search trees", 0.0, 0.05);
  Tree reference_tree, distorted_tree;
  both(
      params.parallel, [&] { prepare(reference_tree, reference); }, [&] { prepare(distorted_tree, distorted); });

  // Both directions at once: each has serial parts (sample placement, the sums,
  // the refinement's bookkeeping) that the other's parallel loops fill in. Each
  // reports its own fraction; the job's is their mean.
  progress.set_stage("both directions", 0.05, 1.0);
  std::atomic<double> done[2] = {0.0, 0.0};
  auto half = [&](int k) {
    return [&, k](double fraction, const std::string&) {
      done[k].store(fraction, std::memory_order_relaxed);
      progress.report(0.5 * (done[0].load(std::memory_order_relaxed) + done[1].load(std::memory_order_relaxed)));
    };
  };
  Progress forward_progress(half(0)), backward_progress(half(1));
  forward_progress.link_cancel(progress);
  backward_progress.link_cancel(progress);
  Direction forward, backward;
  // A failure stays inside its branch: an exception leaving parallel_invoke would
  // cancel the other branch's loops silently, midway, and it would go on with
  // half its distances. Each stops on its own (a cancel reaches both), then the
  // first failure is thrown.
  std::exception_ptr failed[2];
  auto measure_forward = [&] {
    try {
      forward = measure(reference, distorted, distorted_tree, params, forward_progress, out.reference_vertex_distance);
    } catch (...) {
      failed[0] = std::current_exception();
    }
  };
  auto measure_backward = [&] {
    try {
      backward =
          measure(distorted, reference, reference_tree, params, backward_progress, out.distorted_vertex_distance);
    } catch (...) {
      failed[1] = std::current_exception();
    }
  };
  both(params.parallel, measure_forward, measure_backward);
  for (const std::exception_ptr& e : failed)
    if (e) std::rethrow_exception(e);
  progress.check_cancel();

  out.ref_to_dist = stats_of(forward.acc, forward.maximum);
  out.dist_to_ref = stats_of(backward.acc, backward.maximum);
  out.symmetric = symmetric_stats(forward, backward);
  return out;
}

PointSetDistance point_set_distance(const Mesh& reference, const Mesh& points, const SurfaceDistanceParams& params,
                                    Progress& progress) {
  check_surface(reference, "reference");
  if (!(surface_area(reference) > 0)) throw PreconditionError("Hausdorff distance: the reference mesh has no area");
  if (points.number_of_vertices() == 0) throw PreconditionError("Hausdorff distance: the point set has no point");
  progress.check_cancel();

  PointSetDistance out;
  out.bbox_diagonal = bbox_diagonal(reference);
  progress.set_stage("building the search tree", 0.0, 0.05);
  Tree tree;
  prepare(tree, reference);
  progress.set_stage("points to reference", 0.05, 1.0);
  const std::vector<Vertex> vertices(points.vertices().begin(), points.vertices().end());
  WorkCounter counter(progress, vertices.size());
  out.point_distance.resize(vertices.size());
  for_each_index(vertices.size(), params.parallel, counter,
                 [&](std::size_t i) { out.point_distance[i] = closest(tree, points.point(vertices[i])).distance; });

  Accumulator acc;
  for (double d : out.point_distance) acc.add_face(d);
  // Every point is measured, so the largest distance is exact: no refinement.
  out.points_to_ref = stats_of(acc, Maximum{acc.max, acc.max, true});
  return out;
}

MetricResult point_set_result(const PointSetDistance& d) {
  MetricResult r;
  r.metric = "hausdorff";
  const std::string unit = "mesh units";
  const double diag = d.bbox_diagonal;
  const DistanceStats& s = d.points_to_ref;
  add_summary(r, s, diag, "one-sided Hausdorff distance from the points to the reference surface",
              "the same (every point is measured)", "of the points to the reference surface");
  add_direction(r, "dist_to_ref", "from the distorted points to the reference surface", s, diag);
  r.add("samples_dist", static_cast<double>(s.samples), "", "points of the distorted point set");
  r.add("bbox_diagonal", diag, unit, "bounding-box diagonal of the reference");
  r.notes.push_back("the distorted mesh is a point set: " + std::to_string(s.samples) +
                    " points measured to the reference surface, each exactly; the other direction and the "
                    "symmetric values are not defined for points");
  r.maps.push_back({"distance_to_reference", MapDomain::Distorted, d.point_distance, unit});
  return r;
}

MetricResult hausdorff_result(const SurfaceDistance& d) {
  MetricResult r;
  r.metric = "hausdorff";
  const std::string unit = "mesh units";
  const double diag = d.bbox_diagonal;
  add_summary(r, d.symmetric, diag, "symmetric Hausdorff distance: max of both one-sided maxima",
              "upper bound of the symmetric Hausdorff distance", "over the face samples of both meshes");
  add_direction(r, "ref_to_dist", "from the reference to the distorted surface", d.ref_to_dist, diag);
  add_direction(r, "dist_to_ref", "from the distorted to the reference surface", d.dist_to_ref, diag);
  r.add("samples_ref", static_cast<double>(d.ref_to_dist.samples), "", "vertices and face samples of the reference");
  r.add("samples_dist", static_cast<double>(d.dist_to_ref.samples), "", "vertices and face samples of the distorted");
  r.add("bbox_diagonal", diag, unit, "bounding-box diagonal of the reference");
  r.notes.push_back("mean and rms: area-weighted, over " + std::to_string(d.ref_to_dist.face_samples) + " and " +
                    std::to_string(d.dist_to_ref.face_samples) + " area-uniform face samples");
  if (d.symmetric.max_converged)
    r.notes.push_back("maxima refined until no point can be more than 0.01 % farther (see *_max_bound)");
  else
    r.notes.push_back(
        "the refinement of the maxima reached its size limit: the true values lie between *_max "
        "and *_max_bound");
  r.maps.push_back({"distance_to_reference", MapDomain::Distorted, d.distorted_vertex_distance, unit});
  r.maps.push_back({"distance_to_distorted", MapDomain::Reference, d.reference_vertex_distance, unit});
  return r;
}

VertexDisplacement vertex_displacement(const Mesh& reference, const Mesh& distorted, Progress& progress) {
  if (reference.number_of_vertices() != distorted.number_of_vertices())
    throw PreconditionError("RMS: the meshes have different vertex counts (" +
                            std::to_string(reference.number_of_vertices()) + " and " +
                            std::to_string(distorted.number_of_vertices()) + ")");
  if (reference.number_of_vertices() == 0) throw PreconditionError("RMS: the meshes have no vertex");
  progress.check_cancel();

  VertexDisplacement out;
  out.bbox_diagonal = bbox_diagonal(reference);
  out.displacement.reserve(reference.number_of_vertices());
  double sum_sq = 0;
  auto y = distorted.vertices().begin();
  for (Vertex x : reference.vertices()) {
    const double sq = CGAL::squared_distance(reference.point(x), distorted.point(*y++));
    sum_sq += sq;
    out.displacement.push_back(std::sqrt(sq));
  }
  out.rms = std::sqrt(sum_sq / static_cast<double>(out.displacement.size()));
  out.max = *std::max_element(out.displacement.begin(), out.displacement.end());
  return out;
}

MetricResult rms_result(const VertexDisplacement& d) {
  MetricResult r;
  r.metric = "rms";
  const std::string unit = "mesh units";
  r.add("rms", d.rms, unit, "sqrt of the mean squared vertex displacement");
  r.add("rms_relative", relative(d.rms, d.bbox_diagonal), "", "rms / reference bbox diagonal");
  r.add("max", d.max, unit, "largest vertex displacement");
  r.add("max_relative", relative(d.max, d.bbox_diagonal), "", "max / reference bbox diagonal");
  r.add("bbox_diagonal", d.bbox_diagonal, unit, "bounding-box diagonal of the reference");
  r.maps.push_back({"displacement", MapDomain::Distorted, d.displacement, unit});
  return r;
}

}  // namespace meshqa
