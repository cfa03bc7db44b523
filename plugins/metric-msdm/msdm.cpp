// SPDX-License-Identifier: GPL-3.0-or-later
#include "msdm.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <utility>

#include "exp_lanes.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "rank_pairing.h"
#include "side_by_side.h"
#include "surface_graph.h"
#include "window_walk.h"

namespace meshqa {
namespace {

constexpr double kStructureWeight = 0.5;  // MEPP: weight of S against L and C

using Samples = WindowSamples;

struct Scratch {
  WindowWalker walker;
  Samples reference, distorted;
  // Gaussian weights: of each window around its own mesh's vertex, and of the
  // reference window around the distorted mesh's vertex.
  std::vector<double> reference_weight, distorted_weight, reference_weight_across;
  RankPairing pairing;
  std::vector<std::uint32_t> reference_pair, distorted_pair;  // each sample's partner in the other window
};

// The Gaussian weight of each sample around `centre`.
void weights_around(const Samples& samples, const double* centre, double sigma, std::vector<double>& w) {
  const SamplePoints& p = samples.at;
  w.resize(samples.size());
  const GaussianPoints points{p.x.data(),
                              p.y.data(),
                              p.z.data(),
                              samples.size(),
                              {centre[0], centre[1], centre[2]},
                              1.0 / (2.0 * sigma * sigma)};
  gaussian_weights(points, w.data());
}

// The sums below run over both windows side by side (side_by_side.h); each keeps the
// order it would have alone.
struct WeightedSums {
  double weight = 0, sum = 0;
  void add(double w, double x) { weight += w, sum += w * x; }
};

struct Moments {
  double mean = 0, variance = 0, deviation = 0;
};

struct WindowStatistics {
  Moments x, y;
  double covariance = 0;
};

// Weighted means, variances and deviations of the curvature of both windows
// (weights wx and wy), and the mean of the two halves of MEPP's covariance: Σ w_i
// (x_i − mean_x)(y_pair(i) − mean_y) / Σ w_i over the samples of one window, each
// paired with a sample of the other by MEPP's rank-window matching, and the same from
// the other window. MEPP weights both halves by the distance to the distorted mesh's
// vertex: wx_across for x, wy for y. The variances and the covariance share a pass.
WindowStatistics window_statistics(const Samples& x, const std::vector<double>& wx,
                                   const std::vector<double>& wx_across, const Samples& y,
                                   const std::vector<double>& wy, Scratch& s) {
  s.pairing.pair_both(x.at, y.at, s.reference_pair, s.distorted_pair);
  WeightedSums sx, sy;
  side_by_side(
      x.size(), [&](std::size_t i) { sx.add(wx[i], x.value[i]); }, y.size(),
      [&](std::size_t i) { sy.add(wy[i], y.value[i]); });
  const double mx = sx.sum / sx.weight, my = sy.sum / sy.weight;
  // (w (x − mean_x)) (y − mean_y), in MEPP's order: exactly the variance for
  // identical windows. The y half's weights are wy, whose sum sy holds.
  double vx = 0, vy = 0, across = 0, from_x = 0, from_y = 0;
  side_by_side(
      x.size(),
      [&](std::size_t i) {
        const double d = x.value[i] - mx;
        vx += wx[i] * d * d;
        across += wx_across[i];
        from_x += wx_across[i] * d * (y.value[s.reference_pair[i]] - my);
      },
      y.size(),
      [&](std::size_t i) {
        const double d = y.value[i] - my;
        vy += wy[i] * d * d;
        from_y += wy[i] * d * (x.value[s.distorted_pair[i]] - mx);
      });
  WindowStatistics out;
  out.x.mean = mx, out.y.mean = my;
  out.x.variance = vx / sx.weight, out.y.variance = vy / sy.weight;
  out.x.deviation = std::sqrt(out.x.variance), out.y.deviation = std::sqrt(out.y.variance);
  out.covariance = (from_x / across + from_y / sy.weight) / 2;
  return out;
}

struct Fields {
  const SurfaceGraph& reference;
  const SurfaceGraph& distorted;
  const WindowMesh& reference_windows;
  const WindowMesh& distorted_windows;
};

double local_msdm(const Fields& f, std::uint32_t v, double radius, double sigma, Scratch& s) {
  s.walker.collect(f.reference_windows, f.distorted_windows, v, radius, s.reference, s.distorted);
  if (s.reference.size() == 0 || s.distorted.size() == 0) return 0;  // isolated vertex
  weights_around(s.reference, f.reference.position(v), sigma, s.reference_weight);
  weights_around(s.distorted, f.distorted.position(v), sigma, s.distorted_weight);
  weights_around(s.reference, f.distorted.position(v), sigma, s.reference_weight_across);
  const WindowStatistics w =
      window_statistics(s.reference, s.reference_weight, s.reference_weight_across, s.distorted, s.distorted_weight, s);
  const Moments &x = w.x, &y = w.y;
  const double cov = w.covariance;
  // σxσy as √(σx²σy²): the same value, and exactly the covariance for identical windows.
  const double sxy = std::sqrt(x.variance * y.variance);
  const double luminance = std::abs(x.mean - y.mean) / (std::max(x.mean, y.mean) + 1);
  const double contrast = std::abs(x.deviation - y.deviation) / (std::max(x.deviation, y.deviation) + 1);
  const double structure = std::abs(sxy - cov) / (sxy + 1);
  const double cubes = luminance * luminance * luminance + contrast * contrast * contrast +
                       kStructureWeight * structure * structure * structure;
  return std::cbrt(cubes / (2 + kStructureWeight));
}

void check_inputs(const Mesh& reference, const Mesh& distorted, const MsdmParams& p) {
  if (!(p.curvature_radius > 0) || !(p.window_radius > 0) || !(p.sigma > 0) || !std::isfinite(p.curvature_radius) ||
      !std::isfinite(p.window_radius) || !std::isfinite(p.sigma))
    throw ParameterError("MSDM radii must be positive and finite");
  if (reference.number_of_vertices() == 0 || reference.number_of_faces() == 0)
    throw PreconditionError("MSDM needs non-empty meshes");
  if (!same_connectivity(reference, distorted))
    throw PreconditionError(
        "MSDM needs meshes with the same connectivity (vertex j of one is vertex j of the other); "
        "use msdm2 for meshes of different connectivity");
  if (!(max_dimension(reference) > 0)) throw PreconditionError("the reference mesh has no extent");
}

}  // namespace

MsdmResult compute_msdm(const Mesh& reference, const Mesh& distorted, const MsdmParams& params, Progress& progress) {
  check_inputs(reference, distorted, params);
  const double maxdim = max_dimension(reference);
  // Numbered alike, so that graph vertex v is vertex v of both meshes.
  const std::pair<SurfaceGraph, SurfaceGraph> graphs = make_surface_graphs(reference, distorted);
  const SurfaceGraph& reference_graph = graphs.first;
  const SurfaceGraph& distorted_graph = graphs.second;
  const double h = params.curvature_radius * maxdim;
  WindowMesh reference_windows(reference_graph), distorted_windows(distorted_graph);
  progress.set_stage("curvature", 0.0, 0.1);
  auto [reference_curvature, distorted_curvature] =
      mean_absolute_curvature_of_both(reference_windows, distorted_windows, h, progress);
  for (double& c : reference_curvature) c *= maxdim;
  for (double& c : distorted_curvature) c *= maxdim;
  reference_windows.set_field(reference_curvature);
  distorted_windows.set_field(distorted_curvature);

  progress.set_stage("local statistics", 0.1, 1.0);
  const Fields fields{reference_graph, distorted_graph, reference_windows, distorted_windows};
  const double radius = params.window_radius * maxdim;
  const double sigma = params.sigma * maxdim;
  const std::size_t n = reference_graph.vertex_count();
  MsdmResult result;
  result.local.assign(n, 0.0);
  tbb::enumerable_thread_specific<Scratch> scratch;
  WorkCounter counter(progress, n);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, n, 64), [&](const tbb::blocked_range<std::size_t>& r) {
    Scratch& s = scratch.local();
    for (std::size_t v = r.begin(); v != r.end(); ++v)
      result.local[v] = local_msdm(fields, static_cast<std::uint32_t>(v), radius, sigma, s);
    counter.add(r.size());
  });
  double sum_cubes = 0;
  for (double l : result.local) sum_cubes += l * l * l;
  result.value = std::cbrt(sum_cubes / static_cast<double>(n));
  result.local = to_mesh_order(reference_graph, result.local);
  return result;
}

}  // namespace meshqa
