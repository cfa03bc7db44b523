// SPDX-License-Identifier: GPL-3.0-or-later
// Reading and writing meshes: OFF, OBJ, PLY (ascii and binary) and STL (ascii and
// binary). Every failure throws FileError naming the file and the problem.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "meshqa/export.h"
#include "meshqa/mesh_fwd.h"

namespace meshqa {

enum class MeshFormat { Off, Obj, PlyAscii, PlyBinary, StlAscii, StlBinary };

MESHQA_CORE_EXPORT const char* format_name(MeshFormat format);

// Guesses the format from the extension (.off .obj .ply .stl); PLY and STL default
// to their binary flavour. Throws FileError for an unknown extension.
MESHQA_CORE_EXPORT MeshFormat format_for_writing(const std::filesystem::path& file);

// Vertices and polygons as they appear in a file, before any topology is built.
struct PolygonSoup {
  std::vector<double> coords;               // x0 y0 z0 x1 y1 z1 ...
  std::vector<std::uint32_t> face_offsets;  // face f = indices[face_offsets[f] .. face_offsets[f+1])
  std::vector<std::uint32_t> indices;
  // What the file holds beyond the geometry, which meshqa does not keep: "vertex
  // properties red, green, blue", "texture coordinates (8 vt lines)".
  std::vector<std::string> ignored;
  std::size_t vertex_count() const { return coords.size() / 3; }
  std::size_t face_count() const { return face_offsets.empty() ? 0 : face_offsets.size() - 1; }
};

// One kind of change that loading made so that a file becomes a usable mesh.
struct Repair {
  std::string kind;  // "dropped_duplicate_faces", "duplicated_vertices", ... (see text())
  std::size_t count = 0;
  // "dropped 2 duplicate faces": the words every front end shows.
  MESHQA_CORE_EXPORT std::string text() const;
};

// What loading changed, kind by kind, in the order the changes were made.
struct LoadReport {
  std::vector<Repair> repairs;
  bool point_set = false;  // the file has vertices and no faces
  // What the file holds beyond the geometry and is not kept (see PolygonSoup).
  std::vector<std::string> ignored;
  bool changed() const { return !repairs.empty(); }
  MESHQA_CORE_EXPORT std::size_t count(const std::string& kind) const;  // 0 when not made
  // The repairs' texts, the point set and what was ignored, joined by "; ".
  MESHQA_CORE_EXPORT std::string summary() const;
  MESHQA_CORE_EXPORT void add(const std::string& kind, std::size_t count);
};

// Where the time of one read went, in seconds; for benchmarks.
struct LoadTimings {
  double read = 0;   // the file into memory
  double parse = 0;  // the bytes into a soup, with its syntax, count, index and finiteness checks
  double build = 0;  // the soup into a Surface_mesh (add_face), repairs included
  double check = 0;  // the non-manifold vertex check of the built mesh
  double total() const { return read + parse + build + check; }
};

struct ReadOptions {
  // Hand on triangles only: polygons with more corners are triangulated (reported
  // as a repair), or refused when strict.
  bool require_triangles = true;
  // Refuse, with the reason, any file that is not already a clean manifold polygon
  // mesh, instead of repairing it; a file without faces is refused too.
  bool strict = false;
  // A file with vertices and no faces loads as a point set (not when strict).
  bool allow_point_set = true;
  // Where to say what was repaired; may be null.
  LoadReport* report = nullptr;
  // Where to say how long each stage took; may be null.
  LoadTimings* timings = nullptr;
};

// Reads and validates a mesh file. Checks, each with its own message: the file is
// readable, its header and element counts are sound and fit the file size, no data
// is missing (truncated), indices are in range and coordinates are finite.
//
// A soup that does not form a manifold polygon mesh is repaired with CGAL's Polygon
// Mesh Processing, in this order: repeated corners are removed from faces, faces
// that pass through a point twice are split, faces left with fewer than three
// corners and duplicate faces are dropped, faces are oriented consistently, and
// vertices where the surface is not manifold (non-manifold edges and vertices,
// orientation seams) are duplicated. Vertex ids hold: vertex j of the file is
// vertex j of the mesh (a vertex no face uses any more stays, isolated), and the
// duplicates come after the file's vertices, so that two files repaired alike
// still correspond vertex by vertex. Polygons are then triangulated where
// triangles are required. Each change is counted in options.report; with
// options.strict the first problem is refused instead.
MESHQA_CORE_EXPORT Mesh read_mesh(const std::filesystem::path& file, const ReadOptions& options = {});

// The same for a file's bytes already in memory (an upload, an archive member):
// `name` gives the extension where the content does not tell the format, and names
// the data in error messages.
MESHQA_CORE_EXPORT Mesh read_mesh_from_memory(std::string_view bytes, const std::filesystem::path& name,
                                              const ReadOptions& options = {});

// Reads a file into a polygon soup without building topology (still validated for
// syntax, counts, indices and finiteness).
MESHQA_CORE_EXPORT PolygonSoup read_polygon_soup(const std::filesystem::path& file);

// Builds a Surface_mesh from a soup, repairing it as read_mesh() does; the file name
// is used in error messages only.
MESHQA_CORE_EXPORT Mesh mesh_from_soup(const PolygonSoup& soup, const std::filesystem::path& file,
                                       const ReadOptions& options = {});

// A per-vertex value saved as a PLY vertex property (`property double NAME`).
struct VertexProperty {
  std::string name;
  const std::vector<double>* values = nullptr;  // one per vertex, in vertex order
};

struct WriteOptions {
  std::optional<MeshFormat> format;  // default: from the extension
  // Optional per-vertex scalar, written as a PLY vertex property (PLY only).
  const std::vector<double>* vertex_scalar = nullptr;
  std::string scalar_name = "quality";
  // More per-vertex properties, after vertex_scalar (PLY only).
  std::vector<VertexProperty> properties;
  // Optional per-vertex colour, written as PLY's red, green, blue (PLY only).
  const std::vector<std::array<std::uint8_t, 3>>* vertex_colors = nullptr;
};

// Writes atomically: the data goes to a temporary file beside the target, which is
// renamed over the target only once everything has been written and flushed. On
// failure the previous file, if any, is untouched. The mode of a replaced file is
// kept, a symlink is written through to its target, and temporaries that an
// earlier save of the same target left behind (its process was killed) are removed. Text formats write each double
// as the shortest text that reads back as the same double, so nothing is lost.
MESHQA_CORE_EXPORT void write_mesh(const Mesh& mesh, const std::filesystem::path& file,
                                   const WriteOptions& options = {});

// The vertex count an OFF or PLY header announces, without reading further; for
// other formats an estimate from the file's size. For planning work, not for
// trusting: a file is only checked when it is read.
MESHQA_CORE_EXPORT std::size_t estimated_vertex_count(const std::filesystem::path& file);

// Deletes the temporary files of the saves in progress, for a signal handler that is
// about to end the process (only async-signal-safe calls); true when there was one.
// The targets keep their previous content.
MESHQA_CORE_EXPORT bool abandon_temporary_files() noexcept;

// Writes bytes to a file the same atomic way (temporary file, flushed, renamed).
MESHQA_CORE_EXPORT void write_file_atomically(const std::filesystem::path& file, const std::string& bytes);

}  // namespace meshqa
