// SPDX-License-Identifier: GPL-3.0-or-later
// OBJ reader: our own bounded parser over the in-memory file, with std::from_chars
// for numbers, like the other readers (CGAL's stream-based readers are not safe on
// hostile input). Only geometry matters here: "v" and "f" lines are read, every
// other statement (vt, vn, g, o, s, usemtl, mtllib, l, ...) is skipped. Face
// corners may be "v", "v/vt", "v//vn" or "v/vt/vn"; negative indices count back
// from the last vertex defined so far.
#include <limits>

#include "io_internal.h"

namespace fs = std::filesystem;

namespace meshqa::detail {
namespace {

std::string at_line(std::size_t line) { return "line " + std::to_string(line) + ": "; }

// Returns true when the line has more values (a weight or a colour: not kept).
bool read_vertex(Tokenizer& tokens, PolygonSoup& soup, const fs::path& file) {
  for (int axis = 0; axis < 3; ++axis) {
    const std::string_view token = tokens.next_on_line();
    if (token.empty()) fail(file, at_line(tokens.line()) + "a vertex needs 3 coordinates");
    soup.coords.push_back(to_double(token, tokens.line(), file));
  }
  if (soup.vertex_count() > std::numeric_limits<std::uint32_t>::max()) fail(file, "too many vertices");
  return !tokens.next_on_line().empty();
}

// The vertex of one face corner, as a 0-based index (possibly beyond the vertices
// read so far: OBJ does not forbid forward references, so the range is checked
// once the whole file is read).
std::uint32_t corner_vertex(std::string_view token, std::size_t line, std::size_t vertices_so_far,
                            const fs::path& file) {
  const std::string_view digits = token.substr(0, token.find('/'));
  if (digits.empty()) fail(file, at_line(line) + "expected a vertex index, got " + quote(token));
  const std::int64_t index = to_integer(digits, line, file);
  if (index == 0) fail(file, at_line(line) + "vertex index 0 is invalid (OBJ indices start at 1)");
  if (index < 0) {
    const auto back = static_cast<std::uint64_t>(-(index + 1)) + 1;  // no overflow for INT64_MIN
    if (back > vertices_so_far)
      fail(file, at_line(line) + "relative index " + std::to_string(index) + " refers to a vertex before the first");
    return static_cast<std::uint32_t>(vertices_so_far - back);
  }
  if (static_cast<std::uint64_t>(index) > std::numeric_limits<std::uint32_t>::max())
    fail(file, at_line(line) + "vertex index " + std::to_string(index) + " is out of range");
  return static_cast<std::uint32_t>(index - 1);
}

void read_face(Tokenizer& tokens, PolygonSoup& soup, const fs::path& file) {
  const std::size_t line = tokens.line();
  const std::size_t vertices_so_far = soup.vertex_count();
  for (std::string_view token = tokens.next_on_line(); !token.empty(); token = tokens.next_on_line())
    soup.indices.push_back(corner_vertex(token, line, vertices_so_far, file));
  if (soup.indices.size() > std::numeric_limits<std::uint32_t>::max()) fail(file, "too many face corners");
  soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.indices.size()));
}

void check_forward_references(const PolygonSoup& soup, const std::vector<std::size_t>& face_lines,
                              const fs::path& file) {
  const std::size_t vertices = soup.vertex_count();
  for (std::size_t f = 0; f < soup.face_count(); ++f)
    for (std::uint32_t i = soup.face_offsets[f]; i < soup.face_offsets[f + 1]; ++i)
      if (soup.indices[i] >= vertices)
        fail(file, at_line(face_lines[f]) + "face " + std::to_string(f) + " refers to vertex " +
                       std::to_string(std::uint64_t{soup.indices[i]} + 1) + " but there are only " +
                       std::to_string(vertices) + " vertices");
}

}  // namespace

PolygonSoup read_obj(std::string_view data, const fs::path& file) {
  PolygonSoup soup;
  soup.face_offsets.push_back(0);
  std::vector<std::size_t> face_lines;
  std::size_t texture_lines = 0;
  std::size_t normal_lines = 0;
  std::size_t line_elements = 0;
  std::size_t longer_vertices = 0;
  Tokenizer tokens(data, true);
  while (!tokens.at_end()) {
    const std::string_view keyword = tokens.next();
    if (keyword == "v") {
      if (read_vertex(tokens, soup, file)) ++longer_vertices;
    } else if (keyword == "f") {
      face_lines.push_back(tokens.line());
      read_face(tokens, soup, file);
    } else if (keyword == "vt") {
      ++texture_lines;
    } else if (keyword == "vn") {
      ++normal_lines;
    } else if (keyword == "l") {
      ++line_elements;
    }
    tokens.skip_line();
  }
  check_forward_references(soup, face_lines, file);
  auto note = [&soup](std::size_t count, const char* what, const char* keyword) {
    if (count > 0)
      soup.ignored.push_back(std::string(what) + " (" + std::to_string(count) + " " + keyword +
                             (count == 1 ? " line)" : " lines)"));
  };
  note(longer_vertices, "values after x y z (a weight or a colour)", "v");
  note(texture_lines, "texture coordinates", "vt");
  note(normal_lines, "normals", "vn");
  note(line_elements, "polylines", "l");
  return soup;
}

}  // namespace meshqa::detail
