// SPDX-License-Identifier: GPL-3.0-or-later
// The evaluation service: every metric ends in one state with its reason, and a
// failure is never a number.
#include <gtest/gtest.h>

#include <cmath>

#include "meshqa/evaluation.h"
#include "meshqa/registry.h"
#include "meshqa/sdk.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

struct Knob {
  double value = 1.0;
};

std::shared_ptr<const Metric> fake(const std::string& id, std::function<double(double, Progress&)> body,
                                   std::vector<Requirement> requirements = {}) {
  MetricInfo info;
  info.id = id;
  info.name = id;
  info.requirements = std::move(requirements);
  info.best = 0;
  info.worst = HUGE_VAL;
  ParamBinding<Knob> p;
  p.bind("value", &Knob::value).with_range(-10, 10);
  return make_metric(info, p, [body](const Mesh&, const Mesh&, const Knob& k, Progress& progress) {
    MetricResult r;
    r.add("value", body(k.value, progress));
    return r;
  });
}

struct NotAnException {};

class EvaluationTest : public ::testing::Test {
 protected:
  Mesh a = test::grid(2);
  Mesh b = test::grid(3);
};

TEST_F(EvaluationTest, EveryStateWithItsReason) {
  const std::vector<MetricRequest> requests = {
      {fake("plain", [](double v, Progress&) { return v; }), {{"value", 2.5}}},
      {fake("needs-same-count", [](double v, Progress&) { return v; }, {Requirement::SameVertexCount}), {}},
      {fake("throws", [](double, Progress&) -> double { throw PreconditionError("no area"); }), {}},
      {fake("throws-anything", [](double, Progress&) -> double { throw NotAnException(); }), {}},
      {fake("nan", [](double, Progress&) { return std::nan(""); }), {}},
      {fake("bad-parameter", [](double v, Progress&) { return v; }), {{"value", 99.0}}},
  };
  Progress progress;
  const std::vector<Evaluation> e = evaluate(a, b, requests, progress);
  ASSERT_EQ(e.size(), requests.size());
  EXPECT_EQ(e[0].status, EvaluationStatus::Done);
  EXPECT_EQ(e[0].result->headline().value, 2.5);
  EXPECT_EQ(e[0].parameters.get_real("value"), 2.5);
  EXPECT_EQ(e[1].status, EvaluationStatus::NotApplicable);
  EXPECT_NE(e[1].reason.find("one-to-one vertex correspondence"), std::string::npos) << e[1].reason;
  EXPECT_EQ(e[2].status, EvaluationStatus::Failed);
  EXPECT_EQ(e[2].reason, "no area");
  EXPECT_EQ(e[3].status, EvaluationStatus::Failed);
  EXPECT_EQ(e[3].reason, "throws-anything threw something that is not a std::exception");
  EXPECT_EQ(e[4].status, EvaluationStatus::Failed);
  EXPECT_NE(e[4].reason.find("NaN"), std::string::npos) << e[4].reason;
  EXPECT_EQ(e[5].status, EvaluationStatus::Failed);
  EXPECT_NE(e[5].reason.find("value"), std::string::npos) << e[5].reason;
  for (std::size_t i = 1; i < e.size(); ++i) EXPECT_FALSE(e[i].result) << i;  // a failure is never a number
}

// The same surface with its vertices listed in reverse order (and faces renumbered).
Mesh reversed_copy(const Mesh& mesh) {
  Mesh out;
  const std::size_t n = mesh.number_of_vertices();
  for (std::size_t i = 0; i < n; ++i) out.add_vertex(mesh.point(Vertex(static_cast<Mesh::size_type>(n - 1 - i))));
  for (const Face f : mesh.faces()) {
    std::vector<Vertex> corners;
    for (const Vertex v : mesh.vertices_around_face(mesh.halfedge(f)))
      corners.push_back(Vertex(static_cast<Mesh::size_type>(n - 1 - v)));
    out.add_face(corners);
  }
  return out;
}

Mesh points_of(const Mesh& mesh) {
  Mesh out;
  for (const Vertex v : mesh.vertices()) out.add_vertex(mesh.point(v));
  return out;
}

TEST_F(EvaluationTest, CorrespondenceIsCheckedBeyondTheCountAndMessagesNameTheFiles) {
  const auto per_vertex = fake("per-vertex", [](double v, Progress&) { return v; }, {Requirement::SameVertexCount});
  const auto surface = fake("surface", [](double v, Progress&) { return v; }, {Requirement::TriangleMesh});
  const Mesh permuted = reversed_copy(a);
  ASSERT_EQ(permuted.number_of_vertices(), a.number_of_vertices());
  Progress progress;
  const PairLabels labels{"ref.off", "copy.off"};
  auto e = evaluate(a, permuted, {{per_vertex, {}}}, progress, {}, labels);
  EXPECT_EQ(e[0].status, EvaluationStatus::NotApplicable);
  EXPECT_EQ(e[0].reason,
            "needs vertex j of one mesh to be vertex j of the other, but the faces of the reference mesh (ref.off) and "
            "the distorted mesh (copy.off) differ (a remeshed or reordered copy)");
  e = evaluate(a, b, {{per_vertex, {}}}, progress, {}, labels);
  EXPECT_NE(e[0].reason.find("the reference mesh (ref.off) has 9 vertices and the distorted mesh (copy.off) 16"),
            std::string::npos)
      << e[0].reason;

  // A point set pairs by vertex order only, and cannot stand in for a surface.
  const Mesh cloud = points_of(a);
  e = evaluate(a, cloud, {{per_vertex, {}}, {surface, {}}}, progress, {}, labels);
  EXPECT_EQ(e[0].status, EvaluationStatus::Done);
  EXPECT_EQ(e[1].status, EvaluationStatus::NotApplicable);
  EXPECT_EQ(e[1].reason, "the distorted mesh (copy.off) is a point set (no faces), and surface needs a surface");
}

TEST_F(EvaluationTest, ACancelStopsTheRunningMetricAndTheRest) {
  Progress progress;
  const std::vector<MetricRequest> requests = {
      {fake("first", [](double v, Progress&) { return v; }), {}},
      {fake("cancels",
            [&progress](double, Progress& p) -> double {
              progress.request_cancel();
              p.check_cancel();
              return 0;
            }),
       {}},
      {fake("never-runs", [](double v, Progress&) { return v; }), {}},
  };
  const std::vector<Evaluation> e = evaluate(a, a, requests, progress);
  EXPECT_EQ(e[0].status, EvaluationStatus::Done);
  EXPECT_EQ(e[1].status, EvaluationStatus::Cancelled);
  EXPECT_EQ(e[2].status, EvaluationStatus::Cancelled);
  EXPECT_FALSE(e[2].result);
}

TEST_F(EvaluationTest, EachMetricIsAStageAndTheObserverSeesEveryOne) {
  std::vector<std::pair<double, std::string>> seen;
  Progress progress([&](double f, const std::string& s) { seen.emplace_back(f, s); }, std::chrono::milliseconds(0));
  auto reporting = [](double v, Progress& p) {
    p.set_stage("half");
    p.report(0.5);
    return v;
  };
  const std::vector<MetricRequest> requests = {{fake("one", reporting), {}}, {fake("two", reporting), {}}};
  std::vector<std::size_t> started, finished;
  EvaluationObserver observer;
  observer.started = [&](std::size_t i) { started.push_back(i); };
  observer.finished = [&](std::size_t i, const Evaluation&) { finished.push_back(i); };
  evaluate(a, a, requests, progress, observer);
  EXPECT_EQ(started, (std::vector<std::size_t>{0, 1}));
  EXPECT_EQ(finished, (std::vector<std::size_t>{0, 1}));
  bool second_half = false;
  for (std::size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i].first, seen[i - 1].first);
  for (const auto& [f, s] : seen) second_half = second_half || (s == "two: half" && std::abs(f - 0.75) < 1e-12);
  EXPECT_TRUE(second_half);
}

TEST_F(EvaluationTest, InfiniteHeadlineOnlyAtADeclaredEndOfTheRange) {
  auto inf = [](double, Progress&) { return HUGE_VAL; };
  auto minus_inf = [](double, Progress&) { return -HUGE_VAL; };
  Progress progress;
  const std::vector<Evaluation> e =
      evaluate(a, a, {{fake("at-worst", inf), {}}, {fake("beyond", minus_inf), {}}}, progress);
  EXPECT_EQ(e[0].status, EvaluationStatus::Done);  // worst is declared +inf
  EXPECT_EQ(e[1].status, EvaluationStatus::Failed);
}

TEST_F(EvaluationTest, EveryMetricOfARegistryInItsOrder) {
  PluginRegistry registry;
  registry.add(fake("x", [](double v, Progress&) { return v; }));
  registry.add(fake("y", [](double v, Progress&) { return v; }));
  const std::vector<MetricRequest> all = every_metric(registry);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all[1].metric->info().id, "y");
  EXPECT_STREQ(status_name(EvaluationStatus::NotApplicable), "not-applicable");
}

}  // namespace
}  // namespace meshqa
