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

inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }
inline bool is_space(char c) { return c == '\n' || is_blank(c); }

// Splits text into whitespace-separated tokens, counting lines. With comments on,
// '#' starts a comment that runs to the end of the line. Never reads past the end
// of the buffer; an exhausted tokenizer returns empty tokens. Inline: the readers
// take a token per number, hundreds of thousands per mesh.
class Tokenizer {
 public:
  // first_line numbers the first line of text, for text that starts inside a file.
  Tokenizer(std::string_view text, bool hash_comments, std::size_t first_line = 1)
      : pos_(text.data()),
        end_(text.data() + text.size()),
        hash_comments_(hash_comments),
        line_(first_line),
        token_line_(first_line) {}

  // The next token, crossing line ends; empty at the end of the text.
  std::string_view next() {
    skip_blanks(true);
    token_line_ = line_;
    if (pos_ == end_) return {};
    return take_token();
  }
  // The next token on the current line; empty if the line has no more.
  std::string_view next_on_line() {
    skip_blanks(false);
    token_line_ = line_;
    if (pos_ == end_ || *pos_ == '\n') return {};
    return take_token();
  }
  // Drops what is left of the current line, including its line end.
  void skip_line() {
    while (pos_ != end_ && *pos_ != '\n') ++pos_;
    if (pos_ != end_) {
      ++pos_;
      ++line_;
    }
  }
  // True when no token is left.
  bool at_end() {
    skip_blanks(true);
    return pos_ == end_;
  }
  // 1-based line of the last token returned (or of the current position).
  std::size_t line() const { return token_line_; }
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - pos_); }

 private:
  void skip_blanks(bool cross_lines) {
    while (pos_ != end_) {
      const char c = *pos_;
      if (c == '\n') {
        if (!cross_lines) return;
        ++line_;
        ++pos_;
      } else if (is_blank(c)) {
        ++pos_;
      } else if (c == '#' && hash_comments_) {
        while (pos_ != end_ && *pos_ != '\n') ++pos_;
      } else {
        return;
      }
    }
  }
  std::string_view take_token() {
    const char* start = pos_;
    while (pos_ != end_ && !is_space(*pos_) && !(hash_comments_ && *pos_ == '#')) ++pos_;
    token_line_ = line_;
    return {start, static_cast<std::size_t>(pos_ - start)};
  }

  const char* pos_;
  const char* end_;
  bool hash_comments_;
  std::size_t line_;
  std::size_t token_line_;
};

double to_double(std::string_view token, std::size_t line, const std::filesystem::path& file);
std::int64_t to_integer(std::string_view token, std::size_t line, const std::filesystem::path& file);

// The tokenizer's next token as a number; false when the text has ended (the
// caller knows what was missing). A token that is not a number throws, naming the
// line.
inline bool next_double(Tokenizer& tokens, const std::filesystem::path& file, double& value) {
  const std::string_view token = tokens.next();
  if (token.empty()) return false;
  value = to_double(token, tokens.line(), file);
  return true;
}

inline bool next_integer(Tokenizer& tokens, const std::filesystem::path& file, std::int64_t& value) {
  const std::string_view token = tokens.next();
  if (token.empty()) return false;
  // Plain digits, as indices are written, without a call to from_chars; anything
  // else (a sign, a long or malformed token) goes through to_integer.
  if (token.size() <= 18) {
    std::int64_t digits = 0;
    std::size_t i = 0;
    for (; i < token.size() && token[i] >= '0' && token[i] <= '9'; ++i) digits = digits * 10 + (token[i] - '0');
    if (i == token.size()) {
      value = digits;
      return true;
    }
  }
  value = to_integer(token, tokens.line(), file);
  return true;
}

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
