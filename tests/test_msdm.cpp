// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include "curvature.h"
#include "exp_lanes.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "msdm.h"
#include "msdm2.h"
#include "nested_windows.h"
#include "principal_lanes.h"
#include "rank_pairing.h"
#include "smoothing.h"
#include "sphere_walk.h"
#include "surface_graph.h"
#include "test_meshes.h"
#include "window_walk.h"

namespace meshqa {
namespace {

// MEPP2's msdm2 filter (3 scales, distorted → reference), reference-values.md.
constexpr double kMepp2Cow = 0.51294271678;
constexpr double kMepp2ArmadilloF03 = 0.54115195850;

// Open cylinder of radius r around the z axis, rings of `around` vertices, each ring
// turned by half a step so that the triangles are equilateral.
Mesh cylinder(double r, int around, int rings) {
  const double step = 2 * M_PI * r / around;
  const double rise = step * std::sqrt(3.0) / 2;
  Mesh mesh;
  for (int j = 0; j <= rings; ++j)
    for (int i = 0; i < around; ++i) {
      const double a = 2 * M_PI * (i + 0.5 * (j % 2)) / around;
      mesh.add_vertex(Point(r * std::cos(a), r * std::sin(a), rise * j));
    }
  auto at = [around](int i, int j) { return Vertex(static_cast<Mesh::size_type>(j * around + (i % around))); };
  for (int j = 0; j < rings; ++j)
    for (int i = 0; i < around; ++i) {
      if (j % 2 == 0) {
        mesh.add_face(at(i, j), at(i + 1, j), at(i, j + 1));
        mesh.add_face(at(i + 1, j), at(i + 1, j + 1), at(i, j + 1));
      } else {
        mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
        mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
    }
  return mesh;
}

// MEPP's pairing as a plain scan upwards through the clipped rank window.
std::vector<std::uint32_t> pair_by_scan(const SamplePoints& from, const SamplePoints& to) {
  const std::size_t gap = from.size() > to.size() ? from.size() - to.size() : to.size() - from.size();
  const std::size_t last = to.size() - 1;
  std::vector<std::uint32_t> pair;
  for (std::size_t i = 0; i < from.size(); ++i) {
    const std::size_t lo = std::min(i > 2 * gap ? i - 2 * gap : 0, last), hi = std::min(i + 2 * gap, last);
    std::size_t best = lo;
    double best_d2 = 0;
    for (std::size_t j = lo; j <= hi; ++j) {
      const double dx = to.x[j] - from.x[i], dy = to.y[j] - from.y[i], dz = to.z[j] - from.z[i];
      const double d2 = dx * dx + dy * dy + dz * dz;
      if (j == lo || d2 < best_d2) best_d2 = d2, best = j;
    }
    pair.push_back(static_cast<std::uint32_t>(best));
  }
  return pair;
}

// Points on a coarse grid, so that equal distances (ties) are common.
SamplePoints grid_points(std::size_t n, std::mt19937& random, double scale = 1) {
  std::uniform_int_distribution<int> cell(0, 3);
  SamplePoints p;
  for (std::size_t i = 0; i < n; ++i) {
    p.x.push_back(scale * cell(random));
    p.y.push_back(scale * cell(random));
    p.z.push_back(scale * cell(random));
  }
  return p;
}

Mesh smoothed(const Mesh& mesh, double factor) {
  Progress progress;
  return laplacian_smooth(mesh, {factor, 10, false, true}, progress);
}

Mesh transformed(const Mesh& mesh, double scale, const Vector& shift) {
  Mesh out = mesh;
  for (Vertex v : out.vertices()) out.point(v) = Point(CGAL::ORIGIN + (out.point(v) - CGAL::ORIGIN) * scale + shift);
  return out;
}

double msdm2(const Mesh& reference, const Mesh& distorted, Msdm2Direction direction = {},
             Msdm2Ties ties = Msdm2Ties::Geometric) {
  Progress progress;
  Msdm2Params params;
  params.direction = direction;
  params.ties = ties;
  return compute_msdm2(reference, distorted, params, progress).value;
}

double msdm(const Mesh& reference, const Mesh& distorted) {
  Progress progress;
  return compute_msdm(reference, distorted, {}, progress).value;
}

double dot(const std::array<double, 3>& a, const Point& b) { return a[0] * b.x() + a[1] * b.y() + a[2] * b.z(); }

// ---------------------------------------------------------------- curvature

TEST(Curvature, FineSphereHasInverseRadius) {
  const double radius = 2.0;
  const Mesh sphere = test::sphere(7, radius);
  const SurfaceGraph graph = make_surface_graph(sphere);
  WalkBuffers buffers;
  for (std::uint32_t v = 0; v < graph.vertex_count(); v += 97) {
    const PrincipalCurvature k = principal_curvature(curvature_tensor(graph, v, 0.3, EdgeRule::Complete, buffers));
    EXPECT_NEAR(k.kmin, 1 / radius, 0.01 / radius) << "vertex " << v;
    EXPECT_NEAR(k.kmax, 1 / radius, 0.01 / radius) << "vertex " << v;
    // Both principal directions are tangent to the sphere.
    const Point& p = sphere.point(Vertex(graph.mesh_index[v]));
    EXPECT_LT(std::abs(dot(k.dir_min, p)) / radius, 0.05);
    EXPECT_LT(std::abs(dot(k.dir_max, p)) / radius, 0.05);
  }
}

TEST(Curvature, PlaneHasZeroCurvature) {
  const SurfaceGraph graph = make_surface_graph(test::grid(30, 3.0, 0.5));
  Progress progress;
  for (EdgeRule rule : {EdgeRule::Complete, EdgeRule::MeppOutward}) {
    for (const PrincipalCurvature& k : principal_curvatures(graph, 0.35, rule, progress)) {
      EXPECT_EQ(k.kmin, 0.0);
      EXPECT_EQ(k.kmax, 0.0);
    }
    for (double c : mean_absolute_curvature(graph, 0.35, rule, progress)) EXPECT_EQ(c, 0.0);
  }
}

TEST(Curvature, CylinderAwayFromTheRims) {
  const double r = 1.0, ball = 0.25;
  const Mesh tube = cylinder(r, 120, 130);  // about 6.8 long
  const SurfaceGraph graph = make_surface_graph(tube);
  Progress progress;
  const std::vector<PrincipalCurvature> k = principal_curvatures(graph, ball, EdgeRule::Complete, progress);
  int checked = 0;
  for (std::uint32_t v = 0; v < graph.vertex_count(); ++v) {
    const double z = graph.position(v)[2];
    if (z < 1.5 || z > 5.0) continue;  // the rims cut the ball short
    ++checked;
    EXPECT_NEAR(k[v].kmax, 1 / r, 0.01 / r);
    EXPECT_NEAR(k[v].kmin, 0.0, 0.01 / r);
    // The bending is around the axis; along it the surface is straight.
    EXPECT_GT(std::abs(k[v].dir_min[2]), 0.99);
    EXPECT_LT(std::abs(k[v].dir_max[2]), 0.05);
  }
  EXPECT_GT(checked, 1000);
}

TEST(Curvature, MeppEdgeRuleReadsLowOnASphere) {
  // MEPP skips the edges roughly tangent to the sphere around the centre; MSDM and
  // MSDM2 are defined with that estimate, which is known to read 10-20 % low.
  const SurfaceGraph graph = make_surface_graph(test::sphere(5, 1.0));
  Progress progress;
  for (double c : mean_absolute_curvature(graph, 0.15, EdgeRule::MeppOutward, progress)) {
    EXPECT_GT(c, 0.7);
    EXPECT_LT(c, 0.97);
  }
}

TEST(Curvature, MeanAbsoluteMatchesThePrincipalCurvatures) {
  const SurfaceGraph graph = make_surface_graph(test::data_mesh("bunny2503.off"));
  Progress progress;
  const double radius = 0.004;
  const auto principal = principal_curvatures(graph, radius, EdgeRule::MeppOutward, progress);
  const auto mean = mean_absolute_curvature(graph, radius, EdgeRule::MeppOutward, progress);
  for (std::size_t v = 0; v < mean.size(); ++v) {
    const double expected = (std::abs(principal[v].kmin) + std::abs(principal[v].kmax)) / 2;
    EXPECT_NEAR(mean[v], expected, 1e-12 * (1 + expected)) << "vertex " << v;
  }
}

// Q diag(l) Qᵀ for a random rotation Q, as the six entries xx, xy, xz, yy, yz, zz.
std::array<double, 6> rotated_diagonal(const std::array<double, 3>& l, std::mt19937& random) {
  std::normal_distribution<double> normal;
  double q[4] = {normal(random), normal(random), normal(random), normal(random)};
  const double norm = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (double& c : q) c /= norm;
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double m[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)},
                          {2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)},
                          {2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)}};
  auto entry = [&](int i, int j) {
    return m[i][0] * l[0] * m[j][0] + m[i][1] * l[1] * m[j][1] + m[i][2] * l[2] * m[j][2];
  };
  return {entry(0, 0), entry(0, 1), entry(0, 2), entry(1, 1), entry(1, 2), entry(2, 2)};
}

// (|λa| + |λb|) / 2 of the two eigenvalues of largest magnitude.
double two_largest_magnitudes(std::array<double, 3> l) {
  for (double& v : l) v = std::abs(v);
  std::sort(l.begin(), l.end());
  return (l[1] + l[2]) / 2;
}

TEST(PrincipalLanes, KnownEigenvaluesIncludingNearDoubleRoots) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<std::array<double, 3>> spectra = {
      {1, 1, 1},  {0, 0, 0},           {2, 0, 0},          {-3, 1, 1},         {1, 1, 0},        {1, -1, 0},
      {5, 5, -5}, {1e-150, 2e-150, 0}, {1e150, -1e149, 0}, {1, 1 + 1e-9, 0.3}, {1, 1 + 1e-12, 0}};
  for (int i = 0; i < 500; ++i) spectra.push_back({uniform(random), uniform(random), uniform(random)});
  for (int i = 0; i < 200; ++i) {  // two eigenvalues a hair apart, as at umbilics and along creases
    const double a = uniform(random), gap = std::pow(10.0, -4 - i % 10);
    spectra.push_back({a, a * (1 + gap), uniform(random) * 0.01});
  }
  for (const auto& l : spectra) {
    const auto t = rotated_diagonal(l, random);
    const double scale = std::max({std::abs(l[0]), std::abs(l[1]), std::abs(l[2])});
    EXPECT_NEAR(mean_absolute_principal(t[0], t[1], t[2], t[3], t[4], t[5]), two_largest_magnitudes(l), 4e-15 * scale)
        << l[0] << " " << l[1] << " " << l[2];
  }
}

TEST(PrincipalLanes, LanesGiveTheScalarBits) {
  std::mt19937 random(11);
  std::uniform_real_distribution<double> uniform(-1, 1);
  std::vector<std::array<double, 6>> tensors;
  for (int i = 0; i < 2000; ++i) {
    const double a = uniform(random);
    const std::array<double, 3> l = i % 4 == 0   ? std::array<double, 3>{a, a, uniform(random)}
                                    : i % 4 == 1 ? std::array<double, 3>{a, a * (1 + 1e-10), 0}
                                                 : std::array<double, 3>{a, uniform(random), uniform(random)};
    tensors.push_back(i % 4 == 3 ? std::array<double, 6>{a, uniform(random), uniform(random), uniform(random),
                                                         uniform(random), uniform(random)}
                                 : rotated_diagonal(l, random));
  }
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  for (const auto& t : {std::array<double, 6>{2, 0, 0, 2, 0, 2},
                        {0, 0, 0, 0, 0, 0},
                        {1, 0, 0, 0, 0, 0},
                        {nan, 0, 0, 1, 0, 1},
                        {1, inf, 0, 1, 0, 1},
                        {-0.0, 0, 0, -0.0, 0, 0},
                        {1e-300, 0, 1e-300, 0, 0, 0}})
    tensors.push_back(t);
  std::vector<double> entry[6];
  for (const auto& t : tensors)
    for (int k = 0; k < 6; ++k) entry[k].push_back(t[k]);
  const SymmetricTensors all{entry[0].data(), entry[1].data(), entry[2].data(), entry[3].data(),
                             entry[4].data(), entry[5].data(), tensors.size()};
  std::vector<double> widest(tensors.size()), scalar(tensors.size());
  mean_absolute_principals(all, widest.data(), PrincipalKernel::Widest);
  mean_absolute_principals(all, scalar.data(), PrincipalKernel::Scalar);
  for (std::size_t i = 0; i < tensors.size(); ++i) {
    const auto& t = tensors[i];
    const double one = mean_absolute_principal(t[0], t[1], t[2], t[3], t[4], t[5]);
    EXPECT_EQ(std::memcmp(&one, &scalar[i], sizeof(double)), 0) << "tensor " << i;
    if (std::isnan(scalar[i]))
      EXPECT_TRUE(std::isnan(widest[i])) << "tensor " << i;
    else
      EXPECT_EQ(std::memcmp(&widest[i], &scalar[i], sizeof(double)), 0)
          << "tensor " << i << ": " << widest[i] << " vs " << scalar[i];
  }
}

TEST(Curvature, SameResultWithOneThread) {
  const SurfaceGraph graph = make_surface_graph(test::data_mesh("bunny2503.off"));
  Progress progress;
  const auto parallel = mean_absolute_curvature(graph, 0.005, EdgeRule::MeppOutward, progress);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(parallel, mean_absolute_curvature(graph, 0.005, EdgeRule::MeppOutward, progress));
}

TEST(Curvature, SeveralRadiiInOneWalkMatchOneWalkPerRadius) {
  const SurfaceGraph graph = make_surface_graph(test::data_mesh("bunny2503.off"));
  Progress progress;
  const std::vector<double> radii = {0.003, 0.0045, 0.006, 0.012};
  for (EdgeRule rule : {EdgeRule::MeppOutward, EdgeRule::Complete}) {
    const auto together = mean_absolute_curvatures(graph, radii, rule, progress);
    ASSERT_EQ(together.size(), radii.size());
    for (std::size_t k = 0; k < radii.size(); ++k) {
      const auto alone = mean_absolute_curvature(graph, radii[k], rule, progress);
      ASSERT_EQ(together[k].size(), alone.size());
      for (std::size_t v = 0; v < alone.size(); ++v)
        ASSERT_NEAR(together[k][v], alone[v], 1e-12 * (1 + alone[v])) << "radius " << radii[k] << ", vertex " << v;
    }
  }
  EXPECT_THROW(mean_absolute_curvatures(graph, {0.006, 0.003}, EdgeRule::Complete, progress), ParameterError);
  EXPECT_THROW(mean_absolute_curvatures(graph, {}, EdgeRule::Complete, progress), ParameterError);
  EXPECT_THROW(mean_absolute_curvatures(graph, {0.003, NAN}, EdgeRule::Complete, progress), ParameterError);
}

TEST(Curvature, RefusesABadRadius) {
  const SurfaceGraph graph = make_surface_graph(test::grid(4));
  Progress progress;
  EXPECT_THROW(principal_curvatures(graph, 0.0, EdgeRule::Complete, progress), ParameterError);
  EXPECT_THROW(mean_absolute_curvature(graph, -1.0, EdgeRule::Complete, progress), ParameterError);
  EXPECT_THROW(mean_absolute_curvature(graph, NAN, EdgeRule::Complete, progress), ParameterError);
}

// ---------------------------------------------------------------- walk

TEST(SphereWalk, CompleteRuleReachesExactlyTheConnectedVerticesInside) {
  const SurfaceGraph graph = make_surface_graph(test::grid(20, 1.0));
  WalkBuffers buffers;
  for (std::uint32_t centre : {0u, 17u, 220u}) {
    const double* o = graph.position(centre);
    std::vector<bool> reached(graph.vertex_count(), false);
    reached[centre] = true;
    int clipped = 0;
    walk_ball(graph, centre, 0.23, EdgeRule::Complete, buffers, [&](const WalkedEdge& e) {
      if (e.first_visit) reached[e.to] = true;
      if (!e.reached) {
        ++clipped;
        // The clipped point lies on the sphere.
        const double* p = graph.position(e.from);
        const double x[3] = {p[0] + e.fraction * e.edge[0] - o[0], p[1] + e.fraction * e.edge[1] - o[1],
                             p[2] + e.fraction * e.edge[2] - o[2]};
        EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 0.23, 1e-12);
      }
    });
    EXPECT_GT(clipped, 0);
    for (std::uint32_t v = 0; v < graph.vertex_count(); ++v) {
      const double* p = graph.position(v);
      const double d = std::hypot(p[0] - o[0], p[1] - o[1]);
      EXPECT_EQ(reached[v], d <= 0.23) << "vertex " << v;
    }
  }
}

TEST(SphereWalk, NestedWalkMatchesOneWalkPerBall) {
  const SurfaceGraph graph = make_surface_graph(test::data_mesh("bunny2503.off"));
  const double radii[3] = {0.004, 0.006, 0.011};
  WalkBuffers single;
  NestedWalkBuffers nested;
  for (std::uint32_t centre = 0; centre < graph.vertex_count(); centre += 53) {
    std::vector<int> vertices(3, 0), clipped(3, 0), nested_vertices(3, 0), nested_clipped(3, 0);
    for (int k = 0; k < 3; ++k)
      walk_ball(graph, centre, radii[k], EdgeRule::MeppOutward, single, [&](const WalkedEdge& e) {
        vertices[k] += e.first_visit;
        clipped[k] += !e.reached;
      });
    walk_nested_balls(
        graph, centre, radii, 3, EdgeRule::MeppOutward, nested,
        [&](std::uint32_t v, int level) {
          for (int k = level; k < 3; ++k) nested_vertices[k] += v != centre;
        },
        [&](const NestedEdge& e) {
          for (int k = e.from_ball; k < e.to_ball; ++k) ++nested_clipped[k];
        });
    EXPECT_EQ(vertices, nested_vertices) << "centre " << centre;
    EXPECT_EQ(clipped, nested_clipped) << "centre " << centre;
  }
}

TEST(SurfaceGraph, NumberingIsAPermutationWithTheMeshAdjacency) {
  const Mesh mesh = test::data_mesh("cow_simp.off");
  const SurfaceGraph graph = make_surface_graph(mesh);
  ASSERT_EQ(graph.vertex_count(), mesh.number_of_vertices());
  for (std::uint32_t v = 0; v < graph.vertex_count(); ++v) {
    EXPECT_EQ(graph.graph_index[graph.mesh_index[v]], v);
    const Vertex h(graph.mesh_index[v]);
    const Point& p = mesh.point(h);
    EXPECT_EQ(graph.position(v)[0], p.x());
    EXPECT_EQ(graph.first[v + 1] - graph.first[v], mesh.degree(h));
  }
}

// ---------------------------------------------------------------- MSDM2

TEST(Msdm2, MatchesMepp2OnTheCowPair) {
  const Mesh cow = test::data_mesh("cow.off"), simple = test::data_mesh("cow_simp.off");
  EXPECT_NEAR(msdm2(cow, simple), kMepp2Cow, 1e-9);
  EXPECT_NEAR(msdm2(cow, simple, Msdm2Direction::DistortedToReference, Msdm2Ties::Mepp2), kMepp2Cow, 1e-9);
}

TEST(Msdm2, MatchesMepp2OnArmadilloSmoothedAt03) {
  const Mesh reference = test::data_mesh("armadillo.off"), smooth = test::data_mesh("armadillo_lap_f0.3_i10.off");
  // With MEPP2's choice among faces tied for the closest point: MEPP2's value.
  EXPECT_NEAR(msdm2(reference, smooth, Msdm2Direction::DistortedToReference, Msdm2Ties::Mepp2), kMepp2ArmadilloF03,
              1e-9);
  // The geometric choice differs at the level by which MEPP2's own value moves when
  // the meshes are translated (measured 3.6e-5 here).
  EXPECT_NEAR(msdm2(reference, smooth), kMepp2ArmadilloF03, 1e-4);
}

// Exactly 0: every vertex matches itself (the closest-point search returns the
// corner itself, not a rounded copy of it).
TEST(Msdm2, IdenticalMeshesGiveZero) {
  for (const char* name : {"cow.off", "bunny2503.off", "armadillo.off"}) {
    const Mesh mesh = test::data_mesh(name);
    for (Msdm2Direction d :
         {Msdm2Direction::DistortedToReference, Msdm2Direction::ReferenceToDistorted, Msdm2Direction::Symmetric})
      EXPECT_EQ(msdm2(mesh, mesh, d), 0.0) << name;
  }
}

// A sphere of radius 1 and one of radius 1/2 outside it, touching it at a vertex that
// both have: two vertices at one point, with different curvatures.
Mesh touching_spheres() {
  const Mesh big = test::sphere(3, 1.0), small = test::sphere(3, 0.5);
  const Point touch = big.point(Vertex(0));
  const Point far = small.point(Vertex(3));  // antipodal to vertex 0 on a sphere
  Mesh mesh = big;
  std::vector<Vertex> added;
  for (Vertex v : small.vertices()) {
    const Point& q = small.point(v);
    added.push_back(mesh.add_vertex(
        v == Vertex(3) ? touch
                       : Point(q.x() - far.x() + touch.x(), q.y() - far.y() + touch.y(), q.z() - far.z() + touch.z())));
  }
  for (Face f : small.faces()) {
    std::vector<Vertex> corners;
    for (Vertex v : small.vertices_around_face(small.halfedge(f))) corners.push_back(added[v.idx()]);
    mesh.add_face(corners);
  }
  return mesh;
}

TEST(Msdm2, CoincidentVerticesReadTheirOwnCurvature) {
  const Mesh mesh = touching_spheres();
  ASSERT_EQ(mesh.point(Vertex(0)),
            mesh.point(Vertex(static_cast<std::uint32_t>(test::sphere(3).number_of_vertices() + 3))));
  for (Msdm2Direction d :
       {Msdm2Direction::DistortedToReference, Msdm2Direction::ReferenceToDistorted, Msdm2Direction::Symmetric})
    EXPECT_EQ(msdm2(mesh, mesh, d), 0.0);
}

TEST(Msdm2, GrowsWithSmoothingStrength) {
  for (const char* name : {"bunny2503.off", "armadillo.off"}) {
    const Mesh reference = test::data_mesh(name);
    double previous = 0;
    for (double factor : {0.1, 0.3, 0.5}) {
      const double value = msdm2(reference, smoothed(reference, factor));
      EXPECT_GT(value, previous) << name << " f " << factor;
      EXPECT_LT(value, 1.0);
      previous = value;
    }
  }
}

TEST(Msdm2, InvariantToScaleAndTranslation) {
  const Mesh cow = test::data_mesh("cow.off"), simple = test::data_mesh("cow_simp.off");
  const Vector shift(12.5, -3.25, 40.0);
  for (double scale : {0.001, 3.7, 250.0}) {
    const Mesh a = transformed(cow, scale, shift), b = transformed(simple, scale, shift);
    EXPECT_NEAR(msdm2(a, b), kMepp2Cow, 1e-9) << "scale " << scale;
    EXPECT_NEAR(msdm2(a, b, Msdm2Direction::Symmetric), msdm2(cow, simple, Msdm2Direction::Symmetric), 1e-9);
  }
}

TEST(Msdm2, DirectionsAndSymmetricAverage) {
  const Mesh cow = test::data_mesh("cow.off"), simple = test::data_mesh("cow_simp.off");
  Progress progress;
  Msdm2Params params;
  params.direction = Msdm2Direction::Symmetric;
  const Msdm2Result both = compute_msdm2(cow, simple, params, progress);
  const double forward = msdm2(cow, simple), backward = msdm2(cow, simple, Msdm2Direction::ReferenceToDistorted);
  EXPECT_EQ(both.distorted_to_reference, forward);
  EXPECT_EQ(both.reference_to_distorted, backward);
  EXPECT_DOUBLE_EQ(both.value, (forward + backward) / 2);
  // Reference-to-distorted is the default direction with the meshes swapped.
  EXPECT_EQ(backward, msdm2(simple, cow));
  EXPECT_NE(forward, backward);
  ASSERT_EQ(both.local_on_distorted.size(), simple.number_of_vertices());
  ASSERT_EQ(both.local_on_reference.size(), cow.number_of_vertices());
  for (double l : both.local_on_distorted) EXPECT_TRUE(l >= 0 && l < 1);
}

TEST(Msdm2, LocalMapPoolsToTheGlobalValue) {
  const Mesh cow = test::data_mesh("cow.off"), simple = test::data_mesh("cow_simp.off");
  Progress progress;
  const Msdm2Result r = compute_msdm2(cow, simple, {}, progress);
  EXPECT_TRUE(r.local_on_reference.empty());
  double cubes = 0;
  for (double l : r.local_on_distorted) cubes += l * l * l;
  EXPECT_NEAR(std::cbrt(cubes / r.local_on_distorted.size()), r.value, 1e-12);
}

TEST(Msdm2, SameResultWithOneThread) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh smooth = smoothed(bunny, 0.3);
  const double parallel = msdm2(bunny, smooth);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(parallel, msdm2(bunny, smooth));
}

TEST(Msdm2, CancellationStopsTheComputation) {
  Progress progress;
  progress.request_cancel();
  EXPECT_THROW(compute_msdm2(test::data_mesh("cow.off"), test::data_mesh("cow_simp.off"), {}, progress), Cancelled);
}

TEST(Msdm2, RefusesUnsuitableInput) {
  Progress progress;
  const Mesh cow = test::data_mesh("cow_simp.off");
  EXPECT_THROW(compute_msdm2(Mesh(), cow, {}, progress), PreconditionError);
  EXPECT_THROW(compute_msdm2(cow, transformed(cow, 0.0, Vector(1, 2, 3)), {}, progress), PreconditionError);
  Mesh quad;
  const Vertex a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0)),
               c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  EXPECT_THROW(compute_msdm2(cow, quad, {}, progress), PreconditionError);
  Msdm2Params scales;
  scales.scales = 0;
  EXPECT_THROW(compute_msdm2(cow, cow, scales, progress), ParameterError);
  scales.scales = 1000;
  EXPECT_THROW(compute_msdm2(cow, cow, scales, progress), ParameterError);
}

// ---------------------------------------------------------------- MSDM

TEST(Msdm, IdenticalMeshesGiveZero) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  EXPECT_EQ(msdm(bunny, bunny), 0.0);
}

TEST(Msdm, GrowsWithSmoothingStrength) {
  for (const char* name : {"bunny2503.off", "armadillo.off"}) {
    const Mesh reference = test::data_mesh(name);
    double previous = 0;
    for (double factor : {0.1, 0.3, 0.5}) {
      const double value = msdm(reference, smoothed(reference, factor));
      EXPECT_GT(value, previous) << name << " f " << factor;
      EXPECT_LT(value, 1.0);
      previous = value;
    }
  }
}

TEST(Msdm, InvariantToScaleAndTranslation) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh smooth = smoothed(bunny, 0.3);
  const double value = msdm(bunny, smooth);
  const Vector shift(-1.5, 7.0, 0.25);
  for (double scale : {0.01, 42.0})
    EXPECT_NEAR(msdm(transformed(bunny, scale, shift), transformed(smooth, scale, shift)), value, 1e-9);
}

TEST(Msdm, LocalMapPoolsToTheGlobalValue) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  Progress progress;
  const MsdmResult r = compute_msdm(bunny, smoothed(bunny, 0.3), {}, progress);
  ASSERT_EQ(r.local.size(), bunny.number_of_vertices());
  double cubes = 0;
  // MEPP pairs samples by rank, so the covariance is not bounded by σxσy and S can
  // exceed 1 in windows of few samples (bunny2503 is coarse: some hold 5); a local
  // value may then pass 1.
  for (double l : r.local) {
    EXPECT_TRUE(l >= 0 && std::isfinite(l)) << l;
    cubes += l * l * l;
  }
  EXPECT_LT(r.value, 1.0);
  EXPECT_NEAR(std::cbrt(cubes / r.local.size()), r.value, 1e-12);
}

TEST(Msdm, SameResultWithOneThread) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh smooth = smoothed(bunny, 0.3);
  const double parallel = msdm(bunny, smooth);
  tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
  EXPECT_EQ(parallel, msdm(bunny, smooth));
}

TEST(Msdm, RefusesDifferentConnectivityThatMsdm2Accepts) {
  const Mesh cow = test::data_mesh("cow.off"), simple = test::data_mesh("cow_simp.off");
  Progress progress;
  EXPECT_THROW(compute_msdm(cow, simple, {}, progress), PreconditionError);
  EXPECT_GT(msdm2(cow, simple), 0.0);
}

TEST(Msdm, CancellationStopsTheComputation) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  Progress progress;
  progress.request_cancel();
  EXPECT_THROW(compute_msdm(bunny, bunny, {}, progress), Cancelled);
}

// A disc around a vertex of `spokes` neighbours, with a second ring outside: the
// centre's edges fill several groups of vector lanes.
Mesh fan(int spokes) {
  Mesh mesh;
  const Vertex centre = mesh.add_vertex(Point(0, 0, 0));
  std::vector<Vertex> inner, outer;
  for (int i = 0; i < spokes; ++i) {
    const double a = 2 * M_PI * i / spokes, b = 2 * M_PI * (i + 0.5) / spokes;
    inner.push_back(mesh.add_vertex(Point(std::cos(a), std::sin(a), 0.1 * (i % 3))));
    outer.push_back(mesh.add_vertex(Point(2 * std::cos(b), 2 * std::sin(b), -0.2 * (i % 2))));
  }
  for (int i = 0; i < spokes; ++i) {
    const int j = (i + 1) % spokes;
    mesh.add_face(centre, inner[i], inner[j]);
    mesh.add_face(inner[i], outer[i], inner[j]);
    mesh.add_face(inner[j], outer[i], outer[j]);
  }
  return mesh;
}

void expect_same_samples(const WindowSamples& a, const WindowSamples& b, const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a.value[i], b.value[i]) << where << ", sample " << i;
    ASSERT_EQ(a.at.x[i], b.at.x[i]) << where << ", sample " << i;
    ASSERT_EQ(a.at.y[i], b.at.y[i]) << where << ", sample " << i;
    ASSERT_EQ(a.at.z[i], b.at.z[i]) << where << ", sample " << i;
  }
}

// Mesh pairs for the window walks: a closed mesh, one with a boundary, and one with
// a vertex of 21 neighbours.
std::vector<std::pair<Mesh, Mesh>> window_test_pairs() {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh open = cylinder(1.0, 24, 12);
  const Mesh disc = fan(21);
  return {{bunny, smoothed(bunny, 0.3)}, {open, smoothed(open, 0.5)}, {disc, smoothed(disc, 0.5)}};
}

// Where the processor has AVX-512 the windows are walked in its lanes; they must
// hold the plain walk's samples, in its order, to the bit (elsewhere both are the
// plain walk).
TEST(MsdmWindows, VectorWalkGivesThePlainWalksSamples) {
  for (const auto& [reference, distorted] : window_test_pairs()) {
    const auto [a, b] = make_surface_graphs(reference, distorted);
    Progress progress;
    const double extent = max_dimension(reference);
    const std::vector<double> fa = mean_absolute_curvature(a, 0.01 * extent, EdgeRule::MeppOutward, progress);
    const std::vector<double> fb = mean_absolute_curvature(b, 0.01 * extent, EdgeRule::MeppOutward, progress);
    WindowMesh wide_a(a), wide_b(b), plain_a(a, WindowMesh::Kernel::Scalar), plain_b(b, WindowMesh::Kernel::Scalar);
    EXPECT_FALSE(plain_a.vectorised());
    wide_a.set_field(fa), wide_b.set_field(fb), plain_a.set_field(fa), plain_b.set_field(fb);
    WindowWalker wide, plain;
    WindowSamples wa, wb, pa, pb;
    for (double radius : {0.015, 0.05, 0.4, 3.0})
      for (std::uint32_t v = 0; v < a.vertex_count(); ++v) {
        wide.collect(wide_a, wide_b, v, radius * extent, wa, wb);
        plain.collect(plain_a, plain_b, v, radius * extent, pa, pb);
        const std::string where = "radius " + std::to_string(radius) + ", vertex " + std::to_string(v);
        expect_same_samples(wa, pa, where + ", reference");
        expect_same_samples(wb, pb, where + ", distorted");
      }
  }
}

// MSDM's curvature of both meshes, walked two at a time in the vector lanes where
// the processor has them, is each mesh's own mean_absolute_curvature to the bit.
TEST(MsdmWindows, CurvatureOfBothMeshesMatchesEachMeshAlone) {
  for (const auto& [reference, distorted] : window_test_pairs()) {
    const auto [a, b] = make_surface_graphs(reference, distorted);
    const WindowMesh wide_a(a), wide_b(b);
    const double extent = max_dimension(reference);
    for (double radius : {0.005, 0.02, 0.3, 3.0}) {
      Progress progress;
      const auto [fa, fb] = mean_absolute_curvature_of_both(wide_a, wide_b, radius * extent, progress);
      const std::vector<double> alone_a = mean_absolute_curvature(a, radius * extent, EdgeRule::MeppOutward, progress);
      const std::vector<double> alone_b = mean_absolute_curvature(b, radius * extent, EdgeRule::MeppOutward, progress);
      ASSERT_EQ(fa.size(), alone_a.size());
      ASSERT_EQ(fb.size(), alone_b.size());
      EXPECT_EQ(0, std::memcmp(fa.data(), alone_a.data(), fa.size() * sizeof(double))) << "radius " << radius;
      EXPECT_EQ(0, std::memcmp(fb.data(), alone_b.data(), fb.size() * sizeof(double))) << "radius " << radius;
    }
  }
}

// Two vertices joined by two edges: the lanes would stack the neighbour twice.
SurfaceGraph two_vertices_joined_twice() {
  SurfaceGraph graph;
  graph.xyz = {0, 0, 0, 1, 0, 0};
  graph.first = {0, 2, 4};
  graph.neighbour = {1, 1, 0, 0};
  graph.tensor_weight = {0, 0, 0, 0};
  graph.mesh_index = graph.graph_index = {0, 1};
  return graph;
}

TEST(MsdmWindows, AVertexListingANeighbourTwiceIsWalkedByThePlainCode) {
  const SurfaceGraph graph = two_vertices_joined_twice();
  const std::vector<double> field = {1, 2};
  WindowMesh mesh(graph);
  EXPECT_FALSE(mesh.vectorised());
  mesh.set_field(field);
  WindowWalker walker;
  WindowSamples a, b;
  walker.collect(mesh, mesh, 0, 2.0, a, b);
  EXPECT_EQ(a.size(), 2u);  // the centre's two edges; the neighbour's point back inwards
}

// MSDM2's window inputs for a mesh pair numbered alike: the matched point of a
// vertex is the other mesh's vertex, and the fields are both meshes' curvature at
// each radius / 5 (as MSDM2 pairs them).
WindowFields msdm2_test_fields(const SurfaceGraph& walked, const SurfaceGraph& other,
                               const std::vector<double>& radii) {
  WindowFields fields(walked.vertex_count(), static_cast<int>(radii.size()));
  Progress progress;
  for (std::size_t k = 0; k < radii.size(); ++k) {
    const auto scale = static_cast<int>(k);
    const std::vector<double> own = mean_absolute_curvature(walked, radii[k] / 5, EdgeRule::MeppOutward, progress);
    const std::vector<double> matched = mean_absolute_curvature(other, radii[k] / 5, EdgeRule::MeppOutward, progress);
    for (std::uint32_t v = 0; v < walked.vertex_count(); ++v) {
      double* row = fields.row(v);
      for (int c = 0; c < 3; ++c) row[c] = other.position(v)[c];
      WindowFields::own(row, scale) = own[v], WindowFields::matched(row, scale) = matched[v];
    }
  }
  return fields;
}

void expect_same_windows(const std::vector<Msdm2Window>& a, const std::vector<Msdm2Window>& b,
                         const std::string& where) {
  ASSERT_EQ(a.size(), b.size()) << where;
  for (std::size_t k = 0; k < a.size(); ++k) {
    ASSERT_EQ(a[k].size(), b[k].size()) << where << ", window " << k;
    ASSERT_GT(a[k].size(), 0u) << where << ", window " << k;
    for (std::size_t i = 0; i < a[k].size(); ++i) {
      const std::string at = where + ", window " + std::to_string(k) + ", sample " + std::to_string(i);
      ASSERT_EQ(a[k].own[i], b[k].own[i]) << at;
      ASSERT_EQ(a[k].own_d2[i], b[k].own_d2[i]) << at;
      ASSERT_EQ(a[k].matched[i], b[k].matched[i]) << at;
      ASSERT_EQ(a[k].matched_d2[i], b[k].matched_d2[i]) << at;
    }
  }
}

// Where the processor has AVX-512, MSDM2's windows are walked in its lanes, two
// centres taking turns; they must hold the plain nested walk's samples, in its
// order, to the bit.
TEST(Msdm2Windows, VectorWalkGivesThePlainWalksSamples) {
  const std::vector<std::vector<double>> radius_sets = {
      {0.01, 0.015, 0.02}, {0.05}, {0.02, 0.1, 0.4, 3.0}, {0.01, 0.02, 0.03, 0.04, 0.05, 0.06, 0.07}};
  for (const auto& [reference, distorted] : window_test_pairs()) {
    const auto [walked, other] = make_surface_graphs(distorted, reference);
    const double extent = max_dimension(distorted);
    for (const std::vector<double>& set : radius_sets) {
      std::vector<double> radii;
      for (double r : set) radii.push_back(r * extent);
      const WindowFields fields = msdm2_test_fields(walked, other, radii);
      const WindowSource wide(walked, fields, radii), plain(walked, fields, radii, WindowSource::Kernel::Scalar);
      EXPECT_FALSE(plain.vectorised());
      NestedWindowWalker wide_walker, plain_walker;
      std::vector<Msdm2Window> first, second, alone, expected;
      const auto n = static_cast<std::uint32_t>(walked.vertex_count());
      for (std::uint32_t v = 0; v + 1 < n; v += 2) {
        const std::string where = std::to_string(set.size()) + " radii from " + std::to_string(set[0]) + ", vertex ";
        wide_walker.collect(wide, v, v + 1, first, second);
        plain_walker.collect(plain, v, expected);
        expect_same_windows(first, expected, where + std::to_string(v));
        plain_walker.collect(plain, v + 1, expected);
        expect_same_windows(second, expected, where + std::to_string(v + 1));
        wide_walker.collect(wide, v + 1, alone);
        expect_same_windows(alone, expected, where + std::to_string(v + 1) + " alone");
      }
    }
  }
}

TEST(Msdm2Windows, AVertexListingANeighbourTwiceIsWalkedByThePlainCode) {
  const SurfaceGraph graph = two_vertices_joined_twice();
  WindowFields fields(2, 1);
  const WindowSource source(graph, fields, {2.0});
  EXPECT_FALSE(source.vectorised());
  NestedWindowWalker walker;
  std::vector<Msdm2Window> windows;
  walker.collect(source, 0, windows);
  ASSERT_EQ(windows.size(), 1u);
  EXPECT_EQ(windows[0].size(), 2u);  // the centre and its neighbour, reached once
}

TEST(Msdm, RefusesBadParameters) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  Progress progress;
  MsdmParams p;
  p.window_radius = 0;
  EXPECT_THROW(compute_msdm(bunny, bunny, p, progress), ParameterError);
}

}  // namespace
}  // namespace meshqa

namespace meshqa {
namespace {

// pair_both gives each side's pairs as two scans would.
void expect_both_ways_as_scans(RankPairing::Kernel kernel, const SamplePoints& x, const SamplePoints& y) {
  std::vector<std::uint32_t> forth, back;
  RankPairing(kernel).pair_both(x, y, forth, back);
  EXPECT_EQ(forth, pair_by_scan(x, y)) << x.size() << " against " << y.size() << ", kernel "
                                       << static_cast<int>(kernel);
  EXPECT_EQ(back, pair_by_scan(y, x)) << y.size() << " against " << x.size() << " (both ways), kernel "
                                      << static_cast<int>(kernel);
}

TEST(MsdmPairing, MatchesAPlainScanForEveryWindowShape) {
  std::mt19937 random(7);
  std::vector<std::uint32_t> pair;
  // Equal sizes (g = 0), small and large gaps, `from` longer than `to` (queries
  // past the last rank), windows clipped at both ends, runs shorter than a vector
  // group, and odd gaps (4g + 1 steps leave five of a block of eight).
  const std::pair<std::size_t, std::size_t> sizes[] = {{1, 1},     {5, 5},     {40, 40},   {3, 9},    {9, 3},
                                                       {60, 50},   {50, 60},   {200, 17},  {17, 200}, {613, 597},
                                                       {101, 100}, {100, 103}, {405, 400}, {96, 103}};
  for (const auto& [from_size, to_size] : sizes)
    for (int round = 0; round < 5; ++round) {
      const SamplePoints from = grid_points(from_size, random), to = grid_points(to_size, random);
      for (auto kernel : {RankPairing::Kernel::Widest, RankPairing::Kernel::Avx, RankPairing::Kernel::Sse2,
                          RankPairing::Kernel::Scalar}) {
        RankPairing(kernel).pair(from, to, pair);
        EXPECT_EQ(pair, pair_by_scan(from, to))
            << from_size << " against " << to_size << ", kernel " << static_cast<int>(kernel);
        expect_both_ways_as_scans(kernel, from, to);
      }
    }
}

TEST(MsdmPairing, RunsOfDistancesBeyondTheDoubleRangeInsideAndAtTheEnds) {
  std::mt19937 random(13);
  std::vector<std::uint32_t> pair;
  // Runs of far samples put whole windows, or parts of them, at +∞, inside `to` and
  // at its ends; the sizes cover full vector groups, a remainder, and both longer sides.
  const std::pair<std::size_t, std::size_t> sizes[] = {{64, 64}, {64, 70}, {70, 64}, {333, 301}, {301, 333}};
  for (const auto& [from_size, to_size] : sizes) {
    SamplePoints from = grid_points(from_size, random), to = grid_points(to_size, random);
    for (std::size_t i = 20; i < 40; ++i) from.x[i] = 1e300;
    for (std::size_t i = 30; i < 45; ++i) to.x[i] = -1e300;
    for (std::size_t i = 0; i < 6; ++i) to.y[i] = to.y[to_size - 1 - i] = 1e300;
    for (auto kernel : {RankPairing::Kernel::Widest, RankPairing::Kernel::Avx, RankPairing::Kernel::Sse2,
                        RankPairing::Kernel::Scalar}) {
      RankPairing(kernel).pair(from, to, pair);
      EXPECT_EQ(pair, pair_by_scan(from, to))
          << from_size << " against " << to_size << ", kernel " << static_cast<int>(kernel);
      RankPairing(kernel).pair(to, from, pair);
      EXPECT_EQ(pair, pair_by_scan(to, from))
          << to_size << " against " << from_size << ", kernel " << static_cast<int>(kernel);
      expect_both_ways_as_scans(kernel, from, to);
      expect_both_ways_as_scans(kernel, to, from);
    }
  }
}

TEST(MsdmPairing, DistancesBeyondTheDoubleRangeStillPairWithinTheWindow) {
  std::mt19937 random(11);
  // Squared distances overflow to +∞: every candidate ties, and the lowest rank wins.
  const SamplePoints from = grid_points(70, random, 1e300), to = grid_points(50, random, -1e300);
  std::vector<std::uint32_t> pair;
  for (auto kernel : {RankPairing::Kernel::Widest, RankPairing::Kernel::Avx, RankPairing::Kernel::Sse2,
                      RankPairing::Kernel::Scalar}) {
    RankPairing(kernel).pair(from, to, pair);
    EXPECT_EQ(pair, pair_by_scan(from, to)) << "kernel " << static_cast<int>(kernel);
    expect_both_ways_as_scans(kernel, from, to);
  }
}

// Distance in units in the last place between two finite non-negative doubles (their
// bit patterns count up with their values, subnormals included).
std::int64_t ulps_apart(double a, double b) {
  std::int64_t ia, ib;
  std::memcpy(&ia, &a, sizeof a);
  std::memcpy(&ib, &b, sizeof b);
  return ia > ib ? ia - ib : ib - ia;
}

std::vector<double> exponents_to_try(std::mt19937& random) {
  std::vector<double> x;
  std::uniform_real_distribution<double> whole(-745.1, 709.7), weights(-4, 0), small(-1e-6, 1e-6);
  for (int i = 0; i < 100000; ++i) x.push_back(whole(random));
  for (int i = 0; i < 100000; ++i) x.push_back(weights(random));  // the windows' Gaussian weights
  for (int i = 0; i < 1000; ++i) x.push_back(small(random));
  for (double edge : {-745.13, -745.0, -708.4, -708.3, -1.0, 1.0, 0.5 * std::log(2.0), 709.0, 709.78})
    x.push_back(edge);
  return x;
}

TEST(ExpLanes, WithinTwoUnitsInTheLastPlaceOfLibm) {
  std::mt19937 random(5);
  const std::vector<double> x = exponents_to_try(random);
  std::vector<double> y(x.size());
  for (auto kernel : {ExpKernel::Widest, ExpKernel::Avx2, ExpKernel::Sse2, ExpKernel::Scalar}) {
    exp_lanes(x.data(), y.data(), x.size(), kernel);
    std::int64_t worst = 0;
    for (std::size_t i = 0; i < x.size(); ++i) worst = std::max(worst, ulps_apart(y[i], std::exp(x[i])));
    // libm's exp is within about half a unit of the exact value, and so is this one
    // on these values (1 measured).
    EXPECT_LE(worst, 1) << "kernel " << static_cast<int>(kernel);
  }
}

TEST(ExpLanes, SpecialValues) {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const std::vector<double> x = {0.0, -0.0, inf, -inf, nan, 710.0, 1e308, -746.0, -1e308, 709.78, -745.0};
  for (auto kernel : {ExpKernel::Widest, ExpKernel::Avx2, ExpKernel::Sse2, ExpKernel::Scalar}) {
    std::vector<double> y(x.size());
    exp_lanes(x.data(), y.data(), x.size(), kernel);
    EXPECT_EQ(y[0], 1.0);
    EXPECT_EQ(y[1], 1.0);
    EXPECT_EQ(y[2], inf);
    EXPECT_EQ(y[3], 0.0);
    EXPECT_TRUE(std::isnan(y[4]));
    EXPECT_EQ(y[5], inf);
    EXPECT_EQ(y[6], inf);
    EXPECT_EQ(y[7], 0.0);
    EXPECT_EQ(y[8], 0.0);
    EXPECT_TRUE(std::isfinite(y[9]) && y[9] > 1.7e308);
    EXPECT_GT(y[10], 0.0);  // a subnormal
    EXPECT_LT(y[10], 1e-323);
  }
}

TEST(ExpLanes, EveryKernelGivesTheSameBits) {
  std::mt19937 random(9);
  const std::vector<double> all = exponents_to_try(random);
  // Lengths that leave every possible tail after the vector groups, and in place.
  for (std::size_t n = 0; n < 40; ++n) {
    const std::vector<double> x(all.begin() + static_cast<std::ptrdiff_t>(1000 * n),
                                all.begin() + static_cast<std::ptrdiff_t>(1000 * n + n));
    std::vector<double> widest(n), avx2(n), sse2(n), scalar(x);
    exp_lanes(x.data(), widest.data(), n, ExpKernel::Widest);
    exp_lanes(x.data(), avx2.data(), n, ExpKernel::Avx2);
    exp_lanes(x.data(), sse2.data(), n, ExpKernel::Sse2);
    exp_lanes(scalar.data(), scalar.data(), n, ExpKernel::Scalar);
    EXPECT_EQ(0, std::memcmp(widest.data(), scalar.data(), n * sizeof(double))) << n;
    EXPECT_EQ(0, std::memcmp(avx2.data(), scalar.data(), n * sizeof(double))) << n;
    EXPECT_EQ(0, std::memcmp(sse2.data(), scalar.data(), n * sizeof(double))) << n;
  }
  std::vector<double> widest(all.size()), scalar(all.size());
  exp_lanes(all.data(), widest.data(), all.size(), ExpKernel::Widest);
  exp_lanes(all.data(), scalar.data(), all.size(), ExpKernel::Scalar);
  EXPECT_EQ(0, std::memcmp(widest.data(), scalar.data(), all.size() * sizeof(double)));
}

// The Gaussian weights in one pass (the exponents and the exponential in the same
// lanes) give the bits of the exponents' plain loop followed by the plain
// exponential, for every tail length.
TEST(ExpLanes, GaussianWeightsInOnePassGiveTheSameBits) {
  std::mt19937 random(13);
  std::uniform_real_distribution<double> coordinate(-3.0, 3.0);
  std::vector<double> x(70), y(70), z(70);
  for (std::size_t i = 0; i < x.size(); ++i)
    x[i] = coordinate(random), y[i] = coordinate(random), z[i] = coordinate(random);
  for (double scale : {0.5, 40.0, 1e5})
    for (std::size_t n = 0; n <= x.size(); ++n) {
      const GaussianPoints points{x.data(), y.data(), z.data(), n, {0.25, -1.0, 2.0}, scale};
      std::vector<double> fused(n), plain(n), expected(n);
      gaussian_weights(points, fused.data(), ExpKernel::Widest);
      gaussian_weights(points, plain.data(), ExpKernel::Scalar);
      for (std::size_t i = 0; i < n; ++i) {
        const double dx = x[i] - 0.25, dy = y[i] + 1.0, dz = z[i] - 2.0;
        expected[i] = -(dx * dx + dy * dy + dz * dz) * scale;
      }
      exp_lanes(expected.data(), expected.data(), n, ExpKernel::Scalar);
      EXPECT_EQ(0, std::memcmp(fused.data(), expected.data(), n * sizeof(double))) << n << " points, scale " << scale;
      EXPECT_EQ(0, std::memcmp(plain.data(), expected.data(), n * sizeof(double))) << n << " points, scale " << scale;
    }
}

}  // namespace
}  // namespace meshqa
