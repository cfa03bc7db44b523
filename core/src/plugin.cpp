// SPDX-License-Identifier: GPL-3.0-or-later
#include "meshqa/plugin.h"

#include "plugin_internal.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string_view>

#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"

namespace meshqa {

Filter::~Filter() = default;
Metric::~Metric() = default;
PluginModule::~PluginModule() = default;

const char* requirement_text(Requirement requirement) {
  switch (requirement) {
    case Requirement::TriangleMesh:
      return "a triangle mesh";
    case Requirement::Manifold:
      return "a manifold mesh";
    case Requirement::SameVertexCount:
      return "meshes with the same number of vertices";
    case Requirement::SameConnectivity:
      return "meshes with the same connectivity";
    case Requirement::FiniteCoordinates:
      return "finite coordinates";
    case Requirement::DistortedMayBePoints:
      return "the distorted mesh may be a point set";
  }
  return "?";
}

const char* role_name(FilterRole role) {
  switch (role) {
    case FilterRole::General:
      return "general";
    case FilterRole::Smoothing:
      return "smoothing";
    case FilterRole::Distortion:
      return "distortion";
    case FilterRole::Remeshing:
      return "remeshing";
  }
  return "?";
}

const char* direction_text(ScoreDirection direction) {
  return direction == ScoreDirection::HigherIsBetter ? "higher is better" : "lower is better";
}

namespace {

bool has_non_manifold_vertex(const Mesh& mesh) { return inspect(mesh).non_manifold_vertices > 0; }

// "the reference mesh (bunny.off)": the role, and the file where it is known.
std::string named(const char* role, const std::string& label) {
  return std::string("the ") + role + " mesh" + (label.empty() ? "" : " (" + label + ")");
}

// Faces are needed by every plugin that asks for triangles or for the same faces:
// a point set has neither.
bool needs_surface(const PluginInfo& info) {
  for (Requirement r : info.requirements)
    if (r == Requirement::TriangleMesh || r == Requirement::SameConnectivity || r == Requirement::Manifold) return true;
  return false;
}

// A point set stands in for the distorted mesh of a metric that says it may.
bool points_accepted(const PluginInfo& info, const Mesh& mesh, const char* role) {
  return mesh.number_of_faces() == 0 && std::string_view(role) == "distorted" &&
         std::find(info.requirements.begin(), info.requirements.end(), Requirement::DistortedMayBePoints) !=
             info.requirements.end();
}

std::optional<std::string> check_single(const PluginInfo& info, Requirement requirement, const Mesh& mesh,
                                        const char* role, const std::string& label) {
  if (points_accepted(info, mesh, role)) {
    if (requirement == Requirement::FiniteCoordinates && !has_finite_coordinates(mesh))
      return named(role, label) + " has coordinates that are not finite numbers";
    return std::nullopt;
  }
  if (needs_surface(info) && mesh.number_of_faces() == 0)
    return named(role, label) + " is a point set (no faces), and " + info.id + " needs a surface";
  if (requirement == Requirement::TriangleMesh && !is_triangle_mesh(mesh))
    return named(role, label) + " has faces that are not triangles";
  if (requirement == Requirement::Manifold && has_non_manifold_vertex(mesh))
    return named(role, label) + " is not manifold";
  if (requirement == Requirement::FiniteCoordinates && !has_finite_coordinates(mesh))
    return named(role, label) + " has coordinates that are not finite numbers";
  return std::nullopt;
}

// Vertex j of one mesh is vertex j of the other only if the counts agree and, where
// both meshes have faces, the faces agree too: a permuted or remeshed copy has as
// many vertices but pairs the wrong ones. Point sets can only be checked by count.
std::optional<std::string> check_correspondence(Requirement r, const Mesh& reference, const Mesh& distorted,
                                                const PairLabels& labels) {
  if (r != Requirement::SameVertexCount && r != Requirement::SameConnectivity) return std::nullopt;
  if (reference.number_of_vertices() != distorted.number_of_vertices())
    return "needs a one-to-one vertex correspondence, but " + named("reference", labels.reference) + " has " +
           std::to_string(reference.number_of_vertices()) + " vertices and " + named("distorted", labels.distorted) +
           " " + std::to_string(distorted.number_of_vertices());
  const bool both_surfaces = reference.number_of_faces() > 0 && distorted.number_of_faces() > 0;
  if ((r == Requirement::SameConnectivity || both_surfaces) && !same_connectivity(reference, distorted))
    return "needs vertex j of one mesh to be vertex j of the other, but the faces of " +
           named("reference", labels.reference) + " and " + named("distorted", labels.distorted) +
           " differ (a remeshed or reordered copy)";
  return std::nullopt;
}

}  // namespace

std::optional<std::string> unmet_requirement(const PluginInfo& info, const Mesh& input, const std::string& label) {
  for (Requirement r : info.requirements)
    if (auto reason = check_single(info, r, input, "input", label)) return reason;
  return std::nullopt;
}

std::optional<std::string> unmet_requirement(const PluginInfo& info, const Mesh& reference, const Mesh& distorted,
                                             const PairLabels& labels) {
  for (Requirement r : info.requirements) {
    if (auto reason = check_single(info, r, reference, "reference", labels.reference)) return reason;
    if (auto reason = check_single(info, r, distorted, "distorted", labels.distorted)) return reason;
    if (auto reason = check_correspondence(r, reference, distorted, labels)) return reason;
  }
  return std::nullopt;
}

namespace {

// A number the host passes on is a number: NaN never, and an infinite headline only
// where the metric declares it as an end of its range (3DrwPSNR of identical meshes).
void check_values(const MetricInfo& info, const MetricResult& result, const PairLabels& labels) {
  const std::string on =
      labels.reference.empty() ? std::string() : " on " + labels.reference + " and " + labels.distorted;
  const std::string why =
      ": its arithmetic broke down on this geometry (degenerate, or extreme coordinates), so no "
      "value is given";
  for (const Scalar& s : result.scalars)
    if (std::isnan(s.value)) throw Error(info.id + " returned NaN for '" + s.name + "'" + on + why);
  for (const VertexMap& map : result.maps)
    for (std::size_t v = 0; v < map.values.size(); ++v)
      if (std::isnan(map.values[v]))
        throw Error(info.id + " returned NaN in its map '" + map.name + "' (at vertex " + std::to_string(v) + ")" + on +
                    why);
  const double headline = result.headline().value;
  if (std::isinf(headline) && headline != info.best && headline != info.worst)
    throw Error(info.id + " returned an infinite value (" + format_number(headline) + ")");
}

}  // namespace

Mesh run_filter(const Filter& filter, const Mesh& input, const ParamValues& params, Progress& progress,
                const std::string& label) {
  if (auto reason = unmet_requirement(filter.info(), input, label))
    throw PreconditionError(filter.info().id + ": " + *reason);
  try {
    return filter.apply(input, params, progress);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw Error(filter.info().id + " threw something that is not a std::exception");
  }
}

MetricResult run_metric(const Metric& metric, const Mesh& reference, const Mesh& distorted, const ParamValues& params,
                        Progress& progress, const PairLabels& labels) {
  if (auto reason = unmet_requirement(metric.info(), reference, distorted, labels))
    throw PreconditionError(metric.info().id + ": " + *reason);
  return detail::run_metric_checked(metric, reference, distorted, params, progress, labels);
}

namespace detail {

MetricResult run_metric_checked(const Metric& metric, const Mesh& reference, const Mesh& distorted,
                                const ParamValues& params, Progress& progress, const PairLabels& labels) {
  auto start = std::chrono::steady_clock::now();
  MetricResult result;
  try {
    result = metric.compute(reference, distorted, params, progress);
  } catch (const std::exception&) {
    throw;
  } catch (...) {
    throw Error(metric.info().id + " threw something that is not a std::exception");
  }
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.metric.empty()) result.metric = metric.info().id;
  if (result.scalars.empty()) throw Error(metric.info().id + " returned no value");
  check_values(metric.info(), result, labels);
  return result;
}

}  // namespace detail
}  // namespace meshqa
