// SPDX-License-Identifier: GPL-3.0-or-later
// Repairing a polygon soup that does not form a manifold polygon mesh, with CGAL's
// Polygon Mesh Processing, and reporting each kind of change. Vertex ids hold: the
// steps used here never renumber the file's vertices (a vertex that no face uses
// any more stays, isolated, in its slot) and the vertices that orientation
// duplicates are appended after the file's own.
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>

#include <limits>
#include <vector>

#include "io_internal.h"
#include "meshqa/mesh.h"

namespace PMP = CGAL::Polygon_mesh_processing;

namespace meshqa {

namespace {

struct RepairText {
  const char* kind;
  const char* singular;
  const char* plural;
};

// The words for each kind: "dropped 1 duplicate face", "dropped 2 duplicate faces".
constexpr RepairText kRepairTexts[] = {
    {"merged_corners", "removed repeated corners from %n face", "removed repeated corners from %n faces"},
    {"split_faces", "split %n face that passes through one point twice",
     "split %n faces that pass through one point twice"},
    {"dropped_degenerate_faces", "dropped %n degenerate face (fewer than 3 distinct corners)",
     "dropped %n degenerate faces (fewer than 3 distinct corners)"},
    {"dropped_duplicate_faces", "dropped %n duplicate face", "dropped %n duplicate faces"},
    {"reoriented_faces", "reversed %n face to orient the surface consistently",
     "reversed %n faces to orient the surface consistently"},
    {"duplicated_vertices", "duplicated %n non-manifold vertex (the copy is appended after the file's vertices)",
     "duplicated %n non-manifold vertices (the copies are appended after the file's vertices)"},
    {"triangulated_polygons", "triangulated %n polygon", "triangulated %n polygons"},
};

}  // namespace

std::string Repair::text() const {
  for (const RepairText& t : kRepairTexts) {
    if (kind != t.kind) continue;
    std::string words = count == 1 ? t.singular : t.plural;
    words.replace(words.find("%n"), 2, std::to_string(count));
    return words;
  }
  return kind + ": " + std::to_string(count);
}

std::string LoadReport::summary() const {
  std::string text;
  for (const Repair& r : repairs) text += (text.empty() ? "" : "; ") + r.text();
  if (point_set) text += std::string(text.empty() ? "" : "; ") + "no faces: loaded as a point set";
  std::string dropped;
  for (const std::string& what : ignored) dropped += (dropped.empty() ? "" : ", ") + what;
  if (!dropped.empty()) text += (text.empty() ? "not kept: " : "; not kept: ") + dropped;
  return text;
}

std::size_t LoadReport::count(const std::string& kind) const {
  for (const Repair& r : repairs)
    if (r.kind == kind) return r.count;
  return 0;
}

void LoadReport::add(const std::string& kind, std::size_t count) {
  if (count == 0) return;
  for (Repair& r : repairs)
    if (r.kind == kind) {
      r.count += count;
      return;
    }
  repairs.push_back({kind, count});
}

namespace detail {
namespace {

// Counts what orientation changes. CGAL's orienter calls these as it goes.
struct OrientationCounter : PMP::Default_orientation_visitor {
  std::size_t* reversed;
  std::size_t* duplicated;
  OrientationCounter(std::size_t* r, std::size_t* d) : reversed(r), duplicated(d) {}
  void polygon_orientation_reversed(std::size_t) { ++*reversed; }
  void duplicated_vertex(std::size_t, std::size_t) { ++*duplicated; }
};

}  // namespace

void repair_soup(PolygonSoup& soup, LoadReport& report) {
  std::vector<Point> points;
  points.reserve(soup.vertex_count());
  for (std::size_t v = 0; v < soup.vertex_count(); ++v)
    points.emplace_back(soup.coords[3 * v], soup.coords[3 * v + 1], soup.coords[3 * v + 2]);
  std::vector<std::vector<std::size_t>> polygons(soup.face_count());
  for (std::size_t f = 0; f < soup.face_count(); ++f)
    polygons[f].assign(soup.indices.begin() + soup.face_offsets[f], soup.indices.begin() + soup.face_offsets[f + 1]);

  // CGAL's repair_polygon_soup() runs these steps and, besides, merges duplicate
  // points and removes unused ones, which renumbers vertices: metrics that pair
  // vertex j with vertex j would then compare the wrong vertices. So the steps that
  // keep ids are run one by one (the first three are CGAL's, from its internal
  // namespace, as repair_polygon_soup() calls them in CGAL 5.5).
  const Kernel traits;
  report.add("merged_corners", PMP::internal::simplify_polygons_in_polygon_soup(points, polygons, traits));
  report.add("split_faces", PMP::internal::split_pinched_polygons_in_polygon_soup(points, polygons, traits));
  report.add("dropped_degenerate_faces", PMP::internal::remove_invalid_polygons_in_polygon_soup(points, polygons));
  report.add("dropped_duplicate_faces", PMP::merge_duplicate_polygons_in_polygon_soup(points, polygons));
  std::size_t reversed = 0;
  std::size_t duplicated = 0;
  PMP::orient_polygon_soup(points, polygons, CGAL::parameters::visitor(OrientationCounter(&reversed, &duplicated)));
  report.add("reoriented_faces", reversed);
  report.add("duplicated_vertices", duplicated);

  if (points.size() > std::numeric_limits<std::uint32_t>::max()) throw std::length_error("too many vertices");
  for (std::size_t v = soup.vertex_count(); v < points.size(); ++v)
    soup.coords.insert(soup.coords.end(), {points[v].x(), points[v].y(), points[v].z()});
  soup.indices.clear();
  soup.face_offsets.assign(1, 0);
  for (const auto& polygon : polygons) {
    for (std::size_t index : polygon) soup.indices.push_back(static_cast<std::uint32_t>(index));
    soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.indices.size()));
  }
}

bool triangulate(Mesh& mesh, LoadReport& report) {
  std::size_t polygons = 0;
  for (const Face f : mesh.faces())
    if (mesh.degree(f) > 3) ++polygons;
  if (polygons == 0) return true;
  // Not the projected constrained Delaunay triangulation (CGAL's default): on a
  // polygon that folds back on itself in projection it links halfedges wrongly and
  // returns success. Hole filling builds each polygon's triangles from its corners
  // alone, so the halfedge structure stays sound; quads are split either way.
  if (!PMP::triangulate_faces(mesh, CGAL::parameters::use_delaunay_triangulation(false))) return false;
  if (!mesh.is_valid(false)) return false;
  report.add("triangulated_polygons", polygons);
  return true;
}

}  // namespace detail
}  // namespace meshqa
