// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: Lavoué et al.'s MSDM (2006) as the `msdm` metric.
#include "meshqa/sdk.h"
#include "msdm.h"
#include "unit_scale.h"

namespace meshqa {
namespace {

const char* kHelp = R"(MSDM compares the curvature statistics of local windows around corresponding
vertices (vertex j of the reference with vertex j of the distorted mesh), as MEPP's
MSDM component (src/components/Distance/MSDM) computes it. maxdim is the largest side
of the reference's bounding box.

  walk        both neighbourhoods below are walked as MEPP walks them: depth first from
              the vertex (a stack), each vertex's neighbours in the order of CGAL's
              halfedges_around_target (clockwise); the vertex's own edges are all
              taken, and from any other reached vertex v only the edges to w that point
              away from the centre o, (p(w) - p(v)).(p(v) - o) > 0; a reached vertex is
              expanded once; an edge that leaves the ball is clipped at the sphere.
  curvature   normal-cycle tensor of Cohen-Steiner & Morvan over the walked edges of the
              ball of radius --curvature-radius * maxdim (default 0.005: MEPP's dialog),
              normalised by pi r^2; c = (|kmin| + |kmax|)/2 * maxdim.
  window      the walked edges of the ball of radius --window-radius * maxdim (default
              0.015: MEPP), one sample per edge in the order of the walk (the vertex
              itself is not a sample): the edge's end vertex, or the point where it
              leaves the ball with the curvature interpolated there.
  weights     Gaussian, sigma = --sigma * maxdim (default 0.008: MEPP's constant), of the
              distance to the window's vertex.
  statistics  weighted means mu_x, mu_y and deviations s_x, s_y; the covariance s_xy is
              MEPP's: each sample is paired with the nearest sample of the other window
              among the ranks i - 2g .. i + 2g (g the difference of the window sizes), both
              halves weighted by the distance to the distorted mesh's vertex, averaged.
  local       L = |mu_x - mu_y| / (max(mu_x, mu_y) + 1),
              C = |s_x - s_y| / (max(s_x, s_y) + 1),
              S = |s_x s_y - s_xy| / (s_x s_y + 1)   ("+1" stabilisers: MEPP),
              LMSDM = ((L^3 + C^3 + 0.5 S^3) / 2.5)^(1/3) (MEPP's weights and exponent).
  pooling     MSDM = (mean of LMSDM^3)^(1/3); MEPP raises to 0.33333, which differs in
              the fifth significant digit at most.

Range: 0 for identical meshes, larger for more visible distortion; the global value
stays below 1 in practice. Because of MEPP's pairing the covariance is not bounded by
s_x s_y, so in windows of few samples S, and a local LMSDM, can exceed 1. The meshes
must have the same connectivity; use msdm2 for meshes of different connectivity.

Differences from MEPP, all in degenerate cases: faces of zero area have a zero normal;
an isolated vertex has LMSDM 0.

Map "lmsdm" on the distorted mesh: LMSDM of each vertex.)";

MetricResult msdm(const Mesh& reference, const Mesh& distorted, const MsdmParams& p, Progress& progress) {
  MsdmResult r = compute_msdm(reference, distorted, p, progress);
  MetricResult out;
  out.add("msdm", r.value, "", "(mean of LMSDM^3)^(1/3)");
  out.maps.push_back({"lmsdm", MapDomain::Distorted, std::move(r.local), ""});
  return out;
}

std::shared_ptr<const Metric> msdm_metric() {
  MetricInfo i;
  i.id = "msdm";
  i.name = "MSDM";
  i.version = "1.0";
  i.cost = 2.3;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 60;
  i.description =
      "Mesh structural distortion measure: curvature statistics of local windows around corresponding vertices.";
  i.citation =
      "G. Lavoue, E. Drelie Gelasca, F. Dupont, A. Baskurt, T. Ebrahimi, Perceptually driven 3D distance metrics "
      "with application to watermarking, SPIE 6312 (2006); as implemented in MEPP.";
  i.help = kHelp;
  i.requirements = {Requirement::SameConnectivity, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "";
  i.best = 0;
  i.worst = 1;

  ParamBinding<MsdmParams> p;
  p.bind("curvature-radius", &MsdmParams::curvature_radius)
      .with_label("Curvature radius")
      .with_range(1e-5, 0.5)
      .with_unit("x maxdim")
      .with_help("Radius of the curvature neighbourhood, as a fraction of the reference's largest side.");
  p.bind("window-radius", &MsdmParams::window_radius)
      .with_label("Window radius")
      .with_range(1e-5, 0.5)
      .with_unit("x maxdim")
      .with_help("Radius of the local windows, as a fraction of the reference's largest side.");
  p.bind("sigma", &MsdmParams::sigma)
      .with_label("Gaussian sigma")
      .with_range(1e-5, 0.5)
      .with_unit("x maxdim")
      .with_help("Width of the Gaussian weights, as a fraction of the reference's largest side.");
  return make_metric(i, p, scale_free(msdm));
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {msdm_metric()}; }
