// SPDX-License-Identifier: GPL-3.0-or-later
// Every metric on degenerate and extreme, but finite, geometry: planar, collinear,
// a single triangle, an isolated vertex, tiny and huge scales. Each one either
// returns a number (for identical meshes: its "no distortion" value) or says why
// it does not, and never hangs: each case runs under ctest's time limit, and the
// seconds are printed.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>

#include "meshqa/evaluation.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

Mesh transformed(Mesh mesh, const std::function<Point(const Point&)>& f) {
  for (const Vertex v : mesh.vertices()) mesh.point(v) = f(mesh.point(v));
  return mesh;
}

Mesh scaled(const Mesh& mesh, double s) {
  return transformed(mesh, [s](const Point& p) { return Point(s * p.x(), s * p.y(), s * p.z()); });
}

// Vertex 0 pushed out along its position by a tenth of the mesh's size.
Mesh bumped(Mesh mesh) {
  const Point p = mesh.point(Vertex(0));
  mesh.point(Vertex(0)) = Point(1.1 * p.x(), 1.1 * p.y(), 1.1 * p.z() + 0.1 * std::abs(p.x()));
  return mesh;
}

Mesh single_triangle() {
  Mesh mesh;
  mesh.add_face(mesh.add_vertex(Point(0, 0, 0)), mesh.add_vertex(Point(1, 0, 0)), mesh.add_vertex(Point(0, 1, 0)));
  return mesh;
}

Mesh with_isolated_vertex(Mesh mesh) {
  mesh.add_vertex(Point(5, 5, 5));
  return mesh;
}

struct Case {
  const char* name;
  std::function<Mesh()> reference;
  std::function<Mesh(const Mesh&)> distorted;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> all = {
      {"planar", [] { return test::grid(8); },
       [](const Mesh& m) {
         Mesh d = m;
         d.point(Vertex(40)) = Point(0.5, 0.5, 0.05);
         return d;
       }},
      {"collinear",
       [] { return transformed(test::grid(4), [](const Point& p) { return Point(p.x() + p.y(), 0, 0); }); },
       [](const Mesh& m) { return transformed(m, [](const Point& p) { return Point(1.01 * p.x(), 0, 0); }); }},
      {"single-triangle", single_triangle,
       [](const Mesh& m) {
         Mesh d = m;
         d.point(Vertex(2)) = Point(0, 1, 0.2);
         return d;
       }},
      {"isolated-vertex", [] { return with_isolated_vertex(test::sphere(2)); }, bumped},
      {"tiny-1e-300", [] { return scaled(test::sphere(2), 1e-300); }, bumped},
      {"tiny-1e-30", [] { return scaled(test::sphere(2), 1e-30); }, bumped},
      {"huge-1e30", [] { return scaled(test::sphere(2), 1e30); }, bumped},
      {"huge-1e300", [] { return scaled(test::sphere(2), 1e300); }, bumped},
      {"one-vertex-at-1e38", [] { return test::sphere(2); },
       [](const Mesh& m) {
         Mesh d = m;
         d.point(Vertex(3)) = Point(1e38, -1e38, 1e38);
         return d;
       }},
  };
  return all;
}

class Degenerate : public ::testing::TestWithParam<std::size_t> {};

// A result is a number the metric's range allows, or a state with a reason.
void expect_sound(const Evaluation& e, const MetricInfo& info, bool identical, double size, const std::string& where) {
  if (e.status != EvaluationStatus::Done) {
    EXPECT_TRUE(e.status == EvaluationStatus::NotApplicable || e.status == EvaluationStatus::Failed) << where;
    EXPECT_FALSE(e.reason.empty()) << where;
    EXPECT_FALSE(e.result) << where;
    return;
  }
  ASSERT_TRUE(e.result) << where;
  for (const Scalar& s : e.result->scalars) EXPECT_FALSE(std::isnan(s.value)) << where << " " << s.name;
  const double value = e.result->headline().value;
  EXPECT_TRUE(std::isfinite(value) || value == info.best || value == info.worst) << where << " = " << value;
  if (identical) {
    // Lengths carry the rounding of the mesh's own size.
    const double tolerance = info.unit == "mesh units" ? 1e-9 * size : 1e-9 * std::max(1.0, std::abs(info.best));
    if (std::isinf(info.best))
      EXPECT_EQ(value, info.best) << where;
    else
      EXPECT_NEAR(value, info.best, tolerance) << where;
  }
}

TEST_P(Degenerate, EveryMetricGivesANumberOrAReason) {
  const Case& c = cases()[GetParam()];
  const Mesh reference = c.reference();
  const Mesh distorted = c.distorted(reference);
  const auto requests = every_metric(test::built_plugins());
  ASSERT_GE(requests.size(), 11u);
  for (const bool identical : {true, false}) {
    const Mesh& other = identical ? reference : distorted;
    Progress progress;
    EvaluationObserver observer;
    auto start = std::chrono::steady_clock::now();
    observer.started = [&](std::size_t) { start = std::chrono::steady_clock::now(); };
    observer.finished = [&](std::size_t i, const Evaluation& e) {
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const std::string where = std::string(c.name) + (identical ? " (identical) " : " (distorted) ") + e.metric;
      std::printf("%-42s %-15s %8.3f s  %s\n", where.c_str(), status_name(e.status), seconds,
                  e.result ? format_number(e.result->headline().value).c_str() : e.reason.c_str());
      expect_sound(e, requests[i].metric->info(), identical, max_dimension(reference), where);
    };
    evaluate(reference, other, requests, progress, observer);
  }
}

INSTANTIATE_TEST_SUITE_P(Geometry, Degenerate, ::testing::Range<std::size_t>(0, 9),
                         [](const ::testing::TestParamInfo<std::size_t>& info) {
                           std::string name = cases()[info.param].name;
                           for (char& ch : name)
                             if (ch == '-') ch = '_';
                           return name;
                         });

}  // namespace
}  // namespace meshqa
