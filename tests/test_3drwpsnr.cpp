// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "meshqa/error.h"
#include "meshqa/progress.h"
#include "rwpsnr.h"
#include "smoothing.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

Mesh points_mesh(const std::vector<std::array<double, 3>>& points) {
  Mesh mesh;
  for (const auto& p : points) mesh.add_vertex(Point(p[0], p[1], p[2]));
  return mesh;
}

const Mesh kReference = points_mesh({{1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 1, 1}});
const Mesh kDistorted = points_mesh({{1.1, 0, 0}, {0, 2, 0.2}, {0, -0.3, 3}, {1, 1, 1}});

RwpsnrResult run(const Mesh& x, const Mesh& y, RwpsnrVariant variant) {
  Progress progress;
  RwpsnrParams params;
  params.variant = variant;
  return compute_3drwpsnr(x, y, params, progress);
}

// Expected values worked independently from the definitions (double precision):
// pairwise distances of the distorted set, their population variance, the
// reference diameter ‖(0,0,3) − (0,2,0)‖ = √13, and the per-vertex quotients.
TEST(Rwpsnr, PaperReadingMatchesHandWorkedExample) {
  RwpsnrResult r = run(kReference, kDistorted, RwpsnrVariant::Paper);
  EXPECT_NEAR(r.variance, 0.62394263457195198, 1e-12);
  EXPECT_NEAR(r.dx_max, std::sqrt(13.0), 1e-12);
  EXPECT_NEAR(r.mse, 0.002751074343339684, 1e-12 * 0.00275);
  EXPECT_NEAR(r.psnr_db, 36.744410256518179, 1e-12 * 36.7);
  EXPECT_FALSE(r.variance_estimated);
  EXPECT_EQ(r.pairs_used, 6u);
  EXPECT_EQ(r.per_vertex[3], 0.0);  // the unmoved vertex
}

TEST(Rwpsnr, ElementwiseReadingMatchesHandWorkedExample) {
  // Vertex 3's y coordinate goes 0 → −0.3: x + y = −0.3, quotient 2·0.3/0.3 = 2.
  RwpsnrResult r = run(kReference, kDistorted, RwpsnrVariant::Elementwise);
  EXPECT_NEAR(r.mse, 0.15895240656957499, 1e-12 * 0.159);
  EXPECT_NEAR(r.psnr_db, 19.126762447054649, 1e-12 * 19.1);
}

TEST(Rwpsnr, InvariantReadingMatchesHandWorkedExample) {
  RwpsnrResult r = run(kReference, kDistorted, RwpsnrVariant::Invariant);
  EXPECT_NEAR(r.variance, 0.027801778701888661, 1e-12);
  EXPECT_NEAR(r.dx_max, 0.58630196997792872, 1e-12);
  EXPECT_NEAR(r.mse, 0.0090613359501626658, 1e-12 * 0.009);
  EXPECT_NEAR(r.psnr_db, 15.79050474612796, 1e-12 * 15.8);
}

TEST(Rwpsnr, IdenticalMeshesGiveInfinityNotNan) {
  Mesh bunny = test::data_mesh("bunny2503.off");
  for (auto variant : {RwpsnrVariant::Paper, RwpsnrVariant::Elementwise, RwpsnrVariant::Invariant}) {
    RwpsnrResult r = run(bunny, bunny, variant);
    EXPECT_EQ(r.mse, 0.0);
    EXPECT_TRUE(std::isinf(r.psnr_db) && r.psnr_db > 0);
  }
}

TEST(Rwpsnr, OppositeVertexIsGuardedAgainstDivisionByZero) {
  Mesh x = points_mesh({{1, 0, 0}, {0, 1, 0}, {0, 0, 1}});
  Mesh y = points_mesh({{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}});  // y_0 = −x_0: x_0 + y_0 = 0
  for (auto variant : {RwpsnrVariant::Paper, RwpsnrVariant::Elementwise}) {
    RwpsnrResult r = run(x, y, variant);
    EXPECT_TRUE(std::isfinite(r.mse));
    EXPECT_TRUE(std::isfinite(r.psnr_db));
  }
  RwpsnrResult paper = run(x, y, RwpsnrVariant::Paper);
  EXPECT_NEAR(paper.per_vertex[0], 2.0 / (1.0 + paper.variance), 1e-15);
}

TEST(Rwpsnr, RefusesDifferentVertexCounts) {
  Progress progress;
  EXPECT_THROW(compute_3drwpsnr(test::data_mesh("cow.off"), test::data_mesh("cow_simp.off"), {}, progress),
               PreconditionError);
}

TEST(Rwpsnr, SampledVarianceAgreesWithExactWithinItsStandardError) {
  std::mt19937_64 rng(7);
  std::normal_distribution<double> gauss(0.0, 1.0);
  Points points(3000);
  for (auto& p : points) p = {gauss(rng), 2 * gauss(rng), 0.5 * gauss(rng)};
  Progress progress;
  PairwiseDistanceStats exact = pairwise_distance_stats(points, 1 << 20, 0, 1, progress);
  PairwiseDistanceStats sampled = pairwise_distance_stats(points, 100, 1000000, 3, progress);
  EXPECT_FALSE(exact.estimated);
  EXPECT_TRUE(sampled.estimated);
  EXPECT_GT(sampled.variance_stderr, 0.0);
  EXPECT_NEAR(sampled.variance, exact.variance, 4 * sampled.variance_stderr);
  EXPECT_LT(sampled.variance_stderr, 0.01 * exact.variance);
}

// The sampled 3DrwPSNR states its own error in dB: the delta-method value of the
// variance's standard error, and the exact value lies within a few of it.
TEST(Rwpsnr, SampledPsnrStatesItsErrorInDecibels) {
  const Mesh reference = test::data_mesh("armadillo.off");
  const Mesh distorted = test::data_mesh("armadillo_lap_f0.3_i10.off");
  Progress progress;
  RwpsnrParams exact_params;
  exact_params.exact_limit = 1 << 20;
  const RwpsnrResult exact = compute_3drwpsnr(reference, distorted, exact_params, progress);
  RwpsnrParams sampled_params;
  sampled_params.exact_limit = 1000;
  sampled_params.sample_pairs = 200000;
  const RwpsnrResult sampled = compute_3drwpsnr(reference, distorted, sampled_params, progress);
  EXPECT_FALSE(exact.variance_estimated);
  EXPECT_EQ(exact.psnr_stderr_db, 0.0);
  ASSERT_TRUE(sampled.variance_estimated);
  EXPECT_NEAR(sampled.psnr_stderr_db, 20 * sampled.variance_stderr / (std::log(10.0) * (1 + sampled.variance)),
              1e-12 * sampled.psnr_stderr_db);
  EXPECT_GT(sampled.psnr_stderr_db, 0.0);
  EXPECT_LT(sampled.psnr_stderr_db, 0.5);
  EXPECT_NEAR(sampled.psnr_db, exact.psnr_db, 4 * sampled.psnr_stderr_db);
  // The armadillo (26,002 vertices) is under the default limit: exact by default.
  EXPECT_FALSE(compute_3drwpsnr(reference, distorted, {}, progress).variance_estimated);
}

TEST(Rwpsnr, ExactPairwiseStatisticsMatchBruteForce) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  Points points(700);
  for (auto& p : points) p = {u(rng), u(rng), u(rng)};
  double sum = 0, sum_sq = 0, count = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j) {
      double d = std::sqrt(std::pow(points[i][0] - points[j][0], 2) + std::pow(points[i][1] - points[j][1], 2) +
                           std::pow(points[i][2] - points[j][2], 2));
      sum += d;
      sum_sq += d * d;
      ++count;
    }
  double mean = sum / count;
  Progress progress;
  PairwiseDistanceStats stats = pairwise_distance_stats(points, 1000, 0, 1, progress);
  EXPECT_NEAR(stats.mean, mean, 1e-12);
  EXPECT_NEAR(stats.variance, sum_sq / count - mean * mean, 1e-12);
}

TEST(Rwpsnr, DiameterThroughHullEqualsBruteForce) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-1, 1);
  Points points(2000);
  for (auto& p : points) p = {u(rng), 3 * u(rng), u(rng)};
  double brute = 0;
  for (std::size_t i = 0; i < points.size(); ++i)
    for (std::size_t j = i + 1; j < points.size(); ++j)
      brute = std::max(brute,
                       std::sqrt(std::pow(points[i][0] - points[j][0], 2) + std::pow(points[i][1] - points[j][1], 2) +
                                 std::pow(points[i][2] - points[j][2], 2)));
  EXPECT_DOUBLE_EQ(point_set_diameter(points), brute);
}

Mesh transformed(const Mesh& mesh, double scale, double shift) {
  Mesh out = mesh;
  for (Vertex v : out.vertices()) {
    const Point& p = out.point(v);
    out.point(v) = Point(scale * p.x() + shift, scale * p.y() - shift, scale * p.z() + 2 * shift);
  }
  return out;
}

TEST(Rwpsnr, InvariantReadingIsInvariantAndPaperReadingIsNot) {
  Mesh bunny = test::data_mesh("bunny2503.off");
  Progress progress;
  Mesh smoothed = laplacian_smooth(bunny, {0.3, 10, false, true}, progress);
  RwpsnrResult inv = run(bunny, smoothed, RwpsnrVariant::Invariant);
  RwpsnrResult inv_moved = run(transformed(bunny, 7.0, 3.0), transformed(smoothed, 7.0, 3.0), RwpsnrVariant::Invariant);
  EXPECT_NEAR(inv_moved.psnr_db, inv.psnr_db, 1e-9);
  // The literal reading carries units through 1 + var and dx_max²: documented as
  // scale-dependent.
  RwpsnrResult paper = run(bunny, smoothed, RwpsnrVariant::Paper);
  RwpsnrResult paper_scaled =
      run(transformed(bunny, 100.0, 0.0), transformed(smoothed, 100.0, 0.0), RwpsnrVariant::Paper);
  EXPECT_GT(std::abs(paper_scaled.psnr_db - paper.psnr_db), 10.0);
}

TEST(Rwpsnr, PaperReadingFallsWithSmoothingStrength) {
  Mesh bunny = test::data_mesh("bunny2503.off");
  Progress progress;
  double previous = std::numeric_limits<double>::infinity();
  for (double f : {0.1, 0.15, 0.25, 0.5}) {
    RwpsnrResult r = run(bunny, laplacian_smooth(bunny, {f, 10, false, true}, progress), RwpsnrVariant::Paper);
    EXPECT_LT(r.psnr_db, previous) << "factor " << f;
    previous = r.psnr_db;
  }
}

}  // namespace
}  // namespace meshqa
