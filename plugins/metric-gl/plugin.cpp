// SPDX-License-Identifier: GPL-3.0-or-later
// Plugin module: the Geometric Laplacian distance as the `gl1` (α = 0.5, Karni &
// Gotsman) and `gl2` (α = 0.15, Sorkine et al.) metrics.
#include <limits>
#include <string>

#include "gl.h"
#include "meshqa/sdk.h"
#include "unit_scale.h"

namespace meshqa {
namespace {

const char* kHelp = R"(Geometric Laplacian distance between two meshes with the same connectivity
(vertex i of one mesh is vertex i of the other):

  GL(v_i) = v_i - sum_j w_ij v_j / sum_j w_ij     over the 1-ring neighbours j of i
  GL      = (1/n) * ( alpha * ||v - v'|| + (1 - alpha) * ||GL(v) - GL(v')|| )

with ||x|| = sqrt(sum_i |x_i|^2) over the n vertices. Karni & Gotsman (2000) weigh both
terms equally, 1/(2n)(...), which is alpha = 0.5: the gl1 metric. Sorkine, Cohen-Or &
Toledo (2003) give the Laplacian term more weight, alpha = 0.15: the gl2 metric.

--laplacian picks the weights w_ij:
  geometric (default)  w_ij = 1/|v_i - v_j|, each mesh with its own edge lengths: Karni &
                       Gotsman's "geometric Laplacian". Refuses meshes with a zero-length edge.
  uniform              w_ij = 1: the topological (umbrella) Laplacian, 1/|N(i)| times the sum.
--normalisation picks the 1/n factor:
  paper (default)      (1/n) * sqrt(sum), as printed. The same per-vertex error then gives a
                       value that falls like 1/sqrt(n) as the mesh gets finer: compare only
                       meshes of the same resolution.
  rms                  sqrt(sum / n): root mean square of each term, resolution independent.

Invariance. GL is a length, in the units of the coordinates: it is unchanged by a rigid
motion or a translation applied to both meshes and grows in proportion under a uniform
scaling of both; it is not scale invariant. Translating only the distorted mesh by t
leaves the Laplacian term at 0 (the weights sum to one) and makes the geometric term
|t|/sqrt(n) (paper) or |t| (rms), so GL = alpha*|t|/sqrt(n) (paper).

Identical meshes give 0; lower is better. An isolated vertex has Laplacian coordinates 0.

Maps (on the distorted mesh): "laplacian_difference" |GL(v_i) - GL(v'_i)| and
"displacement" |v_i - v'_i|.)";

MetricResult gl(const std::string& id, const Mesh& reference, const Mesh& distorted, const GlParams& p,
                Progress& progress) {
  GlResult r = compute_gl(reference, distorted, p, progress);
  MetricResult out;
  out.add(id, r.gl, "", "alpha*geometric_error + (1 - alpha)*laplacian_error");
  out.add("geometric_error", r.geometric_error, "", "||v - v'||, normalised");
  out.add("laplacian_error", r.laplacian_error, "", "||GL(v) - GL(v')||, normalised");
  out.add("alpha", p.alpha, "", "weight of the geometric term");
  out.notes.push_back(std::string("laplacian: ") + (p.weights == LaplacianWeights::Uniform ? "uniform" : "geometric") +
                      ", normalisation: " + (p.normalisation == GlNormalisation::Rms ? "rms" : "paper"));
  out.maps.push_back({"laplacian_difference", MapDomain::Distorted, std::move(r.laplacian_difference), ""});
  out.maps.push_back({"displacement", MapDomain::Distorted, std::move(r.displacement), ""});
  return out;
}

std::shared_ptr<const Metric> gl_metric(const char* id, const char* name, double alpha, const char* citation) {
  MetricInfo i;
  i.id = id;
  i.name = name;
  i.version = "1.0";
  i.cost = 0.35;  // s per million vertices: meshqa bench, armadillo.off, 2 cores
  // bytes per vertex beyond the meshes: /usr/bin/time -v, armadillo subdivided once (104k vertices) vs its Laplacian
  // copy
  i.memory = 25;
  i.description =
      "Geometric Laplacian distance: vertex-position error plus Laplacian-coordinate (smoothness) "
      "error, alpha = " +
      format_number(alpha) + ".";
  i.citation = citation;
  i.help = kHelp;
  i.requirements = {Requirement::SameConnectivity, Requirement::FiniteCoordinates};
  i.direction = ScoreDirection::LowerIsBetter;
  i.unit = "";
  i.best = 0;
  i.worst = std::numeric_limits<double>::infinity();

  ParamBinding<GlParams> p;
  p.bind_choice("laplacian", &GlParams::weights,
                {{"geometric", LaplacianWeights::Geometric}, {"uniform", LaplacianWeights::Uniform}})
      .with_label("Laplacian weights")
      .with_help("geometric: 1/edge length (Karni & Gotsman); uniform: topological umbrella weights.");
  p.bind_choice("normalisation", &GlParams::normalisation,
                {{"paper", GlNormalisation::Paper}, {"rms", GlNormalisation::Rms}})
      .with_label("Normalisation")
      .with_help("paper: (1/n)*L2 norm as printed; rms: root mean square, independent of resolution.");
  // alpha is what tells the two metrics apart, so it is fixed rather than a parameter.
  return make_metric(i, p,
                     [id = std::string(id), alpha](const Mesh& ref, const Mesh& dist, GlParams q, Progress& progress) {
                       q.alpha = alpha;
                       // GL is a length: it scales with the meshes.
                       const UnitScale unit(ref, dist);
                       MetricResult result = gl(id, unit.reference(), unit.distorted(), q, progress);
                       if (!unit.rescaled()) return result;
                       for (Scalar& s : result.scalars)
                         if (s.name != "alpha") s.value *= unit.factor();
                       for (VertexMap& m : result.maps)
                         for (double& v : m.values) v *= unit.factor();
                       unit.note(result);
                       return result;
                     });
}

}  // namespace
}  // namespace meshqa

meshqa::Providers meshqa::plugin_providers() {
  using meshqa::gl_metric;
  return {gl_metric("gl1", "GL1", meshqa::kGl1Alpha,
                    "Z. Karni, C. Gotsman: Spectral compression of mesh geometry. SIGGRAPH 2000."),
          gl_metric("gl2", "GL2", meshqa::kGl2Alpha,
                    "O. Sorkine, D. Cohen-Or, S. Toledo: High-pass quantization for mesh encoding. Symposium on "
                    "Geometry Processing 2003 (after Karni & Gotsman 2000).")};
}
