// SPDX-License-Identifier: GPL-3.0-or-later
#include "document/viewer_mesh.h"

#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/plugin.h"

namespace meshqa::viewer {

MeshPtr load_mesh(const std::string& path) {
  std::string ignored;
  return load_mesh(path, ignored);
}

MeshPtr load_mesh(const std::string& path, std::string& changes, bool strict) {
  // Triangles, as the metrics need them: polygons are triangulated on load, and the
  // log says so like any other repair.
  ReadOptions options;
  options.strict = strict;
  LoadReport report;
  options.report = &report;
  auto mesh = std::make_shared<const Mesh>(meshqa::read_mesh(path, options));
  changes = report.summary();
  return mesh;
}

MeshPtr apply_filter(const Filter& filter, const Mesh& input, const ParamValues& params, Progress& progress) {
  return std::make_shared<const Mesh>(meshqa::run_filter(filter, input, params, progress));
}

void save_mesh(const Mesh& mesh, const std::string& path, const std::vector<double>* scalar,
               const std::string& scalar_name) {
  WriteOptions options;
  options.vertex_scalar = scalar;
  options.scalar_name = scalar_name;
  meshqa::write_mesh(mesh, path, options);
}

std::size_t vertex_count(const Mesh& mesh) { return mesh.number_of_vertices(); }
std::size_t face_count(const Mesh& mesh) { return mesh.number_of_faces(); }

std::vector<double> vertex_positions(const Mesh& mesh) {
  std::vector<double> out;
  out.reserve(3 * mesh.number_of_vertices());
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    out.insert(out.end(), {p.x(), p.y(), p.z()});
  }
  return out;
}

}  // namespace meshqa::viewer
