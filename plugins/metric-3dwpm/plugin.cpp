// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: Corsini et al.'s roughness-based 3DWPM as the `3dwpm1` (dihedral-
// angle roughness) and `3dwpm2` (smoothing roughness) metrics.
#include <limits>
#include <string>

#include "meshqa/sdk.h"
#include "unit_scale.h"
#include "wpm.h"

namespace meshqa {
namespace {

const char* kCitation =
    "M. Corsini, E. Drelie Gelasca, T. Ebrahimi, M. Barni: Watermarked 3-D mesh quality assessment. "
    "IEEE Transactions on Multimedia 9(2), 2007.";

const char* kCommonHelp = R"(3DWPM (3D Watermarking Perception Metric, Corsini, Drelie Gelasca, Ebrahimi & Barni
2007) compares a global roughness rho of the two meshes:

  3DWPM = ln( x + k ) - ln( k ),   x = (rho(distorted) - rho(reference)) / rho(reference)

k > 0 makes the score 0 when the roughness did not change; it is a parameter (--k, default
1e-4). The natural logarithm is used; a base-10 score is 0.4343 times this one.
The paper measures watermarks, which only add roughness; the printed formula has no value
once the roughness drops by more than k (smoothing). --change picks the reading:
  absolute (default)  x = |rho1 - rho0| / rho0: a smoother mesh scores like a rougher one.
  increase            x = max(rho1 - rho0, 0) / rho0: the watermarking case; smoothing scores 0.
The signed relative change is reported as "relative_change".

Each roughness belongs to one mesh, so the meshes may differ in connectivity and vertex
count; both must be triangle meshes. The score is invariant to a translation or rotation of
either mesh, and to a uniform scaling of either mesh (3dwpm1: angles have no size) or of
both together (3dwpm2: its roughness is a length). rho is the area-weighted mean (a third of the incident face
areas per vertex) of a per-vertex roughness. Identical meshes give 0; lower is better. A
flat reference (rho = 0) with a rough distorted mesh has no relative change: refused.

Maps: "reference_roughness" (on the reference), "distorted_roughness" (on the distorted
mesh) and, when the meshes share their connectivity, "roughness_difference" = distorted -
reference per vertex (on the distorted mesh).

)";

const char* kDihedralHelp = R"(3dwpm1: roughness from dihedral angles, multi-scale (Corsini et al. 2007). theta_e is the
angle between the normals of the two faces of an interior edge (0 where the surface is flat
across it). The roughness of a vertex v is the mean over s = 1..--scales of the population
variance of theta_e over the edges with both ends within s edges of v: a smooth or evenly
curved region has even angles (variance ~0), bumps and noise make them uneven. Boundary
edges and edges of zero-area faces carry no angle.)";

const char* kSmoothingHelp =
    R"(3dwpm2: roughness from smoothing (Drelie Gelasca, Ebrahimi, Corsini & Barni 2005): a rough
surface moves a lot when smoothed, a smooth one hardly. The mesh is smoothed with Taubin's
lambda|mu filter (--iterations pairs, defaults lambda 0.6307, mu -0.6732: Taubin 1995's
pass-band k_PB = 0.1) with boundary vertices held; the roughness of a vertex is the distance
it moved along the smoothed surface's normal, |(p - s).n| (tangential sliding of the
smoothing is not roughness). Boundary vertices are left out of rho.)";

MetricResult wpm(const std::string& id, const Mesh& reference, const Mesh& distorted, const WpmParams& p,
                 Progress& progress) {
  WpmResult r = compute_3dwpm(reference, distorted, p, progress);
  const char* unit = p.kind == RoughnessKind::Dihedral ? "rad^2" : "";
  MetricResult out;
  out.add(id, r.score, "", "ln(x + k) - ln(k), x the relative roughness change");
  out.add("relative_change", r.relative_change, "", "(rho1 - rho0) / rho0, signed");
  out.add("reference_roughness", r.reference_roughness, unit, "global roughness rho0 of the reference");
  out.add("distorted_roughness", r.distorted_roughness, unit, "global roughness rho1 of the distorted mesh");
  out.notes.push_back(std::string("change: ") + (p.change == RoughnessChange::Increase ? "increase" : "absolute"));
  if (r.difference_map.empty()) out.notes.push_back("connectivities differ: no per-vertex roughness difference");
  out.maps.push_back({"reference_roughness", MapDomain::Reference, std::move(r.reference_map), unit});
  out.maps.push_back({"distorted_roughness", MapDomain::Distorted, std::move(r.distorted_map), unit});
  if (!r.difference_map.empty())
    out.maps.push_back({"roughness_difference", MapDomain::Distorted, std::move(r.difference_map), unit});
  return out;
}

// cost: seconds per million vertices (meshqa bench, armadillo.off, 2 cores).
// cost: s per million vertices (meshqa bench); memory: bytes per vertex beyond the
// meshes (/usr/bin/time -v, armadillo subdivided once vs its Laplacian copy).
MetricInfo wpm_info(const char* id, const char* name, const char* what, std::string help, const char* source,
                    double cost, double memory) {
  MetricInfo i;
  i.id = id;
  i.name = name;
  i.version = "1.0";
  i.cost = cost;
  i.memory = memory;
  i.description = std::string("Log relative change of the global surface roughness, roughness from ") + what + ".";
  i.citation = std::string(kCitation) + source;
  i.help = std::move(help);
  i.requirements = {Requirement::TriangleMesh, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "";
  i.best = 0;
  i.worst = std::numeric_limits<double>::infinity();
  return i;
}

ParamBinding<WpmParams> common_parameters() {
  ParamBinding<WpmParams> p;
  p.bind("k", &WpmParams::k)
      .with_label("k")
      .with_range(1e-12, 1e6)
      .with_help("Offset inside the logarithm: the score is ln(1 + x/k).");
  p.bind_choice("change", &WpmParams::change,
                {{"absolute", RoughnessChange::Absolute}, {"increase", RoughnessChange::Increase}})
      .with_label("Roughness change")
      .with_help("absolute: |rho1 - rho0|/rho0; increase: only added roughness counts (the paper's case).");
  return p;
}

// The kind is what tells the two metrics apart, so it is fixed rather than a parameter.
auto run_as(RoughnessKind kind, const std::string& id) {
  return [kind, id](const Mesh& ref, const Mesh& dist, WpmParams p, Progress& progress) {
    p.kind = kind;
    return wpm(id, ref, dist, p, progress);
  };
}

std::shared_ptr<const Metric> wpm1() {
  ParamBinding<WpmParams> p = common_parameters();
  p.bind("scales", [](WpmParams& w) -> int& { return w.dihedral.scales; })
      .with_label("Scales")
      .with_range(1, 8)
      .with_unit("rings")
      .with_help("Ring sizes 1..scales whose dihedral-angle variances are averaged.");
  return make_metric(wpm_info("3dwpm1", "3DWPM1", "dihedral angles", std::string(kCommonHelp) + kDihedralHelp,
                              " Dihedral-angle roughness: ibid.", 2.2, 15),
                     p, scale_free(run_as(RoughnessKind::Dihedral, "3dwpm1")));
}

std::shared_ptr<const Metric> wpm2() {
  ParamBinding<WpmParams> p = common_parameters();
  p.bind("iterations", [](WpmParams& w) -> int& { return w.smoothing.iterations; })
      .with_label("Smoothing iterations")
      .with_range(1, 1000)
      .with_help("Taubin lambda|mu pairs applied to get the smoothed copy.");
  p.bind("lambda", [](WpmParams& w) -> double& { return w.smoothing.lambda; })
      .with_label("lambda")
      .with_range(1e-6, 1)
      .with_help("Taubin's shrinking factor.");
  p.bind("mu", [](WpmParams& w) -> double& { return w.smoothing.mu; })
      .with_label("mu")
      .with_range(-1, -1e-6)
      .with_help("Taubin's inflating factor; must be below -lambda.");
  return make_metric(wpm_info("3dwpm2", "3DWPM2", "smoothing", std::string(kCommonHelp) + kSmoothingHelp,
                              " Smoothing roughness: E. Drelie Gelasca, T. Ebrahimi, M. Corsini, M. Barni: Objective "
                              "evaluation of the perceptual quality of 3D watermarking, ICIP 2005.",
                              1.0, 90),
                     p, scale_free(run_as(RoughnessKind::Smoothing, "3dwpm2")));
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {meshqa::wpm1(), meshqa::wpm2()}; }
