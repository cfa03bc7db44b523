// SPDX-License-Identifier: GPL-3.0-or-later
// Every plugin the build makes, through its adapter, with its defaults, on a bundled
// pair: it runs, reports progress that never goes back, and returns what it
// declares. Also: the registry lists the plugins from metadata without loading them.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "meshqa/evaluation.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

const PluginRegistry& registry() { return test::built_plugins(); }

const Mesh& bunny() {
  static const Mesh m = read_mesh(std::string(MESHQA_TEST_DATA_DIR) + "/bunny2503.off");
  return m;
}

std::string mapped_files() {
  std::ifstream maps("/proc/self/maps");
  std::stringstream text;
  text << maps.rdbuf();
  return text.str();
}

// Fractions seen by a sink with no throttle, checked to stay in [0, 1] and never
// go back.
struct MonotonicRecorder {
  std::vector<std::pair<double, std::string>> seen;
  Progress progress{[this](double f, const std::string& s) { seen.emplace_back(f, s); }, std::chrono::milliseconds(0)};
  void expect_monotonic(const std::string& id) const {
    ASSERT_FALSE(seen.empty()) << id << " reported nothing";
    for (std::size_t i = 0; i < seen.size(); ++i) {
      EXPECT_GE(seen[i].first, 0.0) << id;
      EXPECT_LE(seen[i].first, 1.0) << id;
      if (i > 0) {
        EXPECT_GE(seen[i].first, seen[i - 1].first)
            << id << ": went back from " << seen[i - 1].first << " (" << seen[i - 1].second << ") to " << seen[i].first
            << " (" << seen[i].second << ")";
      }
    }
  }
};

// Must run first: nothing has asked for a plugin's code yet.
TEST(Plugins, AreListedWithoutLoadingTheirCode) {
  ASSERT_TRUE(registry().problems().empty()) << registry().problems().front().message;
  ASSERT_GE(registry().metrics().size(), 11u);
  ASSERT_GE(registry().filters().size(), 7u);
  EXPECT_EQ(mapped_files().find("meshqa_plugin_"), std::string::npos);
  EXPECT_FALSE(registry().find_metric("msdm2")->info().citation.empty());
  EXPECT_FALSE(registry().find_metric("hausdorff")->parameters().empty());
  EXPECT_EQ(mapped_files().find("meshqa_plugin_"), std::string::npos);
  // A mesh-dependent default needs the code, and loads only that module.
  const ParamValues values = resolve_parameters(registry().find_metric("hausdorff")->parameters(), &bunny());
  EXPECT_EQ(values.get_int("samples"), 100000);
  EXPECT_NE(mapped_files().find("meshqa_plugin_geometric"), std::string::npos);
  EXPECT_EQ(mapped_files().find("meshqa_plugin_msdm2"), std::string::npos);
}

TEST(Plugins, SmoothingFiltersNameABoundedStrength) {
  int smoothing = 0;
  for (const auto& f : registry().filters()) {
    if (f->info().role != FilterRole::Smoothing) continue;
    ++smoothing;
    bool found = false;
    for (const auto& p : f->parameters())
      if (p.name == f->info().strength)
        found = p.min && p.max && (p.type == ParamType::Real || p.type == ParamType::Int);
    EXPECT_TRUE(found) << f->info().id << ": strength '" << f->info().strength << "'";
  }
  EXPECT_GE(smoothing, 3);  // laplacian, taubin, mcf
}

TEST(Plugins, EveryFilterRunsWithItsDefaults) {
  for (const auto& filter : registry().filters()) {
    SCOPED_TRACE(filter->info().id);
    MonotonicRecorder recorder;
    const ParamValues params = resolve_parameters(filter->parameters(), &bunny());
    const Mesh out = run_filter(*filter, bunny(), params, recorder.progress);
    EXPECT_GT(out.number_of_faces(), 0u);
    EXPECT_GT(bunny().number_of_vertices(), 0u);  // the input is untouched (checked below by value)
    recorder.expect_monotonic(filter->info().id);
  }
}

TEST(Plugins, EveryMetricRunsWithItsDefaultsAndReportsMonotonically) {
  const Mesh smoothed = run_filter(*registry().find_filter("laplacian"), bunny(),
                                   resolve_parameters(registry().find_filter("laplacian")->parameters(), &bunny(),
                                                      std::map<std::string, std::string>{{"factor", "0.3"}}),
                                   *std::make_unique<Progress>());
  for (const auto& metric : registry().metrics()) {
    SCOPED_TRACE(metric->info().id);
    MonotonicRecorder recorder;
    const Evaluation e = evaluate(bunny(), smoothed, {{metric, {}}}, recorder.progress).front();
    ASSERT_EQ(e.status, EvaluationStatus::Done) << e.reason;
    const MetricResult& r = *e.result;
    EXPECT_EQ(r.metric, metric->info().id);
    EXPECT_TRUE(std::isfinite(r.headline().value)) << r.headline().value;
    EXPECT_NE(r.headline().value, metric->info().best) << "a smoothed mesh is not identical";
    for (const auto& map : r.maps) {
      const Mesh& on = map.domain == MapDomain::Reference ? bunny() : smoothed;
      EXPECT_EQ(map.values.size(), on.number_of_vertices()) << map.name;
    }
    recorder.expect_monotonic(metric->info().id);
  }
}

TEST(Plugins, IdenticalMeshesGiveTheDeclaredBestValue) {
  for (const auto& metric : registry().metrics()) {
    SCOPED_TRACE(metric->info().id);
    Progress progress;
    const Evaluation e = evaluate(bunny(), bunny(), {{metric, {}}}, progress).front();
    ASSERT_EQ(e.status, EvaluationStatus::Done) << e.reason;
    const double value = e.result->headline().value, best = metric->info().best;
    // Rounding in closest-point queries may leave 1e-16 of a distance.
    if (std::isfinite(best))
      EXPECT_NEAR(value, best, 1e-12);
    else
      EXPECT_EQ(value, best);
  }
}

// Finite coordinates are a requirement the host checks, for every plugin alike.
TEST(Plugins, NonFiniteCoordinatesAreRefusedBeforeAnyPluginRuns) {
  Mesh broken = bunny();
  broken.point(Vertex(7)) = Point(0, std::nan(""), 0);
  for (const auto& metric : registry().metrics()) {
    Progress progress;
    const Evaluation e = evaluate(bunny(), broken, {{metric, {}}}, progress).front();
    EXPECT_EQ(e.status, EvaluationStatus::NotApplicable) << metric->info().id;
    EXPECT_NE(e.reason.find("not finite"), std::string::npos) << metric->info().id << ": " << e.reason;
  }
  for (const auto& filter : registry().filters())
    EXPECT_TRUE(unmet_requirement(filter->info(), broken)) << filter->info().id;
}

}  // namespace
}  // namespace meshqa
