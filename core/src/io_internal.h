// SPDX-License-Identifier: GPL-3.0-or-later
// Pieces shared by the mesh readers and writers; not part of the public API.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "meshqa/io.h"
#include "meshqa/mesh.h"

namespace meshqa::detail {

[[noreturn]] void fail(const std::filesystem::path& file, const std::string& problem);

// The whole file in memory. Throws "cannot open", "cannot read" or "empty file".
std::string read_whole_file(const std::filesystem::path& file);

// Refuses, from the first bytes and the whole size, data that the readers would
// refuse at the start anyway, so that a huge file that is no mesh is not read whole.
void check_start(std::string_view head, std::uintmax_t size, const std::filesystem::path& file);
// How much of the start check_start() needs.
inline constexpr std::size_t kHeadBytes = std::size_t{64} * 1024;

// The format to read, from the content where it tells (PLY magic, OFF keyword,
// binary STL size) and from the extension otherwise. Reports PlyAscii for either
// PLY flavour: the PLY reader finds the flavour in the header.
MeshFormat detect_format(std::string_view data, const std::filesystem::path& file);

// "OFF" with its optional prefixes ST, C, N, 4 and n, in that order ("COFF", "NOFF").
bool is_off_keyword(std::string_view token);
// An 84-byte header whose triangle count matches the file size exactly.
bool is_binary_stl_size(std::string_view data);
// Starts with "solid" and reads as text (a binary STL header may start with "solid"
// too, so the binary size check wins).
bool looks_like_ascii_stl(std::string_view data);

// Lowercased extension with its dot (".off"), or "" when there is none.
std::string lower_extension(const std::filesystem::path& file);

bool iequals(std::string_view a, std::string_view b);
bool starts_with(std::string_view text, std::string_view prefix);

// A token quoted for an error message: short, single-line, printable.
std::string quote(std::string_view token);

// Whole-token conversions with std::from_chars. A leading '+' is accepted. "nan"
// and "inf" are accepted as numbers so that the caller can report them as
// non-finite coordinates rather than as syntax errors; a magnitude beyond the
// double range becomes an infinity, one below it a zero.
bool parse_double(std::string_view token, double& value);
bool parse_integer(std::string_view token, std::int64_t& value);

// Splits text into whitespace-separated tokens, counting lines. With comments on,
// '#' starts a comment that runs to the end of the line. Never reads past the end
// of the buffer; an exhausted tokenizer returns empty tokens.
class Tokenizer {
 public:
  // first_line numbers the first line of text, for text that starts inside a file.
  Tokenizer(std::string_view text, bool hash_comments, std::size_t first_line = 1);

  // The next token, crossing line ends; empty at the end of the text.
  std::string_view next();
  // The next token on the current line; empty if the line has no more.
  std::string_view next_on_line();
  // Drops what is left of the current line, including its line end.
  void skip_line();
  // True when no token is left.
  bool at_end();
  // 1-based line of the last token returned (or of the current position).
  std::size_t line() const { return token_line_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - pos_); }

 private:
  void skip_blanks(bool cross_lines);
  std::string_view take_token();

  const char* pos_;
  const char* end_;
  bool hash_comments_;
  std::size_t line_;
  std::size_t token_line_;
};

// The tokenizer's next token as a number; false when the text has ended (the
// caller knows what was missing). A token that is not a number throws, naming the
// line.
bool next_double(Tokenizer& tokens, const std::filesystem::path& file, double& value);
bool next_integer(Tokenizer& tokens, const std::filesystem::path& file, std::int64_t& value);
double to_double(std::string_view token, std::size_t line, const std::filesystem::path& file);
std::int64_t to_integer(std::string_view token, std::size_t line, const std::filesystem::path& file);

// Readers, each over the whole file content.
PolygonSoup read_off(std::string_view data, const std::filesystem::path& file);
PolygonSoup read_obj(std::string_view data, const std::filesystem::path& file);
PolygonSoup read_ply(std::string_view data, const std::filesystem::path& file);
PolygonSoup read_stl(std::string_view data, const std::filesystem::path& file);

// Checks what every soup must satisfy whatever its source: consistent offsets,
// finite coordinates, indices in range. Messages count vertices and faces from 0.
void check_soup(const PolygonSoup& soup, const std::filesystem::path& file);

// Adds the triangle abc as CGAL::Euler::add_face(std::vector{a, b, c}, m) does, with
// the same result and the same connectivity, without its allocations; null_face()
// where it would refuse the face.
Face add_triangle(Mesh& m, Vertex a, Vertex b, Vertex c);

// Finds a vertex whose faces do not form one fan: the circulation around it misses
// some of its faces or passes more than one stretch of boundary. Returns the number
// of such vertices and stores the index of the first one in *first when given.
std::size_t count_non_manifold_vertices(const Mesh& mesh, std::size_t* first = nullptr);

// Repairs a soup that does not form a manifold polygon mesh (see read_mesh() for the
// steps), counting each change in the report. The file's vertex ids are kept; new
// vertices are appended.
void repair_soup(PolygonSoup& soup, LoadReport& report);

// Triangulates the faces with more than three corners (CGAL), counting them in the
// report; false when CGAL cannot.
bool triangulate(Mesh& mesh, LoadReport& report);

}  // namespace meshqa::detail
