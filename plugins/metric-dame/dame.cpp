// SPDX-License-Identifier: GPL-3.0-or-later
#include "dame.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>

#include "geometry.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/parallel.h"
#include "meshqa/progress.h"
#include "occlusion.h"

namespace meshqa {
namespace {

constexpr std::size_t kGrain = 512;

template <class Body>
void for_each_index(std::size_t n, bool parallel, WorkCounter& counter, const Body& body) {
  meshqa::for_each_index(n, parallel, counter, body, kGrain);
}
constexpr double kPi = 3.14159265358979323846;

// Unit normals of the faces (zero for a face without area), as CGAL vectors.
using FaceNormals = std::vector<Vec3>;

Vector as_vector(const Vec3& n) { return {n[0], n[1], n[2]}; }

// φ at the edge of h, oriented along h; nothing on a boundary or beside a
// zero-area face. atan2 keeps full precision near 0 and ±π, where acos loses it.
std::optional<double> dihedral_at(const Mesh& mesh, const FaceNormals& normals, Halfedge h) {
  const Halfedge o = mesh.opposite(h);
  if (mesh.is_border(h) || mesh.is_border(o)) return std::nullopt;
  const std::size_t f1 = mesh.face(h).idx(), f2 = mesh.face(o).idx();
  if (!has_normal(normals[f1]) || !has_normal(normals[f2])) return std::nullopt;
  const Vector n1 = as_vector(normals[f1]);
  const Vector n2 = as_vector(normals[f2]);
  const Vector axis = mesh.point(mesh.target(h)) - mesh.point(mesh.source(h));
  const double sine = CGAL::cross_product(n1, n2) * axis / std::sqrt(axis.squared_length());
  return std::atan2(sine, n1 * n2);
}

DihedralAngles angles_along(const Mesh& mesh, const FaceNormals& normals, const std::vector<Halfedge>& halfedges,
                            bool parallel, Progress& progress) {
  const std::size_t n = halfedges.size();
  DihedralAngles out{std::vector<double>(n, 0.0), std::vector<char>(n, 0)};
  WorkCounter counter(progress, n);
  for_each_index(n, parallel, counter, [&](std::size_t e) {
    if (auto phi = dihedral_at(mesh, normals, halfedges[e])) {
      out.angle[e] = *phi;
      out.valid[e] = 1;
    }
  });
  return out;
}

std::vector<Halfedge> first_halfedges(const Mesh& mesh) {
  std::vector<Halfedge> out(mesh.number_of_edges());
  for (Edge e : mesh.edges()) out[e.idx()] = mesh.halfedge(e);
  return out;
}

// The distorted mesh's halfedge with the same end vertices as each reference
// edge's first halfedge: the faces may list their corners from another start, so
// edge indices need not agree between the two meshes.
std::vector<Halfedge> matching_halfedges(const Mesh& reference, const Mesh& distorted) {
  std::vector<Halfedge> out(reference.number_of_edges());
  for (Edge e : reference.edges()) {
    const Halfedge h = reference.halfedge(e);
    const Halfedge g = distorted.halfedge(reference.source(h), reference.target(h));
    if (g == Mesh::null_halfedge())
      throw PreconditionError("DAME: an edge of the reference has no counterpart in the distorted mesh");
    out[e.idx()] = g;
  }
  return out;
}

// Change of angle on the circle, in [0, π]: a fold from +179° to −179° is 2°.
double angle_change(double a, double b) {
  const double d = std::abs(a - b);
  return d > kPi ? 2.0 * kPi - d : d;
}

// The same directions, each run of four (the width of the occlusion test's vector
// lanes) made of neighbours: a lowest one left, then the three nearest to it. The
// rays of a packet that enter a node of the hierarchy are mostly neighbours, so
// they then share a few runs and the tests skip the others. The order changes no
// visibility: it counts the rays that escape.
std::vector<std::array<double, 3>> grouped_by_neighbourhood(std::vector<std::array<double, 3>> left) {
  std::vector<std::array<double, 3>> out;
  out.reserve(left.size());
  auto cosine = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  while (!left.empty()) {
    auto lowest = std::min_element(left.begin(), left.end(), [](const auto& a, const auto& b) { return a[2] < b[2]; });
    const std::array<double, 3> seed = *lowest;
    left.erase(lowest);
    out.push_back(seed);
    for (int k = 1; k < 4 && !left.empty(); ++k) {
      auto nearest = std::max_element(left.begin(), left.end(),
                                      [&](const auto& a, const auto& b) { return cosine(a, seed) < cosine(b, seed); });
      out.push_back(*nearest);
      left.erase(nearest);
    }
  }
  return out;
}

// Directions spread evenly over the unit hemisphere z > 0 (equal solid angle per
// direction: z uniform in (0, 1), longitudes on the golden-angle spiral).
std::vector<std::array<double, 3>> hemisphere_directions(int count) {
  std::vector<std::array<double, 3>> out(static_cast<std::size_t>(count));
  const double golden_angle = kPi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < count; ++i) {
    const double z = 1.0 - (i + 0.5) / count;
    const double r = std::sqrt(1.0 - z * z);
    out[static_cast<std::size_t>(i)] = {r * std::cos(i * golden_angle), r * std::sin(i * golden_angle), z};
  }
  return grouped_by_neighbourhood(out);
}

OcclusionTester::Vec3 coords(const Vector& v) { return {v.x(), v.y(), v.z()}; }

double one_face_visibility(const Mesh& mesh, const OcclusionTester& tester, const FaceNormals& normals,
                           const std::vector<std::array<double, 3>>& directions, Face f) {
  if (!has_normal(normals[f.idx()])) return 0.0;
  const Halfedge h = mesh.halfedge(f);
  const Point& a = mesh.point(mesh.source(h));
  const Point& b = mesh.point(mesh.target(h));
  const Point& c = mesh.point(mesh.target(mesh.next(h)));
  // The frame is taken from the face itself, so the rays turn with the mesh and
  // the weight is unchanged by rotation.
  const Vector n = as_vector(normals[f.idx()]);
  const Vector t = (b - a) / std::sqrt((b - a).squared_length());
  const Vector s = CGAL::cross_product(n, t);
  const OcclusionTester::Vec3 origin = coords(CGAL::centroid(a, b, c) - CGAL::ORIGIN);
  const auto face = static_cast<std::uint32_t>(f.idx());
  int free = 0;
  OcclusionTester::Vec3 rays[OcclusionTester::kPacket];
  for (std::size_t first = 0; first < directions.size(); first += OcclusionTester::kPacket) {
    const int count = static_cast<int>(std::min<std::size_t>(OcclusionTester::kPacket, directions.size() - first));
    for (int i = 0; i < count; ++i) {
      const auto& d = directions[first + static_cast<std::size_t>(i)];
      rays[i] = coords(d[0] * t + d[1] * s + d[2] * n);
    }
    free += count - __builtin_popcountll(tester.blocked_rays(origin, rays, count, face));
  }
  return static_cast<double>(free) / static_cast<double>(directions.size());
}

std::vector<double> visibility_from(const Mesh& mesh, const FaceNormals& normals, int directions, bool parallel,
                                    Progress& progress) {
  const OcclusionTester tester(mesh, OcclusionTester::Kernel::Widest, parallel);
  const auto pattern = hemisphere_directions(directions);
  const std::vector<std::uint32_t> order = tester.faces_in_leaf_order();
  std::vector<double> out(mesh.number_of_faces(), 0.0);
  WorkCounter counter(progress, out.size());
  for_each_index(order.size(), parallel, counter, [&](std::size_t i) {
    out[order[i]] = one_face_visibility(mesh, tester, normals, pattern, Face(order[i]));
  });
  return out;
}

double mean_over_valid(const std::vector<double>& values, const std::vector<char>& valid) {
  double sum = 0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < values.size(); ++i)
    if (valid[i]) {
      sum += values[i];
      ++count;
    }
  return count == 0 ? 0.0 : sum / static_cast<double>(count);
}

// The factors of each edge's term, kept apart for the averages reported beside DAME.
struct EdgeTerms {
  explicit EdgeTerms(std::size_t n) : change(n, 0.0), masking(n, 1.0), visibility(n, 1.0), error(n, 0.0) {}
  std::vector<double> change, masking, visibility, error;
};

void check_input(const Mesh& reference, const Mesh& distorted, const DameParams& params) {
  if (!(params.masking_strength >= 0) || !std::isfinite(params.masking_strength))
    throw ParameterError("DAME: the masking strength must be a finite number >= 0");
  if (params.view_directions < 1) throw ParameterError("DAME: at least one view direction is needed");
  if (!is_triangle_mesh(reference) || !is_triangle_mesh(distorted))
    throw PreconditionError("DAME: every face must be a triangle");
  if (!same_connectivity(reference, distorted))
    throw PreconditionError(
        "DAME needs the same connectivity: vertex j of one mesh must be vertex j of the other, "
        "with the same faces");
}

// Mean of the weighted changes of each vertex's edges that have one.
std::vector<double> vertex_means(const Mesh& mesh, const std::vector<double>& edge_error, const std::vector<char>& used,
                                 bool parallel, Progress& progress) {
  std::vector<double> out(mesh.number_of_vertices(), 0.0);
  WorkCounter counter(progress, out.size());
  for_each_index(out.size(), parallel, counter, [&](std::size_t i) {
    const Vertex v(static_cast<Mesh::size_type>(i));
    if (mesh.is_isolated(v)) return;
    double sum = 0;
    int count = 0;
    for (Halfedge h : CGAL::halfedges_around_target(mesh.halfedge(v), mesh)) {
      const std::size_t e = mesh.edge(h).idx();
      if (used[e]) {
        sum += edge_error[e];
        ++count;
      }
    }
    if (count > 0) out[i] = sum / count;
  });
  return out;
}

// ρ_e of edge_roughness; a fixed-size buffer per edge, nothing allocated in the loop.
double roughness_at(const Mesh& mesh, const DihedralAngles& angles, Edge e) {
  std::array<double, 5> around;  // the edge and the other two edges of each of its faces
  std::size_t count = 0;
  around[count++] = angles.angle[e.idx()];
  for (Halfedge h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))})
    for (Halfedge g : {mesh.next(h), mesh.prev(h)}) {
      const std::size_t k = mesh.edge(g).idx();
      if (angles.valid[k]) around[count++] = angles.angle[k];
    }
  double mean = 0;
  for (std::size_t i = 0; i < count; ++i) mean += around[i];
  mean /= static_cast<double>(count);
  double deviation = 0;
  for (std::size_t i = 0; i < count; ++i) deviation += std::abs(around[i] - mean);
  return deviation / static_cast<double>(count);
}

std::vector<double> roughness_around(const Mesh& mesh, const DihedralAngles& angles, bool parallel,
                                     Progress& progress) {
  std::vector<double> out(mesh.number_of_edges(), 0.0);
  WorkCounter counter(progress, out.size());
  for_each_index(out.size(), parallel, counter, [&](std::size_t i) {
    if (angles.valid[i]) out[i] = roughness_at(mesh, angles, Edge(static_cast<Mesh::size_type>(i)));
  });
  return out;
}

// What the weighting of each edge reads, all indexed by reference edge.
struct EdgeInputs {
  DihedralAngles reference, distorted;
  std::vector<char> used;               // has an angle in both meshes
  std::vector<double> roughness;        // ρ_e of the reference
  std::vector<double> face_visibility;  // V(f) of the reference; empty when not weighted
};

// Edges with a dihedral angle in both meshes; counts them and the interior edges
// left out beside a zero-area face.
std::vector<char> usable_edges(const Mesh& reference, const DihedralAngles& a, const DihedralAngles& b, DameResult& r) {
  std::vector<char> used(a.angle.size(), 0);
  for (std::size_t e = 0; e < used.size(); ++e) {
    used[e] = a.valid[e] && b.valid[e];
    if (used[e])
      ++r.edges;
    else if (!reference.is_border(Edge(static_cast<Mesh::size_type>(e))))
      ++r.skipped_edges;
  }
  if (r.edges == 0) throw PreconditionError("DAME: no edge has two non-degenerate faces in both meshes");
  return used;
}

EdgeTerms edge_terms(const Mesh& reference, const EdgeInputs& in, const DameParams& params, double mean_roughness,
                     Progress& progress) {
  const std::size_t n = in.used.size();
  EdgeTerms terms(n);
  WorkCounter counter(progress, n);
  for_each_index(n, params.parallel, counter, [&](std::size_t i) {
    if (!in.used[i]) return;
    terms.change[i] = angle_change(in.reference.angle[i], in.distorted.angle[i]);
    if (mean_roughness > 0) terms.masking[i] = 1.0 / (1.0 + params.masking_strength * in.roughness[i] / mean_roughness);
    if (!in.face_visibility.empty()) {
      const Halfedge h = reference.halfedge(Edge(static_cast<Mesh::size_type>(i)));
      terms.visibility[i] = 0.5 * (in.face_visibility[reference.face(h).idx()] +
                                   in.face_visibility[reference.face(reference.opposite(h)).idx()]);
    }
    terms.error[i] = terms.change[i] * terms.masking[i] * terms.visibility[i];
  });
  return terms;
}

// Means over the used edges, summed in edge order so that they do not depend on
// the number of threads.
void summarise(const EdgeTerms& terms, const std::vector<char>& used, DameResult& r) {
  double sum = 0, sum_unweighted = 0, sum_masking = 0, sum_visibility = 0;
  for (std::size_t i = 0; i < used.size(); ++i) {
    if (!used[i]) continue;
    sum += terms.error[i];
    sum_unweighted += terms.change[i];
    sum_masking += terms.masking[i];
    sum_visibility += terms.visibility[i];
    r.max_change = std::max(r.max_change, terms.change[i]);
  }
  const double count = static_cast<double>(r.edges);
  r.dame = sum / count;
  r.unweighted = sum_unweighted / count;
  r.mean_masking = sum_masking / count;
  r.mean_visibility = sum_visibility / count;
}

}  // namespace

DihedralAngles oriented_dihedral_angles(const Mesh& mesh) {
  Progress quiet;
  return angles_along(mesh, face_normals(mesh), first_halfedges(mesh), false, quiet);
}

std::vector<double> edge_roughness(const Mesh& mesh, const DihedralAngles& angles) {
  Progress quiet;
  return roughness_around(mesh, angles, false, quiet);
}

std::vector<double> face_visibility(const Mesh& mesh, int directions, bool parallel, Progress& progress) {
  if (directions < 1) throw ParameterError("visibility: at least one view direction is needed");
  return visibility_from(mesh, face_normals(mesh), directions, parallel, progress);
}

DameResult compute_dame(const Mesh& reference_in, const Mesh& distorted_in, const DameParams& params,
                        Progress& progress) {
  check_input(reference_in, distorted_in, params);
  std::optional<Mesh> reference_copy, distorted_copy;
  const Mesh& reference = compacted(reference_in, reference_copy);
  const Mesh& distorted = compacted(distorted_in, distorted_copy);

  progress.set_stage("dihedral angles", 0.0, 0.15);
  const FaceNormals ref_normals = face_normals(reference);
  const FaceNormals dist_normals = face_normals(distorted);
  EdgeInputs in{
      angles_along(reference, ref_normals, first_halfedges(reference), params.parallel, progress),
      angles_along(distorted, dist_normals, matching_halfedges(reference, distorted), params.parallel, progress),
      {},
      {},
      {}};
  DameResult r;
  in.used = usable_edges(reference, in.reference, in.distorted, r);
  in.roughness = roughness_around(reference, in.reference, params.parallel, progress);
  r.mean_roughness = mean_over_valid(in.roughness, in.reference.valid);
  if (params.visibility) {
    progress.set_stage("visibility", 0.15, 0.95);
    in.face_visibility = visibility_from(reference, ref_normals, params.view_directions, params.parallel, progress);
  }
  progress.set_stage("weighting", 0.95, 1.0);
  const EdgeTerms terms = edge_terms(reference, in, params, r.mean_roughness, progress);
  summarise(terms, in.used, r);
  r.vertex_error = vertex_means(reference, terms.error, in.used, params.parallel, progress);
  return r;
}

}  // namespace meshqa
