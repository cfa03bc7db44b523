// SPDX-License-Identifier: GPL-3.0-or-later
#include "msdm2.h"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_invoke.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <tuple>
#include <unordered_map>

#include "closest_point_tree.h"
#include "curvature.h"
#include "exp_lanes.h"
#include "face_triangles.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "nested_windows.h"
#include "plain_points.h"
#include "side_by_side.h"
#include "surface_graph.h"

namespace meshqa {
namespace {

// The matching runs with the arithmetic of MEPP2's kernel (CGAL::Cartesian<double>;
// Simple_cartesian computes the same without reference-counted points): its
// inexact predicates decide which of two faces sharing the closest edge or vertex
// is returned, and the interpolated curvature depends on that face. With our
// exact-predicate kernel the armadillo pairs differ from MEPP2 by ~7e-6.
using MatchKernel = PlainKernel;
using MatchPoint = PlainPoint;
using MatchVector = MatchKernel::Vector_3;

// The primitives hold their triangles: bounding boxes and distance tests read them
// instead of walking halfedges, at 72 bytes more per face (180 MB at 2.5M faces).
using Tree = CGAL::AABB_tree<CGAL::AABB_traits<MatchKernel, FaceTriangle>>;

// MEPP2's constants (FEVV/Filters/CGAL/Surface_mesh/msdm2.h).
constexpr double kFirstCurvatureRadius = 0.002;  // × maxdim, scale 0
constexpr double kCurvatureRadiusStep = 0.001;   // × maxdim, added per scale
constexpr double kWindowPerCurvatureRadius = 5;  // neighbourhood radius = 5 h_i
constexpr double kStructureWeight = 0.5;         // weight of S against L and C
constexpr int kMaxScales = 32;                   // the nested walk takes at most 255 balls

// A part [begin, end] of the whole job's progress.
struct Span {
  double begin = 0, end = 1;
  double at(double f) const { return begin + f * (end - begin); }
  Span part(double b, double e) const { return {at(b), at(e)}; }
};

// Where each walked vertex lands on the other mesh: the closest point, and the
// weights that read the other mesh's curvature there from the closest triangle.
struct Matching {
  std::vector<double> xyz;  // 3 per walked vertex
  std::vector<std::array<std::uint32_t, 3>> corner;
  std::vector<std::array<double, 3>> weight;
};

double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }

// Heron's formula in the product form MEPP2 uses, clamped at zero.
double heron_area(double a, double b, double c) {
  const double s = (a + b + c) / 2;
  const double product = s * (s - a) * (s - b) * (s - c);
  return product > 0 ? std::sqrt(product) : 0.0;
}

// MEPP2's interpolation weights: the areas of the triangles that the walked vertex
// itself (not its projection) spans with each edge of the matched face, normalised.
std::array<double, 3> corner_weights(const Point& p, const Point& x1, const Point& x2, const Point& x3) {
  const double l1 = distance(x3, x2), l2 = distance(x1, x3), l3 = distance(x1, x2);
  const double t1 = distance(x1, p), t2 = distance(x2, p), t3 = distance(x3, p);
  const double a1 = heron_area(l1, t2, t3), a2 = heron_area(t1, l2, t3), a3 = heron_area(t1, t2, l3);
  const double sum = a1 + a2 + a3;
  if (!(sum > 0)) return {1.0 / 3, 1.0 / 3, 1.0 / 3};
  return {a1 / sum, a2 / sum, a3 / sum};
}

// MEPP2's search: CGAL's AABB tree over the faces in MEPP2's order, searched from the
// nearest first corner of a face (a k-d tree); the tree's shape and the search's
// start decide which tied face comes back.
std::unique_ptr<Tree> mepp2_tree(const Mesh& mesh) {
  const std::vector<Face> faces(mesh.faces().begin(), mesh.faces().end());
  auto tree = std::make_unique<Tree>();
  for (const FaceTriangle& primitive : face_triangles(mesh, faces)) tree->insert(primitive);
  // Built now: otherwise lazily by the first query, behind a lock.
  tree->build();
  tree->accelerate_distance_queries();
  return tree;
}

// Barycentric coordinates of q (on the plane of abc) in the triangle abc.
std::array<double, 3> barycentric(const MatchPoint& q, const MatchPoint& a, const MatchPoint& b, const MatchPoint& c) {
  const MatchVector v0 = b - a, v1 = c - a, v2 = q - a;
  const double d00 = v0 * v0, d01 = v0 * v1, d11 = v1 * v1, d20 = v2 * v0, d21 = v2 * v1;
  const double den = d00 * d11 - d01 * d01;
  if (!(den > 0)) return {1, 0, 0};
  const double v = (d11 * d20 - d01 * d21) / den, w = (d00 * d21 - d01 * d20) / den;
  return {1 - v - w, v, w};
}

// The closest point is often shared by several faces (an edge or a vertex of the
// other surface, when the point lies outside a convex edge or inside a concave
// one). Their distances tie, the search returns one of them by rounding noise, and
// MEPP2's interpolation differs from face to face, so MEPP2's value moves by up to
// ~1e-4 when both meshes are merely translated. The geometric rule breaks the tie
// by geometry instead: among the faces around the shared edge or vertex whose
// closest point is the same, the one whose normal is most aligned with p − q. A
// point lying exactly on several coincident vertices of the other mesh (a pinched
// vertex split in two) takes the one with its own index, else the lowest.
class FacePicker {
 public:
  // With MEPP2's ties it returns the face found.
  FacePicker(const Mesh& target, const std::vector<std::uint32_t>& target_dense, Msdm2Ties ties)
      : mesh_(target), dense_(target_dense), geometric_(ties == Msdm2Ties::Geometric) {
    if (geometric_) find_coincident_vertices();
  }

  Face pick(const MatchPoint& p, const MatchPoint& q, Face found, std::uint32_t walked_index) const {
    if (!geometric_) return found;
    const MatchVector away = p - q;
    const double length2 = away * away;
    if (!(length2 > 0)) return on_surface(p, found, walked_index);
    const Halfedge h0 = mesh_.halfedge(found);
    const Vertex corner[3] = {mesh_.target(h0), mesh_.target(mesh_.next(h0)), mesh_.target(mesh_.prev(h0))};
    const MatchPoint x[3] = {point(corner[0]), point(corner[1]), point(corner[2])};
    const std::array<double, 3> l = barycentric(q, x[0], x[1], x[2]);
    const int small = (l[0] < kTolerance) + (l[1] < kTolerance) + (l[2] < kTolerance);
    if (small == 0) return found;
    Face best = found;
    double best_alignment = alignment(found, away, length2);
    const double size2 = CGAL::squared_distance(x[0], x[1]);
    auto consider = [&](Face g) {
      if (g == found || g == Mesh::null_face()) return;
      if (CGAL::squared_distance(closest_on(g, p), q) > kTolerance * kTolerance * size2) return;
      const double a = alignment(g, away, length2);
      if (a > best_alignment) best_alignment = a, best = g;
    };
    if (small >= 2) {  // at a vertex: the one with the largest coordinate
      const int top = l[0] >= l[1] && l[0] >= l[2] ? 0 : (l[1] >= l[2] ? 1 : 2);
      for (Face g : mesh_.faces_around_target(mesh_.halfedge(corner[top]))) consider(g);
    } else {  // on the edge opposite the small coordinate
      const int off = l[0] < kTolerance ? 0 : (l[1] < kTolerance ? 1 : 2);
      Halfedge h = h0;
      while (mesh_.target(h) != corner[(off + 2) % 3]) h = mesh_.next(h);
      consider(mesh_.face(mesh_.opposite(h)));
    }
    return best;
  }

 private:
  static constexpr double kTolerance = 1e-9;  // relative: barycentric coordinates, distances / edge length

  MatchPoint point(Vertex v) const { return plain_point(mesh_.point(v)); }

  MatchKernel::Triangle_3 triangle(Face f) const {
    const Halfedge h = mesh_.halfedge(f);
    return {point(mesh_.target(h)), point(mesh_.target(mesh_.next(h))), point(mesh_.target(mesh_.prev(h)))};
  }

  MatchPoint closest_on(Face f, const MatchPoint& p) const {
    return MatchKernel::Construct_projected_point_3()(triangle(f), p);
  }

  // |cos| of the angle between the face normal and the direction to the point.
  double alignment(Face f, const MatchVector& away, double length2) const {
    const MatchKernel::Triangle_3 t = triangle(f);
    const MatchVector n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    const double n2 = n * n;
    if (!(n2 > 0)) return 0;
    return std::abs(n * away) / std::sqrt(n2 * length2);
  }

  // p on the surface: any face through p reads the same curvature, unless p is a
  // vertex of `found` that has coincident copies.
  Face on_surface(const MatchPoint& p, Face found, std::uint32_t walked_index) const {
    if (coincident_.empty()) return found;
    for (Vertex c : mesh_.vertices_around_face(mesh_.halfedge(found))) {
      if (point(c) != p) continue;
      const auto group = coincident_.find(dense_[c.idx()]);
      if (group == coincident_.end()) return found;
      const std::vector<Vertex>& copies = groups_[group->second];
      Vertex chosen = copies.front();
      for (Vertex u : copies)
        if (dense_[u.idx()] == walked_index) chosen = u;
      for (Face g : mesh_.faces_around_target(mesh_.halfedge(chosen)))
        if (g != Mesh::null_face()) return g;
      return found;
    }
    return found;
  }

  // Coincident points share a Morton cell: each run of equal codes (nearly always one
  // vertex) is split into its groups of equal points.
  void find_coincident_vertices() {
    const std::vector<Vertex> handles(mesh_.vertices().begin(), mesh_.vertices().end());
    const std::vector<std::uint64_t> keys = morton_keys(mesh_);  // by dense index
    const std::vector<std::uint32_t> order = order_by_key(keys);
    std::vector<Vertex> run;
    for (std::size_t i = 0; i < order.size();) {
      std::size_t j = i + 1;
      while (j < order.size() && keys[order[j]] == keys[order[i]]) ++j;
      if (j - i > 1) {
        run.clear();
        for (std::size_t k = i; k < j; ++k) run.push_back(handles[order[k]]);  // ascending index
        group_equal_points(run);
      }
      i = j;
    }
  }

  void group_equal_points(std::vector<Vertex>& run) {
    while (!run.empty()) {
      const Point first = mesh_.point(run.front());
      std::vector<Vertex> group;
      std::vector<Vertex> rest;
      for (Vertex v : run) (mesh_.point(v) == first ? group : rest).push_back(v);
      if (group.size() > 1) {
        for (Vertex v : group) coincident_[dense_[v.idx()]] = groups_.size();
        groups_.push_back(std::move(group));
      }
      run.swap(rest);
    }
  }

  const Mesh& mesh_;
  const std::vector<std::uint32_t>& dense_;
  bool geometric_;
  std::vector<std::vector<Vertex>> groups_;                    // coincident vertices, lowest index first
  std::unordered_map<std::uint32_t, std::size_t> coincident_;  // dense index → group
};

// What the matching needs of the other mesh, made before it, beside the curvature:
// its search tree and the tie rule's face picker. The geometric rule's answer does
// not depend on how the search goes, so it takes the faster hierarchy of
// closest_point_tree.h; MEPP2's ties need CGAL's tree searched as MEPP2 searches it.
struct MatchTarget {
  MatchTarget(const Mesh& mesh, Msdm2Ties ties) : dense(dense_vertex_index(mesh)), picker(mesh, dense, ties) {
    if (ties == Msdm2Ties::Mepp2)
      mepp2 = mepp2_tree(mesh);
    else
      tree = std::make_unique<ClosestPointTree>(mesh);
  }
  std::vector<std::uint32_t> dense;
  FacePicker picker;
  std::unique_ptr<ClosestPointTree> tree;  // the geometric rule's
  std::unique_ptr<Tree> mepp2;             // MEPP2's
};

Matching match_onto(const Mesh& walked, const SurfaceGraph& walked_graph, const Mesh& target,
                    const SurfaceGraph& target_graph, const MatchTarget& prepared, Msdm2Ties ties, Progress& progress) {
  const FacePicker& picker = prepared.picker;
  const std::vector<Vertex> handles(walked.vertices().begin(), walked.vertices().end());
  const std::size_t n = handles.size();
  auto graph_vertex = [&](Vertex c) { return target_graph.graph_index[prepared.dense[c.idx()]]; };
  Matching m;
  m.xyz.resize(3 * n);
  m.corner.resize(n);
  m.weight.resize(n);
  WorkCounter counter(progress, n);
  // In graph order, so that consecutive queries visit the same parts of the tree;
  // with the geometric rule each starts from the previous answer.
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 512), [&](const tbb::blocked_range<std::size_t>& r) {
    std::uint32_t previous = ClosestPointTree::kNone;
    for (std::size_t i = r.begin(); i != r.end(); ++i) {
      const Point& p = walked.point(handles[walked_graph.mesh_index[i]]);
      const MatchPoint query = plain_point(p);
      MatchPoint q;
      Face found;
      if (ties == Msdm2Ties::Mepp2) {
        std::tie(q, found) = prepared.mepp2->closest_point_and_primitive(query);
      } else {
        const ClosestPointTree::Closest closest = prepared.tree->closest(query, previous);
        previous = closest.triangle;
        q = closest.point;
        found = prepared.tree->face(closest.triangle);
      }
      const Face face = picker.pick(query, q, found, walked_graph.mesh_index[i]);
      const Halfedge h = target.halfedge(face);
      const Vertex c[3] = {target.target(h), target.target(target.next(h)), target.target(target.next(target.next(h)))};
      m.xyz[3 * i] = q.x(), m.xyz[3 * i + 1] = q.y(), m.xyz[3 * i + 2] = q.z();
      m.corner[i] = {graph_vertex(c[0]), graph_vertex(c[1]), graph_vertex(c[2])};
      m.weight[i] = corner_weights(p, target.point(c[0]), target.point(c[1]), target.point(c[2]));
    }
    counter.add(r.size());
  });
  return m;
}

// The curvature fields MSDM2 compares, one per radius: (|kmin| + |kmax|)/2, made
// scale-free by maxdim.
std::vector<std::vector<double>> curvature_fields(const SurfaceGraph& graph, const std::vector<double>& radii,
                                                  double maxdim, Progress& progress) {
  std::vector<std::vector<double>> fields = mean_absolute_curvatures(graph, radii, EdgeRule::MeppOutward, progress);
  for (auto& field : fields)
    for (double& c : field) c *= maxdim;
  return fields;
}

// The other mesh's field at walked vertex i's match, interpolated on the matched face.
double read_at_match(const Matching& m, std::size_t i, const std::vector<double>& target_field) {
  const auto& c = m.corner[i];
  const auto& w = m.weight[i];
  return w[0] * target_field[c[0]] + w[1] * target_field[c[1]] + w[2] * target_field[c[2]];
}

// What the windows read of each walked vertex: its matched point, and at every scale
// its own curvature and the other mesh's curvature at the matched point.
WindowFields window_fields(const Matching& matching, const std::vector<std::vector<double>>& own,
                           const std::vector<std::vector<double>>& target) {
  WindowFields fields(matching.corner.size(), static_cast<int>(own.size()));
  for (std::uint32_t v = 0; v < matching.corner.size(); ++v) {
    double* row = fields.row(v);
    for (std::size_t c = 0; c < 3; ++c) row[c] = matching.xyz[3 * std::size_t{v} + c];
    for (std::size_t k = 0; k < own.size(); ++k) {
      WindowFields::own(row, static_cast<int>(k)) = own[k][v];
      WindowFields::matched(row, static_cast<int>(k)) = read_at_match(matching, v, target[k]);
    }
  }
  return fields;
}

struct Scratch {
  NestedWindowWalker walker;
  std::vector<Msdm2Window> windows, second;          // one per scale, of each centre
  std::vector<double> w1, w2, second_w1, second_w2;  // Gaussian weights of both sides, of each centre
};

// The Gaussian weights of a window's samples on both sides, e^(−d²/2σ²).
void gaussian_weights(const Msdm2Window& win, double sigma, std::vector<double>& w1, std::vector<double>& w2) {
  const double k = 1.0 / (2.0 * sigma * sigma);
  const std::size_t n = win.size();
  w1.resize(n);
  w2.resize(n);
  for (std::size_t i = 0; i < n; ++i) w1[i] = -win.own_d2[i] * k, w2[i] = -win.matched_d2[i] * k;
  exp_lanes(w1.data(), w1.data(), n);
  exp_lanes(w2.data(), w2.data(), n);
}

// The weighted statistics of one window, summed sample by sample in window order.
// As in MEPP2, the covariance is weighted by the matched side's weights and divided
// by the walked side's weight sum.
class WindowStatistics {
 public:
  WindowStatistics(const Msdm2Window& win, const std::vector<double>& w1, const std::vector<double>& w2)
      : own_(win.own.data()), matched_(win.matched.data()), w1_(w1.data()), w2_(w2.data()), size_(win.size()) {}
  std::size_t size() const { return size_; }

  // First pass: weight sums and weighted means.
  void add_moments(std::size_t i) {
    sw1_ += w1_[i], m1_ += w1_[i] * own_[i];
    sw2_ += w2_[i], m2_ += w2_[i] * matched_[i];
  }
  void finish_moments() { m1_ /= sw1_, m2_ /= sw2_; }

  // Second pass: variances and covariance.
  void add_spreads(std::size_t i) {
    const double d1 = own_[i] - m1_, d2 = matched_[i] - m2_;
    v1_ += w1_[i] * d1 * d1;
    v2_ += w2_[i] * d2 * d2;
    cov_ += w2_[i] * d1 * d2;
  }

  // (L + C + 0.5 S) / 2.5 with MEPP2's "+1" stabilisers.
  double score() const {
    const double v1 = v1_ / sw1_, v2 = v2_ / sw2_, cov = cov_ / sw1_;
    const double sd1 = std::sqrt(v1), sd2 = std::sqrt(v2);
    // σ1σ2 as √(σ1²σ2²): the same value, and exactly the covariance for identical windows.
    const double sd12 = std::sqrt(v1 * v2);
    const double luminance = std::abs(m1_ - m2_) / (std::max(m1_, m2_) + 1);
    const double contrast = std::abs(sd1 - sd2) / (std::max(sd1, sd2) + 1);
    const double structure = std::abs(sd12 - cov) / (sd12 + 1);
    return (luminance + contrast + kStructureWeight * structure) / (2 + kStructureWeight);
  }

 private:
  const double *own_, *matched_, *w1_, *w2_;
  std::size_t size_;
  double sw1_ = 0, sw2_ = 0, m1_ = 0, m2_ = 0, v1_ = 0, v2_ = 0, cov_ = 0;
};

// Local MSDM2 of two vertices: the mean of each one's scales' scores.
std::pair<double, double> local_scores_of_two(const std::vector<Msdm2Window>& first,
                                              const std::vector<Msdm2Window>& second, const std::vector<double>& radii,
                                              Scratch& s) {
  double sum_first = 0, sum_second = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    gaussian_weights(first[k], radii[k] / 2, s.w1, s.w2);
    gaussian_weights(second[k], radii[k] / 2, s.second_w1, s.second_w2);
    WindowStatistics a(first[k], s.w1, s.w2), b(second[k], s.second_w1, s.second_w2);
    side_by_side(
        a.size(), [&](std::size_t i) { a.add_moments(i); }, b.size(), [&](std::size_t i) { b.add_moments(i); });
    a.finish_moments(), b.finish_moments();
    side_by_side(
        a.size(), [&](std::size_t i) { a.add_spreads(i); }, b.size(), [&](std::size_t i) { b.add_spreads(i); });
    sum_first += a.score(), sum_second += b.score();
  }
  const auto scales = static_cast<double>(radii.size());
  return {sum_first / scales, sum_second / scales};
}

// Local MSDM2 of one vertex.
double local_score(const std::vector<Msdm2Window>& windows, const std::vector<double>& radii, Scratch& s) {
  double sum = 0;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    gaussian_weights(windows[k], radii[k] / 2, s.w1, s.w2);
    WindowStatistics w(windows[k], s.w1, s.w2);
    for (std::size_t i = 0; i < w.size(); ++i) w.add_moments(i);
    w.finish_moments();
    for (std::size_t i = 0; i < w.size(); ++i) w.add_spreads(i);
    sum += w.score();
  }
  return sum / static_cast<double>(radii.size());
}

// Local MSDM2 of every walked vertex, two centres at a time (their walks take turns
// in the vector code).
std::vector<double> local_scores(const WindowSource& source, Progress& progress) {
  const std::size_t n = source.graph().vertex_count();
  std::vector<double> local(n, 0.0);
  tbb::enumerable_thread_specific<Scratch> scratch;
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& r) {
    Scratch& s = scratch.local();
    std::size_t v = r.begin();
    for (; v + 1 < r.end(); v += 2) {
      const auto centre = static_cast<std::uint32_t>(v);
      s.walker.collect(source, centre, centre + 1, s.windows, s.second);
      std::tie(local[v], local[v + 1]) = local_scores_of_two(s.windows, s.second, source.radii(), s);
    }
    if (v < r.end()) {
      s.walker.collect(source, static_cast<std::uint32_t>(v), s.windows);
      local[v] = local_score(s.windows, source.radii(), s);
    }
    counter.add(r.size());
  });
  return local;
}

struct DirectionResult {
  double value = 0;
  std::vector<double> local;
};

// Curvature radius factor (× maxdim) of every scale, accumulated as MEPP2 does so the
// radii are the same doubles.
std::vector<double> curvature_radius_factors(int scales) {
  std::vector<double> factors;
  double factor = kFirstCurvatureRadius;
  for (int i = 0; i < scales; ++i, factor += kCurvatureRadiusStep) factors.push_back(factor);
  return factors;
}

// Curvature of both meshes at every scale, on graph vertices; the other mesh's
// field is read at the matches later.
struct Curvatures {
  std::vector<std::vector<double>> walked, target;
};

Curvatures both_curvatures(const SurfaceGraph& walked, const SurfaceGraph& target, const std::vector<double>& factors,
                           double maxdim, Progress& progress) {
  std::vector<double> radii;
  radii.reserve(factors.size());
  for (double factor : factors) radii.push_back(maxdim * factor);
  return {curvature_fields(walked, radii, maxdim, progress), curvature_fields(target, radii, maxdim, progress)};
}

// What one direction needs before its windows: the other mesh's search tree and face
// picker, and the curvature of both meshes; they are prepared side by side (the tree
// on one thread).
struct Prepared {
  std::unique_ptr<MatchTarget> target;
  Curvatures curvatures;
};

// One direction, walking `walked` and matching onto `target`; prepared.target is
// freed once the vertices are matched.
DirectionResult one_direction(const Mesh& walked, const SurfaceGraph& walked_graph, const Mesh& target,
                              const SurfaceGraph& target_graph, const Msdm2Params& params, Prepared& prepared,
                              Progress& progress, Span span) {
  const double maxdim = max_dimension(walked);
  const std::vector<double> factors = curvature_radius_factors(params.scales);
  progress.set_stage("matching vertices to the other surface", span.at(0.15), span.at(0.2));
  const Matching matching =
      match_onto(walked, walked_graph, target, target_graph, *prepared.target, params.ties, progress);
  prepared.target.reset();

  std::vector<double> window_radii;
  window_radii.reserve(factors.size());
  for (double factor : factors) window_radii.push_back(factor * kWindowPerCurvatureRadius * maxdim);
  const WindowFields fields = window_fields(matching, prepared.curvatures.walked, prepared.curvatures.target);
  prepared.curvatures = {};
  progress.set_stage("local statistics", span.at(0.2), span.at(1));
  DirectionResult out;
  out.local = local_scores(WindowSource(walked_graph, fields, std::move(window_radii)), progress);
  // An isolated vertex (no edge) is no part of the surface: its window holds only
  // itself and it would score the curvature it lacks, so that a mesh compared with
  // itself scored above 0. It scores 0 and is left out of the pooling.
  double sum_cubes = 0;
  std::size_t pooled = 0;
  for (std::uint32_t v = 0; v < out.local.size(); ++v) {
    if (walked_graph.first[v] == walked_graph.first[v + 1]) {
      out.local[v] = 0;
      continue;
    }
    sum_cubes += out.local[v] * out.local[v] * out.local[v];
    ++pooled;
  }
  out.value = pooled == 0 ? 0.0 : std::cbrt(sum_cubes / static_cast<double>(pooled));
  out.local = to_mesh_order(walked_graph, out.local);
  return out;
}

// Curvature of both meshes at every scale of the direction walking `walked`.
Curvatures direction_curvatures(const Mesh& walked, const SurfaceGraph& walked_graph, const SurfaceGraph& target_graph,
                                int scales, Progress& progress) {
  return both_curvatures(walked_graph, target_graph, curvature_radius_factors(scales), max_dimension(walked), progress);
}

// Both meshes' graphs at once. Meshes of one vertex count share the walked mesh's
// Morton order, sorted once (the graphs' numbering changes no result of a
// direction: its pooling goes in the walked graph's order).
void make_graphs(const Mesh& walked, const Mesh& target, SurfaceGraph& walked_graph, SurfaceGraph& target_graph) {
  if (walked.number_of_vertices() == target.number_of_vertices()) {
    std::tie(walked_graph, target_graph) = make_surface_graphs(walked, target);
    return;
  }
  tbb::parallel_invoke([&] { walked_graph = make_surface_graph(walked); },
                       [&] { target_graph = make_surface_graph(target); });
}

void check_mesh(const Mesh& mesh, const char* role) {
  const std::string which = role;
  if (mesh.number_of_vertices() == 0 || mesh.number_of_faces() == 0)
    throw PreconditionError("MSDM2 needs a non-empty " + which + " mesh");
  if (!is_triangle_mesh(mesh)) throw PreconditionError("MSDM2 needs a triangle mesh; the " + which + " mesh is not");
  if (!(max_dimension(mesh) > 0)) throw PreconditionError("the " + which + " mesh has no extent");
}

}  // namespace

Msdm2Result compute_msdm2(const Mesh& reference, const Mesh& distorted, const Msdm2Params& params, Progress& progress) {
  if (params.scales < 1 || params.scales > kMaxScales)
    throw ParameterError("MSDM2 takes 1 to " + std::to_string(kMaxScales) + " scales (got " +
                         std::to_string(params.scales) + ")");
  check_mesh(reference, "reference");
  check_mesh(distorted, "distorted");
  const bool forward = params.direction != Msdm2Direction::ReferenceToDistorted;
  const bool backward = params.direction != Msdm2Direction::DistortedToReference;
  const Span first = forward && backward ? Span{0, 0.5} : Span{0, 1};
  const Span second = forward && backward ? Span{0.5, 1} : Span{0, 1};
  // The first direction walks the distorted mesh unless only the other was asked for.
  const Mesh& walked = forward ? distorted : reference;
  const Mesh& target = forward ? reference : distorted;

  // The first search tree is built while the graphs and curvatures are computed.
  SurfaceGraph reference_graph, distorted_graph;
  Prepared prepared;
  progress.set_stage("curvature at " + std::to_string(params.scales) + " scales", first.at(0), first.at(0.15));
  tbb::parallel_invoke([&] { prepared.target = std::make_unique<MatchTarget>(target, params.ties); },
                       [&] {
                         make_graphs(walked, target, forward ? distorted_graph : reference_graph,
                                     forward ? reference_graph : distorted_graph);
                         prepared.curvatures =
                             direction_curvatures(walked, forward ? distorted_graph : reference_graph,
                                                  forward ? reference_graph : distorted_graph, params.scales, progress);
                       });

  Msdm2Result result;
  if (forward) {
    DirectionResult d =
        one_direction(distorted, distorted_graph, reference, reference_graph, params, prepared, progress, first);
    result.distorted_to_reference = d.value;
    result.local_on_distorted = std::move(d.local);
  }
  if (backward) {
    if (forward) {  // the symmetric case: prepare the second direction the same way
      progress.set_stage("curvature at " + std::to_string(params.scales) + " scales", second.at(0), second.at(0.15));
      tbb::parallel_invoke([&] { prepared.target = std::make_unique<MatchTarget>(distorted, params.ties); },
                           [&] {
                             prepared.curvatures = direction_curvatures(reference, reference_graph, distorted_graph,
                                                                        params.scales, progress);
                           });
    }
    DirectionResult d =
        one_direction(reference, reference_graph, distorted, distorted_graph, params, prepared, progress, second);
    result.reference_to_distorted = d.value;
    result.local_on_reference = std::move(d.local);
  }
  if (forward && backward)
    result.value = (result.distorted_to_reference + result.reference_to_distorted) / 2;
  else
    result.value = forward ? result.distorted_to_reference : result.reference_to_distorted;
  return result;
}

}  // namespace meshqa
