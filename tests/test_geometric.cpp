// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "geometric_distance.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/progress.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

SurfaceDistanceParams with_samples(std::int64_t samples) {
  SurfaceDistanceParams p;
  p.samples = samples;
  return p;
}

SurfaceDistance distance(const Mesh& reference, const Mesh& distorted, const SurfaceDistanceParams& params) {
  Progress progress;
  return surface_distance(reference, distorted, params, progress);
}

void expect_all(const DistanceStats& s, double value, double tolerance) {
  EXPECT_NEAR(s.min, value, tolerance);
  EXPECT_NEAR(s.max, value, tolerance);
  EXPECT_NEAR(s.mean, value, tolerance);
  EXPECT_NEAR(s.rms, value, tolerance);
}

void expect_identical(const DistanceStats& a, const DistanceStats& b) {
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.max_bound, b.max_bound);
  EXPECT_EQ(a.mean, b.mean);
  EXPECT_EQ(a.rms, b.rms);
  EXPECT_EQ(a.samples, b.samples);
}

// A polyhedron inscribed in the unit sphere against the same one scaled by 1.01:
// every scaled vertex 1.01 v is 0.01 from v, and nothing of the (convex, inside the
// unit ball) original is closer, so the distorted-to-reference maximum is exactly
// 0.01. Points inside faces are closer, and the other direction stays below 0.01.
TEST(GeometricDistance, ScaledSphereClosedForm) {
  const Mesh reference = test::sphere(4);
  const Mesh distorted = test::sphere(4, 1.01);
  const SurfaceDistance d = distance(reference, distorted, with_samples(50000));

  EXPECT_NEAR(d.dist_to_ref.max, 0.01, 1e-9);
  EXPECT_NEAR(d.symmetric.max, 0.01, 1e-9);
  EXPECT_LE(d.ref_to_dist.max, 0.01 + 1e-12);
  for (const DistanceStats* s : {&d.ref_to_dist, &d.dist_to_ref, &d.symmetric}) {
    EXPECT_GT(s->mean, 0.0095);
    EXPECT_LT(s->mean, 0.01);
    EXPECT_GT(s->rms, s->mean);
    EXPECT_LT(s->rms, 0.01);
  }
  ASSERT_EQ(d.distorted_vertex_distance.size(), distorted.number_of_vertices());
  for (double v : d.distorted_vertex_distance) EXPECT_NEAR(v, 0.01, 1e-9);
  EXPECT_NEAR(d.bbox_diagonal, 2 * std::sqrt(3.0), 0.1);
}

TEST(VertexRms, ScaledSphereIsExactlyTheScaleOffset) {
  Progress progress;
  const VertexDisplacement d = vertex_displacement(test::sphere(3), test::sphere(3, 1.01), progress);
  EXPECT_NEAR(d.rms, 0.01, 1e-12);
  EXPECT_NEAR(d.max, 0.01, 1e-12);
  for (double v : d.displacement) EXPECT_NEAR(v, 0.01, 1e-12);
}

// Parallel planes at distance h: every point of either grid is exactly h from the
// other, also with different triangulations of the same square.
TEST(GeometricDistance, ParallelGridsAreAtTheirSeparation) {
  const double h = 0.25;
  const SurfaceDistance d = distance(test::grid(10, 1.0, 0.0), test::grid(7, 1.0, h), with_samples(20000));
  expect_all(d.ref_to_dist, h, 1e-12);
  expect_all(d.dist_to_ref, h, 1e-12);
  expect_all(d.symmetric, h, 1e-12);
  for (double v : d.distorted_vertex_distance) EXPECT_NEAR(v, h, 1e-12);
  for (double v : d.reference_vertex_distance) EXPECT_NEAR(v, h, 1e-12);
}

TEST(GeometricDistance, IdenticalMeshesAreAtZero) {
  const Mesh mesh = test::sphere(3);
  const SurfaceDistance d = distance(mesh, mesh, with_samples(20000));
  expect_all(d.symmetric, 0.0, 1e-12);
  for (double v : d.distorted_vertex_distance) EXPECT_EQ(v, 0.0);

  Progress progress;
  const VertexDisplacement r = vertex_displacement(mesh, mesh, progress);
  EXPECT_EQ(r.rms, 0.0);
  EXPECT_EQ(r.max, 0.0);
}

// MeshLab 2020.09 (docs: reference-values.md) with its default 78006 samples per
// direction. Its maxima are sampling estimates and can only fall short of the true
// one-sided distance, which ours brackets; its ref-to-dist maximum sits at a vertex,
// which both sample. Its mean and RMS are plain averages over vertex, edge and face
// samples, a third of them at vertices, where the ref-to-dist distances are largest;
// ours are area-weighted, so they are compared with an independent dense Monte Carlo
// estimate (10^6 area-uniform points per direction, another generator), and with MeshLab's
// only loosely.
TEST(GeometricDistance, ArmadilloMatchesMeshLab) {
  const Mesh reference = test::data_mesh("armadillo.off");
  const Mesh distorted = test::data_mesh("armadillo_lap_f0.3_i10.off");
  const SurfaceDistance d = distance(reference, distorted, with_samples(default_face_samples(reference)));

  EXPECT_NEAR(d.ref_to_dist.max, 1.091670, 1e-5);
  EXPECT_GE(d.dist_to_ref.max, 0.797105);
  for (const DistanceStats* s : {&d.ref_to_dist, &d.dist_to_ref}) {
    EXPECT_GE(s->max_bound, s->max);
    EXPECT_LE(s->max_bound, s->max * (1 + 1e-4) + 1e-9);
  }
  EXPECT_NEAR(d.dist_to_ref.max, 0.9197, 1e-4);
  EXPECT_NEAR(d.symmetric.max, 1.091670, 1e-5);

  EXPECT_NEAR(d.ref_to_dist.mean, 0.207861, 0.005 * 0.207861);
  EXPECT_NEAR(d.ref_to_dist.rms, 0.249849, 0.005 * 0.249849);
  EXPECT_NEAR(d.dist_to_ref.mean, 0.195587, 0.005 * 0.195587);
  EXPECT_NEAR(d.dist_to_ref.rms, 0.235245, 0.005 * 0.235245);
  EXPECT_NEAR(d.ref_to_dist.mean, 0.220806, 0.07 * 0.220806);
  EXPECT_NEAR(d.ref_to_dist.rms, 0.266279, 0.07 * 0.266279);
  EXPECT_NEAR(d.dist_to_ref.mean, 0.193076, 0.02 * 0.193076);
  EXPECT_NEAR(d.dist_to_ref.rms, 0.232459, 0.02 * 0.232459);
  EXPECT_LT(d.ref_to_dist.min, 1e-3);
  EXPECT_LT(d.dist_to_ref.min, 1e-3);
  // The diagonal of armadillo.off; 226.98 is that of the smoothed copy.
  EXPECT_NEAR(d.bbox_diagonal, 228.8025, 1e-3);

  Progress progress;
  const VertexDisplacement r = vertex_displacement(reference, distorted, progress);
  // A vertex is never farther from the other surface than from where it came from.
  for (std::size_t j = 0; j < r.displacement.size(); ++j)
    EXPECT_LE(d.distorted_vertex_distance[j], r.displacement[j] + 1e-12);
  EXPECT_GT(r.rms, d.dist_to_ref.rms);
}

// The unit square, and the same square with a pyramidal pit of depth h under its
// centre. The point of the square farthest from the pit is its centre, at
// 0.5 h / sqrt(h^2 + 0.25) from each wall: on the square's diagonal edge, where no
// vertex is and few samples fall, so only the refinement finds it.
TEST(GeometricDistance, RefinementFindsAMaximumBetweenSamples) {
  const double h = 0.5;
  Mesh pit;
  const Vertex a = pit.add_vertex(Point(0, 0, 0)), b = pit.add_vertex(Point(1, 0, 0));
  const Vertex c = pit.add_vertex(Point(1, 1, 0)), d = pit.add_vertex(Point(0, 1, 0));
  const Vertex apex = pit.add_vertex(Point(0.5, 0.5, -h));
  pit.add_face(a, b, apex);
  pit.add_face(b, c, apex);
  pit.add_face(c, d, apex);
  pit.add_face(d, a, apex);

  const SurfaceDistance r = distance(test::grid(1), pit, with_samples(10));
  const double expected = 0.5 * h / std::sqrt(h * h + 0.25);
  EXPECT_NEAR(r.ref_to_dist.max, expected, 1e-4 * expected);
  EXPECT_LE(r.ref_to_dist.max, expected + 1e-12);
  EXPECT_GE(r.ref_to_dist.max_bound, expected - 1e-12);
  EXPECT_TRUE(r.ref_to_dist.max_converged);
  EXPECT_NEAR(r.dist_to_ref.max, h, 1e-12);  // at the apex
}

TEST(GeometricDistance, SameSeedGivesSameNumbersWhateverTheThreads) {
  const Mesh reference = test::sphere(3);
  const Mesh distorted = test::sphere(2, 1.02);
  SurfaceDistanceParams p = with_samples(30000);
  p.seed = 7;
  const SurfaceDistance a = distance(reference, distorted, p);
  const SurfaceDistance b = distance(reference, distorted, p);
  p.parallel = false;
  const SurfaceDistance c = distance(reference, distorted, p);
  for (const SurfaceDistance* other : {&b, &c}) {
    expect_identical(a.ref_to_dist, other->ref_to_dist);
    expect_identical(a.dist_to_ref, other->dist_to_ref);
    expect_identical(a.symmetric, other->symmetric);
    EXPECT_EQ(a.distorted_vertex_distance, other->distorted_vertex_distance);
  }
  p.seed = 8;
  EXPECT_NE(distance(reference, distorted, p).ref_to_dist.mean, a.ref_to_dist.mean);
}

TEST(GeometricDistance, SampleCountIsExact) {
  const Mesh reference = test::sphere(3);
  const Mesh distorted = test::sphere(2, 1.1);
  for (std::int64_t n : {1, 977, 40000}) {
    const SurfaceDistance d = distance(reference, distorted, with_samples(n));
    EXPECT_EQ(d.ref_to_dist.face_samples, static_cast<std::size_t>(n));
    EXPECT_EQ(d.dist_to_ref.face_samples, static_cast<std::size_t>(n));
    EXPECT_EQ(d.ref_to_dist.samples, d.ref_to_dist.face_samples + reference.number_of_vertices());
    EXPECT_TRUE(std::isfinite(d.symmetric.mean));
  }
}

// Two spheres of different resolution: the maximum does not depend on the sampling,
// and the refinement brackets it tightly.
TEST(GeometricDistance, MaximumDoesNotDependOnTheSampling) {
  const Mesh reference = test::sphere(4);
  const Mesh distorted = test::sphere(2, 1.003);
  const SurfaceDistance sparse = distance(reference, distorted, with_samples(100));
  const SurfaceDistance dense = distance(reference, distorted, with_samples(400000));
  for (const auto& [a, b] :
       {std::pair{sparse.ref_to_dist, dense.ref_to_dist}, {sparse.dist_to_ref, dense.dist_to_ref}}) {
    EXPECT_NEAR(a.max, b.max, 1e-4 * b.max);
    EXPECT_LE(b.max, a.max_bound + 1e-12);  // the bound is rigorous up to rounding
    EXPECT_LE(a.max, b.max_bound + 1e-12);
    EXPECT_LE(a.max_bound, a.max * (1 + 1e-4) + 1e-9);
  }
}

TEST(GeometricDistance, CancelledProgressStops) {
  Progress progress;
  progress.request_cancel();
  EXPECT_THROW(surface_distance(test::sphere(2), test::sphere(2, 1.1), with_samples(1000), progress), Cancelled);
  EXPECT_THROW(vertex_displacement(test::sphere(2), test::sphere(2, 1.1), progress), Cancelled);
}

TEST(GeometricDistance, CancelDuringTheLoopStops) {
  Progress* self = nullptr;
  Progress progress([&](double fraction, const std::string&) {
    if (fraction > 0.1) self->request_cancel();
  });
  self = &progress;
  EXPECT_THROW(surface_distance(test::sphere(4), test::sphere(4, 1.1), with_samples(2000000), progress), Cancelled);
}

TEST(GeometricDistance, RefusesBadInput) {
  Progress progress;
  const Mesh sphere = test::sphere(1);
  Mesh points;
  points.add_vertex(Point(0, 0, 0));
  EXPECT_THROW(surface_distance(sphere, points, with_samples(100), progress), PreconditionError);
  EXPECT_THROW(surface_distance(sphere, sphere, with_samples(0), progress), ParameterError);
  EXPECT_THROW(vertex_displacement(sphere, test::sphere(2), progress), PreconditionError);
}

// Points against the unit square z = 0: straight above it, below it, beside it
// (the closest point is on the edge x = 1) and on it.
TEST(GeometricDistance, PointSetToSurfaceClosedForm) {
  Mesh points;
  for (const Point& p : {Point(0.5, 0.5, 0.3), Point(0.25, 0.75, -0.1), Point(2, 0.5, 0), Point(0.3, 0.6, 0)})
    points.add_vertex(p);
  Progress progress;
  const PointSetDistance d = point_set_distance(test::grid(10, 1.0, 0.0), points, with_samples(1000), progress);
  ASSERT_EQ(d.point_distance.size(), 4u);
  EXPECT_NEAR(d.point_distance[0], 0.3, 1e-12);
  EXPECT_NEAR(d.point_distance[1], 0.1, 1e-12);
  EXPECT_NEAR(d.point_distance[2], 1.0, 1e-12);
  EXPECT_NEAR(d.point_distance[3], 0.0, 1e-12);
  EXPECT_NEAR(d.points_to_ref.max, 1.0, 1e-12);
  EXPECT_EQ(d.points_to_ref.max_bound, d.points_to_ref.max);
  EXPECT_NEAR(d.points_to_ref.min, 0.0, 1e-12);
  EXPECT_NEAR(d.points_to_ref.mean, 1.4 / 4, 1e-12);
  EXPECT_NEAR(d.points_to_ref.rms, std::sqrt(1.1 / 4), 1e-12);
  EXPECT_EQ(d.points_to_ref.samples, 4u);

  const MetricResult r = point_set_result(d);
  EXPECT_EQ(r.headline().name, "hausdorff");
  EXPECT_NEAR(r.headline().value, 1.0, 1e-12);
  EXPECT_EQ(r.find("ref_to_dist_max"), nullptr);
  ASSERT_NE(r.find_map("distance_to_reference"), nullptr);
  EXPECT_EQ(r.find_map("distance_to_reference")->values, d.point_distance);

  EXPECT_THROW(point_set_distance(points, points, with_samples(1000), progress), PreconditionError);
  EXPECT_THROW(point_set_distance(test::grid(2, 1.0, 0.0), Mesh(), with_samples(1000), progress), PreconditionError);
}

TEST(GeometricDistance, ResultNamesHeadlineAndMaps) {
  const Mesh reference = test::grid(4);
  const Mesh distorted = test::grid(4, 1.0, 0.5);
  const MetricResult r = hausdorff_result(distance(reference, distorted, with_samples(1000)));
  EXPECT_EQ(r.metric, "hausdorff");
  EXPECT_EQ(r.headline().name, "hausdorff");
  EXPECT_NEAR(r.headline().value, 0.5, 1e-12);
  ASSERT_NE(r.find("hausdorff_relative"), nullptr);
  EXPECT_NEAR(r.find("hausdorff_relative")->value, 0.5 / std::sqrt(2.0), 1e-12);
  for (const char* name :
       {"hausdorff_bound", "mean", "rms", "ref_to_dist_max", "ref_to_dist_mean", "ref_to_dist_rms", "ref_to_dist_min",
        "dist_to_ref_max", "dist_to_ref_mean", "dist_to_ref_rms", "dist_to_ref_min", "dist_to_ref_rms_relative",
        "samples_ref", "samples_dist", "bbox_diagonal"})
    EXPECT_NE(r.find(name), nullptr) << name;
  const VertexMap* map = r.find_map("distance_to_reference");
  ASSERT_NE(map, nullptr);
  EXPECT_EQ(map->domain, MapDomain::Distorted);
  EXPECT_EQ(map->values.size(), distorted.number_of_vertices());

  Progress progress;
  const MetricResult v = rms_result(vertex_displacement(reference, distorted, progress));
  EXPECT_EQ(v.headline().name, "rms");
  EXPECT_NEAR(v.headline().value, 0.5, 1e-12);
  ASSERT_NE(v.find_map("displacement"), nullptr);
}

}  // namespace
}  // namespace meshqa
