// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: the seed paper's 3DrwPSNR as the `3drwpsnr` metric.
#include <cstdio>
#include <limits>

#include "meshqa/sdk.h"
#include "rwpsnr.h"

namespace meshqa {
namespace {

const char* kHelp = R"(The seed paper defines
  3DrwMSE  = (1/M) sum_j ( 2*|(x_j - y_j)/(x_j + y_j)| / (1 + var(y)) )^2
  3DrwPSNR = 10*log10( dx_max^2 / 3DrwMSE )
with x_j, y_j vertex j of the reference and of the distorted mesh (same vertex order),
var(y) "the variance of the distance between all the vertices of the deformed model" and
dx_max "the maximum distance of all vertices within the original model". The printed
formula is ambiguous; --variant picks the reading:

  paper (default)  the text phrase by phrase: r_j = 2*||x_j - y_j|| / ||x_j + y_j|| (norms of
                   the position vectors); var = population variance of all pairwise distances
                   between the distorted vertices; dx_max = diameter of the reference vertex set
                   (exact, through the convex hull); raw coordinates. Pairwise statistics are
                   exact up to --exact-limit vertices and above that estimated from --pairs
                   random pairs (seeded by --seed); the output says which, with the standard
                   error of the estimate and what it makes of 3DrwPSNR in dB.
  elementwise      the MATLAB-style reading (X-Y)./(X+Y) per coordinate (3M samples), with the
                   variance of each axis of the distorted coordinates; same dx_max. It explodes
                   where a coordinate changes sign or crosses zero: use with care.
  invariant        a repair, invariant to translation, rotation and uniform scale: both meshes
                   are mapped to (p - c)/L with c the reference centroid and L its bounding-box
                   diagonal; r_j = 2*||x'_j - y'_j|| / (||x'_j|| + ||y'_j||); var = variance of
                   ||y'_j||; dx_max = max_j ||x'_j||.

Caveats. The paper and invariant readings fall as damage grows, as a quality score should;
no reading reproduces the paper's printed numbers. The paper reading is strongly
scale-dependent (the 1 + var weight and dx_max^2 carry units): the same relative damage
scores ~50 dB on a model scaled by 0.01 and ~150 dB at native size, which is the spread the
paper reports across its models. Compare values only between meshes of similar size, or use
--variant invariant.

Guards. Identical meshes give 3DrwMSE = 0 and 3DrwPSNR = +inf (reported as "inf"). Where
x_j + y_j = 0 but x_j != y_j the quotient is undefined; the symmetric denominator
||x_j|| + ||y_j|| is used there instead (the term is then 2). A vertex that did not move
contributes 0. No NaN is ever produced.

Per-vertex map "weighted_relative_error": r_j / (1 + var) on the distorted mesh (for
elementwise, the RMS of the three coordinate terms).)";

const char* variant_name(RwpsnrVariant v) {
  return v == RwpsnrVariant::Paper ? "paper" : v == RwpsnrVariant::Elementwise ? "elementwise" : "invariant";
}

MetricResult rwpsnr(const Mesh& reference, const Mesh& distorted, const RwpsnrParams& p, Progress& progress) {
  RwpsnrResult r = compute_3drwpsnr(reference, distorted, p, progress);
  MetricResult out;
  out.add("3drwpsnr", r.psnr_db, "dB", "10 log10(dx_max^2 / 3DrwMSE)");
  out.add("3drwmse", r.mse, "", "weighted relative mean squared error");
  out.add("variance", r.variance, "", "var(y) as the variant defines it");
  out.add("dx_max", r.dx_max, "", "maximum distance within the reference, as the variant defines it");
  out.add("variance_stderr", r.variance_stderr, "", "standard error of the estimated variance (0 if exact)");
  out.add("3drwpsnr_stderr", r.psnr_stderr_db, "dB",
          "standard error of 3drwpsnr from the estimated variance (0 if exact)");
  out.add("pairs", static_cast<double>(r.pairs_used), "", "vertex pairs behind the variance");
  out.notes.push_back(std::string("variant: ") + variant_name(p.variant));
  if (r.variance_estimated) {
    char error[32];
    std::snprintf(error, sizeof error, "%.2g", r.psnr_stderr_db);
    out.notes.push_back("variance estimated from " + std::to_string(r.pairs_used) + " random pairs (seed " +
                        std::to_string(p.seed) + "): 3drwpsnr within ±" + error +
                        " dB (one standard error); --exact-limit " + std::to_string(r.per_vertex.size()) +
                        " computes it exactly");
  }
  if (r.mse == 0) out.notes.push_back("identical vertex positions: 3DrwMSE = 0, 3DrwPSNR = +inf");
  out.maps.push_back({"weighted_relative_error", MapDomain::Distorted, std::move(r.per_vertex), ""});
  return out;
}

std::shared_ptr<const Metric> rwpsnr_metric() {
  MetricInfo i;
  i.id = "3drwpsnr";
  i.name = "3DrwPSNR";
  i.version = "1.0";
  i.cost = 2.7;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 5;
  i.description =
      "3D relative weighted PSNR: relative vertex differences weighted by the spread of the distorted mesh (the "
      "seed paper's metric).";
  i.citation =
      "Application of the Laplacian smoothing on 3D static models and their evaluation by the new objective "
      "quality metric 3DrwPSNR (equations 1-2); after the 2D rwPSNR of Loukil et al., 2012.";
  i.help = kHelp;
  i.requirements = {Requirement::SameVertexCount, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::HigherIsBetter;
  i.unit = "dB";
  i.best = std::numeric_limits<double>::infinity();
  i.worst = -std::numeric_limits<double>::infinity();

  ParamBinding<RwpsnrParams> p;
  p.bind_choice("variant", &RwpsnrParams::variant,
                {{"paper", RwpsnrVariant::Paper},
                 {"elementwise", RwpsnrVariant::Elementwise},
                 {"invariant", RwpsnrVariant::Invariant}})
      .with_label("Reading of the formula")
      .with_help("paper: literal text; elementwise: per-coordinate quotient; invariant: scale-free repair.");
  p.bind("exact-limit", &RwpsnrParams::exact_limit)
      .with_label("Exact pairwise statistics up to")
      .with_min(2)
      .with_unit("vertices")
      .with_help("Above this vertex count the pairwise-distance variance is estimated from random pairs.");
  p.bind("pairs", &RwpsnrParams::sample_pairs)
      .with_label("Sampled pairs")
      .with_min(2)
      .with_help("Number of random vertex pairs for the estimated variance.");
  p.bind("seed", &RwpsnrParams::seed).with_label("Seed").with_help("Seed of the random pair sampler.");
  return make_metric(i, p, rwpsnr);
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {rwpsnr_metric()}; }
