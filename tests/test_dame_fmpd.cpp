// SPDX-License-Identifier: GPL-3.0-or-later
#include <gtest/gtest.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>

#include "dame.h"
#include "fmpd.h"
#include "meshqa/error.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "meshqa/registry.h"
#include "occlusion.h"
#include "smoothing.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

const double kPi = std::acos(-1.0);

// Two triangles on the edge (0,0,0)–(1,0,0); the second is turned about that edge
// by `fold` (positive: down, a convex ridge; negative: up, a valley).
Mesh folded_pair(double fold) {
  Mesh mesh;
  const Vertex a = mesh.add_vertex(Point(0, 0, 0));
  const Vertex b = mesh.add_vertex(Point(1, 0, 0));
  const Vertex c = mesh.add_vertex(Point(0.5, 1, 0));
  const Vertex d = mesh.add_vertex(Point(0.5, -std::cos(fold), -std::sin(fold)));
  mesh.add_face(a, b, c);
  mesh.add_face(b, a, d);
  return mesh;
}

// Three triangles in a row in the plane z = 0: f0 (p0 p1 p2), f1 (p1 p3 p2),
// f2 (p2 p3 p4); f0 is then folded down about the edge p1–p2 by `fold`.
Mesh strip(double fold) {
  Mesh mesh;
  // p0 turns about the axis through (0.5, 0.5, 0), at distance √½ from it.
  const double in_plane = 0.5 * std::cos(fold), down = std::sqrt(0.5) * std::sin(fold);
  const Vertex p0 = mesh.add_vertex(Point(0.5 - in_plane, 0.5 - in_plane, -down));
  const Vertex p1 = mesh.add_vertex(Point(1, 0, 0));
  const Vertex p2 = mesh.add_vertex(Point(0, 1, 0));
  const Vertex p3 = mesh.add_vertex(Point(1, 1, 0));
  const Vertex p4 = mesh.add_vertex(Point(0, 2, 0));
  mesh.add_face(p0, p1, p2);
  mesh.add_face(p1, p3, p2);
  mesh.add_face(p2, p3, p4);
  return mesh;
}

// The unit cube, outward (or inward) facing, two triangles per side.
Mesh cube(bool inward = false) {
  Mesh mesh;
  for (int i = 0; i < 8; ++i) mesh.add_vertex(Point(i & 1, (i >> 1) & 1, (i >> 2) & 1));
  const int quads[6][4] = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  for (const auto& q : quads) {
    std::array<Vertex, 4> v{Vertex(q[0]), Vertex(q[1]), Vertex(q[2]), Vertex(q[3])};
    if (inward) std::swap(v[1], v[3]);
    mesh.add_face(v[0], v[1], v[2]);
    mesh.add_face(v[0], v[2], v[3]);
  }
  return mesh;
}

// The open square pyramid: apex (0,0,1) over (±1,0,0), (0,±1,0); four equilateral
// faces of side √2, every corner 60°.
Mesh open_pyramid() {
  Mesh mesh;
  const Vertex apex = mesh.add_vertex(Point(0, 0, 1));
  const Vertex a = mesh.add_vertex(Point(1, 0, 0));
  const Vertex b = mesh.add_vertex(Point(0, 1, 0));
  const Vertex c = mesh.add_vertex(Point(-1, 0, 0));
  const Vertex d = mesh.add_vertex(Point(0, -1, 0));
  mesh.add_face(apex, a, b);
  mesh.add_face(apex, b, c);
  mesh.add_face(apex, c, d);
  mesh.add_face(apex, d, a);
  return mesh;
}

// Closed square pyramid: apex (0,0,h) over the square (±1,±1,0), base in two triangles.
Mesh closed_pyramid(double h) {
  Mesh mesh;
  const Vertex apex = mesh.add_vertex(Point(0, 0, h));
  const Vertex a = mesh.add_vertex(Point(1, 1, 0));
  const Vertex b = mesh.add_vertex(Point(-1, 1, 0));
  const Vertex c = mesh.add_vertex(Point(-1, -1, 0));
  const Vertex d = mesh.add_vertex(Point(1, -1, 0));
  mesh.add_face(apex, a, b);
  mesh.add_face(apex, b, c);
  mesh.add_face(apex, c, d);
  mesh.add_face(apex, d, a);
  mesh.add_face(a, c, b);
  mesh.add_face(a, d, c);
  return mesh;
}

// Every vertex moved by amplitude × a seeded uniform vector of [-1, 1]³; the same
// seed gives the same pattern, so larger amplitudes scale the same displacement.
Mesh noisy(const Mesh& mesh, double amplitude, unsigned seed = 5) {
  Mesh out = mesh;
  std::mt19937_64 rng(seed);
  auto unit = [&rng] { return static_cast<double>(rng() >> 11) * 0x1.0p-52 - 1.0; };
  for (Vertex v : out.vertices()) {
    const double dx = unit(), dy = unit(), dz = unit();
    out.point(v) = out.point(v) + amplitude * Vector(dx, dy, dz);
  }
  return out;
}

// A fixed rotation (about an oblique axis), a uniform scale and a translation.
Mesh moved(const Mesh& mesh, double scale = 2.5) {
  const double angle = 0.7;
  const Vector axis = Vector(1, -2, 3) / std::sqrt(14.0);
  const double c = std::cos(angle), s = std::sin(angle);
  Mesh out = mesh;
  for (Vertex v : out.vertices()) {
    const Vector p = out.point(v) - CGAL::ORIGIN;
    const Vector rotated = c * p + s * CGAL::cross_product(axis, p) + (1 - c) * (axis * p) * axis;
    out.point(v) = CGAL::ORIGIN + scale * rotated + Vector(3.0, -1.5, 0.25);
  }
  return out;
}

Mesh smoothed(const Mesh& mesh, double factor) {
  Progress progress;
  return laplacian_smooth(mesh, {factor, 10, false, true}, progress);
}

DameResult dame(const Mesh& reference, const Mesh& distorted, DameParams params = {}) {
  Progress progress;
  return compute_dame(reference, distorted, params, progress);
}

FmpdResult fmpd(const Mesh& reference, const Mesh& distorted, FmpdParams params = {}) {
  Progress progress;
  return compute_fmpd(reference, distorted, params, progress);
}

double diagonal(const Mesh& mesh) { return bbox_diagonal(mesh); }

// ---- DAME -------------------------------------------------------------------

TEST(DameOcclusion, AgreesWithTestingEveryTriangle) {
  // Rays from face centroids in random directions, against an exact test of every
  // other face (CGAL's exact kernel): the hierarchy may only make it faster.
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  const Mesh mesh = test::data_mesh("bunny2503.off");
  const OcclusionTester tester(mesh);
  const OcclusionTester scalar(mesh, OcclusionTester::Kernel::Scalar);
  std::vector<Exact::Triangle_3> triangles;
  auto exact = [](const Point& p) { return Exact::Point_3(p.x(), p.y(), p.z()); };
  for (Face f : mesh.faces()) {
    const Halfedge h = mesh.halfedge(f);
    triangles.emplace_back(exact(mesh.point(mesh.source(h))), exact(mesh.point(mesh.target(h))),
                           exact(mesh.point(mesh.target(mesh.next(h)))));
  }
  std::mt19937 random(7);
  std::normal_distribution<double> gaussian;
  std::uniform_int_distribution<std::uint32_t> any_face(0, static_cast<std::uint32_t>(mesh.number_of_faces() - 1));
  int blocked = 0;
  for (int ray = 0; ray < 600; ++ray) {
    const std::uint32_t face = any_face(random);
    const Halfedge h = mesh.halfedge(Face(face));
    const Point c =
        CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
    const OcclusionTester::Vec3 direction{gaussian(random), gaussian(random), gaussian(random)};
    const Exact::Ray_3 exact_ray(exact(c), Exact::Vector_3(direction[0], direction[1], direction[2]));
    bool expected = false;
    for (std::uint32_t g = 0; g < triangles.size() && !expected; ++g)
      expected = g != face && CGAL::do_intersect(exact_ray, triangles[g]);
    EXPECT_EQ(tester.blocked({c.x(), c.y(), c.z()}, direction, face), expected)
        << "ray " << ray << " from face " << face;
    EXPECT_EQ(scalar.blocked({c.x(), c.y(), c.z()}, direction, face), expected)
        << "ray " << ray << " from face " << face << ", one ray at a time";
    blocked += expected;
  }
  // Both outcomes are well represented.
  EXPECT_GT(blocked, 100);
  EXPECT_LT(blocked, 500);

  // Packets of rays from one origin give the same answers as single rays.
  for (int packet = 0; packet < 40; ++packet) {
    const std::uint32_t face = any_face(random);
    const Halfedge h = mesh.halfedge(Face(face));
    const Point c =
        CGAL::centroid(mesh.point(mesh.source(h)), mesh.point(mesh.target(h)), mesh.point(mesh.target(mesh.next(h))));
    const OcclusionTester::Vec3 origin{c.x(), c.y(), c.z()};
    const int count = packet % 2 == 0 ? OcclusionTester::kPacket : 37;
    std::vector<OcclusionTester::Vec3> directions(static_cast<std::size_t>(count));
    for (auto& d : directions) d = {gaussian(random), gaussian(random), gaussian(random)};
    const std::uint64_t mask = tester.blocked_rays(origin, directions.data(), count, face);
    // The vector lanes and the one-ray-at-a-time code answer alike.
    EXPECT_EQ(mask, scalar.blocked_rays(origin, directions.data(), count, face)) << "packet " << packet;
    for (int r = 0; r < count; ++r)
      ASSERT_EQ((mask >> r) & 1, tester.blocked(origin, directions[static_cast<std::size_t>(r)], face) ? 1u : 0u)
          << "packet " << packet << ", ray " << r;
    if (count < 64) {
      EXPECT_EQ(mask >> count, 0u);
    }
  }
}

// On a closed convex mesh around the origin, the ray from a face's centroid to
// another face's meets that face, and the ray away from the origin meets none.
void expect_rays_in_blocked_and_out_free(const Mesh& convex) {
  const OcclusionTester tester(convex);
  std::vector<Point> centroids;
  for (Face f : convex.faces()) {
    const Halfedge h = convex.halfedge(f);
    centroids.push_back(CGAL::centroid(convex.point(convex.source(h)), convex.point(convex.target(h)),
                                       convex.point(convex.target(convex.next(h)))));
  }
  for (std::uint32_t f = 0; f < centroids.size(); ++f) {
    const Point& c = centroids[f];
    const Point& other = centroids[(f + 1) % centroids.size()];
    const OcclusionTester::Vec3 origin{c.x(), c.y(), c.z()},
        in{other.x() - c.x(), other.y() - c.y(), other.z() - c.z()};
    EXPECT_TRUE(tester.blocked(origin, in, f)) << "face " << f;
    EXPECT_FALSE(tester.blocked(origin, origin, f)) << "face " << f;
  }
}

TEST(DameOcclusion, SmallTrees) {
  // A tetrahedron is one leaf under the root; an icosahedron a few.
  Mesh tetrahedron;
  const Vertex v[4] = {tetrahedron.add_vertex(Point(1, 1, 1)), tetrahedron.add_vertex(Point(1, -1, -1)),
                       tetrahedron.add_vertex(Point(-1, 1, -1)), tetrahedron.add_vertex(Point(-1, -1, 1))};
  tetrahedron.add_face(v[0], v[1], v[2]);
  tetrahedron.add_face(v[0], v[3], v[1]);
  tetrahedron.add_face(v[0], v[2], v[3]);
  tetrahedron.add_face(v[1], v[3], v[2]);
  ASSERT_EQ(tetrahedron.number_of_faces(), 4u);
  expect_rays_in_blocked_and_out_free(tetrahedron);
  expect_rays_in_blocked_and_out_free(test::sphere(0));
  // No faces: nothing blocks.
  EXPECT_FALSE(OcclusionTester(Mesh()).blocked({0, 0, 0}, {1, 0, 0}, 0));
}

TEST(Dame, DihedralAngleOfAFoldIsTheFoldAngle) {
  for (double fold : {0.3, 1.2, kPi - 0.05}) {
    const DihedralAngles ridge = oriented_dihedral_angles(folded_pair(fold));
    const DihedralAngles valley = oriented_dihedral_angles(folded_pair(-fold));
    int interior = 0;
    for (std::size_t e = 0; e < ridge.angle.size(); ++e) {
      if (!ridge.valid[e]) continue;
      ++interior;
      EXPECT_NEAR(ridge.angle[e], fold, 1e-12);
      EXPECT_NEAR(valley.angle[e], -fold, 1e-12);
    }
    EXPECT_EQ(interior, 1);
  }
}

TEST(Dame, FoldGivesTheChangeOfAngle) {
  // One interior edge: no roughness around it (masking 1), and a convex fold hides
  // nothing (visibility 1), so DAME is the bare change of angle.
  EXPECT_NEAR(dame(folded_pair(0.2), folded_pair(0.5)).dame, 0.3, 1e-12);
  EXPECT_NEAR(dame(folded_pair(0.0), folded_pair(0.4)).dame, 0.4, 1e-12);
  // A ridge folded through to a valley of the same opening: the angles are
  // ±(π − 0.05), 0.1 apart on the circle.
  DameParams bare;
  bare.visibility = false;
  const DameResult through = dame(folded_pair(kPi - 0.05), folded_pair(-(kPi - 0.05)), bare);
  EXPECT_NEAR(through.dame, 0.1, 1e-12);
  EXPECT_NEAR(through.max_change, 0.1, 1e-12);
}

TEST(Dame, MaskingOfAStripIsHandWorked) {
  // Reference: f0 folded by 0.4 about e1, f1 and f2 flat (0 at e2). Around either
  // edge the angles are {0.4, 0}: roughness 0.2 at both, mean 0.2, so with s = 1
  // each change counts 1 / (1 + 0.2/0.2) = 1/2.
  const Mesh reference = strip(0.4);
  const DihedralAngles angles = oriented_dihedral_angles(reference);
  const std::vector<double> roughness = edge_roughness(reference, angles);
  int interior = 0;
  for (std::size_t e = 0; e < roughness.size(); ++e)
    if (angles.valid[e]) {
      ++interior;
      EXPECT_NEAR(roughness[e], 0.2, 1e-12);
    }
  EXPECT_EQ(interior, 2);
  // Distorted: fold 0.7 at e1 (change 0.3), e2 unchanged; both folds are convex
  // (visibility 1): DAME = (0.3 · 1/2 + 0) / 2.
  const DameResult r = dame(reference, strip(0.7));
  EXPECT_NEAR(r.dame, 0.075, 1e-12);
  EXPECT_NEAR(r.unweighted, 0.15, 1e-12);
  EXPECT_NEAR(r.mean_masking, 0.5, 1e-12);
  EXPECT_NEAR(r.mean_roughness, 0.2, 1e-12);
  EXPECT_EQ(r.edges, 2u);
  // p0 and p4 touch only boundary edges, p1 touches e1, p2 both (0.15 and 0), p3 e2.
  EXPECT_EQ(r.vertex_error[0], 0.0);
  EXPECT_NEAR(r.vertex_error[1], 0.15, 1e-12);
  EXPECT_NEAR(r.vertex_error[2], 0.075, 1e-12);
  EXPECT_EQ(r.vertex_error[3], 0.0);
  EXPECT_EQ(r.vertex_error[4], 0.0);
  DameParams off;
  off.masking_strength = 0;
  EXPECT_NEAR(dame(reference, strip(0.7), off).dame, 0.15, 1e-12);
}

TEST(Dame, VisibilityOfACubeIsAllOrNothing) {
  Progress progress;
  for (double v : face_visibility(cube(), 64, true, progress)) EXPECT_EQ(v, 1.0);
  for (double v : face_visibility(cube(/*inward=*/true), 64, true, progress)) EXPECT_EQ(v, 0.0);
  // In a valley part of each face's hemisphere is hidden by the other face.
  for (double v : face_visibility(folded_pair(-1.0), 64, true, progress)) {
    EXPECT_GT(v, 0.0);
    EXPECT_LT(v, 1.0);
  }
}

TEST(Dame, IdenticalMeshesGiveZero) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const DameResult r = dame(bunny, bunny);
  EXPECT_EQ(r.dame, 0.0);
  EXPECT_EQ(r.unweighted, 0.0);
  for (double v : r.vertex_error) EXPECT_EQ(v, 0.0);
  EXPECT_GT(r.edges, 7000u);
  EXPECT_GT(r.mean_visibility, 0.5);
  EXPECT_LT(r.mean_visibility, 1.0);  // the bunny has hidden corners
}

TEST(Dame, GrowsWithTheNoiseAmplitude) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const double d = diagonal(bunny);
  double previous = 0;
  for (double amplitude : {0.0005, 0.001, 0.002, 0.004}) {
    const double value = dame(bunny, noisy(bunny, amplitude * d)).dame;
    EXPECT_GT(value, previous * 1.2) << "amplitude " << amplitude;
    previous = value;
  }
}

TEST(Dame, InvariantToRotationTranslationAndScale) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh distorted = noisy(bunny, 0.002 * diagonal(bunny));
  const DameResult base = dame(bunny, distorted);
  const DameResult both = dame(moved(bunny), moved(distorted));
  const DameResult shrunk = dame(moved(bunny, 0.01), moved(distorted, 0.01));
  // Angles belong to each surface: moving the distorted copy alone changes nothing.
  const DameResult one = dame(bunny, moved(distorted, 3.0));
  for (const DameResult* r : {&both, &shrunk, &one}) {
    EXPECT_NEAR(r->dame, base.dame, 1e-9);
    EXPECT_NEAR(r->unweighted, base.unweighted, 1e-9);
    EXPECT_NEAR(r->mean_visibility, base.mean_visibility, 1e-9);
  }
}

TEST(Dame, SameNumbersWhateverTheThreads) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh distorted = smoothed(bunny, 0.3);
  DameParams p;
  const DameResult a = dame(bunny, distorted, p);
  p.parallel = false;
  const DameResult b = dame(bunny, distorted, p);
  EXPECT_EQ(a.dame, b.dame);
  EXPECT_EQ(a.mean_visibility, b.mean_visibility);
  EXPECT_EQ(a.vertex_error, b.vertex_error);
}

TEST(Dame, RefusesBadInput) {
  const Mesh sphere = test::sphere(1);
  EXPECT_THROW(dame(sphere, test::sphere(2)), PreconditionError);  // other connectivity
  Mesh quad;
  const Vertex a = quad.add_vertex(Point(0, 0, 0)), b = quad.add_vertex(Point(1, 0, 0));
  const Vertex c = quad.add_vertex(Point(1, 1, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c, d);
  EXPECT_THROW(dame(quad, quad), PreconditionError);
  Mesh single;
  single.add_face(single.add_vertex(Point(0, 0, 0)), single.add_vertex(Point(1, 0, 0)),
                  single.add_vertex(Point(0, 1, 0)));
  EXPECT_THROW(dame(single, single), PreconditionError);  // no interior edge
  DameParams negative;
  negative.masking_strength = -1;
  EXPECT_THROW(dame(sphere, sphere, negative), ParameterError);
  DameParams no_views;
  no_views.view_directions = 0;
  EXPECT_THROW(dame(sphere, sphere, no_views), ParameterError);
}

TEST(Dame, DegenerateFacesAreSkippedNotNan) {
  Mesh distorted = folded_pair(0.3);
  distorted.point(Vertex(3)) = Point(0.5, 0, 0);  // the second face collapses onto the edge
  Mesh reference = test::grid(3);
  Mesh collapsed = reference;
  collapsed.point(Vertex(5)) = collapsed.point(Vertex(6));  // two faces lose their area
  const DameResult r = dame(reference, collapsed);
  EXPECT_TRUE(std::isfinite(r.dame));
  EXPECT_GT(r.skipped_edges, 0u);
  EXPECT_THROW(dame(folded_pair(0.3), distorted), PreconditionError);  // its only edge is gone
}

TEST(Dame, CancelledProgressStops) {
  const Mesh sphere = test::sphere(3);
  Progress progress;
  progress.request_cancel();
  EXPECT_THROW(compute_dame(sphere, noisy(sphere, 0.01), {}, progress), Cancelled);
}

TEST(Dame, CancelDuringTheVisibilityLoopStops) {
  const Mesh sphere = test::sphere(4);
  Progress* self = nullptr;
  Progress progress([&](double fraction, const std::string&) {
    if (fraction > 0.3) self->request_cancel();
  });
  self = &progress;
  DameParams p;
  p.view_directions = 256;
  EXPECT_THROW(compute_dame(sphere, noisy(sphere, 0.01), p, progress), Cancelled);
}

// ---- FMPD -------------------------------------------------------------------

TEST(Fmpd, AngleDefectOfAPyramidApex) {
  Progress progress;
  for (double h : {0.5, 1.0, 3.0}) {
    const RoughnessField field = roughness_field(closed_pyramid(h), false, progress);
    // Each side face has the apex angle acos(h² / (2 + h²)).
    EXPECT_NEAR(field.curvature[0], 2 * kPi - 4 * std::acos(h * h / (2 + h * h)), 1e-12);
    double total = 0;
    for (double k : field.curvature) total += k;
    EXPECT_NEAR(total, 4 * kPi, 1e-12);  // Gauss–Bonnet for a closed genus-0 surface
  }
}

TEST(Fmpd, RoughnessOfTheOpenPyramidIsHandWorked) {
  // Apex: 2π − 4·60° = 2π/3. Rim vertices: π − 2·60° = π/3. Every corner is 60°, so
  // an interior edge weighs 2 · cot(60°)/2 = 1/√3 and a rim edge 1/(2√3).
  // Apex: |2π/3 − π/3| = π/3 (all neighbours alike). Rim vertex (1,0,0): neighbours
  // apex (1/√3), two rim vertices (1/(2√3) each): weighted mean π/2, so |π/3 − π/2| = π/6.
  Progress progress;
  const RoughnessField f = roughness_field(open_pyramid(), false, progress);
  EXPECT_NEAR(f.curvature[0], 2 * kPi / 3, 1e-12);
  EXPECT_NEAR(f.roughness[0], kPi / 3, 1e-12);
  for (int i = 1; i <= 4; ++i) {
    EXPECT_NEAR(f.curvature[i], kPi / 3, 1e-12);
    EXPECT_NEAR(f.roughness[i], kPi / 6, 1e-12);
  }
  // Faces of area √3/2: the apex holds 4/3 of one, each rim vertex 2/3; the mean
  // (π/3 · 2√3/3 + 4 · π/6 · √3/3) / 2√3 = 2π/9.
  EXPECT_NEAR(f.area, 2 * std::sqrt(3.0), 1e-12);
  EXPECT_NEAR(f.mass[0], 2 * std::sqrt(3.0) / 3, 1e-12);
  EXPECT_NEAR(f.mean_roughness, 2 * kPi / 9, 1e-12);
}

TEST(Fmpd, MaskingFunctionIsHandWorked) {
  const FmpdConstants k;
  const double eps_a = std::pow(0.0005, 0.15);
  const double turn = std::pow(0.01, 0.15) - eps_a;
  EXPECT_EQ(masked_roughness(0.0001, 0.01, 0.2, k), 0.0);  // below ε: clamped to ε
  EXPECT_NEAR(masked_roughness(0.005, 0.01, 0.2, k), std::pow(0.005, 0.15) - eps_a, 1e-15);
  EXPECT_NEAR(masked_roughness(0.1, 0.01, 0.2, k), turn + 0.5 * (std::pow(0.1, 0.15) - eps_a - turn), 1e-15);
  EXPECT_NEAR(masked_roughness(3.0, 0.01, 0.2, k), turn + 0.5 * (std::pow(0.2, 0.15) - eps_a - turn), 1e-15);
}

TEST(Fmpd, OpenPyramidAgainstItsTallerSelfIsHandWorked) {
  // Same pyramid, apex at height 2: corners at the apex acos(4/5), at the rim
  // (π − acos(4/5))/2; every value below follows from those by the formulas of
  // roughness_field and the masking constants, evaluated independently here.
  const Mesh tall = [] {
    Mesh m = open_pyramid();
    m.point(Vertex(0)) = Point(0, 0, 2);
    return m;
  }();
  const FmpdResult r = fmpd(open_pyramid(), tall);
  const double apex = std::acos(4.0 / 5.0), rim = (kPi - apex) / 2;
  const double k_apex = 2 * kPi - 4 * apex, k_rim = kPi - 2 * rim;
  // Weights: interior edge 2·cot(rim)/2, rim edge cot(apex)/2.
  const double w_in = 1 / std::tan(rim), w_rim = 0.5 / std::tan(apex);
  const double r_apex = std::abs(k_apex - k_rim);
  const double r_rim = std::abs(k_rim - (w_in * k_apex + 2 * w_rim * k_rim) / (w_in + 2 * w_rim));
  // Face area: half of |(1,0,−2) × (0,1,−2)| = 3/2; masses 4·(3/2)/3 and 2·(3/2)/3.
  const double mean_tall = (r_apex * 2 + 4 * r_rim * 1) / 6;
  EXPECT_NEAR(r.distorted_mean_roughness, mean_tall, 1e-12);
  const double threshold = std::min(mean_tall, 2 * kPi / 9), cap = std::max(0.2, 5 * threshold);
  const FmpdConstants k;
  auto gr = [&](double apex_r, double rim_r, double apex_mass, double rim_mass) {
    return (masked_roughness(apex_r, threshold, cap, k) * apex_mass +
            4 * masked_roughness(rim_r, threshold, cap, k) * rim_mass) /
           (apex_mass + 4 * rim_mass);
  };
  const double gr_ref = gr(kPi / 3, kPi / 6, 2 * std::sqrt(3.0) / 3, std::sqrt(3.0) / 3);
  const double gr_tall = gr(r_apex, r_rim, 2, 1);
  EXPECT_NEAR(r.threshold, threshold, 1e-12);
  EXPECT_NEAR(r.unclamped, 8 * std::abs(gr_ref - gr_tall), 1e-12);
}

TEST(Fmpd, IdenticalMeshesGiveZero) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const FmpdResult r = fmpd(bunny, bunny);
  EXPECT_EQ(r.fmpd, 0.0);
  EXPECT_EQ(r.reference_masked, r.distorted_masked);
  EXPECT_GT(r.reference_global_roughness, 0.0);
}

TEST(Fmpd, GrowsWithTheNoiseAmplitude) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const double d = diagonal(bunny);
  double previous = 0;
  for (double amplitude : {0.0005, 0.001, 0.002, 0.004}) {
    const FmpdResult r = fmpd(bunny, noisy(bunny, amplitude * d));
    EXPECT_GT(r.unclamped, previous * 1.05) << "amplitude " << amplitude;
    EXPECT_GT(r.distorted_global_roughness, r.reference_global_roughness);  // noise roughens
    previous = r.unclamped;
  }
}

TEST(Fmpd, InvariantToRotationTranslationAndScaleOfEitherMesh) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh distorted = noisy(bunny, 0.001 * diagonal(bunny));
  const FmpdResult base = fmpd(bunny, distorted);
  for (const FmpdResult& r : {fmpd(moved(bunny), moved(distorted)), fmpd(bunny, moved(distorted, 0.01)),
                              fmpd(moved(bunny, 40.0), distorted)}) {
    EXPECT_NEAR(r.fmpd, base.fmpd, 1e-9);
    EXPECT_NEAR(r.reference_global_roughness, base.reference_global_roughness, 1e-9);
  }
}

TEST(Fmpd, SymmetricAndWorksAcrossConnectivities) {
  const Mesh fine = test::sphere(4), coarse = test::sphere(2);
  const FmpdResult ab = fmpd(fine, coarse), ba = fmpd(coarse, fine);
  EXPECT_EQ(ab.fmpd, ba.fmpd);
  EXPECT_TRUE(std::isfinite(ab.fmpd));
  EXPECT_EQ(ab.reference_masked.size(), fine.number_of_vertices());
  EXPECT_EQ(ab.distorted_masked.size(), coarse.number_of_vertices());
  // The cow and its 148-vertex simplification: a real reduced-reference comparison.
  const FmpdResult cow = fmpd(test::data_mesh("cow.off"), test::data_mesh("cow_simp.off"));
  EXPECT_GT(cow.fmpd, 0.0);
  EXPECT_LE(cow.fmpd, 1.0);
}

TEST(Fmpd, ClampStopsAtOne) {
  const Mesh sphere = test::sphere(3);
  const Mesh wrecked = noisy(sphere, 0.2);
  FmpdParams p;
  EXPECT_LE(fmpd(sphere, wrecked, p).fmpd, 1.0);
  p.clamp = false;
  const FmpdResult open = fmpd(sphere, wrecked, p);
  EXPECT_GT(open.fmpd, 1.0);
  EXPECT_EQ(open.fmpd, open.unclamped);
}

TEST(Fmpd, SameNumbersWhateverTheThreads) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh distorted = smoothed(bunny, 0.3);
  FmpdParams p;
  const FmpdResult a = fmpd(bunny, distorted, p);
  p.parallel = false;
  const FmpdResult b = fmpd(bunny, distorted, p);
  EXPECT_EQ(a.fmpd, b.fmpd);
  EXPECT_EQ(a.distorted_masked, b.distorted_masked);
}

TEST(Fmpd, RefusesBadInput) {
  Mesh empty;
  EXPECT_THROW(fmpd(empty, test::sphere(1)), PreconditionError);
  Mesh flat;
  flat.add_face(flat.add_vertex(Point(0, 0, 0)), flat.add_vertex(Point(1, 0, 0)), flat.add_vertex(Point(2, 0, 0)));
  EXPECT_THROW(fmpd(test::sphere(1), flat), PreconditionError);  // no area
}

TEST(Fmpd, IsolatedVerticesAreLeftOut) {
  Mesh with_extra = open_pyramid();
  with_extra.add_vertex(Point(5, 5, 5));
  const FmpdResult r = fmpd(open_pyramid(), with_extra);
  EXPECT_EQ(r.fmpd, 0.0);
  EXPECT_EQ(r.distorted_masked.back(), 0.0);
}

TEST(Fmpd, CancelledProgressStops) {
  Progress progress;
  progress.request_cancel();
  EXPECT_THROW(compute_fmpd(test::sphere(3), test::sphere(2), {}, progress), Cancelled);
}

// ---- Both, through their plugin modules ------------------------------------

TEST(DameFmpdPlugins, RunThroughTheRegistry) {
  PluginRegistry registry;
  for (const char* module : {"meshqa_plugin_dame.so", "meshqa_plugin_fmpd.so"})
    ASSERT_TRUE(registry.load_file(std::string(MESHQA_PLUGIN_DIR) + "/" + module))
        << registry.problems().back().message;
  const auto dame_metric = registry.find_metric("dame");
  const auto fmpd_metric = registry.find_metric("fmpd");
  ASSERT_NE(dame_metric, nullptr);
  ASSERT_NE(fmpd_metric, nullptr);
  const Mesh bunny = test::data_mesh("bunny2503.off");
  const Mesh smooth = smoothed(bunny, 0.3);
  Progress progress;
  const MetricResult d =
      run_metric(*dame_metric, bunny, smooth, resolve_parameters(dame_metric->parameters(), &bunny), progress);
  EXPECT_EQ(d.headline().name, "dame");
  EXPECT_NEAR(d.headline().value, dame(bunny, smooth).dame, 1e-15);
  ASSERT_NE(d.find_map("dihedral_error"), nullptr);
  EXPECT_EQ(d.find_map("dihedral_error")->values.size(), bunny.number_of_vertices());
  const MetricResult f =
      run_metric(*fmpd_metric, bunny, smooth, resolve_parameters(fmpd_metric->parameters(), &bunny), progress);
  EXPECT_EQ(f.headline().name, "fmpd");
  EXPECT_NEAR(f.headline().value, fmpd(bunny, smooth).fmpd, 1e-15);
  EXPECT_EQ(f.maps.front().name, "roughness_difference");
  // DAME refuses another connectivity before running; FMPD accepts it.
  const Mesh cow = test::data_mesh("cow.off");
  EXPECT_THROW(run_metric(*dame_metric, bunny, cow, resolve_parameters(dame_metric->parameters(), &bunny), progress),
               PreconditionError);
  const MetricResult across = run_metric(*fmpd_metric, cow, test::data_mesh("cow_simp.off"),
                                         resolve_parameters(fmpd_metric->parameters(), &cow), progress);
  EXPECT_EQ(across.find_map("roughness_difference"), nullptr);
}

// Bunny against its Laplacian-smoothed copies (10 iterations): stronger smoothing,
// larger distances. Golden values (9 significant digits), so that any change to the
// numbers shows; the values computed independently from the definitions are pinned
// in tests/python/test_pinned_dame_fmpd.py.
TEST(DameFmpd, BunnyAgainstLaplacianSmoothing) {
  const Mesh bunny = test::data_mesh("bunny2503.off");
  struct Expected {
    double factor, dame, unweighted, fmpd;
  };
  const Expected table[] = {{0.1, 0.0331819111, 0.0826102278, 0.270907038},
                            {0.3, 0.0510178084, 0.12713813, 0.450454053},
                            {0.5, 0.0560383529, 0.139937924, 0.542699024}};
  for (const Expected& e : table) {
    SCOPED_TRACE(e.factor);
    const Mesh smooth = smoothed(bunny, e.factor);
    const DameResult d = dame(bunny, smooth);
    const FmpdResult f = fmpd(bunny, smooth);
    EXPECT_NEAR(d.dame, e.dame, e.dame * 6e-9);
    EXPECT_NEAR(d.unweighted, e.unweighted, e.unweighted * 6e-9);
    EXPECT_NEAR(f.fmpd, e.fmpd, e.fmpd * 6e-9);
    EXPECT_EQ(f.unclamped, f.fmpd);  // below 1: nothing clipped
  }
}

}  // namespace
}  // namespace meshqa
