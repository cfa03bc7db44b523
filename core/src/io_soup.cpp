// SPDX-License-Identifier: GPL-3.0-or-later
// From a file to a polygon soup to a Surface_mesh, with every check that a reader
// does not already make, and the outer API that turns any failure into FileError.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <stdexcept>

#include "io_internal.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"

namespace fs = std::filesystem;

namespace meshqa {
namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

// Runs one public entry point, so that nothing but FileError leaves it: running
// out of memory on a huge (but size-consistent) file must not end the program.
template <class Work>
auto guarded(const fs::path& file, Work&& work) -> decltype(work()) {
  try {
    return work();
  } catch (const FileError&) {
    throw;
  } catch (const std::bad_alloc&) {
    throw FileError(file, "not enough memory to read the mesh");
  } catch (const std::length_error&) {
    throw FileError(file, "not enough memory to read the mesh");
  } catch (const std::exception& e) {
    throw FileError(file, std::string("cannot read: ") + e.what());
  }
}

std::string face_name(std::size_t f) { return "face " + std::to_string(f); }

// The first vertex that appears twice in a face, if any.
std::optional<std::uint32_t> repeated_vertex(const std::uint32_t* begin, const std::uint32_t* end) {
  const auto size = static_cast<std::size_t>(end - begin);
  if (size <= 8) {
    for (const std::uint32_t* a = begin; a != end; ++a)
      for (const std::uint32_t* b = a + 1; b != end; ++b)
        if (*a == *b) return *a;
    return std::nullopt;
  }
  std::vector<std::uint32_t> sorted(begin, end);  // large polygons: stay O(n log n)
  std::sort(sorted.begin(), sorted.end());
  const auto it = std::adjacent_find(sorted.begin(), sorted.end());
  if (it == sorted.end()) return std::nullopt;
  return *it;
}

// What makes a soup unusable as it stands, with the messages of strict mode: faces
// with fewer than three corners or a repeated corner, and polygons where triangles
// are required.
std::optional<std::string> face_problem(const PolygonSoup& soup, bool require_triangles) {
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    const std::uint32_t* begin = soup.indices.data() + soup.face_offsets[f];
    const std::uint32_t* end = soup.indices.data() + soup.face_offsets[f + 1];
    const auto size = static_cast<std::size_t>(end - begin);
    if (size < 3) return face_name(f) + " has only " + std::to_string(size) + " vertices (a face needs at least 3)";
    if (require_triangles && size != 3)
      return face_name(f) + " has " + std::to_string(size) + " vertices; only triangle meshes are supported";
    if (const auto repeated = repeated_vertex(begin, end))
      return face_name(f) + " repeats vertex " + std::to_string(*repeated) + " (degenerate face)";
  }
  return std::nullopt;
}

// Says why Surface_mesh refused a face: an edge that already has faces on both
// sides, an edge that a neighbour already runs in the same direction (the two
// faces disagree on orientation), or else a vertex whose fan cannot take the face.
std::string refusal_reason(const Mesh& mesh, const std::vector<Vertex>& corners) {
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vertex u = corners[i];
    const Vertex v = corners[(i + 1) % corners.size()];
    const Halfedge h = mesh.halfedge(u, v);
    if (h == Mesh::null_halfedge() || mesh.is_border(h)) continue;
    const std::string edge =
        "edge " + std::to_string(static_cast<std::size_t>(u)) + "-" + std::to_string(static_cast<std::size_t>(v));
    if (!mesh.is_border(mesh.opposite(h))) return edge + " would get a third face";
    return edge + " is already used in this direction by another face: inconsistent orientation";
  }
  return "at a vertex whose faces cannot form one fan";
}

// The mesh, or why Surface_mesh cannot hold the soup as it stands (the soup's faces
// have at least three distinct corners each).
struct Built {
  Mesh mesh;
  std::string problem;  // empty when the mesh is sound
};

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// check_seconds gains the time of the non-manifold vertex check.
Built try_build(const PolygonSoup& soup, double& check_seconds) {
  const std::size_t vertices = soup.vertex_count();
  const std::size_t faces = soup.face_count();
  Built built;
  Mesh& mesh = built.mesh;
  mesh.reserve(static_cast<Mesh::size_type>(vertices),
               static_cast<Mesh::size_type>(std::max(vertices + faces, soup.indices.size() / 2 + 3)),
               static_cast<Mesh::size_type>(faces));
  for (std::size_t v = 0; v < vertices; ++v)
    mesh.add_vertex(Point(soup.coords[3 * v], soup.coords[3 * v + 1], soup.coords[3 * v + 2]));

  std::vector<Vertex> corners;
  for (std::size_t f = 0; f < faces; ++f) {
    corners.clear();
    for (std::uint32_t i = soup.face_offsets[f]; i < soup.face_offsets[f + 1]; ++i)
      corners.push_back(Vertex(soup.indices[i]));
    const bool added = corners.size() == 3
                           ? detail::add_triangle(mesh, corners[0], corners[1], corners[2]) != Mesh::null_face()
                           : mesh.add_face(corners) != Mesh::null_face();
    if (!added) {
      built.problem = face_name(f) + " makes a non-manifold edge or vertex (" + refusal_reason(mesh, corners) + ")";
      return built;
    }
  }

  const auto check_start = std::chrono::steady_clock::now();
  std::size_t first = 0;
  if (detail::count_non_manifold_vertices(mesh, &first) > 0)
    built.problem = "vertex " + std::to_string(first) + " is a non-manifold vertex (its faces do not form one fan)";
  check_seconds += seconds_since(check_start);
  return built;
}

Mesh point_set(const PolygonSoup& soup) {
  Mesh mesh;
  mesh.reserve(static_cast<Mesh::size_type>(soup.vertex_count()), 0, 0);
  for (std::size_t v = 0; v < soup.vertex_count(); ++v)
    mesh.add_vertex(Point(soup.coords[3 * v], soup.coords[3 * v + 1], soup.coords[3 * v + 2]));
  return mesh;
}

// From a checked soup to the mesh the options ask for: as it is when it is clean,
// repaired (and reported) when not, refused when strict. check_seconds gains the
// time of the manifold checks.
Mesh build_soup(PolygonSoup soup, const fs::path& file, const ReadOptions& options, double& check_seconds) {
  LoadReport local;
  LoadReport& report = options.report ? *options.report : local;
  report = {};
  report.ignored = soup.ignored;
  if (soup.face_count() == 0) {
    if (soup.vertex_count() == 0) detail::fail(file, "no vertices and no faces");
    if (options.strict || !options.allow_point_set) detail::fail(file, "no faces");
    report.point_set = true;
    return point_set(soup);
  }
  if (options.strict) {
    if (auto problem = face_problem(soup, options.require_triangles)) detail::fail(file, *problem);
    Built built = try_build(soup, check_seconds);
    if (!built.problem.empty()) detail::fail(file, built.problem);
    return std::move(built.mesh);
  }
  const bool faces_sound = !face_problem(soup, false);
  Built built;
  if (faces_sound) built = try_build(soup, check_seconds);
  if (!faces_sound || !built.problem.empty()) {
    detail::repair_soup(soup, report);
    if (soup.face_count() == 0) detail::fail(file, "no faces left after dropping the degenerate ones");
    built = try_build(soup, check_seconds);
    if (!built.problem.empty()) detail::fail(file, "cannot be repaired: " + built.problem);
  }
  if (options.require_triangles && !detail::triangulate(built.mesh, report))
    detail::fail(file, "a polygon cannot be triangulated");
  return std::move(built.mesh);
}

// The soup into the mesh, timed when the options ask.
Mesh build_mesh(PolygonSoup soup, const fs::path& file, const ReadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  double check_seconds = 0;
  Mesh mesh = build_soup(std::move(soup), file, options, check_seconds);
  if (options.timings) {
    options.timings->check = check_seconds;
    options.timings->build = seconds_since(start) - check_seconds;
  }
  return mesh;
}

PolygonSoup read_soup(std::string_view data, const fs::path& file) {
  const MeshFormat format = detail::detect_format(data, file);
  std::string_view text = data;
  if (format != MeshFormat::StlBinary && detail::starts_with(text, kUtf8Bom)) text.remove_prefix(kUtf8Bom.size());
  PolygonSoup soup;
  switch (format) {
    case MeshFormat::Off:
      soup = detail::read_off(text, file);
      break;
    case MeshFormat::Obj:
      soup = detail::read_obj(text, file);
      break;
    case MeshFormat::PlyAscii:
    case MeshFormat::PlyBinary:
      soup = detail::read_ply(text, file);
      break;
    case MeshFormat::StlAscii:
    case MeshFormat::StlBinary:
      soup = detail::read_stl(text, file);
      break;
  }
  detail::check_soup(soup, file);
  return soup;
}

PolygonSoup timed_read_soup(std::string_view data, const fs::path& file, const ReadOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PolygonSoup soup = read_soup(data, file);
  if (options.timings) options.timings->parse = seconds_since(start);
  return soup;
}

}  // namespace

namespace detail {

void check_soup(const PolygonSoup& soup, const fs::path& file) {
  if (soup.coords.size() % 3 != 0) fail(file, "the vertex coordinates do not come in threes");
  const std::size_t vertices = soup.vertex_count();
  if (vertices > std::numeric_limits<std::uint32_t>::max()) fail(file, "too many vertices");
  const auto& offsets = soup.face_offsets;
  if (offsets.empty() ? !soup.indices.empty() : (offsets.front() != 0 || offsets.back() != soup.indices.size()))
    fail(file, "the face offsets do not match the face indices");
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
    if (offsets[f] > offsets[f + 1]) fail(file, "the face offsets do not match the face indices");

  for (std::size_t i = 0; i < soup.coords.size(); ++i)
    if (!std::isfinite(soup.coords[i])) fail(file, "vertex " + std::to_string(i / 3) + " has a non-finite coordinate");
  for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
    for (std::uint32_t i = offsets[f]; i < offsets[f + 1]; ++i)
      if (soup.indices[i] >= vertices)
        fail(file, "face " + std::to_string(f) + " refers to vertex " + std::to_string(soup.indices[i]) +
                       " but there are only " + std::to_string(vertices) + " vertices");
}

}  // namespace detail

PolygonSoup read_polygon_soup(const fs::path& file) {
  return guarded(file, [&] { return read_soup(detail::read_whole_file(file), file); });
}

Mesh mesh_from_soup(const PolygonSoup& soup, const fs::path& file, const ReadOptions& options) {
  return guarded(file, [&] {
    detail::check_soup(soup, file);
    return build_mesh(soup, file, options);
  });
}

Mesh read_mesh(const fs::path& file, const ReadOptions& options) {
  return guarded(file, [&] {
    const auto start = std::chrono::steady_clock::now();
    const std::string bytes = detail::read_whole_file(file);
    if (options.timings) options.timings->read = seconds_since(start);
    return build_mesh(timed_read_soup(bytes, file, options), file, options);
  });
}

Mesh read_mesh_from_memory(std::string_view bytes, const fs::path& name, const ReadOptions& options) {
  return guarded(name, [&] {
    if (bytes.empty()) detail::fail(name, "empty file");
    detail::check_start(bytes.substr(0, detail::kHeadBytes), bytes.size(), name);
    if (options.timings) options.timings->read = 0;
    return build_mesh(timed_read_soup(bytes, name, options), name, options);
  });
}

}  // namespace meshqa
