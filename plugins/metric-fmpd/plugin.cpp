// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: the Fast Mesh Perceptual Distance as the `fmpd` metric.
#include <cmath>

#include "fmpd.h"
#include "meshqa/mesh_check.h"
#include "meshqa/sdk.h"
#include "unit_scale.h"

namespace meshqa {
namespace {

const char* kHelp = R"(Definition. For each mesh separately:
  K_i   = 2 pi - sum of the corner angles at vertex i (pi instead of 2 pi on a boundary): the discrete
          Gaussian curvature (angle defect), not divided by an area;
  R_i   = | |K_i| - sum_j w_ij |K_j| / sum_j w_ij |, j the neighbours of i, w_ij = sum over the faces
          of edge ij of cot(opposite angle)/2, each half bounded to [0.001, 1000]: the local roughness,
          the normalised cotangent Laplacian of |K|;
  A_i   = a third of the area of the faces around i; mean roughness Rm = sum R_i A_i / sum A_i.
Masking (a power function, shared by both meshes): with eps = 0.0005, T = max(eps, min(Rm_ref, Rm_dist)),
cap = max(0.2, 5 min(Rm_ref, Rm_dist)), a = 0.15, b = 0.5:
  r = clamp(R_i, eps, cap)^a - eps^a;  t = T^a - eps^a;  R*_i = r if r <= t, else t + b (r - t).
Global roughness GR = sum R*_i A_i / sum A_i, and
  FMPD = min(1, c |GR_ref - GR_dist|),  c = 8.

Sources. The definitions -- roughness as the Laplacian of the Gaussian curvature, the masking power
function, the area-weighted global roughness and the scaled difference -- are those of Wang, Torkhani
& Montanvert 2012. Every constant above (eps, a, b, the cap 0.2 / 5 x mean, the threshold at the
smaller mean roughness, c = 8 and the clip to 1, the cotangent bounds) is taken from the authors'
reference MATLAB implementation (perceptual_distance.m, GIPSA-lab), which says c only brings the
distance into [0, 1]. Choices here: corner angles are computed with atan2 (the reference uses acos of
a clamped cosine: the same to rounding); isolated vertices are left out (the reference divides by
zero there); --clamp false reports the unclipped value, useful to rank strongly distorted meshes.

Reduced reference. Each mesh contributes only its roughness distribution; the two are compared
through GR, so the meshes may have different connectivity and vertex counts. Strictly, the masking
threshold and cap use the smaller of the two mean roughnesses, so each GR is computed knowing both
means (as the authors do). Angles, cotangents and area ratios do not change under translation,
rotation or uniform scaling: neither does FMPD.

Scalars: fmpd (headline), fmpd_unclamped, global_roughness_reference, global_roughness_distorted,
mean_roughness_reference, mean_roughness_distorted, threshold, cap. Maps: masked_roughness (R*_i of
the distorted mesh), masked_roughness_reference (R*_i of the reference) and, when both meshes share
their connectivity, roughness_difference = |R*_i(ref) - R*_i(dist)| on the distorted mesh, listed
first.)";

MetricResult fmpd(const Mesh& reference, const Mesh& distorted, const FmpdParams& p, Progress& progress) {
  FmpdResult r = compute_fmpd(reference, distorted, p, progress);
  MetricResult out;
  out.add("fmpd", r.fmpd, "", "c |GR_ref - GR_dist| (clipped to 1 unless --clamp false)");
  out.add("fmpd_unclamped", r.unclamped, "", "c |GR_ref - GR_dist|");
  out.add("global_roughness_reference", r.reference_global_roughness, "", "GR of the reference");
  out.add("global_roughness_distorted", r.distorted_global_roughness, "", "GR of the distorted mesh");
  out.add("mean_roughness_reference", r.reference_mean_roughness, "", "area-weighted mean of R_i, reference");
  out.add("mean_roughness_distorted", r.distorted_mean_roughness, "", "area-weighted mean of R_i, distorted");
  out.add("threshold", r.threshold, "", "turning point of the masking function");
  out.add("cap", r.cap, "", "upper clamp of the roughness");
  if (p.clamp && r.unclamped > 1) out.notes.push_back("FMPD clipped to 1 (unclipped value in fmpd_unclamped)");
  if (same_connectivity(reference, distorted)) {
    std::vector<double> difference(r.distorted_masked.size());
    for (std::size_t i = 0; i < difference.size(); ++i)
      difference[i] = std::abs(r.reference_masked[i] - r.distorted_masked[i]);
    out.maps.push_back({"roughness_difference", MapDomain::Distorted, std::move(difference), ""});
  }
  out.maps.push_back({"masked_roughness", MapDomain::Distorted, std::move(r.distorted_masked), ""});
  out.maps.push_back({"masked_roughness_reference", MapDomain::Reference, std::move(r.reference_masked), ""});
  return out;
}

std::shared_ptr<const Metric> fmpd_metric() {
  MetricInfo i;
  i.id = "fmpd";
  i.name = "FMPD";
  i.version = "1.0";
  i.cost = 0.46;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 5;
  i.description =
      "Fast Mesh Perceptual Distance: difference of the global roughness of the two meshes (Laplacian of the "
      "Gaussian curvature, with a masking power function); reduced reference, any connectivity.";
  i.citation =
      "K. Wang, F. Torkhani, A. Montanvert, \"A fast roughness-based approach to the assessment of 3D mesh visual "
      "quality\", Computers & Graphics 36(7), 2012.";
  i.help = kHelp;
  i.requirements = {Requirement::TriangleMesh, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "";
  i.best = 0;
  i.worst = 1;

  ParamBinding<FmpdParams> p;
  p.bind("clamp", &FmpdParams::clamp)
      .with_label("Clip to [0, 1]")
      .with_help("Clip FMPD to 1 as the authors do; false: report c |GR_ref - GR_dist| unclipped.");
  return make_metric(i, p, scale_free(fmpd));
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {fmpd_metric()}; }
