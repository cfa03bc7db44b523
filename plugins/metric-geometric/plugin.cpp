// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: geometric distances as the `hausdorff` and `rms` metrics.
#include <cstdint>
#include <limits>

#include "geometric_distance.h"
#include "meshqa/sdk.h"
#include "unit_scale.h"

namespace meshqa {
namespace {

const char* const kMetroCitation =
    "P. Cignoni, C. Rocchini, R. Scopigno, \"Metro: measuring error on simplified surfaces\", "
    "Computer Graphics Forum 17(2), 1998.";

const char* const kHausdorffHelp =
    "Directions. ref_to_dist_* takes points of the reference and measures their distance to the closest\n"
    "point of the distorted surface (exact point-triangle distance through an AABB tree, not the\n"
    "distance to the closest vertex); dist_to_ref_* goes the other way. Each value is also given divided\n"
    "by the bounding-box diagonal of the reference (*_relative).\n"
    "\n"
    "Mean, RMS and min. Each mesh gets --samples points spread uniformly by area over its faces (each\n"
    "face gets its share samples * area_f / area to within one point, by systematic sampling, and\n"
    "uniform points inside it; drawn from --seed, so a run gives the same numbers whatever the number\n"
    "of threads). mean and rms are taken over these face points: estimates of the area-weighted averages\n"
    "(1/|A|) * integral over A of d(p, B) and of d(p, B)^2 (then the square root). min is over the face\n"
    "points and the vertices.\n"
    "\n"
    "Max. The one-sided Hausdorff distance max_p d(p, B) is not left to the sampling luck: starting from\n"
    "the vertices and face points, every face is bounded from above (d changes no faster than p moves;\n"
    "and the distance to one fixed triangle of B is convex, so over a piece of face it peaks at a\n"
    "corner), and the pieces whose bound exceeds the largest distance found are split in four and\n"
    "measured again, until no piece could hold a distance more than 0.01 % larger. *_max is the largest\n"
    "distance measured (attained at a point of the surface); *_max_bound an upper bound of the true\n"
    "value (within 0.01 % of *_max unless the refinement hit its size limit).\n"
    "\n"
    "Symmetric values. hausdorff = max(ref_to_dist_max, dist_to_ref_max) (the headline), with\n"
    "hausdorff_bound likewise; mean and rms are over the union of both meshes' face points (with equal\n"
    "counts: the average of the two means, and the square root of the average of the two mean squares).\n"
    "\n"
    "Maps. distance_to_reference: each distorted vertex to the reference surface; distance_to_distorted:\n"
    "each reference vertex to the distorted surface. Isolated vertices get a value in the maps but do not\n"
    "count in the statistics.\n"
    "\n"
    "Point sets. When the distorted file has vertices and no faces (a scan), each point is measured\n"
    "exactly to the reference surface: hausdorff is then the one-sided distance from the points to the\n"
    "reference, with mean, rms and dist_to_ref_* over the points (each counts once); the other direction\n"
    "and the symmetric values are not defined. The reference must be a surface.\n"
    "\n"
    "MeshLab. Its \"Hausdorff Distance\" filter measures one direction per run: Sampled Mesh = reference\n"
    "and Target Mesh = distorted corresponds to ref_to_dist_*, swapped to dist_to_ref_*. Its max is the\n"
    "largest sampled distance, so it can fall short of the true value, which ours brackets. Its mean\n"
    "and RMS average vertex, edge and face samples alike, with a third of them at vertices, so they lean\n"
    "towards the distances at vertices; ours weigh the surface evenly. On the armadillo against its\n"
    "smoothed copy the two differ by 1 to 6 %.\n"
    "\n"
    "The default sample count, max(100000, 2 x reference vertex count), keeps mean and RMS within\n"
    "0.2 % of a run ten times denser on a 26k-vertex model.";

const char* const kRmsHelp =
    "Vertex j of the reference is paired with vertex j of the distorted mesh, so the two must have the\n"
    "same vertex count and order (a smoothed or noised copy, not a remeshed one; use `hausdorff` for\n"
    "meshes of different connectivity). Scalars: rms, max (largest displacement), and both divided by\n"
    "the bounding-box diagonal of the reference (rms_relative, max_relative). Map: displacement,\n"
    "|x_j - y_j| for each distorted vertex.";

MetricInfo distance_info(const char* id, const char* name, const char* description, const char* help) {
  MetricInfo i;
  i.id = id;
  i.name = name;
  i.version = "1.0";
  i.description = description;
  i.citation = kMetroCitation;
  i.help = help;
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "mesh units";
  i.best = 0;
  i.worst = std::numeric_limits<double>::infinity();
  return i;
}

std::shared_ptr<const Metric> hausdorff_metric() {
  MetricInfo i = distance_info(
      "hausdorff", "Hausdorff distance",
      "Surface-to-surface distances as in Metro and MeshLab's \"Hausdorff Distance\": one-sided and symmetric "
      "Hausdorff distance, mean and RMS distance, in both directions. Works between meshes of any connectivity.",
      kHausdorffHelp);
  i.requirements = {Requirement::TriangleMesh, Requirement::FiniteCoordinates, Requirement::DistortedMayBePoints};
  // meshqa bench on bunny2503 and armadillo (2 cores): at least 100000 samples, so
  // small meshes cost a fixed 0.18 s.
  i.cost = 9.7;
  i.cost_per_call = 0.18;
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 300;

  ParamBinding<SurfaceDistanceParams> p;
  p.bind("samples", &SurfaceDistanceParams::samples)
      .with_label("Face samples")
      .with_range(1, 1e9)
      .with_help(
          "Area-uniform random points on the faces of each mesh, for the mean, RMS and min distances (the "
          "max is refined separately). More: closer estimates, slower.")
      .with_mesh_default([](const Mesh& m) { return ParamValue(default_face_samples(m)); },
                         "max(100000, 2 x the reference's vertex count)");
  p.bind("seed", &SurfaceDistanceParams::seed)
      .with_label("Random seed")
      .with_help("Seed of the face sampling; the same seed gives the same numbers.");
  return make_metric(
      i, p, scale_lengths([](const Mesh& ref, const Mesh& dist, const SurfaceDistanceParams& q, Progress& progress) {
        if (dist.number_of_faces() == 0) return point_set_result(point_set_distance(ref, dist, q, progress));
        return hausdorff_result(surface_distance(ref, dist, q, progress));
      }));
}

std::shared_ptr<const Metric> rms_metric() {
  MetricInfo i = distance_info("rms", "Vertex RMS",
                               "Root mean square of the displacement of corresponding vertices, sqrt(mean_j |x_j - "
                               "y_j|^2), and the largest displacement.",
                               kRmsHelp);
  i.requirements = {Requirement::SameVertexCount, Requirement::FiniteCoordinates};
  i.cost = 0.01;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  return make_metric(i, ParamBinding<NoParams>(),
                     scale_lengths([](const Mesh& ref, const Mesh& dist, NoParams, Progress& progress) {
                       return rms_result(vertex_displacement(ref, dist, progress));
                     }));
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {meshqa::hausdorff_metric(), meshqa::rms_metric()}; }
