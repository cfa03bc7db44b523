// SPDX-License-Identifier: GPL-3.0-or-later
#include "msdm.h"

#include <tbb/blocked_range.h>
#include <tbb/enumerable_thread_specific.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

#include "curvature.h"
#include "exp_lanes.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"
#include "meshqa/progress.h"
#include "rank_pairing.h"
#include "sphere_walk.h"
#include "surface_graph.h"
#include "window_walk.h"

namespace meshqa {
namespace {

constexpr double kStructureWeight = 0.5;  // MEPP: weight of S against L and C

using Samples = WindowSamples;

struct Scratch {
  WindowWalker walker;
  Samples reference, distorted;
  std::vector<double> reference_weight, distorted_weight;
  RankPairing pairing;
  std::vector<std::uint32_t> pair;  // of one half of the covariance at a time
};

void gaussian_weights(const Samples& samples, const double* centre, double sigma, std::vector<double>& w) {
  const double k = 1.0 / (2.0 * sigma * sigma);
  const SamplePoints& p = samples.at;
  w.resize(samples.size());
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double d[3] = {p.x[i] - centre[0], p.y[i] - centre[1], p.z[i] - centre[2]};
    w[i] = -(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) * k;
  }
  exp_lanes(w.data(), w.data(), w.size());
}

struct Moments {
  double mean = 0, variance = 0, deviation = 0;
};

Moments weighted_moments(const Samples& samples, const std::vector<double>& w) {
  double sw = 0, sum = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) sw += w[i], sum += w[i] * samples.value[i];
  Moments m;
  m.mean = sum / sw;
  double var = 0;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const double d = samples.value[i] - m.mean;
    var += w[i] * d * d;
  }
  m.variance = var / sw;
  m.deviation = std::sqrt(m.variance);
  return m;
}

// Σ w_i (x_i − mean_from)(y_{pair(i)} − mean_to) / Σ w_i over the samples of `from`,
// each paired with a sample of `to` by MEPP's rank-window matching.
double half_covariance(const Samples& from, const std::vector<double>& w, double mean_from, const Samples& to,
                       double mean_to, Scratch& s) {
  std::vector<std::uint32_t>& pair = s.pair;
  s.pairing.pair(from.at, to.at, pair);
  double sw = 0, sum = 0;
  for (std::size_t i = 0; i < from.size(); ++i) {
    sw += w[i];
    sum += w[i] * (from.value[i] - mean_from) * (to.value[pair[i]] - mean_to);
  }
  return sum / sw;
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
  gaussian_weights(s.reference, f.reference.position(v), sigma, s.reference_weight);
  gaussian_weights(s.distorted, f.distorted.position(v), sigma, s.distorted_weight);
  const Moments x = weighted_moments(s.reference, s.reference_weight);
  const Moments y = weighted_moments(s.distorted, s.distorted_weight);
  // MEPP weights both halves of the covariance by the distance to the distorted
  // mesh's vertex.
  gaussian_weights(s.reference, f.distorted.position(v), sigma, s.reference_weight);
  const double cov = (half_covariance(s.reference, s.reference_weight, x.mean, s.distorted, y.mean, s) +
                      half_covariance(s.distorted, s.distorted_weight, y.mean, s.reference, x.mean, s)) /
                     2;
  // σxσy as √(σx²σy²): the same value, and exactly the covariance for identical windows.
  const double sxy = std::sqrt(x.variance * y.variance);
  const double luminance = std::abs(x.mean - y.mean) / (std::max(x.mean, y.mean) + 1);
  const double contrast = std::abs(x.deviation - y.deviation) / (std::max(x.deviation, y.deviation) + 1);
  const double structure = std::abs(sxy - cov) / (sxy + 1);
  const double cubes = luminance * luminance * luminance + contrast * contrast * contrast +
                       kStructureWeight * structure * structure * structure;
  return std::cbrt(cubes / (2 + kStructureWeight));
}

std::vector<double> curvature_field(const SurfaceGraph& graph, double radius, double maxdim, Progress& progress) {
  std::vector<double> field = mean_absolute_curvature(graph, radius, EdgeRule::MeppOutward, progress);
  for (double& c : field) c *= maxdim;
  return field;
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
  const SurfaceGraph reference_graph = make_surface_graph(reference);
  // Numbered like the reference, so that graph vertex v is vertex v of both meshes.
  const SurfaceGraph distorted_graph = make_surface_graph(distorted, reference_graph);
  const double h = params.curvature_radius * maxdim;
  progress.set_stage("curvature of the reference", 0.0, 0.05);
  const std::vector<double> reference_curvature = curvature_field(reference_graph, h, maxdim, progress);
  progress.set_stage("curvature of the distorted mesh", 0.05, 0.1);
  const std::vector<double> distorted_curvature = curvature_field(distorted_graph, h, maxdim, progress);

  progress.set_stage("local statistics", 0.1, 1.0);
  const WindowMesh reference_windows(reference_graph, reference_curvature);
  const WindowMesh distorted_windows(distorted_graph, distorted_curvature);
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
