// SPDX-License-Identifier: GPL-3.0-or-later
// Principal curvatures from the normal-cycle curvature tensor of Cohen-Steiner &
// Morvan ("Restricted Delaunay triangulations and normal cycle", SoCG 2003), over
// the sphere-clipped neighbourhood of each vertex, as MEPP and MEPP2 compute it:
//
//   T(v) = 1/(π r²) · Σ_{walked edges e} β(e) · |e ∩ B(v, r)| · ê êᵀ
//
// β the signed dihedral angle of e, |e ∩ B| the part of the edge inside the ball,
// normalised by the area of the disc of radius r. The eigenvector of T with the
// smallest |eigenvalue| is the normal; the other two eigenvalues are the principal
// curvatures, each belonging to the direction perpendicular to its eigenvector.
//
// Which edges count is the EdgeRule of sphere_walk.h: MEPP's outward edges (what
// MSDM and MSDM2 are defined with; about 10–20 % below the true curvature on smooth
// surfaces) or every edge meeting the ball once (the estimate of the paper, which
// converges to the true curvature).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "sphere_walk.h"
#include "surface_graph.h"

namespace meshqa {

class Progress;

struct PrincipalCurvature {
  // Signed: positive where the surface bends away from its normal (a sphere with
  // outward normals has kmin = kmax = 1/R); kmin ≤ kmax.
  double kmin = 0;
  double kmax = 0;
  std::array<double, 3> dir_min{0, 0, 0};  // unit principal directions (zero where undefined)
  std::array<double, 3> dir_max{0, 0, 0};
};

// The sum of T over walked edges, its upper triangle: β · |e ∩ B| · ê êᵀ per edge e,
// which is (β / |e|) · f · e eᵀ with f the part of e inside the ball, so that the
// edge's weight β / |e| (SurfaceGraph::tensor_weight) is computed once per edge and
// the walks need no square root or division per edge.
struct TensorSum {
  double xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  // One edge (p(to) − p(from)) of weight β / |e|, clipped to `fraction` of its
  // length; nothing where weight · fraction is zero. Inline: the walks call it for
  // every edge.
  void add(double weight, const double* edge, double fraction) {
    const double c = weight * fraction;
    if (c == 0) return;
    const double s[3] = {c * edge[0], c * edge[1], c * edge[2]};
    xx += s[0] * edge[0];
    xy += s[0] * edge[1];
    xz += s[0] * edge[2];
    yy += s[1] * edge[1];
    yz += s[1] * edge[2];
    zz += s[2] * edge[2];
  }
  // The tensor of a ball of `radius`: the sum over the area of its disc.
  std::array<double, 9> tensor(double radius) const;
  static double disc_area(double radius) { return M_PI * radius * radius; }
};

// The tensors of a block of vertices, one array per entry, whose (|kmin| + |kmax|) / 2
// the vector eigenvalue code computes together (principal_lanes.h).
class TensorBlock {
 public:
  // Room for n tensors.
  void resize(std::size_t n);
  // Tensor i: a ball's sum over the area of its disc, as TensorSum::tensor divides it.
  void set(std::size_t i, const TensorSum& sum, double area) {
    entries_[0][i] = sum.xx / area, entries_[1][i] = sum.xy / area, entries_[2][i] = sum.xz / area;
    entries_[3][i] = sum.yy / area, entries_[4][i] = sum.yz / area, entries_[5][i] = sum.zz / area;
  }
  // (|kmin| + |kmax|) / 2 of tensors 0 .. n−1 into out[0, n), 0 where not finite.
  void mean_absolute(std::size_t n, double* out) const;

 private:
  std::array<std::vector<double>, 6> entries_;
};

// The curvature tensor of one vertex (row-major 3×3), over the ball of `radius`.
std::array<double, 9> curvature_tensor(const SurfaceGraph& graph, std::uint32_t vertex, double radius, EdgeRule rule,
                                       WalkBuffers& buffers);

// Principal curvatures and directions of a symmetric tensor as above.
PrincipalCurvature principal_curvature(const std::array<double, 9>& tensor);

// Every vertex, in parallel, indexed by graph vertex (SurfaceGraph::mesh_index maps
// back to the mesh's order). \throw ParameterError for a radius that is not
// positive and finite. \throw Cancelled on request.
std::vector<PrincipalCurvature> principal_curvatures(const SurfaceGraph& graph, double radius, EdgeRule rule,
                                                     Progress& progress);

// Only (|kmin| + |kmax|) / 2 per vertex, the field MSDM and MSDM2 compare; cheaper
// (eigenvalues only) and one double per vertex. Same errors as above.
std::vector<double> mean_absolute_curvature(const SurfaceGraph& graph, double radius, EdgeRule rule,
                                            Progress& progress);

// The same for several radii (ascending, at most 255) in one nested walk per vertex:
// element k holds the field of radii[k]. Equal to calling the above per radius, up
// to the order of the sums (a few ulps). Same errors, and ParameterError for radii
// that do not ascend.
std::vector<std::vector<double>> mean_absolute_curvatures(const SurfaceGraph& graph, const std::vector<double>& radii,
                                                          EdgeRule rule, Progress& progress);

}  // namespace meshqa
