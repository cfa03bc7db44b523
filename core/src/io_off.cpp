// SPDX-License-Identifier: GPL-3.0-or-later
// OFF reader: our own bounded parser, not CGAL's. CGAL 5.5's OFF reader has
// undefined behaviour on hostile input, lets std::length_error escape and reserves
// whatever the header claims (35 GB from a 40-byte file). Here the counts are
// checked against the file size before anything is reserved, and every token is
// parsed with std::from_chars inside the in-memory buffer.
//
// Accepted: "OFF" with the optional prefixes ST, C and N (their extra per-vertex
// values are skipped, one vertex per line), '#' comments, the counts on the keyword
// line or on a later line, and face colours after the indices (skipped).
#include <algorithm>
#include <limits>

#include "io_internal.h"

namespace fs = std::filesystem;

namespace meshqa::detail {
namespace {

// The smallest text a vertex can take ("0 0 0\n"), and a face ("0\n"): a header
// claiming more than the file can hold is refused before any allocation.
constexpr std::uint64_t kMinVertexBytes = 6;
constexpr std::uint64_t kMinFaceBytes = 2;

struct OffHeader {
  bool extra_vertex_values = false;
  std::string keyword;  // "COFF", "NOFF", ...
  std::int64_t vertices = 0;
  std::int64_t faces = 0;
};

OffHeader read_header(Tokenizer& tokens, const fs::path& file) {
  const std::string_view keyword = tokens.next();
  if (!is_off_keyword(keyword)) fail(file, "bad magic: expected 'OFF' at the start of the file, got " + quote(keyword));
  const std::size_t keyword_line = tokens.line();
  if (keyword.find('4') != std::string_view::npos || keyword.find('n') != std::string_view::npos)
    fail(file, "bad header: line " + std::to_string(keyword_line) + ": " + quote(keyword) +
                   " (points of another dimension than 3) is not supported");
  OffHeader header;
  header.extra_vertex_values = keyword.size() > 3;
  header.keyword = std::string(keyword);

  std::string_view counts[4];
  std::size_t found = 0;
  std::string_view token = tokens.next_on_line();
  if (iequals(token, "BINARY")) fail(file, "bad header: binary OFF is not supported");
  if (token.empty()) token = tokens.next();
  const std::size_t counts_line = tokens.line();
  while (!token.empty() && found < 4) {
    counts[found++] = token;
    token = tokens.next_on_line();
  }
  if (found < 2 || found > 3)
    fail(file, "bad header: line " + std::to_string(counts_line) + ": expected the counts 'vertices faces [edges]'");
  header.vertices = to_integer(counts[0], counts_line, file);
  header.faces = to_integer(counts[1], counts_line, file);
  if (found == 3) to_integer(counts[2], counts_line, file);  // the edge count is unused but must be a number
  if (header.vertices < 0 || header.faces < 0)
    fail(file, "bad header: line " + std::to_string(counts_line) + ": negative count");
  return header;
}

void check_counts_fit(const OffHeader& header, std::size_t remaining, const fs::path& file) {
  const std::uint64_t budget = remaining + 1;  // the last line may lack its line end
  const auto vertices = static_cast<std::uint64_t>(header.vertices);
  const auto faces = static_cast<std::uint64_t>(header.faces);
  if (vertices > budget / kMinVertexBytes)
    fail(file, "header claims " + std::to_string(vertices) + " vertices but the file has only " +
                   std::to_string(remaining) + " bytes after the header");
  if (faces > (budget - vertices * kMinVertexBytes) / kMinFaceBytes)
    fail(file, "header claims " + std::to_string(faces) + " faces but the file has only " + std::to_string(remaining) +
                   " bytes after the header");
  if (vertices > std::numeric_limits<std::uint32_t>::max()) fail(file, "bad header: too many vertices");
}

[[noreturn]] void fail_truncated(const fs::path& file, const char* what, std::int64_t announced, std::size_t complete) {
  fail(file, "truncated: the header announces " + std::to_string(announced) + " " + what + " but the file ends after " +
                 std::to_string(complete));
}

void read_vertices(Tokenizer& tokens, const OffHeader& header, PolygonSoup& soup, const fs::path& file) {
  const auto count = static_cast<std::size_t>(header.vertices);
  soup.coords.resize(3 * count);
  for (std::size_t v = 0; v < count; ++v) {
    for (int axis = 0; axis < 3; ++axis)
      if (!next_double(tokens, file, soup.coords[3 * v + axis])) fail_truncated(file, "vertices", header.vertices, v);
    if (header.extra_vertex_values) tokens.skip_line();
  }
}

void read_faces(Tokenizer& tokens, const OffHeader& header, PolygonSoup& soup, const fs::path& file) {
  const auto count = static_cast<std::size_t>(header.faces);
  soup.face_offsets.reserve(count + 1);
  soup.face_offsets.push_back(0);
  soup.indices.reserve(std::min<std::size_t>(3 * count, tokens.remaining() / 2));
  std::size_t extra_face_values = 0;
  for (std::size_t f = 0; f < count; ++f) {
    std::int64_t size = 0;
    if (!next_integer(tokens, file, size)) fail_truncated(file, "faces", header.faces, f);
    if (size < 0)
      fail(file,
           "line " + std::to_string(tokens.line()) + ": face " + std::to_string(f) + " has a negative vertex count");
    if (static_cast<std::uint64_t>(size) > tokens.remaining() / 2 + 1)
      fail(file, "truncated: line " + std::to_string(tokens.line()) + ": face " + std::to_string(f) + " claims " +
                     std::to_string(size) + " vertices, more than the rest of the file holds");
    for (std::int64_t i = 0; i < size; ++i) {
      std::int64_t index = 0;
      if (!next_integer(tokens, file, index)) fail_truncated(file, "faces", header.faces, f);
      if (index < 0 || index >= header.vertices)
        fail(file, "line " + std::to_string(tokens.line()) + ": face " + std::to_string(f) + " refers to vertex " +
                       std::to_string(index) + " but there are only " + std::to_string(header.vertices) + " vertices");
      soup.indices.push_back(static_cast<std::uint32_t>(index));
    }
    if (!tokens.next_on_line().empty()) ++extra_face_values;  // a face colour
    tokens.skip_line();
    if (soup.indices.size() > std::numeric_limits<std::uint32_t>::max()) fail(file, "too many face corners");
    soup.face_offsets.push_back(static_cast<std::uint32_t>(soup.indices.size()));
  }
  if (extra_face_values > 0)
    soup.ignored.push_back("face colours (" + std::to_string(extra_face_values) +
                           (extra_face_values == 1 ? " face)" : " faces)"));
}

// The per-vertex values that the keyword's prefixes announce, which are skipped.
void note_vertex_extras(const OffHeader& header, PolygonSoup& soup) {
  const std::string& k = header.keyword;
  const std::size_t off = k.size() - 3;  // the prefixes come before "OFF"
  const std::string prefixes = k.substr(0, off);
  std::vector<std::string> what;
  if (prefixes.find("ST") != std::string::npos) what.emplace_back("texture coordinates");
  if (prefixes.find('C') != std::string::npos) what.emplace_back("colours");
  if (prefixes.find('N') != std::string::npos) what.emplace_back("normals");
  if (what.empty() || header.vertices == 0) return;
  std::string text = "vertex ";
  for (std::size_t i = 0; i < what.size(); ++i) text += (i == 0 ? "" : i + 1 == what.size() ? " and " : ", ") + what[i];
  soup.ignored.push_back(text + " (" + k + ")");
}

}  // namespace

PolygonSoup read_off(std::string_view data, const fs::path& file) {
  Tokenizer tokens(data, true);
  const OffHeader header = read_header(tokens, file);
  check_counts_fit(header, tokens.remaining(), file);
  PolygonSoup soup;
  read_vertices(tokens, header, soup, file);
  read_faces(tokens, header, soup, file);
  note_vertex_extras(header, soup);
  return soup;
}

}  // namespace meshqa::detail
