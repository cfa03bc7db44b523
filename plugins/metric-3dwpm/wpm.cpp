// SPDX-License-Identifier: GPL-3.0-or-later
#include "wpm.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <optional>
#include <utility>

#include "geometry.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "smoothing.h"

namespace meshqa {
namespace {

Vec3 to_vec(const Point& p) { return {p.x(), p.y(), p.z()}; }
Vec3 minus(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// The flat arrays every estimator works on, in dense vertex order (the order of
// mesh.vertices()); edges and faces keep the mesh's own indices.
struct MeshArrays {
  std::vector<Vec3> points;
  OneRing ring;                     // neighbours in index order: independent of how faces were listed
  std::vector<double> vertex_area;  // a third of the incident face areas
  std::vector<char> on_border;
};

void require_triangles(const Mesh& mesh) {
  if (!is_triangle_mesh(mesh)) throw PreconditionError("3DWPM: the mesh must be a triangle mesh");
}

MeshArrays gather(const Mesh& mesh) {
  require_triangles(mesh);
  MeshArrays a;
  const std::vector<std::uint32_t> dense = dense_vertex_index(mesh);
  for (Vertex v : mesh.vertices()) {
    a.points.push_back(to_vec(mesh.point(v)));
    a.on_border.push_back(mesh.is_isolated(v) || mesh.is_border(v, false) ? 1 : 0);
  }
  a.ring = one_ring(mesh);
  a.vertex_area.assign(a.points.size(), 0.0);
  for (Face f : mesh.faces()) {
    std::array<std::uint32_t, 3> corner{};
    int k = 0;
    for (Vertex v : CGAL::vertices_around_face(mesh.halfedge(f), mesh)) corner[k++] = dense[v.idx()];
    const Vec3& p = a.points[corner[0]];
    const double third_area = norm(cross(minus(a.points[corner[1]], p), minus(a.points[corner[2]], p))) / 6.0;
    for (std::uint32_t c : corner) a.vertex_area[c] += third_area;
  }
  return a;
}

// θ_e of every interior edge between two faces with normals; atan2 keeps small
// angles accurate where acos would not.
struct EdgeAngles {
  std::vector<double> angle;
  std::vector<char> valid;
};

EdgeAngles edge_angles(const Mesh& mesh) {
  const std::vector<Vec3> normals = face_normals(mesh);
  EdgeAngles e;
  e.angle.assign(mesh.num_edges(), 0.0);
  e.valid.assign(mesh.num_edges(), 0);
  for (Edge edge : mesh.edges()) {
    if (mesh.is_border(edge)) continue;
    const Halfedge h = mesh.halfedge(edge);
    const std::size_t f = mesh.face(h).idx(), g = mesh.face(mesh.opposite(h)).idx();
    const Vec3& a = normals[f];
    const Vec3& b = normals[g];
    if (!has_normal(a) || !has_normal(b)) continue;
    e.angle[edge.idx()] = std::atan2(norm(cross(a, b)), dot(a, b));
    e.valid[edge.idx()] = 1;
  }
  return e;
}

// Per-thread scratch for the ring searches, so that no vertex allocates.
struct RingWorkspace {
  std::vector<std::uint32_t> stamp;  // vertex visited in search number `epoch`
  std::vector<std::uint8_t> depth;
  std::vector<std::uint32_t> queue;
  std::vector<std::pair<int, double>> angles;  // (smallest ring holding the edge, θ)
  std::uint32_t epoch = 0;
};

// Breadth-first search to `scales` rings; fills ws.queue with the vertices found.
void collect_ring(const MeshArrays& a, std::uint32_t centre, int scales, RingWorkspace& ws) {
  if (ws.stamp.size() != a.points.size()) {
    ws.stamp.assign(a.points.size(), 0);
    ws.depth.assign(a.points.size(), 0);
  }
  ++ws.epoch;
  ws.queue.clear();
  ws.queue.push_back(centre);
  ws.stamp[centre] = ws.epoch;
  ws.depth[centre] = 0;
  for (std::size_t head = 0; head < ws.queue.size(); ++head) {
    const std::uint32_t u = ws.queue[head];
    if (ws.depth[u] == scales) continue;
    for (std::uint32_t k = a.ring.offsets[u]; k < a.ring.offsets[u + 1]; ++k) {
      const std::uint32_t w = a.ring.neighbours[k];
      if (ws.stamp[w] == ws.epoch) continue;
      ws.stamp[w] = ws.epoch;
      ws.depth[w] = static_cast<std::uint8_t>(ws.depth[u] + 1);
      ws.queue.push_back(w);
    }
  }
}

// Population variance of the angles of rings 1..s, in two passes.
double ring_variance(const std::vector<std::pair<int, double>>& angles, int s) {
  double sum = 0;
  std::size_t count = 0;
  for (const auto& [scale, angle] : angles) {
    if (scale > s) continue;
    sum += angle;
    ++count;
  }
  if (count == 0) return 0.0;
  const double mean = sum / static_cast<double>(count);
  double squares = 0;
  for (const auto& [scale, angle] : angles)
    if (scale <= s) squares += (angle - mean) * (angle - mean);
  return squares / static_cast<double>(count);
}

double multiscale_variance(const MeshArrays& a, const EdgeAngles& e, std::uint32_t v, int scales, RingWorkspace& ws) {
  collect_ring(a, v, scales, ws);
  ws.angles.clear();
  for (std::uint32_t u : ws.queue)
    for (std::uint32_t k = a.ring.offsets[u]; k < a.ring.offsets[u + 1]; ++k) {
      const std::uint32_t w = a.ring.neighbours[k];
      const std::uint32_t edge = a.ring.edges[k];
      if (u < w && ws.stamp[w] == ws.epoch && e.valid[edge])
        ws.angles.emplace_back(std::max({1, int{ws.depth[u]}, int{ws.depth[w]}}), e.angle[edge]);
    }
  double total = 0;
  for (int s = 1; s <= scales; ++s) total += ring_variance(ws.angles, s);
  return total / scales;
}

// Σ w_i r_i / Σ w_i in vertex order, the same whatever the thread count.
double weighted_mean(const std::vector<double>& values, const std::vector<double>& weights) {
  double sum = 0, weight_sum = 0;
  for (std::size_t i = 0; i < values.size(); ++i) {
    sum += weights[i] * values[i];
    weight_sum += weights[i];
  }
  if (!(weight_sum > 0)) throw PreconditionError("3DWPM: the mesh has no area to average the roughness over");
  return sum / weight_sum;
}

// Area-weighted vertex normals of a mesh in the dense order of `a`.
std::vector<Vec3> vertex_normals(const Mesh& mesh) {
  const std::vector<std::uint32_t> dense = dense_vertex_index(mesh);
  std::vector<Vec3> normal(mesh.number_of_vertices(), {0, 0, 0});
  for (Face f : mesh.faces()) {
    Halfedge h = mesh.halfedge(f);
    const Vertex u = mesh.source(h), v = mesh.target(h), w = mesh.target(mesh.next(h));
    const Vec3 p = to_vec(mesh.point(u));
    const Vec3 c = cross(minus(to_vec(mesh.point(v)), p), minus(to_vec(mesh.point(w)), p));
    for (Vertex corner : {u, v, w})
      for (int k = 0; k < 3; ++k) normal[dense[corner.idx()]][k] += c[k];
  }
  return normal;
}

double normal_offset(const Vec3& original, const Vec3& smoothed, const Vec3& normal) {
  const Vec3 offset = minus(original, smoothed);
  const double length = norm(normal);
  return length > 0 ? std::abs(dot(offset, normal)) / length : norm(offset);
}

Roughness clean_smoothing_roughness(const Mesh& mesh, const SmoothingRoughnessParams& params, Progress& progress) {
  const MeshArrays a = gather(mesh);
  if (std::all_of(a.on_border.begin(), a.on_border.end(), [](char border) { return border != 0; }))
    throw PreconditionError(
        "3DWPM2: every vertex lies on a boundary (or is isolated), where the smoothing holds it fixed, so no "
        "roughness can be measured: the mesh needs interior vertices");
  Mesh smoothed;
  {
    Progress smoothing(progress, "Taubin smoothing", 0.0, 0.8);
    smoothed = taubin_smooth(mesh, {params.lambda, params.mu, params.iterations, true}, smoothing);
  }
  progress.set_stage("offsets along the normals", 0.8, 1.0);
  std::vector<Vec3> smoothed_points;
  smoothed_points.reserve(a.points.size());
  for (Vertex v : smoothed.vertices()) smoothed_points.push_back(to_vec(smoothed.point(v)));
  const std::vector<Vec3> normals = vertex_normals(smoothed);

  Roughness r;
  const std::size_t n = a.points.size();
  r.per_vertex.assign(n, 0.0);
  std::vector<double> weight(n, 0.0);
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 4096), [&](const tbb::blocked_range<std::size_t>& range) {
    for (std::size_t i = range.begin(); i != range.end(); ++i) {
      if (a.on_border[i]) continue;  // held fixed by the smoothing: no measurement
      r.per_vertex[i] = normal_offset(a.points[i], smoothed_points[i], normals[i]);
      weight[i] = a.vertex_area[i];
    }
    counter.add(range.size());
  });
  r.global = weighted_mean(r.per_vertex, weight);
  return r;
}

}  // namespace

Roughness dihedral_roughness(const Mesh& mesh, const DihedralRoughnessParams& params, Progress& progress) {
  if (params.scales < 1 || params.scales > 8) throw ParameterError("3DWPM: the number of scales must lie in [1, 8]");
  const MeshArrays a = gather(mesh);
  const EdgeAngles angles = edge_angles(mesh);
  const std::size_t n = a.points.size();
  Roughness r;
  r.per_vertex.assign(n, 0.0);
  tbb::enumerable_thread_specific<RingWorkspace> workspaces;
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 256), [&](const tbb::blocked_range<std::size_t>& range) {
    RingWorkspace& ws = workspaces.local();
    for (std::size_t i = range.begin(); i != range.end(); ++i)
      r.per_vertex[i] = multiscale_variance(a, angles, static_cast<std::uint32_t>(i), params.scales, ws);
    counter.add(range.size());
  });
  r.global = weighted_mean(r.per_vertex, a.vertex_area);
  return r;
}

Roughness smoothing_roughness(const Mesh& mesh, const SmoothingRoughnessParams& params, Progress& progress) {
  if (params.iterations < 1) throw ParameterError("3DWPM: the smoothing needs at least one iteration");
  // The smoothing works on a compacted copy; compact here too so both agree on the order.
  std::optional<Mesh> storage;
  return clean_smoothing_roughness(compacted(mesh, storage), params, progress);
}

double wpm_score(double reference_roughness, double distorted_roughness, double k, RoughnessChange change) {
  if (!(k > 0) || !std::isfinite(k)) throw ParameterError("3DWPM: k must be a positive number");
  const double increase = distorted_roughness - reference_roughness;
  const double numerator = change == RoughnessChange::Absolute ? std::abs(increase) : std::max(increase, 0.0);
  if (numerator == 0) return 0.0;
  if (!(reference_roughness > 0))
    throw PreconditionError(
        "3DWPM: the reference has zero roughness (a flat surface), so the relative roughness "
        "change is undefined");
  // ln(x + k) − ln(k) = ln(1 + x/k), without the cancellation of the difference.
  return std::log1p(numerator / reference_roughness / k);
}

WpmResult compute_3dwpm(const Mesh& reference, const Mesh& distorted, const WpmParams& params, Progress& progress) {
  auto roughness = [&](const Mesh& mesh, Progress& stage) {
    return params.kind == RoughnessKind::Dihedral ? dihedral_roughness(mesh, params.dihedral, stage)
                                                  : smoothing_roughness(mesh, params.smoothing, stage);
  };
  if (!(params.k > 0) || !std::isfinite(params.k)) throw ParameterError("3DWPM: k must be a positive number");
  Roughness r0, r1;
  {
    Progress stage(progress, "roughness of the reference", 0.0, 0.5);
    r0 = roughness(reference, stage);
  }
  {
    Progress stage(progress, "roughness of the distorted mesh", 0.5, 1.0);
    r1 = roughness(distorted, stage);
  }

  WpmResult result;
  result.reference_roughness = r0.global;
  result.distorted_roughness = r1.global;
  result.score = wpm_score(r0.global, r1.global, params.k, params.change);
  result.relative_change = r0.global > 0 ? (r1.global - r0.global) / r0.global : 0.0;
  if (same_connectivity(reference, distorted)) {
    result.difference_map.resize(r0.per_vertex.size());
    for (std::size_t i = 0; i < r0.per_vertex.size(); ++i)
      result.difference_map[i] = r1.per_vertex[i] - r0.per_vertex[i];
  }
  result.reference_map = std::move(r0.per_vertex);
  result.distorted_map = std::move(r1.per_vertex);
  return result;
}

}  // namespace meshqa
