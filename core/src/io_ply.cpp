// SPDX-License-Identifier: GPL-3.0-or-later
// PLY reader, ascii and binary (both byte orders): our own bounded parser, not
// CGAL's. CGAL's stream-based readers trust header counts and are not safe on
// hostile input; here every element count is checked against the bytes the file
// has left before anything is reserved, every binary read is bounds-checked, and
// ascii numbers go through std::from_chars inside the in-memory buffer. Binary data
// is decoded here byte by byte, which also makes it independent of the host's byte
// order.
//
// Accepted: a "vertex" element with scalar x, y, z of any PLY type and any other
// properties, a "face" element with a list "vertex_indices" (or "vertex_index") of
// any integer types, and any other elements, which are skipped.
#include <algorithm>
#include <cstring>
#include <limits>
#include <optional>

#include "io_internal.h"

namespace fs = std::filesystem;

namespace meshqa::detail {
namespace {

enum class Type { Int8, UInt8, Int16, UInt16, Int32, UInt32, Float32, Float64 };
enum class Role { Skip, X, Y, Z, Indices };
enum class Encoding { Ascii, LittleEndian, BigEndian };

struct Property {
  std::string name;
  Type type = Type::Float32;  // of the entries, for a list
  bool list = false;
  Type count_type = Type::UInt8;
  Role role = Role::Skip;
};

struct Element {
  std::string name;
  std::uint64_t count = 0;
  std::vector<Property> properties;
};

struct Header {
  std::optional<Encoding> encoding;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
  std::size_t body_line = 1;       // line number where ascii data starts
  std::size_t vertex_element = 0;  // index into elements
  std::optional<std::size_t> face_element;
};

bool type_from_name(std::string_view name, Type& type) {
  static constexpr std::pair<std::string_view, Type> kNames[] = {
      {"char", Type::Int8},     {"int8", Type::Int8},       {"uchar", Type::UInt8},    {"uint8", Type::UInt8},
      {"short", Type::Int16},   {"int16", Type::Int16},     {"ushort", Type::UInt16},  {"uint16", Type::UInt16},
      {"int", Type::Int32},     {"int32", Type::Int32},     {"uint", Type::UInt32},    {"uint32", Type::UInt32},
      {"float", Type::Float32}, {"float32", Type::Float32}, {"double", Type::Float64}, {"float64", Type::Float64}};
  for (const auto& [known, value] : kNames)
    if (known == name) {
      type = value;
      return true;
    }
  return false;
}

std::size_t size_of(Type type) {
  switch (type) {
    case Type::Int8:
    case Type::UInt8:
      return 1;
    case Type::Int16:
    case Type::UInt16:
      return 2;
    case Type::Int32:
    case Type::UInt32:
    case Type::Float32:
      return 4;
    case Type::Float64:
      return 8;
  }
  return 1;
}

bool is_integer(Type type) { return type != Type::Float32 && type != Type::Float64; }

std::string element_label(const Element& element) {
  if (element.name == "vertex") return "vertices";
  if (element.name == "face") return "faces";
  return "'" + element.name + "' elements";
}

std::string item_label(const Element& element, std::uint64_t item) {
  const std::string of = std::to_string(item) + " of " + std::to_string(element.count);
  if (element.name == "vertex" || element.name == "face") return element.name + " " + of;
  return "'" + element.name + "' element " + of;
}

std::string at_line(std::size_t line) { return "bad header: line " + std::to_string(line) + ": "; }

Type read_type(std::string_view token, std::size_t line, const fs::path& file) {
  Type type{};
  if (token.empty()) fail(file, at_line(line) + "incomplete property line");
  if (!type_from_name(token, type)) fail(file, at_line(line) + "unknown property type " + quote(token));
  return type;
}

Property read_property(Tokenizer& words, std::size_t line, const fs::path& file) {
  Property property;
  std::string_view token = words.next();
  if (token == "list") {
    property.list = true;
    property.count_type = read_type(words.next(), line, file);
    property.type = read_type(words.next(), line, file);
    if (!is_integer(property.count_type)) fail(file, at_line(line) + "a list count must have an integer type");
  } else {
    property.type = read_type(token, line, file);
  }
  token = words.next();
  if (token.empty()) fail(file, at_line(line) + "property without a name");
  property.name = std::string(token);
  return property;
}

Encoding read_encoding(std::string_view token, std::size_t line, const fs::path& file) {
  if (token == "ascii") return Encoding::Ascii;
  if (token == "binary_little_endian") return Encoding::LittleEndian;
  if (token == "binary_big_endian") return Encoding::BigEndian;
  fail(file, at_line(line) + "unknown format " + quote(token));
}

// Splits the header into lines; the header ends at "end_header".
class HeaderLines {
 public:
  explicit HeaderLines(std::string_view data) : data_(data) {}
  bool next(std::string_view& line) {
    if (pos_ >= data_.size()) return false;
    const std::size_t end = data_.find('\n', pos_);
    const std::size_t stop = end == std::string_view::npos ? data_.size() : end;
    line = data_.substr(pos_, stop - pos_);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    pos_ = end == std::string_view::npos ? data_.size() : end + 1;
    ++number_;
    return true;
  }
  std::size_t number() const { return number_; }
  std::size_t offset() const { return pos_; }

 private:
  std::string_view data_;
  std::size_t pos_ = 0;
  std::size_t number_ = 0;
};

Role axis_role(const std::string& name) {
  if (name == "x") return Role::X;
  if (name == "y") return Role::Y;
  if (name == "z") return Role::Z;
  return Role::Skip;
}

void assign_vertex_roles(Element& element, const fs::path& file) {
  unsigned seen = 0;
  for (Property& property : element.properties) {
    const Role role = axis_role(property.name);
    if (role == Role::Skip) continue;
    const unsigned bit = 1u << static_cast<unsigned>(role);
    if (property.list) fail(file, "bad header: vertex property '" + property.name + "' is a list");
    if (seen & bit) fail(file, "bad header: vertex property '" + property.name + "' appears twice");
    seen |= bit;
    property.role = role;
  }
  if (seen != ((1u << static_cast<unsigned>(Role::X)) | (1u << static_cast<unsigned>(Role::Y)) |
               (1u << static_cast<unsigned>(Role::Z))))
    fail(file, "bad header: the vertex element needs the properties x, y and z");
}

void assign_face_roles(Element& element, const fs::path& file) {
  for (Property& property : element.properties)
    if (property.list && (property.name == "vertex_indices" || property.name == "vertex_index")) {
      if (!is_integer(property.type)) fail(file, "bad header: face vertex indices must have an integer type");
      property.role = Role::Indices;
      return;
    }
  fail(file, "bad header: the face element has no 'vertex_indices' list");
}

// The first "vertex" and the first "face" element are the mesh; any other element
// is skipped.
void assign_roles(Header& header, const fs::path& file) {
  std::optional<std::size_t> vertex_element;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    Element& element = header.elements[e];
    if (element.name == "vertex" && !vertex_element) {
      vertex_element = e;
      assign_vertex_roles(element, file);
    } else if (element.name == "face" && !header.face_element) {
      header.face_element = e;
      assign_face_roles(element, file);
    }
  }
  if (!vertex_element) fail(file, "bad header: no vertex element");
  header.vertex_element = *vertex_element;
  if (header.elements[header.vertex_element].count > std::numeric_limits<std::uint32_t>::max())
    fail(file, "bad header: too many vertices");
}

Header read_header(std::string_view data, const fs::path& file) {
  HeaderLines lines(data);
  std::string_view line;
  if (!lines.next(line) || line != "ply") fail(file, "bad magic: expected 'ply' on the first line");
  Header header;
  for (;;) {
    if (!lines.next(line)) fail(file, "bad header: no 'end_header' line");
    const std::size_t number = lines.number();
    Tokenizer words(line, false);
    const std::string_view keyword = words.next();
    if (keyword.empty() || keyword == "comment" || keyword == "obj_info") continue;
    if (keyword == "end_header") break;
    if (keyword == "format") {
      header.encoding = read_encoding(words.next(), number, file);
    } else if (keyword == "element") {
      const std::string_view name = words.next();
      const std::string_view count = words.next();
      if (name.empty() || count.empty()) fail(file, at_line(number) + "expected 'element NAME COUNT'");
      const std::int64_t value = to_integer(count, number, file);
      if (value < 0) fail(file, at_line(number) + "negative count for element '" + std::string(name) + "'");
      header.elements.push_back({std::string(name), static_cast<std::uint64_t>(value), {}});
    } else if (keyword == "property") {
      if (header.elements.empty()) fail(file, at_line(number) + "property before any element");
      header.elements.back().properties.push_back(read_property(words, number, file));
    } else {
      fail(file, at_line(number) + "unexpected " + quote(keyword));
    }
  }
  if (!header.encoding) fail(file, "bad header: no 'format' line");
  header.body_offset = lines.offset();
  header.body_line = lines.number() + 1;
  assign_roles(header, file);
  return header;
}

// Refuses counts that the rest of the file cannot hold, before anything is
// allocated from them: a binary item takes at least its fixed-size fields (and the
// counts of its lists), an ascii item at least two characters per property.
void check_counts_fit(const Header& header, std::size_t body_size, const fs::path& file) {
  const bool ascii = header.encoding == Encoding::Ascii;
  std::uint64_t budget = body_size + (ascii ? 1 : 0);
  for (const Element& element : header.elements) {
    std::uint64_t item_bytes = 0;
    for (const Property& property : element.properties)
      item_bytes += ascii ? 2 : size_of(property.list ? property.count_type : property.type);
    if (item_bytes == 0) continue;
    if (element.count > budget / item_bytes)
      fail(file, "header claims " + std::to_string(element.count) + " " + element_label(element) +
                     " but the file has only " + std::to_string(body_size) + " bytes after the header");
    budget -= element.count * item_bytes;
  }
}

// Where the values of the vertex and face elements go.
class SoupBuilder {
 public:
  SoupBuilder(const Header& header, PolygonSoup& soup, const fs::path& file)
      : soup_(soup), file_(file), vertices_(header.elements[header.vertex_element].count) {
    soup_.coords.resize(3 * vertices_);
    soup_.face_offsets.push_back(0);
  }
  void coordinate(std::uint64_t vertex, Role axis, double value) {
    soup_.coords[3 * vertex + static_cast<std::size_t>(axis) - static_cast<std::size_t>(Role::X)] = value;
  }
  // line is 0 for binary data.
  void index(std::uint64_t face, std::int64_t value, std::size_t line) {
    if (value < 0 || static_cast<std::uint64_t>(value) >= vertices_)
      fail(file_, (line ? "line " + std::to_string(line) + ": " : std::string()) + "face " + std::to_string(face) +
                      " refers to vertex " + std::to_string(value) + " but there are only " +
                      std::to_string(vertices_) + " vertices");
    soup_.indices.push_back(static_cast<std::uint32_t>(value));
  }
  void end_face() {
    if (soup_.indices.size() > std::numeric_limits<std::uint32_t>::max()) fail(file_, "too many face corners");
    soup_.face_offsets.push_back(static_cast<std::uint32_t>(soup_.indices.size()));
  }

 private:
  PolygonSoup& soup_;
  const fs::path& file_;
  std::uint64_t vertices_;
};

[[noreturn]] void fail_truncated(const fs::path& file, const Element& element, std::uint64_t item) {
  fail(file, "truncated: the data ends in " + item_label(element, item));
}

// Binary data, every read checked against the end of the buffer by the caller.
class BinaryReader {
 public:
  BinaryReader(std::string_view body, bool big_endian)
      : pos_(reinterpret_cast<const unsigned char*>(body.data())), end_(pos_ + body.size()), big_(big_endian) {}
  std::size_t remaining() const { return static_cast<std::size_t>(end_ - pos_); }
  void skip(std::size_t bytes) { pos_ += bytes; }

  std::uint64_t bits(std::size_t bytes) {
    std::uint64_t value = 0;
    for (std::size_t i = 0; i < bytes; ++i) value |= std::uint64_t{pos_[big_ ? bytes - 1 - i : i]} << (8 * i);
    pos_ += bytes;
    return value;
  }

  double real(Type type) {
    const std::uint64_t raw = bits(size_of(type));
    if (type == Type::Float32) {
      const auto word = static_cast<std::uint32_t>(raw);
      float value;
      std::memcpy(&value, &word, sizeof value);
      return value;
    }
    if (type == Type::Float64) {
      double value;
      std::memcpy(&value, &raw, sizeof value);
      return value;
    }
    return static_cast<double>(integer_from(type, raw));
  }

  std::int64_t integer(Type type) { return integer_from(type, bits(size_of(type))); }

 private:
  static std::int64_t integer_from(Type type, std::uint64_t raw) {
    switch (type) {
      case Type::Int8:
        return static_cast<std::int8_t>(static_cast<std::uint8_t>(raw));
      case Type::Int16:
        return static_cast<std::int16_t>(static_cast<std::uint16_t>(raw));
      case Type::Int32:
        return static_cast<std::int32_t>(static_cast<std::uint32_t>(raw));
      default:
        return static_cast<std::int64_t>(raw);
    }
  }

  const unsigned char* pos_;
  const unsigned char* end_;
  bool big_;
};

void read_binary_list(BinaryReader& reader, const Element& element, std::uint64_t item, const Property& property,
                      SoupBuilder& soup, const fs::path& file) {
  const std::size_t entry = size_of(property.type);
  if (reader.remaining() < size_of(property.count_type)) fail_truncated(file, element, item);
  const std::int64_t length = reader.integer(property.count_type);
  if (length < 0) fail(file, item_label(element, item) + " has a list of negative length");
  if (static_cast<std::uint64_t>(length) > reader.remaining() / entry) fail_truncated(file, element, item);
  if (property.role != Role::Indices) {
    reader.skip(static_cast<std::size_t>(length) * entry);
    return;
  }
  for (std::int64_t i = 0; i < length; ++i) soup.index(item, reader.integer(property.type), 0);
}

void read_binary(const Header& header, std::string_view body, SoupBuilder& soup, const fs::path& file) {
  BinaryReader reader(body, header.encoding == Encoding::BigEndian);
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (element.properties.empty()) continue;
    const bool is_face = header.face_element == e;
    for (std::uint64_t item = 0; item < element.count; ++item) {
      for (const Property& property : element.properties) {
        if (property.list) {
          read_binary_list(reader, element, item, property, soup, file);
          continue;
        }
        const std::size_t size = size_of(property.type);
        if (reader.remaining() < size) fail_truncated(file, element, item);
        if (property.role == Role::Skip)
          reader.skip(size);
        else
          soup.coordinate(item, property.role, reader.real(property.type));
      }
      if (is_face) soup.end_face();
    }
  }
}

std::string_view next_ascii(Tokenizer& tokens, const Element& element, std::uint64_t item, const fs::path& file) {
  const std::string_view token = tokens.next();
  if (token.empty()) fail_truncated(file, element, item);
  return token;
}

void read_ascii_list(Tokenizer& tokens, const Element& element, std::uint64_t item, const Property& property,
                     SoupBuilder& soup, const fs::path& file) {
  const std::int64_t length = to_integer(next_ascii(tokens, element, item, file), tokens.line(), file);
  if (length < 0)
    fail(file,
         "line " + std::to_string(tokens.line()) + ": " + item_label(element, item) + " has a list of negative length");
  if (static_cast<std::uint64_t>(length) > tokens.remaining() / 2 + 1) fail_truncated(file, element, item);
  for (std::int64_t i = 0; i < length; ++i) {
    const std::string_view token = next_ascii(tokens, element, item, file);
    if (property.role != Role::Indices) {
      to_double(token, tokens.line(), file);
      continue;
    }
    soup.index(item, to_integer(token, tokens.line(), file), tokens.line());
  }
}

void read_ascii(const Header& header, std::string_view body, SoupBuilder& soup, const fs::path& file) {
  Tokenizer tokens(body, false, header.body_line);
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (element.properties.empty()) continue;
    const bool is_face = header.face_element == e;
    for (std::uint64_t item = 0; item < element.count; ++item) {
      for (const Property& property : element.properties) {
        if (property.list) {
          read_ascii_list(tokens, element, item, property, soup, file);
          continue;
        }
        const double value = to_double(next_ascii(tokens, element, item, file), tokens.line(), file);
        if (property.role != Role::Skip) soup.coordinate(item, property.role, value);
      }
      if (is_face) soup.end_face();
    }
  }
}

}  // namespace

namespace {

// The vertex and face properties besides the geometry, and the other elements
// with items, named as the header names them.
std::vector<std::string> ignored_parts(const Header& header) {
  std::vector<std::string> ignored;
  for (std::size_t e = 0; e < header.elements.size(); ++e) {
    const Element& element = header.elements[e];
    if (element.count == 0) continue;
    const bool mesh_element = e == header.vertex_element || e == header.face_element;
    if (!mesh_element) {
      ignored.push_back("element '" + element.name + "' (" + std::to_string(element.count) + " items)");
      continue;
    }
    std::string names;
    for (const Property& property : element.properties)
      if (property.role == Role::Skip) names += (names.empty() ? "" : ", ") + property.name;
    if (!names.empty()) ignored.push_back(element.name + " properties " + names);
  }
  return ignored;
}

}  // namespace

PolygonSoup read_ply(std::string_view data, const fs::path& file) {
  const Header header = read_header(data, file);
  const std::string_view body = data.substr(header.body_offset);
  check_counts_fit(header, body.size(), file);
  PolygonSoup soup;
  SoupBuilder builder(header, soup, file);
  if (header.face_element) {
    const Element& faces = header.elements[*header.face_element];
    soup.face_offsets.reserve(faces.count + 1);
    soup.indices.reserve(std::min<std::uint64_t>(3 * faces.count, body.size() / 2));
  }
  if (header.encoding == Encoding::Ascii)
    read_ascii(header, body, builder, file);
  else
    read_binary(header, body, builder, file);
  soup.ignored = ignored_parts(header);
  return soup;
}

}  // namespace meshqa::detail
