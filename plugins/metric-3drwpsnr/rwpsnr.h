// SPDX-License-Identifier: GPL-3.0-or-later
// 3DrwPSNR, the seed paper's metric (equations 1 and 2):
//   3DrwMSE  = (1/M) Σ_j ( 2·|(x_j − y_j)/(x_j + y_j)| / (1 + var(y)) )²
//   3DrwPSNR = 10·log10( dx_max² / 3DrwMSE )
// The printed formula leaves the vector division, the variance and the maximum
// distance open; RwpsnrVariant names the three readings we offer.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "meshqa/mesh_fwd.h"

namespace meshqa {

class Progress;

enum class RwpsnrVariant {
  // The text read phrase by phrase: r_j = 2‖x_j − y_j‖ / ‖x_j + y_j‖; var = population
  // variance of all pairwise distances between distorted vertices; dx_max = diameter
  // of the reference vertex set; raw coordinates.
  Paper,
  // MATLAB-style (X−Y)./(X+Y) per coordinate (3M samples), per-axis variance of the
  // distorted coordinates, dx_max as in Paper. Explodes where a coordinate crosses 0.
  Elementwise,
  // Invariant to translation, rotation and uniform scale: both meshes are expressed
  // as (p − c)/L with c the reference centroid and L its bbox diagonal;
  // r_j = 2‖x'_j − y'_j‖ / (‖x'_j‖ + ‖y'_j‖); var = variance of ‖y'_j‖; dx_max = max ‖x'_j‖.
  Invariant,
};

struct RwpsnrParams {
  RwpsnrVariant variant = RwpsnrVariant::Paper;
  // Pairwise statistics (Paper) are exact up to this many vertices (O(M²) work),
  // and estimated from random pairs above it. The exact sum takes about 0.9 s at
  // 80,000 vertices on 2 cores with AVX2 (1.5 s at 104k; meshqa metric, whole process).
  std::int64_t exact_limit = 80000;
  std::int64_t sample_pairs = 4000000;
  std::uint64_t seed = 1;
};

struct RwpsnrResult {
  double psnr_db = 0;   // +inf when the meshes are identical
  double mse = 0;       // 3DrwMSE
  double variance = 0;  // var(y) as the variant defines it (mean of the axes for Elementwise)
  double dx_max = 0;
  bool variance_estimated = false;
  double variance_stderr = 0;      // standard error of the estimate (0 when exact)
  double psnr_stderr_db = 0;       // what that error makes of psnr_db (0 when exact)
  std::uint64_t pairs_used = 0;    // pairs behind the variance (Paper)
  std::vector<double> per_vertex;  // weighted relative error of each vertex
};

// \throw PreconditionError when the vertex counts differ or a mesh is empty;
// Error when the reference has zero extent. \throw Cancelled on request.
RwpsnrResult compute_3drwpsnr(const Mesh& reference, const Mesh& distorted, const RwpsnrParams& params,
                              Progress& progress);

// Building blocks, exposed for tests.
using Points = std::vector<std::array<double, 3>>;

struct PairwiseDistanceStats {
  double mean = 0;
  double variance = 0;  // population variance over all (or the sampled) pairs
  bool estimated = false;
  double variance_stderr = 0;
  std::uint64_t pairs = 0;
};

// Mean and population variance of ‖p_i − p_j‖ over all pairs i < j: exact when
// points.size() <= exact_limit, else the mean is estimated from sample_pairs random
// pairs (the mean of squares is always exact, from the centroid identity).
PairwiseDistanceStats pairwise_distance_stats(const Points& points, std::int64_t exact_limit, std::int64_t sample_pairs,
                                              std::uint64_t seed, Progress& progress);

// Largest distance between two points of the set (exact, through the convex hull).
double point_set_diameter(const Points& points);

}  // namespace meshqa
