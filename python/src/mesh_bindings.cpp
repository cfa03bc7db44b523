// SPDX-License-Identifier: GPL-3.0-or-later
// meshqa.Mesh: a mesh as numpy arrays in and out. Arrays given to Mesh() are
// validated like a file (the same checks, errors naming the row); the arrays the
// accessors return are copies, so nothing a caller does to them changes the mesh.
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cmath>

#include "bindings.h"
#include "meshqa/error.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"

namespace meshqa::python {
namespace {

using Floats = py::array_t<double, py::array::c_style>;
using Indices = py::array_t<std::int64_t, py::array::c_style>;

constexpr const char* kArrays = "<arrays>";

// Dense indices 0..n-1 in vertex order, whatever removed elements the mesh holds.
std::vector<std::uint32_t> dense_index(const Mesh& mesh) {
  std::vector<std::uint32_t> index(mesh.number_of_vertices() + mesh.number_of_removed_vertices(), 0);
  std::uint32_t next = 0;
  for (Vertex v : mesh.vertices()) index[v.idx()] = next++;
  return index;
}

void check_dtype(const py::array& a, const char* name, bool integers) {
  const char kind = a.dtype().kind();
  const bool ok = integers ? (kind == 'i' || kind == 'u') : (kind == 'f' || kind == 'i' || kind == 'u');
  if (!ok)
    throw py::value_error(std::string(name) + " must hold " + (integers ? "integers" : "real numbers") +
                          ", not dtype " + py::str(a.dtype()).cast<std::string>());
}

PolygonSoup soup_from(const py::array& vertices_in, const py::object& faces_in) {
  check_dtype(vertices_in, "vertices", false);
  if (vertices_in.ndim() != 2 || vertices_in.shape(1) != 3)
    throw py::value_error("vertices must be an N x 3 array, got shape " +
                          py::str(vertices_in.attr("shape")).cast<std::string>());
  const Floats vertices = py::cast<Floats>(vertices_in);
  PolygonSoup soup;
  const auto v = vertices.unchecked<2>();
  soup.coords.reserve(static_cast<std::size_t>(v.shape(0)) * 3);
  for (py::ssize_t i = 0; i < v.shape(0); ++i)
    for (py::ssize_t k = 0; k < 3; ++k) {
      if (!std::isfinite(v(i, k)))
        throw py::value_error("vertices[" + std::to_string(i) + "] has a coordinate that is not a finite number");
      soup.coords.push_back(v(i, k));
    }
  // Faces: an M x k integer array, or a list of index sequences (polygons).
  std::vector<std::vector<std::int64_t>> rows;
  if (py::isinstance<py::array>(faces_in)) {
    const py::array array = py::reinterpret_borrow<py::array>(faces_in);
    check_dtype(array, "faces", true);
    if (array.ndim() != 2 || array.shape(1) < 3)
      throw py::value_error("faces must be an M x k array with k >= 3, got shape " +
                            py::str(array.attr("shape")).cast<std::string>());
    const Indices faces = py::cast<Indices>(array);
    const auto f = faces.unchecked<2>();
    for (py::ssize_t i = 0; i < f.shape(0); ++i) {
      rows.emplace_back();
      for (py::ssize_t k = 0; k < f.shape(1); ++k) rows.back().push_back(f(i, k));
    }
  } else {
    for (const py::handle row : faces_in) rows.push_back(row.cast<std::vector<std::int64_t>>());
  }
  const auto count = static_cast<std::int64_t>(soup.vertex_count());
  soup.face_offsets.push_back(0);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].size() < 3) throw py::value_error("faces[" + std::to_string(i) + "] has fewer than 3 vertices");
    for (std::int64_t index : rows[i]) {
      if (index < 0 || index >= count)
        throw py::value_error("faces[" + std::to_string(i) + "] refers to vertex " + std::to_string(index) +
                              " but there are only " + std::to_string(count) + " vertices");
      soup.indices.push_back(static_cast<std::uint32_t>(index));
    }
    soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.indices.size()));
  }
  return soup;
}

PyMesh mesh_from_arrays(const py::array& vertices, const py::object& faces, bool strict) {
  const PolygonSoup soup = soup_from(vertices, faces);
  ReadOptions options;
  options.require_triangles = false;
  options.strict = strict;
  LoadReport report;
  options.report = &report;
  try {
    return {std::make_shared<const Mesh>(mesh_from_soup(soup, kArrays, options)), kArrays, report};
  } catch (const FileError& e) {
    throw py::value_error(e.problem());  // "face 2 repeats vertex 4": the row, as the file reader names it
  }
}

py::dict repairs_of(const PyMesh& m) {
  py::dict out;
  for (const Repair& r : m.repairs.repairs) out[py::str(r.kind)] = r.count;
  if (m.repairs.point_set) out["point_set"] = true;
  return out;
}

Floats vertices_of(const PyMesh& m) {
  Floats out({static_cast<py::ssize_t>(m.mesh->number_of_vertices()), py::ssize_t{3}});
  auto a = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (Vertex v : m.mesh->vertices()) {
    const Point& p = m.mesh->point(v);
    a(i, 0) = p.x(), a(i, 1) = p.y(), a(i, 2) = p.z();
    ++i;
  }
  return out;
}

// Faces as one array when they all have the same number of corners.
Indices faces_of(const PyMesh& m) {
  const Mesh& mesh = *m.mesh;
  std::size_t degree = 0;
  for (Face f : mesh.faces()) {
    const std::size_t d = mesh.degree(f);
    if (degree != 0 && d != degree)
      throw py::value_error("the faces have different numbers of corners; use Mesh.polygons");
    degree = d;
  }
  const std::vector<std::uint32_t> dense = dense_index(mesh);
  Indices out({static_cast<py::ssize_t>(mesh.number_of_faces()), static_cast<py::ssize_t>(degree == 0 ? 3 : degree)});
  auto a = out.mutable_unchecked<2>();
  py::ssize_t i = 0;
  for (Face f : mesh.faces()) {
    py::ssize_t k = 0;
    for (Vertex v : mesh.vertices_around_face(mesh.halfedge(f))) a(i, k++) = dense[v.idx()];
    ++i;
  }
  return out;
}

py::list polygons_of(const PyMesh& m) {
  const std::vector<std::uint32_t> dense = dense_index(*m.mesh);
  py::list out;
  for (Face f : m.mesh->faces()) {
    py::list corners;
    for (Vertex v : m.mesh->vertices_around_face(m.mesh->halfedge(f))) corners.append(dense[v.idx()]);
    out.append(corners);
  }
  return out;
}

py::dict info_of(const PyMesh& m) {
  const MeshInfo i = inspect(*m.mesh);
  py::dict d;
  d["vertices"] = i.vertices;
  d["faces"] = i.faces;
  d["edges"] = i.edges;
  d["bbox_min"] = i.bbox_min;
  d["bbox_max"] = i.bbox_max;
  d["bbox_diagonal"] = i.bbox_diagonal;
  d["max_dimension"] = i.max_dimension;
  d["triangles_only"] = i.triangles_only;
  d["manifold"] = i.manifold();
  d["non_manifold_vertices"] = i.non_manifold_vertices;
  d["closed"] = i.closed;
  d["boundary_loops"] = i.boundary_loops;
  d["boundary_edges"] = i.boundary_edges;
  d["components"] = i.components;
  d["isolated_vertices"] = i.isolated_vertices;
  d["degenerate_faces"] = i.degenerate_faces;
  d["finite"] = i.finite;
  return d;
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<PyMesh>(m, "Mesh", R"(A triangle or polygon mesh (a CGAL Surface_mesh in double precision).

Mesh(vertices, faces) builds one from an N x 3 array of coordinates and an M x k
integer array of vertex indices (or a list of index lists for polygons). The input
is checked like a file: finite coordinates and indices in range, or ValueError
naming the row. Faces that do not form a manifold surface are repaired as files
are (see load()) and `repairs` says how; strict=True raises ValueError instead.

A Mesh never changes: filters return new meshes. `vertices`, `faces` and
`polygons` return copies.)")
      .def(py::init(&mesh_from_arrays), py::arg("vertices"), py::arg("faces"), py::kw_only(), py::arg("strict") = false)
      .def_property_readonly("repairs", &repairs_of,
                             "what loading changed: {kind: count}, e.g. {'dropped_duplicate_faces': 2} "
                             "(empty for a clean file); `repair_notes` has the words")
      .def_property_readonly(
          "repair_notes",
          [](const PyMesh& p) {
            std::vector<std::string> notes;
            for (const Repair& r : p.repairs.repairs) notes.push_back(r.text());
            if (p.repairs.point_set) notes.push_back("no faces: loaded as a point set");
            return notes;
          },
          "what loading changed, one sentence per kind")
      .def_property_readonly("vertices", &vertices_of, "N x 3 float64 array of the coordinates (a copy)")
      .def_property_readonly("faces", &faces_of,
                             "M x k int64 array of vertex indices (a copy); ValueError when the faces differ in size")
      .def_property_readonly("polygons", &polygons_of, "the faces as a list of vertex-index lists (a copy)")
      .def_property_readonly("vertex_count", [](const PyMesh& p) { return p.mesh->number_of_vertices(); })
      .def_property_readonly("face_count", [](const PyMesh& p) { return p.mesh->number_of_faces(); })
      .def_property_readonly(
          "source", [](const PyMesh& p) { return p.source; }, "the file it was read from")
      .def_property_readonly(
          "bbox",
          [](const PyMesh& p) {
            const MeshInfo i = inspect(*p.mesh);
            return py::make_tuple(i.bbox_min, i.bbox_max);
          },
          "(min, max) corners of the axis-aligned bounding box")
      .def("info", &info_of, "the checks `meshqa info` prints, as a dict")
      .def(
          "save",
          [](const PyMesh& p, const std::string& path) {
            py::gil_scoped_release release;
            meshqa::write_mesh(*p.mesh, path);
          },
          py::arg("path"), "writes OFF, OBJ, PLY or STL (by extension) atomically: a failed save leaves the old file")
      .def("__repr__", [](const PyMesh& p) {
        return "<meshqa.Mesh " + std::to_string(p.mesh->number_of_vertices()) + " vertices, " +
               std::to_string(p.mesh->number_of_faces()) + " faces" + (p.source == kArrays ? "" : " from " + p.source) +
               ">";
      });

  m.def(
      "load",
      [](const std::string& path, bool triangles, bool strict) {
        ReadOptions options;
        options.require_triangles = triangles;
        options.strict = strict;
        LoadReport report;
        options.report = &report;
        py::gil_scoped_release release;
        auto mesh = std::make_shared<const Mesh>(read_mesh(path, options));
        return PyMesh{std::move(mesh), path, std::move(report)};
      },
      py::arg("path"), py::arg("triangles") = false, py::arg("strict") = false,
      "reads OFF, OBJ, PLY or STL. A file that is not a clean manifold polygon mesh is repaired with CGAL "
      "(repeated corners, pinched, degenerate and duplicate faces, orientation, non-manifold vertices and "
      "edges, whose copies are appended after the file's vertices) and `repairs` counts each change; a file "
      "with no faces loads as a point set. triangles=True triangulates polygons (reported too). strict=True "
      "refuses all of this with the reason instead.");
}

}  // namespace meshqa::python
