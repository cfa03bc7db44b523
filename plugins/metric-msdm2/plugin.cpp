// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: Lavoué's multiscale MSDM2 as the `msdm2` metric.
#include "meshqa/sdk.h"
#include "msdm2.h"
#include "unit_scale.h"

namespace meshqa {
namespace {

const char* kHelp = R"(MSDM2 compares the curvature statistics of local windows of the two surfaces at
several scales; the meshes may have different connectivity and sampling. It follows
MEPP2's `msdm2` filter (FEVV/Filters/CGAL/Surface_mesh/msdm2.h) step by step and
reproduces MEPP2's values: cow.off vs cow_simp.off gives 0.512942716782 (MEPP2:
0.51294271678).

One direction, walking mesh D (MEPP2: the distorted mesh) and matching onto mesh R:
  matching    every vertex of D is matched to its closest point on R (AABB tree, in
              MEPP2's Cartesian<double> arithmetic); R's curvature there is interpolated
              from the corners of the closest triangle with MEPP2's weights: the areas
              (Heron's formula) of the triangles the vertex of D itself spans with the
              triangle's edges.
  maxdim      the largest side of D's bounding box (MEPP2 takes the mesh it walks).
  scales      scale i = 0, 1, ... has curvature radius h_i = (0.002 + 0.001 i) maxdim
              (MEPP2; 3 scales by default, as in MEPP2 and the paper).
  curvature   normal-cycle tensor of Cohen-Steiner & Morvan over the edges of the ball of
              radius h_i, walked and clipped at the sphere as MEPP2 does (beyond the
              vertex, only edges pointing away from it), normalised by pi h_i^2;
              c = (|kmin| + |kmax|)/2 * maxdim on both meshes (MEPP2's kmax_kmean).
  window      around each vertex of D, the ball of radius 5 h_i (MEPP2): the vertex, the
              vertices reached, and the points where edges leave the ball, with both
              curvature fields and the matched points interpolated along those edges.
  weights     Gaussian, sigma = 5 h_i / 2 (MEPP2), of the distance to the vertex for D's
              samples and to the vertex's matched point for the matched samples.
  local       L = |mu_D - mu_R| / (max(mu_D, mu_R) + 1),
              C = |s_D - s_R| / (max(s_D, s_R) + 1),
              S = |s_D s_R - s_DR| / (s_D s_R + 1)   ("+1" stabilisers: MEPP2),
              score = (L + C + 0.5 S) / 2.5 (exponent 1, MEPP2); as in MEPP2 the
              covariance s_DR is weighted by the matched side's weights and divided by
              D's weight sum.
  pooling     local MSDM2 = mean of the scales' scores; MSDM2 = (mean of local^3)^(1/3).

--direction dist-to-ref (default) is MEPP2's; ref-to-dist walks the reference and
matches onto the distorted mesh (MEPP2 with the files swapped); symmetric is the
average of the two global values (Lavoue 2011; MEPP's "symmetric" option). The notes
name the direction, and each computed direction's value is reported.

--ties: the closest point is often shared by several faces of R (an edge or a vertex,
when the point lies outside a convex edge or inside a concave one); their distances
tie and MEPP2's interpolation differs from face to face. MEPP2 takes whichever face its
search meets, which follows rounding noise: translating or scaling both meshes moves
MEPP2's value by up to ~1e-4 (armadillo vs its Laplacian smoothing at f 0.5).
  geometric (default)  among the faces around the shared edge or vertex with the same
                       closest point, the one whose normal is most aligned with the
                       direction to the point; a point lying exactly on coincident
                       vertices of R (a pinched vertex split in two) takes the copy with
                       its own index. Invariant to translation and uniform scale
                       (measured to 1e-15); differs from MEPP2 by ~1e-5 to 1e-4 where
                       ties are common (armadillo pairs), not at all on the cow pair.
  mepp2                the face the AABB search meets first, as MEPP2 takes it. Where our
                       search meets the tied faces in MEPP2's order this gives MEPP2's
                       values (the armadillo smoothing pairs: to 1e-11); where ties are
                       broken by rounding noise the orders differ (noise pairs: 1e-5 to
                       3.4e-5 from MEPP2's values). Not invariant.

Range: 0 for identical meshes, larger for more visible distortion; the global value
stays below 1 in practice (a local value can pass 1 where the paired covariance is
strongly negative: S is not bounded by 1).

Differences from MEPP2, all in degenerate cases: faces of zero area have a zero normal
(MEPP2 gets NaN); a walk that reaches the sphere exactly at a vertex clips at that
vertex (MEPP2 moves the clip point 1% along the edge); coincident vertices joined by
an edge are walked through.

Maps: "msdm2_local", the local MSDM2 of each vertex of the distorted mesh (dist-to-ref
and symmetric), and "msdm2_local_reference", the same on the reference mesh
(ref-to-dist and symmetric).)";

const char* direction_name(Msdm2Direction d) {
  return d == Msdm2Direction::DistortedToReference   ? "dist-to-ref"
         : d == Msdm2Direction::ReferenceToDistorted ? "ref-to-dist"
                                                     : "symmetric";
}

MetricResult msdm2(const Mesh& reference, const Mesh& distorted, const Msdm2Params& p, Progress& progress) {
  Msdm2Result r = compute_msdm2(reference, distorted, p, progress);
  const std::string direction = direction_name(p.direction);
  MetricResult out;
  out.add("msdm2", r.value, "", "MSDM2, direction " + direction);
  if (r.distorted_to_reference >= 0)
    out.add("msdm2_dist_to_ref", r.distorted_to_reference, "", "distorted walked, matched onto the reference");
  if (r.reference_to_distorted >= 0)
    out.add("msdm2_ref_to_dist", r.reference_to_distorted, "", "reference walked, matched onto the distorted");
  out.notes.push_back("direction: " + direction + ", " + std::to_string(p.scales) +
                      " scales, ties: " + (p.ties == Msdm2Ties::Mepp2 ? "mepp2" : "geometric"));
  if (!r.local_on_distorted.empty())
    out.maps.push_back({"msdm2_local", MapDomain::Distorted, std::move(r.local_on_distorted), ""});
  if (!r.local_on_reference.empty())
    out.maps.push_back({"msdm2_local_reference", MapDomain::Reference, std::move(r.local_on_reference), ""});
  return out;
}

std::shared_ptr<const Metric> msdm2_metric() {
  MetricInfo i;
  i.id = "msdm2";
  i.name = "MSDM2";
  i.version = "1.0";
  i.cost = 3.2;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 420;
  i.description =
      "Multiscale mesh structural distortion measure: curvature statistics of local windows at three scales, for "
      "meshes of any connectivity.";
  i.citation =
      "G. Lavoue, A multiscale metric for 3D mesh visual quality assessment, Computer Graphics Forum 30(5) (SGP "
      "2011); as implemented in MEPP2's msdm2 filter.";
  i.help = kHelp;
  i.requirements = {Requirement::TriangleMesh, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "";
  i.best = 0;
  i.worst = 1;

  ParamBinding<Msdm2Params> p;
  p.bind_choice("direction", &Msdm2Params::direction,
                {{"dist-to-ref", Msdm2Direction::DistortedToReference},
                 {"ref-to-dist", Msdm2Direction::ReferenceToDistorted},
                 {"symmetric", Msdm2Direction::Symmetric}})
      .with_label("Direction")
      .with_help(
          "dist-to-ref: MEPP2's (walk the distorted mesh); ref-to-dist: roles swapped; symmetric: average "
          "of both.");
  p.bind_choice("ties", &Msdm2Params::ties, {{"geometric", Msdm2Ties::Geometric}, {"mepp2", Msdm2Ties::Mepp2}})
      .with_label("Tied closest faces")
      .with_help(
          "geometric: the face facing the point (invariant); mepp2: the face MEPP2's search returns (its "
          "values on the same files, not invariant).");
  p.bind("scales", &Msdm2Params::scales)
      .with_label("Scales")
      .with_range(1, 10)
      .with_help("Number of scales; scale i uses curvature radius (0.002 + 0.001 i) * maxdim.");
  return make_metric(i, p, scale_free(msdm2));
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {msdm2_metric()}; }
