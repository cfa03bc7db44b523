// SPDX-License-Identifier: GPL-3.0-or-later
// Geometric distances between two surfaces: Metro-style surface-to-surface
// distances (Hausdorff, mean, RMS) and the vertex-to-vertex RMS of meshes that
// share their vertex order.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "meshqa/mesh_fwd.h"
#include "meshqa/result.h"

namespace meshqa {

class Progress;

struct SurfaceDistanceParams {
  // Area-uniform random points put on the faces of each mesh, besides its vertices
  // (the count per mesh). They give the mean, RMS and min; the max is refined
  // separately and does not depend on them.
  std::int64_t samples = 100000;
  std::uint64_t seed = 1;  // same seed, same samples, same numbers
  bool parallel = true;    // TBB; the result does not depend on it
};

// The default face-sample count for a mesh: max(100000, 2 × vertex count).
std::int64_t default_face_samples(const Mesh& mesh);

// Distances from the points of one mesh to the surface of the other.
struct DistanceStats {
  // One-sided Hausdorff distance: the largest distance measured, found by refining
  // the faces (branch and bound) until max_bound, an upper bound of the distance of
  // every point of the surface, is within 0.01 % of it. Pathological inputs can make
  // the refinement stop at its size limit first: max_converged is then false.
  double max = 0;
  double max_bound = 0;
  bool max_converged = true;
  double min = 0;   // over the samples: vertices and face points
  double mean = 0;  // over the face points: area-weighted surface averages
  double rms = 0;
  std::size_t samples = 0;       // vertices and face points
  std::size_t face_samples = 0;  // the ones mean and RMS are taken over
};

struct SurfaceDistance {
  DistanceStats ref_to_dist;  // points of the reference, distances to the distorted surface
  DistanceStats dist_to_ref;  // points of the distorted, distances to the reference surface
  // max and max_bound of both, min of both; mean and RMS over the union of both
  // sets of face points.
  DistanceStats symmetric;
  double bbox_diagonal = 0;                       // of the reference; the relative values divide by it
  std::vector<double> reference_vertex_distance;  // each reference vertex to the distorted surface
  std::vector<double> distorted_vertex_distance;  // each distorted vertex to the reference surface
};

// Samples both surfaces and measures each sample's distance to the closest point of
// the other surface (AABB trees), then refines the maxima. The meshes may have any
// connectivity.
// \throw PreconditionError when a mesh has no face, a face that is not a triangle,
//        or no area.
// \throw ParameterError for a sample count below 1.
// \throw Cancelled when progress asks to stop.
SurfaceDistance surface_distance(const Mesh& reference, const Mesh& distorted, const SurfaceDistanceParams& params,
                                 Progress& progress);

// Distances from the points of a point set (a mesh without faces: a scan) to a
// reference surface, each measured exactly: the one direction defined between a
// point set and a surface.
struct PointSetDistance {
  DistanceStats points_to_ref;         // every point counts once (samples = face_samples = points)
  double bbox_diagonal = 0;            // of the reference
  std::vector<double> point_distance;  // in vertex order
};

// \throw PreconditionError when the reference is not a triangle mesh with area, or
//        the point set has no point.
// \throw Cancelled when progress asks to stop.
PointSetDistance point_set_distance(const Mesh& reference, const Mesh& points, const SurfaceDistanceParams& params,
                                    Progress& progress);

// The `hausdorff` metric's result for a point set: `hausdorff` is the one-sided
// distance from the points to the reference surface, with the dist_to_ref_* values;
// map distance_to_reference.
MetricResult point_set_result(const PointSetDistance& d);

// The `hausdorff` metric's result: headline `hausdorff` (symmetric, absolute), then
// symmetric and per-direction scalars, *_relative variants, sample counts and the
// diagonal; maps `distance_to_reference` (on the distorted mesh) and
// `distance_to_distorted` (on the reference).
MetricResult hausdorff_result(const SurfaceDistance& distance);

struct VertexDisplacement {
  double rms = 0;  // sqrt(mean_j |x_j - y_j|^2)
  double max = 0;
  double bbox_diagonal = 0;          // of the reference
  std::vector<double> displacement;  // |x_j - y_j| for each vertex j
};

// Pairs the j-th vertex of one mesh with the j-th vertex of the other.
// \throw PreconditionError when the vertex counts differ or there is no vertex.
// \throw Cancelled when progress asks to stop.
VertexDisplacement vertex_displacement(const Mesh& reference, const Mesh& distorted, Progress& progress);

// The `rms` metric's result: headline `rms`, then `rms_relative`, `max`,
// `max_relative`, `bbox_diagonal`; map `displacement` on the distorted mesh.
MetricResult rms_result(const VertexDisplacement& displacement);

}  // namespace meshqa
