// SPDX-License-Identifier: GPL-3.0-or-later
// The plugin interfaces. A filter turns one mesh into a new one; a metric compares a
// reference with a distorted mesh. Both are plain C++ (no Qt): the Qt glue that
// lets a shared module be loaded lives in plugin_module.h.
#pragma once

#include <initializer_list>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "meshqa/export.h"
#include "meshqa/mesh_fwd.h"
#include "meshqa/parameters.h"
#include "meshqa/result.h"

namespace meshqa {

class Progress;

// Interface version. A change that breaks existing plugins bumps the major number
// (and the entry function's name in plugin_module.h); additions bump the minor number.
constexpr int kInterfaceMajor = 3;  // 3: modules without Qt (plugin_module.h)
constexpr int kInterfaceMinor = 0;

// What a plugin needs of its input; checked by the host before running, so that it
// can explain a refusal instead of failing half-way.
enum class Requirement {
  TriangleMesh,       // every face is a triangle
  Manifold,           // no non-manifold vertex
  SameVertexCount,    // metric: vertex j ↔ vertex j (as many vertices; the same faces where both have faces)
  SameConnectivity,   // metric: identical faces, vertex j ↔ vertex j
  FiniteCoordinates,  // every coordinate is a finite number
  // metric: the distorted mesh may be a point set (vertices, no faces); the other
  // requirements then hold for the reference only
  DistortedMayBePoints,
};

MESHQA_CORE_EXPORT const char* requirement_text(Requirement requirement);

// What a filter is for, so that front ends can offer it in the right place (the
// viewer's live smoothing panel lists the Smoothing filters).
enum class FilterRole { General, Smoothing, Distortion, Remeshing };

MESHQA_CORE_EXPORT const char* role_name(FilterRole role);  // "general", "smoothing", "distortion", "remeshing"

struct PluginInfo {
  std::string id;       // stable name used by scripts: "laplacian", "3drwpsnr"
  std::string name;     // human name
  std::string version;  // of the plugin itself
  std::string description;
  std::string citation;  // the paper to cite for this method
  std::string help;      // longer text: interpretation choices, caveats
  std::vector<Requirement> requirements;
  FilterRole role = FilterRole::General;  // filters only
  // The parameter that sets how strongly a filter changes the mesh (a bounded real
  // or integer): the viewer's strength slider drives it. Empty when there is none.
  std::string strength;
  // Seconds per million vertices (of both meshes, for a metric) with the defaults
  // on a 2-core machine, as `meshqa bench` measures it: sweeps balance their shards
  // and order their cluster jobs by it. A rough figure is enough.
  double cost = 1.0;
  // Seconds per call whatever the size (a metric that samples a fixed number of
  // points on small meshes, say), added to the above.
  double cost_per_call = 0.0;
  // Bytes of memory per vertex (of both meshes, for a metric) it needs beyond the
  // meshes themselves, as measured on a 104k-vertex pair: a sweep with --max-memory
  // refuses, with the estimate, a job that would need more. 0 when not declared.
  double memory = 0.0;
};

enum class ScoreDirection { HigherIsBetter, LowerIsBetter };

MESHQA_CORE_EXPORT const char* direction_text(ScoreDirection direction);  // "higher is better"

struct MetricInfo : PluginInfo {
  ScoreDirection direction = ScoreDirection::LowerIsBetter;
  std::string unit;  // of the headline value
  double best = 0;   // value for identical meshes (may be inf)
  double worst = 0;  // other end of the range (may be inf)
};

class MESHQA_CORE_EXPORT Filter {
 public:
  virtual ~Filter();
  virtual const PluginInfo& info() const = 0;
  virtual ParamList parameters() const = 0;
  // Returns a new mesh; never modifies the input. Throws meshqa::Error subclasses
  // (and Cancelled when progress asks to stop).
  virtual Mesh apply(const Mesh& input, const ParamValues& params, Progress& progress) const = 0;
};

class MESHQA_CORE_EXPORT Metric {
 public:
  virtual ~Metric();
  virtual const MetricInfo& info() const = 0;
  virtual ParamList parameters() const = 0;
  virtual MetricResult compute(const Mesh& reference, const Mesh& distorted, const ParamValues& params,
                               Progress& progress) const = 0;
};

// How messages name the meshes: their files, where the caller knows them.
struct PairLabels {
  std::string reference;
  std::string distorted;
};

// Why a filter cannot run on this mesh, or nothing when it can. A point set (no
// faces) fails every requirement that needs a surface (triangles, same faces,
// manifold). The label names the mesh in the reason.
MESHQA_CORE_EXPORT std::optional<std::string> unmet_requirement(const PluginInfo& info, const Mesh& input,
                                                                const std::string& label = {});
// Why a metric cannot compare these meshes, or nothing when it can. A vertex
// correspondence (SameVertexCount) is checked beyond the count: where both meshes
// have faces, the faces must be the same, so that a reordered copy is refused.
MESHQA_CORE_EXPORT std::optional<std::string> unmet_requirement(const PluginInfo& info, const Mesh& reference,
                                                                const Mesh& distorted, const PairLabels& labels = {});

// Runs a filter or metric after checking requirements and resolving parameters;
// throws PreconditionError with the reason when a requirement is not met. The
// metric's time is measured here, so every front end reports the same thing.
MESHQA_CORE_EXPORT Mesh run_filter(const Filter& filter, const Mesh& input, const ParamValues& params,
                                   Progress& progress, const std::string& label = {});
MESHQA_CORE_EXPORT MetricResult run_metric(const Metric& metric, const Mesh& reference, const Mesh& distorted,
                                           const ParamValues& params, Progress& progress,
                                           const PairLabels& labels = {});

// What a module provides: `return {my_filter(), my_metric()};`.
struct Providers {
  using Entry = std::variant<std::shared_ptr<const Filter>, std::shared_ptr<const Metric>>;
  Providers() = default;
  Providers(std::initializer_list<Entry> entries) {
    for (const Entry& e : entries) {
      if (const auto* f = std::get_if<0>(&e))
        filters.push_back(*f);
      else
        metrics.push_back(std::get<1>(e));
    }
  }
  std::vector<std::shared_ptr<const Filter>> filters;
  std::vector<std::shared_ptr<const Metric>> metrics;
};

// Defined once in every plugin module; called when the host loads the module and
// when the build writes the module's metadata.
Providers plugin_providers();

// The loadable side of a module (generated by meshqa_add_plugin, see plugin_module.h).
class MESHQA_CORE_EXPORT PluginModule {
 public:
  virtual ~PluginModule();
  virtual Providers providers() const = 0;
};

}  // namespace meshqa
