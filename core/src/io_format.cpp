// SPDX-License-Identifier: GPL-3.0-or-later
// Format names and detection, whole-file reading, and the bounded tokenizer and
// number parsing that the text readers share. Numbers go through std::from_chars:
// it is locale-independent (a GUI may set a locale with a decimal comma) and never
// reads past the token it is given.
#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <memory>
#include <sstream>
#include <system_error>

#include "io_internal.h"
#include "meshqa/error.h"

namespace fs = std::filesystem;

namespace meshqa {

const char* format_name(MeshFormat format) {
  switch (format) {
    case MeshFormat::Off:
      return "OFF";
    case MeshFormat::Obj:
      return "OBJ";
    case MeshFormat::PlyAscii:
      return "PLY (ascii)";
    case MeshFormat::PlyBinary:
      return "PLY (binary)";
    case MeshFormat::StlAscii:
      return "STL (ascii)";
    case MeshFormat::StlBinary:
      return "STL (binary)";
  }
  return "unknown";
}

MeshFormat format_for_writing(const fs::path& file) {
  const std::string ext = detail::lower_extension(file);
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".ply") return MeshFormat::PlyBinary;
  if (ext == ".stl") return MeshFormat::StlBinary;
  detail::fail(file, "unknown format: the extension must be one of .off, .obj, .ply, .stl");
}

namespace detail {

namespace {

constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";

char lower(char c) { return (c >= 'A' && c <= 'Z') ? static_cast<char>(c - 'A' + 'a') : c; }

// Strips one leading '+', which from_chars does not take.
bool strip_plus(const char*& begin, const char* end) {
  if (begin == end || *begin != '+') return true;
  ++begin;
  return begin != end && *begin != '+' && *begin != '-';
}

bool has_negative_exponent(std::string_view token) {
  const auto e = token.find_first_of("eE");
  return e != std::string_view::npos && e + 1 < token.size() && token[e + 1] == '-';
}

std::string_view first_token(std::string_view data) {
  Tokenizer tokens(data.substr(0, 4096), true);
  return tokens.next();
}

std::uint64_t stl_triangle_count(std::string_view head) {
  std::uint64_t count = 0;
  for (int i = 3; i >= 0; --i) count = (count << 8) | static_cast<unsigned char>(head[80 + i]);
  return count;
}

// The offset of a NUL byte in what must be text, if any.
void check_text(std::string_view text, const fs::path& file) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos)
    fail(file, "not a text file: a NUL byte at offset " + std::to_string(nul) + " (binary data, or a sparse file)");
}

}  // namespace

void check_start(std::string_view head, std::uintmax_t size, const fs::path& file) {
  const bool binary_stl = size >= 84 && head.size() >= 84 && 84 + 50 * stl_triangle_count(head) == size;
  if (starts_with(head, kUtf8Bom) && !binary_stl) head.remove_prefix(kUtf8Bom.size());
  if (head.size() > 3 && starts_with(head, "ply") && (head[3] == '\n' || head[3] == '\r')) {
    check_text(head.substr(0, head.find("end_header")), file);
    return;
  }
  if (binary_stl) return;
  const std::string ext = lower_extension(file);
  const bool off = is_off_keyword(first_token(head));
  // A binary STL header may start with "solid" too; its count word has NUL bytes.
  const bool ascii_stl = iequals(Tokenizer(head.substr(0, 4096), false).next(), "solid") &&
                         head.substr(0, 512).find('\0') == std::string_view::npos;
  if (off || ascii_stl || ext == ".obj") {
    check_text(head, file);
    return;
  }
  if (ext == ".off") fail(file, "bad magic: expected 'OFF' at the start of the file, got " + quote(first_token(head)));
  if (ext == ".ply") fail(file, "bad magic: expected 'ply' on the first line");
  if (ext == ".stl" && head.size() >= 84) {
    const std::uint64_t triangles = stl_triangle_count(head);
    const std::uint64_t expected = 84 + 50 * triangles;
    fail(file, std::string(size < expected ? "truncated" : "bad header") + ": header claims " +
                   std::to_string(triangles) + " triangles (" + std::to_string(expected) + " bytes) but the file has " +
                   (size < expected ? "only " : "") + std::to_string(size) + " bytes");
  }
}

void fail(const fs::path& file, const std::string& problem) { throw FileError(file, problem); }

std::string read_whole_file(const fs::path& file) {
  // A FIFO or device would block or never end: read regular files only.
  std::error_code ec;
  const fs::file_status status = fs::status(file, ec);
  if (!ec && fs::exists(status) && !fs::is_regular_file(status))
    fail(file, fs::is_directory(status) ? "cannot open: it is a directory" : "cannot open: not a regular file");

  std::unique_ptr<std::FILE, int (*)(std::FILE*)> stream(std::fopen(file.c_str(), "rb"), &std::fclose);
  if (!stream) fail(file, "cannot open: " + std::generic_category().message(errno));

  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec) fail(file, "cannot read: " + ec.message());
  if (size == 0) fail(file, "empty file");
  if (size > std::numeric_limits<std::size_t>::max() / 2) fail(file, "cannot read: the file is too large");

  // The start first: a huge (or sparse) file that is no mesh is refused before the
  // rest is read into memory.
  std::string data(static_cast<std::size_t>(std::min<std::uintmax_t>(size, kHeadBytes)), '\0');
  std::size_t got = std::fread(data.data(), 1, data.size(), stream.get());
  if (std::ferror(stream.get())) fail(file, "cannot read: " + std::generic_category().message(errno));
  if (got == 0) fail(file, "empty file");
  check_start(std::string_view(data).substr(0, got), size, file);
  if (got == data.size() && size > data.size()) {
    data.resize(static_cast<std::size_t>(size));
    got += std::fread(data.data() + got, 1, data.size() - got, stream.get());
    if (std::ferror(stream.get())) fail(file, "cannot read: " + std::generic_category().message(errno));
  }
  data.resize(got);  // the file may have shrunk since it was measured
  return data;
}

std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), lower);
  return ext;
}

bool iequals(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (lower(a[i]) != lower(b[i])) return false;
  return true;
}

bool starts_with(std::string_view text, std::string_view prefix) { return text.substr(0, prefix.size()) == prefix; }

std::string quote(std::string_view token) {
  constexpr std::size_t kMax = 32;
  std::string out = "'";
  for (char c : token.substr(0, kMax)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u < 0x20 || u >= 0x7f) ? '?' : c;
  }
  if (token.size() > kMax) out += "...";
  return out + "'";
}

bool is_off_keyword(std::string_view token) {
  if (token.size() < 3 || token.substr(token.size() - 3) != "OFF") return false;
  std::string_view prefix = token.substr(0, token.size() - 3);
  for (std::string_view part : {"ST", "C", "N", "4", "n"})
    if (starts_with(prefix, part)) prefix.remove_prefix(part.size());
  return prefix.empty();
}

bool is_binary_stl_size(std::string_view data) {
  return data.size() >= 84 && 84 + 50 * stl_triangle_count(data) == data.size();
}

bool looks_like_ascii_stl(std::string_view data) {
  // Binary STL has NUL bytes early: in the triangle count and in every zero
  // coordinate and attribute word.
  Tokenizer tokens(data.substr(0, 4096), false);
  return iequals(tokens.next(), "solid") && data.substr(0, 512).find('\0') == std::string_view::npos &&
         !is_binary_stl_size(data);
}

MeshFormat detect_format(std::string_view data, const fs::path& file) {
  if (starts_with(data, kUtf8Bom) && !is_binary_stl_size(data)) data.remove_prefix(kUtf8Bom.size());
  if (data.size() > 3 && starts_with(data, "ply") && (data[3] == '\n' || data[3] == '\r')) return MeshFormat::PlyAscii;
  if (is_off_keyword(first_token(data))) return MeshFormat::Off;
  if (is_binary_stl_size(data)) return MeshFormat::StlBinary;
  if (looks_like_ascii_stl(data)) return MeshFormat::StlAscii;

  const std::string ext = lower_extension(file);
  if (ext == ".obj") return MeshFormat::Obj;
  if (ext == ".off") return MeshFormat::Off;
  if (ext == ".ply") return MeshFormat::PlyAscii;
  if (ext == ".stl") return MeshFormat::StlBinary;
  fail(file,
       "unknown format: the content is not OFF, PLY or STL and the extension is not "
       ".off, .obj, .ply or .stl");
}

bool parse_double(std::string_view token, double& value) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (!strip_plus(begin, end)) return false;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  if (ptr != end || begin == end) return false;
  if (ec == std::errc::result_out_of_range) {
    const double magnitude = has_negative_exponent(token) ? 0.0 : std::numeric_limits<double>::infinity();
    value = token.front() == '-' ? -magnitude : magnitude;
    return true;
  }
  return ec == std::errc();
}

bool parse_integer(std::string_view token, std::int64_t& value) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (!strip_plus(begin, end)) return false;
  const auto [ptr, ec] = std::from_chars(begin, end, value);
  return begin != end && ptr == end && ec == std::errc();
}

double to_double(std::string_view token, std::size_t line, const fs::path& file) {
  double value = 0;
  if (!parse_double(token, value))
    fail(file, "line " + std::to_string(line) + ": expected a number, got " + quote(token));
  return value;
}

std::int64_t to_integer(std::string_view token, std::size_t line, const fs::path& file) {
  std::int64_t value = 0;
  if (!parse_integer(token, value))
    fail(file, "line " + std::to_string(line) + ": expected an integer, got " + quote(token));
  return value;
}

}  // namespace detail
}  // namespace meshqa

namespace meshqa {

std::size_t estimated_vertex_count(const fs::path& file) {
  std::error_code ec;
  const std::uintmax_t size = fs::file_size(file, ec);
  if (ec || !fs::is_regular_file(file, ec)) return 0;
  std::ifstream in(file, std::ios::binary);
  std::string head(static_cast<std::size_t>(std::min<std::uintmax_t>(size, 4096)), '\0');
  in.read(head.data(), static_cast<std::streamsize>(head.size()));
  head.resize(static_cast<std::size_t>(in.gcount()));
  std::istringstream words(head);
  std::string word;
  if (words >> word) {
    if (word == "ply") {  // "element vertex N" within the header
      while (words >> word)
        if (word == "element" && words >> word && word == "vertex" && words >> word)
          return std::strtoull(word.c_str(), nullptr, 10);
    } else if (word.size() >= 3 && word.substr(word.size() - 3) == "OFF") {
      std::string line;
      while (std::getline(words >> std::ws, line))  // the first line that is not a comment holds the counts
        if (!line.empty() && line[0] != '#') return std::strtoull(line.c_str(), nullptr, 10);
    }
  }
  return static_cast<std::size_t>(size / 40);  // OBJ and STL: about 40 bytes a vertex
}

}  // namespace meshqa
