// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: the Dihedral Angle Mesh Error as the `dame` metric.
#include <string>

#include "dame.h"
#include "meshqa/sdk.h"
#include "unit_scale.h"

namespace meshqa {
namespace {

const char* kHelp = R"(Definition. For every edge e with two faces, the oriented dihedral angle phi_e in (-pi, pi] is
the angle between the unit normals n1, n2 of its faces, atan2((n1 x n2) . e/|e|, n1 . n2): positive
on a convex edge, negative on a concave one, so that flattening a ridge and folding it the other way
are told apart. With dphi_e = |phi_e(reference) - phi_e(distorted)| taken on the circle (in [0, pi]),

  DAME = (1/|E|) sum_e dphi_e * m_e * v_e        (radians; 0 for identical meshes)

over the |E| edges that have two non-zero-area faces in both meshes (boundary edges have no dihedral
angle; edges beside a degenerate face are counted in skipped_edges and left out).

Masking (m_e). A change is harder to see where the surface is already rough (Vasa & Rus 2012, after
the masking effect). rho_e, the roughness of the reference around e, is the mean absolute deviation
of the dihedral angles of e and of the other edges of its two faces from their mean: 0 on a plane or
on an evenly curved patch, large where the angles jump. m_e = 1 / (1 + s * rho_e / mean(rho)), with s
= --masking-strength: at an edge as rough as the reference's average the change counts 1/(1+s);
s = 0 switches masking off. Dividing by the mean keeps the weight free of the tessellation density.

Visibility (v_e). A change on a face that is rarely seen (inside a cavity, under an overhang) matters
less. For each face of the reference, --view-directions rays leave its centroid, spread evenly over
its front hemisphere (equal solid angle each, golden-angle spiral) in a frame attached to the face;
V(f) is the share of them that leave the mesh without meeting another face: the chance that the face
is seen from a random direction in which it faces the viewer (1 on a convex or open flat surface).
v_e = (V(f1) + V(f2)) / 2. --visibility false sets v_e = 1.

Invariance. Angles, the roughness ratio and the face-attached rays are unchanged by translation,
rotation and uniform scaling, so DAME is too (to rounding).

Sources and choices. The measure's structure -- per-edge differences of oriented dihedral angles,
weighted by a masking term from the local roughness and by a visibility term from a set of viewing
directions, averaged over the edges -- is the paper's. The forms of the two weights above and their
defaults (s = 1, 32 directions) are this plugin's own and are not the constants of the paper's final
formula, so the values are not on the scale of published DAME numbers; --masking-strength 0
--visibility false gives the bare mean dihedral-angle change (dame_unweighted, reported always).

Scalars: dame (headline), dame_unweighted, max_change, mean_masking, mean_visibility, mean_roughness
(rho of the reference), edges, skipped_edges. Map dihedral_error: for each vertex, the mean of
dphi_e * m_e * v_e over its edges (0 for a vertex with none).)";

MetricResult dame(const Mesh& reference, const Mesh& distorted, const DameParams& p, Progress& progress) {
  DameResult r = compute_dame(reference, distorted, p, progress);
  MetricResult out;
  out.add("dame", r.dame, "rad", "mean over the edges of the masked, visibility-weighted dihedral-angle change");
  out.add("dame_unweighted", r.unweighted, "rad", "mean dihedral-angle change, no masking, no visibility");
  out.add("max_change", r.max_change, "rad", "largest dihedral-angle change");
  out.add("mean_masking", r.mean_masking, "", "mean masking weight m_e");
  out.add("mean_visibility", r.mean_visibility, "", "mean visibility weight v_e");
  out.add("mean_roughness", r.mean_roughness, "rad", "mean roughness of the reference around its edges");
  out.add("edges", static_cast<double>(r.edges), "", "edges averaged over");
  out.add("skipped_edges", static_cast<double>(r.skipped_edges), "", "interior edges beside a zero-area face");
  if (r.skipped_edges > 0)
    out.notes.push_back(std::to_string(r.skipped_edges) +
                        " interior edges lie beside a zero-area face and have no dihedral angle; left out");
  if (!p.visibility) out.notes.push_back("visibility weights off");
  if (p.masking_strength == 0) out.notes.push_back("masking off");
  out.maps.push_back({"dihedral_error", MapDomain::Distorted, std::move(r.vertex_error), "rad"});
  return out;
}

std::shared_ptr<const Metric> dame_metric() {
  MetricInfo i;
  i.id = "dame";
  i.name = "DAME";
  i.version = "1.0";
  i.cost = 11;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 270;
  i.description =
      "Dihedral Angle Mesh Error: change of the oriented dihedral angle at every edge, weighted by masking "
      "(roughness of the reference) and visibility, averaged over the edges.";
  i.citation =
      "L. Vasa, J. Rus, \"Dihedral Angle Mesh Error: a fast perception correlated distortion measure for fixed "
      "connectivity triangle meshes\", Computer Graphics Forum 31(5), 2012.";
  i.help = kHelp;
  i.requirements = {Requirement::TriangleMesh, Requirement::SameConnectivity, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "rad";
  i.best = 0;
  i.worst = 3.14159265358979323846;

  ParamBinding<DameParams> p;
  p.bind("masking-strength", &DameParams::masking_strength)
      .with_label("Masking strength")
      .with_range(0, 1000)
      .with_help(
          "s in m_e = 1/(1 + s rho_e/mean rho): how much roughness of the reference hides a change; "
          "0: no masking.");
  p.bind("visibility", &DameParams::visibility)
      .with_label("Visibility weights")
      .with_help("Weight each edge by the share of directions from which its faces can be seen.");
  p.bind("view-directions", &DameParams::view_directions)
      .with_label("View directions per face")
      .with_range(1, 4096)
      .with_help(
          "Rays per face over its front hemisphere for the visibility weight. More: smoother weights, "
          "slower.");
  return make_metric(i, p, scale_free(dame));
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() { return {dame_metric()}; }
