// SPDX-License-Identifier: GPL-3.0-or-later
// Building a mesh from a soup gives the connectivity CGAL's add_face gives, in every
// face order: the walks of the MEPP-faithful metrics meet neighbours in the order of
// that connectivity.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "meshqa/error.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "test_meshes.h"

namespace meshqa {
namespace {

PolygonSoup soup_of(const Mesh& mesh) {
  PolygonSoup soup;
  for (Vertex v : mesh.vertices()) {
    const Point& p = mesh.point(v);
    soup.coords.insert(soup.coords.end(), {p.x(), p.y(), p.z()});
  }
  soup.face_offsets.push_back(0);
  for (Face f : mesh.faces()) {
    for (Vertex v : mesh.vertices_around_face(mesh.halfedge(f))) soup.indices.push_back(v.idx());
    soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.indices.size()));
  }
  return soup;
}

// The faces in a random order, each starting at a random corner (orientation kept).
PolygonSoup shuffled(const PolygonSoup& soup, std::mt19937& random) {
  std::vector<std::vector<std::uint32_t>> faces;
  for (std::size_t f = 0; f < soup.face_count(); ++f)
    faces.emplace_back(soup.indices.begin() + soup.face_offsets[f], soup.indices.begin() + soup.face_offsets[f + 1]);
  std::shuffle(faces.begin(), faces.end(), random);
  PolygonSoup out;
  out.coords = soup.coords;
  out.face_offsets.push_back(0);
  for (auto& face : faces) {
    std::rotate(face.begin(), face.begin() + static_cast<std::ptrdiff_t>(random() % face.size()), face.end());
    out.indices.insert(out.indices.end(), face.begin(), face.end());
    out.face_offsets.push_back(static_cast<std::uint32_t>(out.indices.size()));
  }
  return out;
}

// CGAL's add_face face by face; the index of the first face it refuses, if any.
std::optional<std::size_t> build_with_cgal(const PolygonSoup& soup, Mesh& mesh) {
  for (std::size_t v = 0; v < soup.vertex_count(); ++v)
    mesh.add_vertex(Point(soup.coords[3 * v], soup.coords[3 * v + 1], soup.coords[3 * v + 2]));
  for (std::size_t f = 0; f < soup.face_count(); ++f) {
    std::vector<Vertex> corners;
    for (std::uint32_t i = soup.face_offsets[f]; i < soup.face_offsets[f + 1]; ++i)
      corners.push_back(Vertex(soup.indices[i]));
    if (mesh.add_face(corners) == Mesh::null_face()) return f;
  }
  return std::nullopt;
}

void expect_same_connectivity(const Mesh& ours, const Mesh& cgal, const std::string& what) {
  ASSERT_EQ(ours.number_of_vertices(), cgal.number_of_vertices()) << what;
  ASSERT_EQ(ours.number_of_halfedges(), cgal.number_of_halfedges()) << what;
  ASSERT_EQ(ours.number_of_faces(), cgal.number_of_faces()) << what;
  std::size_t differences = 0;
  for (Vertex v : cgal.vertices()) differences += ours.halfedge(v) != cgal.halfedge(v);
  for (Halfedge h : cgal.halfedges())
    differences += ours.next(h) != cgal.next(h) || ours.prev(h) != cgal.prev(h) || ours.target(h) != cgal.target(h) ||
                   ours.face(h) != cgal.face(h);
  for (Face f : cgal.faces()) differences += ours.halfedge(f) != cgal.halfedge(f);
  EXPECT_EQ(differences, 0u) << what;
}

// The soup read strictly gives CGAL's mesh, or is refused at the face CGAL refuses.
void expect_built_like_cgal(const PolygonSoup& soup, const std::string& what) {
  Mesh cgal;
  const std::optional<std::size_t> refused = build_with_cgal(soup, cgal);
  ReadOptions strict;
  strict.strict = true;
  strict.require_triangles = false;
  if (!refused) {
    expect_same_connectivity(mesh_from_soup(soup, "soup.off", strict), cgal, what);
    return;
  }
  try {
    mesh_from_soup(soup, "soup.off", strict);
    ADD_FAILURE() << what << ": CGAL refuses face " << *refused << ", the reader does not";
  } catch (const FileError& e) {
    EXPECT_NE(std::string(e.what()).find("face " + std::to_string(*refused) + " makes a non-manifold"),
              std::string::npos)
        << what << ": " << e.what();
  }
}

TEST(MeshBuild, SameConnectivityAsCgalInFileOrder) {
  for (const char* name : {"cow.off", "bunny2503.off", "armadillo.off", "armadillo_lap_f0.3_i10.off"})
    expect_built_like_cgal(read_polygon_soup(test::data_path(name)), name);
}

TEST(MeshBuild, SameConnectivityAsCgalInShuffledOrders) {
  std::mt19937 random(3);
  const std::vector<std::pair<std::string, PolygonSoup>> soups = {
      {"cow", read_polygon_soup(test::data_path("cow.off"))},
      {"open grid", soup_of(test::grid(12))},
      {"sphere", soup_of(test::sphere(2))}};
  // Random orders join separate fans at a vertex (patches relinked) and fill gaps
  // between faces met earlier, thousands of times.
  for (const auto& [name, soup] : soups)
    for (int order = 0; order < 12; ++order)
      expect_built_like_cgal(shuffled(soup, random), name + ", order " + std::to_string(order));
}

TEST(MeshBuild, SameRefusalsAsCgalOnBrokenSoups) {
  auto soup = [](const std::vector<std::vector<std::uint32_t>>& faces) {
    PolygonSoup s;
    for (int v = 0; v < 8; ++v) s.coords.insert(s.coords.end(), {double(v % 2), double((v >> 1) % 2), double(v >= 4)});
    s.face_offsets.push_back(0);
    for (const auto& f : faces) {
      s.indices.insert(s.indices.end(), f.begin(), f.end());
      s.face_offsets.push_back(static_cast<std::uint32_t>(s.indices.size()));
    }
    return s;
  };
  expect_built_like_cgal(soup({{0, 1, 2}, {0, 1, 3}}), "an edge used twice in one direction");
  expect_built_like_cgal(soup({{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}), "an edge with three faces");
  expect_built_like_cgal(soup({{0, 1, 2}, {0, 3, 4}, {0, 5, 6}, {0, 2, 3}, {0, 4, 5}, {0, 6, 1}}),
                         "a fan closed in a scattered order");
  expect_built_like_cgal(soup({{0, 1, 2}, {0, 2, 3}, {0, 3, 1}, {0, 4, 5}}), "a fan closed, then a face at its centre");
}

}  // namespace
}  // namespace meshqa
