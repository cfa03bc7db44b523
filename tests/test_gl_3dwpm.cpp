// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "gl.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "smoothing.h"
#include "test_meshes.h"
#include "wpm.h"

namespace meshqa {
namespace {

const double kPi = 3.14159265358979323846;

// A square pyramid without its base: apex over four boundary vertices.
Mesh open_pyramid(double apex_x, double apex_y, double apex_z) {
  Mesh mesh;
  Vertex apex = mesh.add_vertex(Point(apex_x, apex_y, apex_z));
  Vertex a = mesh.add_vertex(Point(1, 0, 0));
  Vertex b = mesh.add_vertex(Point(0, 1, 0));
  Vertex c = mesh.add_vertex(Point(-1, 0, 0));
  Vertex d = mesh.add_vertex(Point(0, -1, 0));
  mesh.add_face(apex, a, b);
  mesh.add_face(apex, b, c);
  mesh.add_face(apex, c, d);
  mesh.add_face(apex, d, a);
  return mesh;
}

// Three triangles in a strip: A B C and B D C flat in z = 0, D B E standing up in
// x = 1. Interior edges: BC (flat, θ = 0) and BD (θ = π/2).
Mesh folded_strip() {
  Mesh mesh;
  Vertex a = mesh.add_vertex(Point(0, 0, 0));
  Vertex b = mesh.add_vertex(Point(1, 0, 0));
  Vertex c = mesh.add_vertex(Point(0, 1, 0));
  Vertex d = mesh.add_vertex(Point(1, 1, 0));
  Vertex e = mesh.add_vertex(Point(1, 0.5, 1));
  mesh.add_face(a, b, c);
  mesh.add_face(b, d, c);
  mesh.add_face(d, b, e);
  return mesh;
}

// Every coordinate moved by a seeded uniform draw in [−amplitude, amplitude].
Mesh with_noise(const Mesh& input, double amplitude, unsigned seed) {
  Mesh mesh = input;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> offset(-amplitude, amplitude);
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    const double x = p.x() + offset(rng), y = p.y() + offset(rng), z = p.z() + offset(rng);
    mesh.point(v) = Point(x, y, z);
  }
  return mesh;
}

Mesh transformed(const Mesh& input, double scale, const Vector& shift) {
  Mesh mesh = input;
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    mesh.point(v) = Point(scale * p.x() + shift.x(), scale * p.y() + shift.y(), scale * p.z() + shift.z());
  }
  return mesh;
}

Mesh smoothed(const Mesh& mesh, double factor) {
  Progress progress;
  return laplacian_smooth(mesh, {factor, 10, false, true}, progress);
}

const Mesh& bunny() {
  static const Mesh mesh = test::data_mesh("bunny2503.off");
  return mesh;
}

GlResult gl(const Mesh& x, const Mesh& y, double alpha, LaplacianWeights weights = LaplacianWeights::Geometric,
            GlNormalisation normalisation = GlNormalisation::Paper) {
  Progress progress;
  return compute_gl(x, y, {alpha, weights, normalisation}, progress);
}

WpmResult wpm(const Mesh& x, const Mesh& y, RoughnessKind kind, RoughnessChange change = RoughnessChange::Absolute) {
  Progress progress;
  WpmParams params;
  params.kind = kind;
  params.change = change;
  return compute_3dwpm(x, y, params, progress);
}

// ---------------------------------------------------------------- GL

TEST(Gl, IdenticalMeshesScoreZero) {
  for (double alpha : {kGl1Alpha, kGl2Alpha})
    for (auto weights : {LaplacianWeights::Geometric, LaplacianWeights::Uniform}) {
      GlResult r = gl(bunny(), bunny(), alpha, weights);
      EXPECT_EQ(r.gl, 0.0);
      ASSERT_EQ(r.laplacian_difference.size(), bunny().number_of_vertices());
      for (double d : r.laplacian_difference) EXPECT_EQ(d, 0.0);
    }
}

TEST(Gl, GeometricLaplacianOfPyramidApexMatchesHandComputation) {
  // Apex p = (1/4, 1/2, 1) over (±1, 0, 0), (0, ±1, 0). Squared edge lengths:
  // to (1,0,0) 1.8125, to (0,1,0) 1.3125, to (−1,0,0) 2.8125, to (0,−1,0) 3.3125.
  const double wa = 1 / std::sqrt(1.8125), wb = 1 / std::sqrt(1.3125);
  const double wc = 1 / std::sqrt(2.8125), wd = 1 / std::sqrt(3.3125);
  const double w = wa + wb + wc + wd;
  Progress progress;
  Coords geometric = laplacian_coordinates(open_pyramid(0.25, 0.5, 1), LaplacianWeights::Geometric, progress);
  EXPECT_NEAR(geometric[0][0], 0.25 - (wa - wc) / w, 1e-12);
  EXPECT_NEAR(geometric[0][1], 0.5 - (wb - wd) / w, 1e-12);
  EXPECT_NEAR(geometric[0][2], 1.0, 1e-12);
  // Uniform weights: the neighbours' centroid is the origin, δ is the apex itself.
  Coords uniform = laplacian_coordinates(open_pyramid(0.25, 0.5, 1), LaplacianWeights::Uniform, progress);
  EXPECT_NEAR(uniform[0][0], 0.25, 1e-12);
  EXPECT_NEAR(uniform[0][1], 0.5, 1e-12);
  EXPECT_NEAR(uniform[0][2], 1.0, 1e-12);
  // A base vertex (1,0,0), uniform: neighbours apex, (0,1,0), (0,−1,0).
  EXPECT_NEAR(uniform[1][0], 1 - 0.25 / 3, 1e-12);
  EXPECT_NEAR(uniform[1][1], -0.5 / 3, 1e-12);
  EXPECT_NEAR(uniform[1][2], -1.0 / 3, 1e-12);
}

TEST(Gl, RaisedApexMatchesHandComputation) {
  // The apex goes up by d; uniform weights. Δv: only the apex, |Δv| = d. ΔGL: the
  // apex's own +d (its neighbours stay), each base vertex −d/3 (the apex is one of
  // its three neighbours): Σ|ΔGL|² = d² + 4d²/9 = 13d²/9. n = 5.
  const double d = 0.3;
  GlResult r = gl(open_pyramid(0, 0, 1), open_pyramid(0, 0, 1 + d), kGl1Alpha, LaplacianWeights::Uniform);
  EXPECT_NEAR(r.geometric_error, d / 5, 1e-12);
  EXPECT_NEAR(r.laplacian_error, d * std::sqrt(13.0) / 3 / 5, 1e-12);
  EXPECT_NEAR(r.gl, 0.5 * d / 5 + 0.5 * d * std::sqrt(13.0) / 15, 1e-12);
  EXPECT_NEAR(r.laplacian_difference[0], d, 1e-12);
  EXPECT_NEAR(r.laplacian_difference[3], d / 3, 1e-12);
  EXPECT_NEAR(r.displacement[0], d, 1e-12);
  EXPECT_EQ(r.displacement[1], 0.0);

  GlResult gl2 =
      gl(open_pyramid(0, 0, 1), open_pyramid(0, 0, 1 + d), kGl2Alpha, LaplacianWeights::Uniform, GlNormalisation::Rms);
  EXPECT_NEAR(gl2.gl, 0.15 * d / std::sqrt(5.0) + 0.85 * d * std::sqrt(13.0) / 3 / std::sqrt(5.0), 1e-12);
}

TEST(Gl, TranslatingTheDistortedMeshCostsOnlyTheGeometricTerm) {
  const Mesh sphere = test::sphere(2);
  const Vector t(0.3, -0.2, 0.1);
  const double n = static_cast<double>(sphere.number_of_vertices());
  const double length = std::sqrt(t.squared_length());
  GlResult paper = gl(sphere, transformed(sphere, 1, t), kGl1Alpha);
  EXPECT_NEAR(paper.laplacian_error, 0.0, 1e-14);
  EXPECT_NEAR(paper.geometric_error, length / std::sqrt(n), 1e-12);
  EXPECT_NEAR(paper.gl, kGl1Alpha * length / std::sqrt(n), 1e-12);
  GlResult rms = gl(sphere, transformed(sphere, 1, t), kGl2Alpha, LaplacianWeights::Geometric, GlNormalisation::Rms);
  EXPECT_NEAR(rms.gl, kGl2Alpha * length, 1e-12);
}

TEST(Gl, InvariantToTranslatingBothButNotScaleInvariant) {
  const Mesh noisy = with_noise(bunny(), 0.001, 7);
  const double base = gl(bunny(), noisy, kGl1Alpha).gl;
  const Vector t(5, -3, 2);
  EXPECT_NEAR(gl(transformed(bunny(), 1, t), transformed(noisy, 1, t), kGl1Alpha).gl, base, 1e-9 * base);
  // Scaling both by 2 is exact in binary: GL, a length, doubles exactly.
  EXPECT_DOUBLE_EQ(gl(transformed(bunny(), 2, {0, 0, 0}), transformed(noisy, 2, {0, 0, 0}), kGl1Alpha).gl, 2 * base);
  EXPECT_DOUBLE_EQ(gl(transformed(bunny(), 2, {0, 0, 0}), transformed(noisy, 2, {0, 0, 0}), kGl2Alpha).gl,
                   2 * gl(bunny(), noisy, kGl2Alpha).gl);
}

TEST(Gl, GrowsWithNoiseAmplitude) {
  const double diagonal = bbox_diagonal(bunny());
  for (double alpha : {kGl1Alpha, kGl2Alpha})
    for (auto weights : {LaplacianWeights::Geometric, LaplacianWeights::Uniform}) {
      double previous = 0;
      for (double amplitude : {0.0005, 0.001, 0.002, 0.004}) {
        const double value = gl(bunny(), with_noise(bunny(), amplitude * diagonal, 11), alpha, weights).gl;
        EXPECT_GT(value, previous) << "amplitude " << amplitude;
        previous = value;
      }
    }
}

TEST(Gl, GrowsWithSmoothingStrength) {
  double previous = 0;
  for (double factor : {0.1, 0.3, 0.5}) {
    const double value = gl(bunny(), smoothed(bunny(), factor), kGl1Alpha).gl;
    EXPECT_GT(value, previous) << "factor " << factor;
    previous = value;
  }
}

TEST(Gl, RefusesBadInput) {
  EXPECT_THROW(gl(test::data_mesh("cow.off"), test::data_mesh("cow_simp.off"), kGl1Alpha), PreconditionError);
  EXPECT_THROW(gl(bunny(), bunny(), 1.5), ParameterError);
  EXPECT_THROW(gl(Mesh(), Mesh(), kGl1Alpha), PreconditionError);
  // The apex on top of a base vertex: a zero-length edge has no weight 1/l.
  const Mesh collapsed = open_pyramid(1, 0, 0);
  EXPECT_THROW(gl(open_pyramid(0, 0, 1), collapsed, kGl1Alpha), PreconditionError);
  GlResult uniform = gl(open_pyramid(0, 0, 1), collapsed, kGl1Alpha, LaplacianWeights::Uniform);
  EXPECT_TRUE(std::isfinite(uniform.gl));
}

TEST(Gl, SameResultOnOneThread) {
  const Mesh noisy = with_noise(bunny(), 0.002, 3);
  const GlResult parallel = gl(bunny(), noisy, kGl2Alpha);
  tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
  const GlResult sequential = gl(bunny(), noisy, kGl2Alpha);
  EXPECT_EQ(parallel.gl, sequential.gl);
  EXPECT_EQ(parallel.laplacian_difference, sequential.laplacian_difference);
}

TEST(Gl, CancellationThrows) {
  Progress progress;
  progress.request_cancel();
  EXPECT_THROW(compute_gl(bunny(), bunny(), {}, progress), Cancelled);
}

// ---------------------------------------------------------------- 3DWPM

TEST(Wpm, IdenticalMeshesScoreZero) {
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing}) {
    WpmResult r = wpm(bunny(), bunny(), kind);
    EXPECT_EQ(r.score, 0.0);
    EXPECT_EQ(r.relative_change, 0.0);
    EXPECT_GT(r.reference_roughness, 0.0);
    ASSERT_EQ(r.difference_map.size(), bunny().number_of_vertices());
    for (double d : r.difference_map) EXPECT_EQ(d, 0.0);
  }
}

TEST(Wpm, DihedralRoughnessMatchesHandComputation) {
  // Rings of size 1. B, C and D see both interior edges, θ ∈ {0, π/2}: variance
  // π²/16. A sees only BC and E only BD: variance 0. Vertex areas (a third of the
  // incident triangles, each of area 1/2): A 1/6, B 1/2, C 1/3, D 1/3, E 1/6, total
  // 3/2, so ρ = (1/2 + 1/3 + 1/3) · (π²/16) / (3/2) = 7π²/144.
  Progress progress;
  Roughness one = dihedral_roughness(folded_strip(), {1}, progress);
  const double quarter = kPi * kPi / 16;
  EXPECT_NEAR(one.per_vertex[0], 0.0, 1e-12);
  EXPECT_NEAR(one.per_vertex[1], quarter, 1e-12);
  EXPECT_NEAR(one.per_vertex[2], quarter, 1e-12);
  EXPECT_NEAR(one.per_vertex[3], quarter, 1e-12);
  EXPECT_NEAR(one.per_vertex[4], 0.0, 1e-12);
  EXPECT_NEAR(one.global, 7 * kPi * kPi / 144, 1e-12);
  // Two rings: A reaches BD in its 2-ring, so its roughness is (0 + π²/16) / 2.
  Roughness two = dihedral_roughness(folded_strip(), {2}, progress);
  EXPECT_NEAR(two.per_vertex[0], quarter / 2, 1e-12);
  EXPECT_NEAR(two.per_vertex[1], quarter, 1e-12);
}

TEST(Wpm, SmoothingRoughnessMatchesHandComputation) {
  // Open pyramid, apex (0,0,h), base held (boundary). One λ|μ pair moves the apex
  // to the neighbours' centroid's height 0 by h → h(1−λ) → h(1−λ)(1−μ), straight
  // down along the smoothed normal; the apex is the only interior vertex.
  const double h = 0.8, lambda = 0.6307, mu = -0.6732;
  Progress progress;
  Roughness r = smoothing_roughness(open_pyramid(0, 0, h), {lambda, mu, 1}, progress);
  const double expected = h * (1 - (1 - lambda) * (1 - mu));
  EXPECT_NEAR(r.per_vertex[0], expected, 1e-12);
  EXPECT_EQ(r.per_vertex[1], 0.0);
  EXPECT_NEAR(r.global, expected, 1e-12);
}

TEST(Wpm, ScoreMatchesFormula) {
  const double k = 1e-4;
  EXPECT_NEAR(wpm_score(2, 3, k, RoughnessChange::Absolute), std::log(0.5 + k) - std::log(k), 1e-12);
  EXPECT_NEAR(wpm_score(2, 1, k, RoughnessChange::Absolute), std::log(0.5 + k) - std::log(k), 1e-12);
  EXPECT_NEAR(wpm_score(2, 3, 0.01, RoughnessChange::Increase), std::log(0.51) - std::log(0.01), 1e-12);
  EXPECT_EQ(wpm_score(2, 1, k, RoughnessChange::Increase), 0.0);
  EXPECT_EQ(wpm_score(0, 0, k, RoughnessChange::Absolute), 0.0);
  EXPECT_THROW(wpm_score(0, 1, k, RoughnessChange::Absolute), PreconditionError);
  EXPECT_THROW(wpm_score(1, 2, 0, RoughnessChange::Absolute), ParameterError);
}

TEST(Wpm, GrowsWithNoiseAmplitude) {
  const double diagonal = bbox_diagonal(bunny());
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing})
    for (auto change : {RoughnessChange::Absolute, RoughnessChange::Increase}) {
      double previous = 0;
      for (double amplitude : {0.0005, 0.001, 0.002, 0.004}) {
        WpmResult r = wpm(bunny(), with_noise(bunny(), amplitude * diagonal, 5), kind, change);
        EXPECT_GT(r.relative_change, 0.0);
        EXPECT_GT(r.score, previous) << "amplitude " << amplitude;
        previous = r.score;
      }
    }
}

TEST(Wpm, SmoothingLowersRoughnessAndScoresGrowWithStrength) {
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing}) {
    double previous = 0;
    for (double factor : {0.1, 0.3, 0.5}) {
      WpmResult r = wpm(bunny(), smoothed(bunny(), factor), kind);
      EXPECT_LT(r.relative_change, 0.0);
      EXPECT_GT(r.score, previous) << "factor " << factor;
      previous = r.score;
      EXPECT_EQ(wpm(bunny(), smoothed(bunny(), factor), kind, RoughnessChange::Increase).score, 0.0);
    }
  }
}

TEST(Wpm, ComparesMeshesOfDifferentConnectivity) {
  const Mesh cow = test::data_mesh("cow.off");
  const Mesh simplified = test::data_mesh("cow_simp.off");
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing}) {
    WpmResult r = wpm(cow, simplified, kind);
    EXPECT_TRUE(std::isfinite(r.score));
    EXPECT_GT(r.score, 0.0);
    EXPECT_TRUE(r.difference_map.empty());
    EXPECT_EQ(r.reference_map.size(), cow.number_of_vertices());
    EXPECT_EQ(r.distorted_map.size(), simplified.number_of_vertices());
  }
}

TEST(Wpm, InvariantToSimilarityTransforms) {
  const Mesh noisy = with_noise(bunny(), 0.002 * bbox_diagonal(bunny()), 9);
  const Vector t(10, -4, 3);
  // Dihedral angles have no size: moving and scaling the distorted mesh alone changes nothing.
  const double dihedral = wpm(bunny(), noisy, RoughnessKind::Dihedral).score;
  EXPECT_NEAR(wpm(bunny(), transformed(noisy, 2, t), RoughnessKind::Dihedral).score, dihedral, 1e-9 * dihedral);
  // The smoothing roughness is a length: the same similarity applied to both.
  const double smoothing = wpm(bunny(), noisy, RoughnessKind::Smoothing).score;
  EXPECT_NEAR(wpm(transformed(bunny(), 2, t), transformed(noisy, 2, t), RoughnessKind::Smoothing).score, smoothing,
              1e-9 * smoothing);
}

TEST(Wpm, RefusesBadInput) {
  Mesh quad;
  Vertex a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0));
  Vertex c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing}) {
    EXPECT_THROW(wpm(quad, quad, kind), PreconditionError);
    // A flat reference has no roughness to compare a rough copy with.
    const Mesh flat = test::grid(8);
    EXPECT_THROW(wpm(flat, with_noise(flat, 0.01, 1), kind), PreconditionError);
    EXPECT_EQ(wpm(flat, flat, kind).score, 0.0);
  }
  Progress progress;
  EXPECT_THROW(dihedral_roughness(bunny(), {0}, progress), ParameterError);
  EXPECT_THROW(smoothing_roughness(bunny(), {0.6307, -0.6732, 0}, progress), ParameterError);
  // A mesh whose vertices all lie on its boundary: the smoothing moves none of them.
  Mesh triangle;
  triangle.add_face(triangle.add_vertex(Point(0, 0, 0)), triangle.add_vertex(Point(1, 0, 0)),
                    triangle.add_vertex(Point(0, 1, 0)));
  try {
    smoothing_roughness(triangle, {0.6307, -0.6732, 5}, progress);
    ADD_FAILURE() << "a mesh without interior vertices was measured";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("needs interior vertices"), std::string::npos) << e.what();
  }
}

TEST(Wpm, SameResultOnOneThread) {
  const Mesh noisy = with_noise(bunny(), 0.002, 4);
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing}) {
    const WpmResult parallel = wpm(bunny(), noisy, kind);
    tbb::global_control one_thread(tbb::global_control::max_allowed_parallelism, 1);
    const WpmResult sequential = wpm(bunny(), noisy, kind);
    EXPECT_EQ(parallel.score, sequential.score);
    EXPECT_EQ(parallel.distorted_map, sequential.distorted_map);
  }
}

TEST(Wpm, CancellationThrows) {
  for (auto kind : {RoughnessKind::Dihedral, RoughnessKind::Smoothing}) {
    Progress progress;
    progress.request_cancel();
    WpmParams params;
    params.kind = kind;
    EXPECT_THROW(compute_3dwpm(bunny(), bunny(), params, progress), Cancelled);
  }
}

// Golden values for bunny2503 against its MEPP Laplacian-smoothed copies (10
// iterations), so that any change to the numbers shows. They are regression pins;
// the values computed independently from the papers' formulas are pinned in
// tests/python/test_pinned_gl_3dwpm.py.
TEST(Golden, BunnyAgainstLaplacianSmoothing) {
  struct Expected {
    double factor, gl1, gl2, gl1_rms, gl2_rms, wpm1, wpm1_change, wpm2, wpm2_change;
  };
  const Expected table[] = {
      {0.1, 1.640559727e-05, 1.24144171e-05, 0.0008207718838, 0.0006210931759, 8.250631352, -0.382904, 8.317582643,
       -0.409425},
      {0.3, 2.995285081e-05, 1.998311276e-05, 0.001498540856, 0.0009997549519, 8.41478668, -0.451231, 8.785405399,
       -0.653712},
      {0.5, 3.819421857e-05, 2.31384369e-05, 0.001910856412, 0.00115761579, 8.686394368, -0.592079, 8.855295234,
       -0.701042},
  };
  // The table holds 10 significant digits (6 for the relative changes).
  auto near = [](double actual, double expected, double digits) {
    EXPECT_NEAR(actual, expected, std::abs(expected) * 0.6 * std::pow(10.0, 1 - digits)) << expected;
  };
  for (const Expected& e : table) {
    SCOPED_TRACE(e.factor);
    const Mesh distorted = smoothed(bunny(), e.factor);
    near(gl(bunny(), distorted, kGl1Alpha).gl, e.gl1, 10);
    near(gl(bunny(), distorted, kGl2Alpha).gl, e.gl2, 10);
    near(gl(bunny(), distorted, kGl1Alpha, LaplacianWeights::Geometric, GlNormalisation::Rms).gl, e.gl1_rms, 10);
    near(gl(bunny(), distorted, kGl2Alpha, LaplacianWeights::Geometric, GlNormalisation::Rms).gl, e.gl2_rms, 10);
    const WpmResult w1 = wpm(bunny(), distorted, RoughnessKind::Dihedral);
    const WpmResult w2 = wpm(bunny(), distorted, RoughnessKind::Smoothing);
    near(w1.score, e.wpm1, 10);
    near(w1.relative_change, e.wpm1_change, 6);
    near(w2.score, e.wpm2, 10);
    near(w2.relative_change, e.wpm2_change, 6);
  }
}

}  // namespace
}  // namespace meshqa
