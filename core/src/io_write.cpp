// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh writers and the atomic save. Each writer encodes the whole file in memory
// first, so that nothing touches the disk until the mesh is known to fit the
// format; then the bytes go to a temporary file beside the target, which replaces
// the target only once it is completely written and flushed.
//
// Numbers in text formats use std::to_chars without a precision: the shortest
// text that reads back as exactly the same double. PLY binary is written here too,
// byte by byte in little-endian order, so the output does not depend on the host.
// STL is the one lossy format: it stores float32 coordinates and triangles only.
#include <array>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>
#include <new>
#include <optional>
#include <random>
#include <string_view>
#include <system_error>

#if defined(__unix__) || defined(__APPLE__)
#include <signal.h>
#include <unistd.h>
#endif

#include "io_internal.h"
#include "meshqa/error.h"
#include "meshqa/mesh.h"

namespace fs = std::filesystem;

namespace meshqa {
namespace {

// The scalar of the old single-value option first, then the others.
std::vector<VertexProperty> vertex_properties(const WriteOptions& options) {
  std::vector<VertexProperty> all;
  if (options.vertex_scalar) all.push_back({options.scalar_name, options.vertex_scalar});
  all.insert(all.end(), options.properties.begin(), options.properties.end());
  return all;
}

// Live vertices numbered 0..n-1 in index order: a mesh with removed elements is
// written as if its garbage had been collected, without reordering the rest.
std::vector<std::uint32_t> vertex_numbers(const Mesh& mesh) {
  std::vector<std::uint32_t> numbers(mesh.num_vertices(), 0);
  std::uint32_t next = 0;
  for (const Vertex v : mesh.vertices()) numbers[v] = next++;
  return numbers;
}

class Encoder {
 public:
  Encoder(const Mesh& mesh, const fs::path& file, const WriteOptions& options)
      : mesh_(mesh), file_(file), options_(options), numbers_(vertex_numbers(mesh)) {}

  std::string encode(MeshFormat format) {
    switch (format) {
      case MeshFormat::Off:
        off();
        break;
      case MeshFormat::Obj:
        obj();
        break;
      case MeshFormat::PlyAscii:
        ply(false);
        break;
      case MeshFormat::PlyBinary:
        ply(true);
        break;
      case MeshFormat::StlAscii:
        stl_ascii();
        break;
      case MeshFormat::StlBinary:
        stl_binary();
        break;
    }
    return std::move(out_);
  }

 private:
  void text(std::string_view s) { out_.append(s); }

  void number(double value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out_.append(buffer, result.ptr);
  }

  void number(float value) {
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out_.append(buffer, result.ptr);
  }

  void number(std::uint64_t value) {
    char buffer[24];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    out_.append(buffer, result.ptr);
  }

  template <class T>
  void binary(T value) {
    static_assert(sizeof(T) <= 8);
    std::uint64_t bits = 0;
    std::memcpy(&bits, &value, sizeof value);
    for (std::size_t i = 0; i < sizeof value; ++i) out_.push_back(static_cast<char>((bits >> (8 * i)) & 0xff));
  }

  void point(const Point& p) {
    number(p.x());
    text(" ");
    number(p.y());
    text(" ");
    number(p.z());
  }

  std::uint64_t face_size(Face f) const { return mesh_.degree(f); }

  void off() {
    text("OFF\n");
    number(std::uint64_t{mesh_.number_of_vertices()});
    text(" ");
    number(std::uint64_t{mesh_.number_of_faces()});
    text(" 0\n");
    for (const Vertex v : mesh_.vertices()) {
      point(mesh_.point(v));
      text("\n");
    }
    for (const Face f : mesh_.faces()) {
      number(face_size(f));
      for (const Vertex v : mesh_.vertices_around_face(mesh_.halfedge(f))) {
        text(" ");
        number(std::uint64_t{numbers_[v]});
      }
      text("\n");
    }
  }

  void obj() {
    text("# written by meshqa\n");
    for (const Vertex v : mesh_.vertices()) {
      text("v ");
      point(mesh_.point(v));
      text("\n");
    }
    for (const Face f : mesh_.faces()) {
      text("f");
      for (const Vertex v : mesh_.vertices_around_face(mesh_.halfedge(f))) {
        text(" ");
        number(std::uint64_t{numbers_[v]} + 1);
      }
      text("\n");
    }
  }

  void ply_header(bool binary_data) {
    text("ply\nformat ");
    text(binary_data ? "binary_little_endian" : "ascii");
    text(" 1.0\ncomment written by meshqa\nelement vertex ");
    number(std::uint64_t{mesh_.number_of_vertices()});
    text("\nproperty double x\nproperty double y\nproperty double z\n");
    for (const VertexProperty& property : vertex_properties(options_)) {
      text("property double ");
      text(property.name);
      text("\n");
    }
    if (options_.vertex_colors) text("property uchar red\nproperty uchar green\nproperty uchar blue\n");
    text("element face ");
    number(std::uint64_t{mesh_.number_of_faces()});
    text("\nproperty list uchar int vertex_indices\nend_header\n");
  }

  void ply(bool binary_data) {
    if (mesh_.number_of_vertices() > static_cast<std::size_t>(std::numeric_limits<std::int32_t>::max()))
      detail::fail(file_, "too many vertices for PLY's int indices");
    for (const Face f : mesh_.faces())
      if (face_size(f) > 255)
        detail::fail(file_, "face " + std::to_string(std::size_t{f}) + " has more than 255 vertices, too many for PLY");
    ply_header(binary_data);
    const std::vector<VertexProperty> properties = vertex_properties(options_);
    std::size_t i = 0;
    for (const Vertex v : mesh_.vertices()) {
      const Point& p = mesh_.point(v);
      if (binary_data) {
        binary(p.x());
        binary(p.y());
        binary(p.z());
        for (const VertexProperty& property : properties) binary((*property.values)[i]);
        if (options_.vertex_colors)
          for (std::uint8_t c : (*options_.vertex_colors)[i]) binary(c);
      } else {
        point(p);
        for (const VertexProperty& property : properties) {
          text(" ");
          number((*property.values)[i]);
        }
        if (options_.vertex_colors)
          for (std::uint8_t c : (*options_.vertex_colors)[i]) {
            text(" ");
            number(std::uint64_t{c});
          }
        text("\n");
      }
      ++i;
    }
    for (const Face f : mesh_.faces()) {
      if (binary_data)
        binary(static_cast<std::uint8_t>(face_size(f)));
      else
        number(face_size(f));
      for (const Vertex v : mesh_.vertices_around_face(mesh_.halfedge(f))) {
        if (binary_data) {
          binary(static_cast<std::int32_t>(numbers_[v]));
        } else {
          text(" ");
          number(std::uint64_t{numbers_[v]});
        }
      }
      if (!binary_data) text("\n");
    }
  }

  // STL is lossy: it stores float32 coordinates, and triangles only.
  std::array<Point, 3> triangle(Face f) const {
    if (face_size(f) != 3)
      detail::fail(file_, "STL stores triangles only, but face " + std::to_string(std::size_t{f}) + " has " +
                              std::to_string(face_size(f)) + " vertices");
    const Halfedge h = mesh_.halfedge(f);
    return {mesh_.point(mesh_.source(h)), mesh_.point(mesh_.target(h)), mesh_.point(mesh_.target(mesh_.next(h)))};
  }

  static std::array<float, 3> unit_normal(const std::array<Point, 3>& t) {
    const Vector n = CGAL::cross_product(t[1] - t[0], t[2] - t[0]);
    const double length = std::sqrt(n.squared_length());
    if (!(length > 0) || !std::isfinite(length)) return {0.f, 0.f, 0.f};
    return {static_cast<float>(n.x() / length), static_cast<float>(n.y() / length), static_cast<float>(n.z() / length)};
  }

  void floats(const std::array<float, 3>& v) {
    number(v[0]);
    text(" ");
    number(v[1]);
    text(" ");
    number(v[2]);
  }

  static std::array<float, 3> to_float(const Point& p) {
    return {static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())};
  }

  void stl_ascii() {
    text("solid meshqa\n");
    for (const Face f : mesh_.faces()) {
      const std::array<Point, 3> t = triangle(f);
      text("  facet normal ");
      floats(unit_normal(t));
      text("\n    outer loop\n");
      for (const Point& p : t) {
        text("      vertex ");
        floats(to_float(p));
        text("\n");
      }
      text("    endloop\n  endfacet\n");
    }
    text("endsolid meshqa\n");
  }

  void stl_binary() {
    if (mesh_.number_of_faces() > std::numeric_limits<std::uint32_t>::max())
      detail::fail(file_, "too many triangles for binary STL");
    // The header must not start with "solid", or readers may take the file for text.
    std::string header = "binary STL written by meshqa";
    header.resize(80, ' ');
    text(header);
    binary(static_cast<std::uint32_t>(mesh_.number_of_faces()));
    for (const Face f : mesh_.faces()) {
      const std::array<Point, 3> t = triangle(f);
      for (const float c : unit_normal(t)) binary(c);
      for (const Point& p : t)
        for (const float c : to_float(p)) binary(c);
      binary(std::uint16_t{0});
    }
  }

  const Mesh& mesh_;
  const fs::path& file_;
  const WriteOptions& options_;
  std::vector<std::uint32_t> numbers_;
  std::string out_;
};

bool is_ply(MeshFormat format) { return format == MeshFormat::PlyAscii || format == MeshFormat::PlyBinary; }

void check_scalar(const Mesh& mesh, const fs::path& file, const WriteOptions& options, MeshFormat format) {
  const std::vector<VertexProperty> properties = vertex_properties(options);
  if (properties.empty() && !options.vertex_colors) return;
  if (!is_ply(format)) detail::fail(file, "per-vertex values can only be saved in PLY");
  if (options.vertex_colors && options.vertex_colors->size() != mesh.number_of_vertices())
    detail::fail(file, "per-vertex colours: " + std::to_string(options.vertex_colors->size()) + " colours for " +
                           std::to_string(mesh.number_of_vertices()) + " vertices");
  std::vector<std::string> names = {"x", "y", "z"};
  if (options.vertex_colors) names.insert(names.end(), {"red", "green", "blue"});
  for (const VertexProperty& property : properties) {
    if (property.values->size() != mesh.number_of_vertices())
      detail::fail(file, "per-vertex values " + detail::quote(property.name) + ": " +
                             std::to_string(property.values->size()) + " values for " +
                             std::to_string(mesh.number_of_vertices()) + " vertices");
    const std::string& name = property.name;
    const bool printable = std::all_of(name.begin(), name.end(), [](char c) { return c > ' ' && c < 0x7f; });
    if (name.empty() || !printable || std::find(names.begin(), names.end(), name) != names.end())
      detail::fail(file, "per-vertex values: " + detail::quote(name) + " cannot be a PLY property name here");
    names.push_back(name);
  }
}

std::string random_suffix() {
  std::random_device device;
  std::uint64_t value = (std::uint64_t{device()} << 32) ^ device();
  char buffer[17];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, 16);
  std::string suffix = ".tmp-";
#if defined(__unix__) || defined(__APPLE__)
  suffix += std::to_string(::getpid()) + "-";
#endif
  return suffix + std::string(buffer, result.ptr);
}

std::string system_error_text() { return std::generic_category().message(errno); }

// The file a save must replace: a symlink's final target, so that saving through a
// link updates what it points to instead of replacing the link with a file.
fs::path real_target(const fs::path& file) {
  fs::path target = file;
  for (int hops = 0; hops < 40; ++hops) {
    std::error_code ec;
    if (!fs::is_symlink(fs::symlink_status(target, ec))) return target;
    const fs::path next = fs::read_symlink(target, ec);
    if (ec) detail::fail(file, "cannot write: " + ec.message());
    target = next.is_absolute() ? next : target.parent_path() / next;
  }
  detail::fail(file, "cannot write: too many levels of symbolic links");
}

// "bunny.off.tmp-1234-9f3e…" is a temporary of bunny.off written by process 1234.
std::optional<long> temporary_owner(const std::string& name, const std::string& target_name) {
  const std::string prefix = target_name + ".tmp-";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string_view rest = std::string_view(name).substr(prefix.size());
  long pid = 0;
  const auto [end, ec] = std::from_chars(rest.data(), rest.data() + rest.size(), pid);
  if (ec != std::errc() || end == rest.data() || end == rest.data() + rest.size() || *end != '-') return std::nullopt;
  return pid;
}

// Removes the temporaries of earlier saves of this target whose process has ended
// (killed before it could clean up): they are this program's own leftovers.
void remove_stale_temporaries(const fs::path& target) {
#if defined(__unix__) || defined(__APPLE__)
  std::error_code ec;
  const fs::path dir = target.has_parent_path() ? target.parent_path() : fs::path(".");
  const std::string target_name = target.filename().string();
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    const auto owner = temporary_owner(it->path().filename().string(), target_name);
    if (!owner || *owner <= 0 || *owner == ::getpid()) continue;
    if (::kill(static_cast<pid_t>(*owner), 0) == 0 || errno != ESRCH) continue;  // alive, or not ours to judge
    std::error_code ignored;
    fs::remove(it->path(), ignored);
  }
#else
  (void)target;
#endif
}

// The temporaries being written, where a signal handler can find them. Fixed slots
// and plain char arrays: the handler may only read memory and call unlink().
constexpr std::size_t kPendingSlots = 32;
constexpr std::size_t kPendingPath = 4096;
std::atomic<int> g_pending_state[kPendingSlots];  // 0 free, 1 being filled, 2 holds a path
char g_pending_path[kPendingSlots][kPendingPath];

int register_pending(const fs::path& path) {
  const std::string text = path.string();
  if (text.size() >= kPendingPath) return -1;
  for (std::size_t i = 0; i < kPendingSlots; ++i) {
    int expected = 0;
    if (!g_pending_state[i].compare_exchange_strong(expected, 1)) continue;
    std::memcpy(g_pending_path[i], text.c_str(), text.size() + 1);
    g_pending_state[i].store(2);
    return static_cast<int>(i);
  }
  return -1;
}

void unregister_pending(int slot) {
  if (slot >= 0) g_pending_state[slot].store(0);
}

// The temporary file, removed unless it was renamed over the target.
class TemporaryFile {
 public:
  explicit TemporaryFile(const fs::path& file) : file_(file), target_(real_target(file)) {
    remove_stale_temporaries(target_);
    // Registered before it exists: a signal that lands just after the file is
    // created must find it (removing a name not yet created does nothing).
    for (int attempt = 0; attempt < 8 && !stream_; ++attempt) {
      path_ = target_;
      path_ += random_suffix();
      slot_ = register_pending(path_);
      stream_ = std::fopen(path_.c_str(), "wbx");  // x: never reuse an existing file
      if (stream_) break;
      const int error = errno;
      unregister_pending(slot_);  // someone else's file, or none: not ours to remove
      slot_ = -1;
      errno = error;
      if (error != EEXIST) break;
    }
    if (!stream_) detail::fail(file_, "cannot write: " + system_error_text());
    // A file replaced keeps its permissions: a private 0600 file must not come
    // back readable by everyone.
    std::error_code ec;
    const fs::file_status existing = fs::status(target_, ec);
    if (!ec && fs::is_regular_file(existing)) fs::permissions(path_, existing.permissions(), ec);
  }
  TemporaryFile(const TemporaryFile&) = delete;
  TemporaryFile& operator=(const TemporaryFile&) = delete;
  ~TemporaryFile() {
    if (stream_) std::fclose(stream_);
    if (!committed_) {
      std::error_code ignored;
      fs::remove(path_, ignored);
    }
    unregister_pending(slot_);
  }

  void write(const std::string& bytes) {
    if (std::fwrite(bytes.data(), 1, bytes.size(), stream_) != bytes.size() || std::fflush(stream_) != 0)
      detail::fail(file_, "cannot write: " + system_error_text());
#if defined(__unix__) || defined(__APPLE__)
    // Durable before the rename, so that a crash leaves the old file or the new one.
    if (::fsync(::fileno(stream_)) != 0) detail::fail(file_, "cannot write: " + system_error_text());
#endif
    std::FILE* stream = stream_;
    stream_ = nullptr;
    if (std::fclose(stream) != 0) detail::fail(file_, "cannot write: " + system_error_text());
  }

  void commit() {
    std::error_code ec;
    fs::rename(path_, target_, ec);
    if (ec) detail::fail(file_, "cannot write: " + ec.message());
    committed_ = true;
    unregister_pending(slot_);
    slot_ = -1;
  }

 private:
  fs::path file_;    // as the caller named it, for messages
  fs::path target_;  // the file replaced
  fs::path path_;
  std::FILE* stream_ = nullptr;
  bool committed_ = false;
  int slot_ = -1;  // in the pending table
};

}  // namespace

bool abandon_temporary_files() noexcept {
  bool any = false;
  for (std::size_t i = 0; i < kPendingSlots; ++i) {
    if (g_pending_state[i].load() != 2) continue;
#if defined(__unix__) || defined(__APPLE__)
    ::unlink(g_pending_path[i]);
#endif
    any = true;
  }
  return any;
}

void write_file_atomically(const fs::path& file, const std::string& bytes) {
  TemporaryFile temporary(file);
  temporary.write(bytes);
  temporary.commit();
}

void write_mesh(const Mesh& mesh, const fs::path& file, const WriteOptions& options) {
  const MeshFormat format = options.format ? *options.format : format_for_writing(file);
  check_scalar(mesh, file, options, format);
  try {
    const std::string bytes = Encoder(mesh, file, options).encode(format);
    TemporaryFile temporary(file);
    temporary.write(bytes);
    temporary.commit();
  } catch (const std::bad_alloc&) {
    throw FileError(file, "not enough memory to write the mesh");
  } catch (const std::length_error&) {
    throw FileError(file, "not enough memory to write the mesh");
  }
}

}  // namespace meshqa
