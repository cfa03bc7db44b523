// SPDX-License-Identifier: GPL-3.0-or-later
// Mesh reading and writing: round trips through every format, one test per kind
// of malformed input (each must name the file and the specific problem), and the
// atomic save.
#include <gtest/gtest.h>
#include <sys/resource.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "meshqa/error.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "meshqa/mesh_check.h"

namespace fs = std::filesystem;
using namespace meshqa;

namespace {

class MeshIo : public ::testing::Test {
 protected:
  void SetUp() override {
    std::random_device device;
    dir_ = fs::temp_directory_path() / ("meshqa-test-io-" + std::to_string(device()) + std::to_string(device()));
    fs::create_directories(dir_);
  }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }

  fs::path path(const std::string& name) const { return dir_ / name; }

  fs::path write(const std::string& name, const std::string& bytes) const {
    const fs::path file = path(name);
    std::ofstream out(file, std::ios::binary);
    out << bytes;
    return file;
  }

  std::vector<std::string> directory_entries() const {
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir_)) names.push_back(entry.path().filename().string());
    return names;
  }

  fs::path dir_;
};

std::string read_bytes(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// Expects a FileError whose message names the file and contains the phrase.
void expect_error(const std::function<void()>& action, const fs::path& file, const std::string& phrase) {
  try {
    action();
    ADD_FAILURE() << "no error for " << file << "; expected: " << phrase;
  } catch (const FileError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(file.string()), std::string::npos) << message;
    EXPECT_NE(message.find(phrase), std::string::npos) << "message: " << message << "\nexpected: " << phrase;
    EXPECT_EQ(e.file(), file);
  }
}

void expect_read_error(const fs::path& file, const std::string& phrase, const ReadOptions& options = {}) {
  expect_error([&] { read_mesh(file, options); }, file, phrase);
}

// Coordinates that have no short decimal form, so that a lossy writer shows.
Mesh octahedron() {
  Mesh mesh;
  const double third = 1.0 / 3.0;
  const Vertex px = mesh.add_vertex(Point(1.0 + third, 0.1, -0.0));
  const Vertex nx = mesh.add_vertex(Point(-1.0 - 1e-17, 0.1, 0.2));
  const Vertex py = mesh.add_vertex(Point(0.3, 1.0 / 7.0, 0.0));
  const Vertex ny = mesh.add_vertex(Point(0.1, -std::sqrt(2.0), 1e-300));
  const Vertex pz = mesh.add_vertex(Point(0.0, 0.0, 2.0 / 3.0 + 1e10));
  const Vertex nz = mesh.add_vertex(Point(7.88049e-05, 0.0, -123456789.123456789));
  mesh.add_face(px, py, pz);
  mesh.add_face(py, nx, pz);
  mesh.add_face(nx, ny, pz);
  mesh.add_face(ny, px, pz);
  mesh.add_face(py, px, nz);
  mesh.add_face(nx, py, nz);
  mesh.add_face(ny, nx, nz);
  mesh.add_face(px, ny, nz);
  return mesh;
}

// An open grid of n x n quads, each split in two triangles.
Mesh grid(int n) {
  Mesh mesh;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.add_vertex(Point(i / 3.0, j * 0.1, std::sin(i * 0.7 + j)));
  auto at = [n](int i, int j) { return Vertex(static_cast<Mesh::size_type>(j * (n + 1) + i)); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(at(i, j), at(i + 1, j), at(i + 1, j + 1));
      mesh.add_face(at(i, j), at(i + 1, j + 1), at(i, j + 1));
    }
  return mesh;
}

void expect_same_points(const Mesh& expected, const Mesh& actual) {
  ASSERT_EQ(expected.number_of_vertices(), actual.number_of_vertices());
  for (const Vertex v : expected.vertices())
    for (int axis = 0; axis < 3; ++axis)
      EXPECT_EQ(expected.point(v)[axis], actual.point(v)[axis]) << "vertex " << v << " axis " << axis;
}

std::vector<std::array<float, 3>> face_corners_as_float(const Mesh& mesh, Face f) {
  std::vector<std::array<float, 3>> corners;
  for (const Vertex v : mesh.vertices_around_face(mesh.halfedge(f))) {
    const Point& p = mesh.point(v);
    corners.push_back({static_cast<float>(p.x()), static_cast<float>(p.y()), static_cast<float>(p.z())});
  }
  return corners;
}

// STL renumbers vertices in order of appearance: compare faces by position, as
// float32, allowing each face to start at another corner.
void expect_same_stl_geometry(const Mesh& expected, const Mesh& actual) {
  ASSERT_EQ(expected.number_of_faces(), actual.number_of_faces());
  auto fa = actual.faces().begin();
  for (const Face fe : expected.faces()) {
    const auto want = face_corners_as_float(expected, fe);
    const auto got = face_corners_as_float(actual, *fa++);
    ASSERT_EQ(want.size(), got.size());
    bool match = false;
    for (std::size_t shift = 0; shift < got.size() && !match; ++shift) {
      match = true;
      for (std::size_t i = 0; i < want.size(); ++i) match = match && want[i] == got[(i + shift) % got.size()];
    }
    EXPECT_TRUE(match) << "face " << fe;
  }
}

std::string off_triangle(const std::string& extra_faces = "") {
  return "OFF\n3 " + std::string(extra_faces.empty() ? "1" : "2") + " 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n" + extra_faces;
}

// Binary helpers for hand-made PLY and STL files.
void put_le(std::string& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}
void put_be(std::string& out, std::uint64_t value, int bytes) {
  for (int i = bytes - 1; i >= 0; --i) out.push_back(static_cast<char>((value >> (8 * i)) & 0xff));
}
std::uint32_t float_bits(float value) {
  std::uint32_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}
std::uint64_t double_bits(double value) {
  std::uint64_t bits;
  std::memcpy(&bits, &value, sizeof bits);
  return bits;
}

std::string binary_stl(const std::string& header_start, const std::vector<std::array<float, 9>>& triangles,
                       std::size_t claimed) {
  std::string out = header_start;
  out.resize(80, ' ');
  put_le(out, claimed, 4);
  for (const auto& t : triangles) {
    for (int i = 0; i < 3; ++i) put_le(out, float_bits(0.f), 4);
    for (float c : t) put_le(out, float_bits(c), 4);
    put_le(out, 0, 2);
  }
  return out;
}

// ---------------------------------------------------------------------------
// Round trips

TEST_F(MeshIo, RoundTripExactFormats) {
  const Mesh original = octahedron();
  const std::pair<MeshFormat, std::string> cases[] = {{MeshFormat::Off, "a.off"},
                                                      {MeshFormat::Obj, "a.obj"},
                                                      {MeshFormat::PlyAscii, "ascii.ply"},
                                                      {MeshFormat::PlyBinary, "binary.ply"}};
  for (const auto& [format, name] : cases) {
    SCOPED_TRACE(format_name(format));
    WriteOptions options;
    options.format = format;
    write_mesh(original, path(name), options);
    const Mesh back = read_mesh(path(name));
    expect_same_points(original, back);
    EXPECT_TRUE(same_connectivity(original, back));
  }
}

TEST_F(MeshIo, RoundTripGridThroughDefaultFormats) {
  const Mesh original = grid(6);
  for (const std::string name : {"g.off", "g.obj", "g.ply"}) {
    SCOPED_TRACE(name);
    write_mesh(original, path(name));
    const Mesh back = read_mesh(path(name));
    expect_same_points(original, back);
    EXPECT_TRUE(same_connectivity(original, back));
  }
}

TEST_F(MeshIo, RoundTripStlMergesVertices) {
  for (const Mesh& original : {octahedron(), grid(5)}) {
    for (const MeshFormat format : {MeshFormat::StlAscii, MeshFormat::StlBinary}) {
      SCOPED_TRACE(format_name(format));
      WriteOptions options;
      options.format = format;
      write_mesh(original, path("m.stl"), options);
      const Mesh back = read_mesh(path("m.stl"));
      EXPECT_EQ(back.number_of_vertices(), original.number_of_vertices());
      expect_same_stl_geometry(original, back);
      const MeshInfo info = inspect(back);
      EXPECT_EQ(info.components, 1u);
      EXPECT_EQ(info.closed, inspect(original).closed);
    }
  }
}

TEST_F(MeshIo, BinaryStlIsTheDefaultForStl) {
  write_mesh(octahedron(), path("m.stl"));
  const std::string bytes = read_bytes(path("m.stl"));
  ASSERT_EQ(bytes.size(), 84u + 50u * 8u);
  EXPECT_NE(bytes.substr(0, 5), "solid");
}

TEST_F(MeshIo, PlyWithPerVertexScalar) {
  const Mesh mesh = octahedron();
  std::vector<double> values;
  for (std::size_t i = 0; i < mesh.number_of_vertices(); ++i)
    values.push_back(0.1 * static_cast<double>(i) + 1.0 / 3.0);
  for (const MeshFormat format : {MeshFormat::PlyAscii, MeshFormat::PlyBinary}) {
    SCOPED_TRACE(format_name(format));
    WriteOptions options;
    options.format = format;
    options.vertex_scalar = &values;
    options.scalar_name = "hausdorff";
    write_mesh(mesh, path("s.ply"), options);

    const std::string bytes = read_bytes(path("s.ply"));
    const std::string header = bytes.substr(0, bytes.find("end_header"));
    EXPECT_NE(header.find("\nproperty double hausdorff\n"), std::string::npos) << header;
    const Mesh back = read_mesh(path("s.ply"));
    expect_same_points(mesh, back);
    EXPECT_TRUE(same_connectivity(mesh, back));

    if (format == MeshFormat::PlyAscii) {
      std::istringstream body(bytes.substr(bytes.find("end_header\n") + 11));
      std::string line;
      std::getline(body, line);
      const std::string last = line.substr(line.rfind(' ') + 1);
      EXPECT_EQ(std::stod(last), values[0]);
    }
  }
}

TEST_F(MeshIo, WritesMeshWithRemovedElementsCompactly) {
  Mesh mesh = octahedron();
  const Vertex extra = mesh.add_vertex(Point(5, 5, 5));
  mesh.remove_vertex(extra);
  ASSERT_TRUE(mesh.has_garbage());
  write_mesh(mesh, path("g.off"));
  const Mesh back = read_mesh(path("g.off"));
  EXPECT_EQ(back.number_of_vertices(), 6u);
  EXPECT_TRUE(same_connectivity(octahedron(), back));
}

// ---------------------------------------------------------------------------
// Readers on valid but varied input

TEST_F(MeshIo, OffVariants) {
  const fs::path same_line = write("a.off", "# comment\nOFF 3 1 0 # counts here\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n");
  EXPECT_EQ(read_mesh(same_line).number_of_faces(), 1u);

  const fs::path coloured = write("c.off",
                                  "COFF\n3 1 0\n0 0 0 255 0 0 255\n1 0 0 0 255 0 255\n0 1 0 0 0 255 255\n"
                                  "3 0 1 2 1.0 0.5 0.0\n");
  const Mesh c = read_mesh(coloured);
  EXPECT_EQ(c.point(Vertex(1)), Point(1, 0, 0));

  const fs::path normals = write("n.off", "NOFF\n3 1 0\n0 0 0 0 0 1\n1 0 0 0 0 1\n0 1 0 0 0 1\n3 0 1 2\n");
  EXPECT_EQ(read_mesh(normals).point(Vertex(2)), Point(0, 1, 0));

  const fs::path exponent = write("e.off", "OFF\r\n3 1 0\r\n7.88049e-005 0 0\r\n1E+000 0 0\r\n+0 1 0\r\n3 0 1 2\r\n");
  const Mesh e = read_mesh(exponent);
  EXPECT_EQ(e.point(Vertex(0)).x(), 7.88049e-05);
  EXPECT_EQ(e.point(Vertex(1)).x(), 1.0);
}

TEST_F(MeshIo, ObjVariants) {
  const fs::path file = write("a.obj",
                              "# comment\nmtllib x.mtl\no thing\ng group\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0 1.0\n"
                              "vt 0 0\nvn 0 0 1\ns off\nusemtl m\nf 1/1/1 2/1/1 3/1/1\nf -3//1 -1//1 -2//1\n"
                              "l 1 2\nf 1/1 2/1 3/1\n");
  ReadOptions options;
  const PolygonSoup soup = read_polygon_soup(file);
  ASSERT_EQ(soup.face_count(), 3u);
  EXPECT_EQ((std::vector<std::uint32_t>(soup.indices.begin() + 3, soup.indices.begin() + 6)),
            (std::vector<std::uint32_t>{1, 3, 2}));
  const fs::path mesh_file = write("b.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  EXPECT_EQ(read_mesh(mesh_file, options).number_of_faces(), 2u);
}

TEST_F(MeshIo, PlyAsciiWithExtraPropertiesAndElements) {
  const fs::path file = write("a.ply",
                              "ply\nformat ascii 1.0\ncomment hello\nelement vertex 4\n"
                              "property float nx\nproperty int x\nproperty int y\nproperty int z\n"
                              "property uchar red\nproperty list uchar float extra\n"
                              "element face 2\nproperty uchar flags\nproperty list uint int vertex_index\n"
                              "element edge 1\nproperty int vertex1\nproperty int vertex2\nend_header\n"
                              "0.5 0 0 0 255 2 1.5 2.5\n0.5 1 0 0 255 0\n0.5 0 1 0 1 1 7\n0.5 1 1 0 0 0\n"
                              "0 3 0 1 2\n0 3 1 3 2\n0 1\n");
  const Mesh mesh = read_mesh(file);
  EXPECT_EQ(mesh.number_of_faces(), 2u);
  EXPECT_EQ(mesh.point(Vertex(3)), Point(1, 1, 0));
}

TEST_F(MeshIo, PlyBinaryBigEndianWithSkippedElement) {
  std::string data =
      "ply\nformat binary_big_endian 1.0\nelement material 2\nproperty uchar r\nproperty list ushort short ids\n"
      "element vertex 3\nproperty float z\nproperty double x\nproperty short y\n"
      "element face 1\nproperty list uchar uint vertex_indices\nproperty float weight\nend_header\n";
  // material: r, then a list of 1 or 0 shorts
  put_be(data, 9, 1);
  put_be(data, 1, 2);
  put_be(data, 7, 2);
  put_be(data, 8, 1);
  put_be(data, 0, 2);
  const double xs[] = {0.1, 1.0 / 3.0, 0.0};
  const int ys[] = {0, -2, 5};
  for (int v = 0; v < 3; ++v) {
    put_be(data, float_bits(0.25f * static_cast<float>(v)), 4);
    put_be(data, double_bits(xs[v]), 8);
    put_be(data, static_cast<std::uint16_t>(ys[v]), 2);
  }
  put_be(data, 3, 1);
  for (std::uint32_t i : {0u, 1u, 2u}) put_be(data, i, 4);
  put_be(data, float_bits(1.f), 4);
  const Mesh mesh = read_mesh(write("b.ply", data));
  ASSERT_EQ(mesh.number_of_vertices(), 3u);
  EXPECT_EQ(mesh.point(Vertex(1)), Point(1.0 / 3.0, -2, 0.25));
  EXPECT_EQ(mesh.point(Vertex(2)), Point(0.0, 5, 0.5));
}

TEST_F(MeshIo, BinaryStlStartingWithSolid) {
  const std::vector<std::array<float, 9>> triangles = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {1, 0, 0, 1, 1, 0, 0, 1, 0}};
  const Mesh mesh = read_mesh(write("s.stl", binary_stl("solid looks like text", triangles, 2)));
  EXPECT_EQ(mesh.number_of_vertices(), 4u);
  EXPECT_EQ(mesh.number_of_faces(), 2u);
}

TEST_F(MeshIo, AsciiStlWithSeveralSolids) {
  const std::string facet =
      "facet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n  vertex 0 1 0\n endloop\nendfacet\n";
  const std::string facet2 =
      "FACET NORMAL nan nan nan\n OUTER LOOP\n  VERTEX 1 0 0\n  VERTEX 1 1 0\n  VERTEX 0 1 0\n ENDLOOP\nENDFACET\n";
  const Mesh mesh =
      read_mesh(write("a.stl", "solid one\n" + facet + "endsolid one\nsolid two\n" + facet2 + "endsolid\n"));
  EXPECT_EQ(mesh.number_of_vertices(), 4u);
  EXPECT_EQ(inspect(mesh).components, 1u);
}

TEST_F(MeshIo, FormatDetectedByContentNotExtension) {
  write_mesh(octahedron(), path("m.ply"));
  fs::rename(path("m.ply"), path("m.off"));
  EXPECT_EQ(read_mesh(path("m.off")).number_of_faces(), 8u);
}

TEST_F(MeshIo, SoupKeepsIsolatedVerticesAndOrder) {
  const fs::path file = write("a.off", "OFF\n4 1 0\n9 9 9\n0 0 0\n1 0 0\n0 1 0\n3 1 2 3\n");
  const Mesh mesh = read_mesh(file);
  ASSERT_EQ(mesh.number_of_vertices(), 4u);
  EXPECT_EQ(mesh.point(Vertex(0)), Point(9, 9, 9));
  EXPECT_EQ(mesh.point(Vertex(3)), Point(0, 1, 0));
  EXPECT_EQ(inspect(mesh).isolated_vertices, 1u);
}

TEST_F(MeshIo, MeshFromSoupChecksTopology) {
  PolygonSoup soup;
  soup.coords = {0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};
  soup.face_offsets = {0, 3, 6, 9};
  soup.indices = {0, 1, 2, 1, 0, 3, 0, 1, 4};
  ReadOptions strict;
  strict.strict = true;
  expect_error([&] { mesh_from_soup(soup, "soup.off", strict); }, "soup.off",
               "face 2 makes a non-manifold edge or vertex");
  EXPECT_EQ(mesh_from_soup(soup, "soup.off").number_of_faces(), 3u);
  soup.face_offsets = {0, 3, 6};
  soup.indices.resize(6);
  EXPECT_EQ(mesh_from_soup(soup, "soup.off").number_of_faces(), 2u);
  soup.indices[5] = 9;
  expect_error([&] { mesh_from_soup(soup, "soup.off"); }, "soup.off",
               "face 1 refers to vertex 9 but there are only 5 vertices");
}

#ifdef MESHQA_TEST_DATA_DIR
TEST_F(MeshIo, ReadsBundledMesh) {
  const fs::path file = fs::path(MESHQA_TEST_DATA_DIR) / "armadillo.off";
  const Mesh mesh = read_mesh(file);
  EXPECT_EQ(mesh.number_of_vertices(), 26002u);
  EXPECT_EQ(mesh.number_of_faces(), 52000u);
  EXPECT_TRUE(inspect(mesh).closed);
  EXPECT_EQ(mesh.point(Vertex(0)), Point(-52.9283, 67.3194, -57.6314));
}
#endif

// ---------------------------------------------------------------------------
// Malformed input: each problem has its own message

TEST_F(MeshIo, MissingFile) { expect_read_error(path("nope.off"), "cannot open: No such file or directory"); }

TEST_F(MeshIo, DirectoryInsteadOfFile) {
  fs::create_directory(path("d.off"));
  expect_read_error(path("d.off"), "cannot open");
}

TEST_F(MeshIo, EmptyFile) { expect_read_error(write("e.off", ""), "empty file"); }

TEST_F(MeshIo, UnknownFormat) { expect_read_error(write("a.xyz", "hello world\n"), "unknown format"); }

TEST_F(MeshIo, BadMagic) {
  expect_read_error(write("a.off", "FOO\n3 1 0\n"), "bad magic");
  expect_read_error(write("a.ply", "plx\nformat ascii 1.0\n"), "bad magic");
}

TEST_F(MeshIo, TruncatedOff) {
  expect_read_error(write("v.off", "OFF\n4 2 0\n0.5 0.5 0.5\n1.5 0.5 0.5\n0.5 1.5 0.5\n"),
                    "truncated: the header announces 4 vertices but the file ends after 3");
  expect_read_error(write("f.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 3\n"),
                    "truncated: the header announces 2 faces but the file ends after 1");
}

TEST_F(MeshIo, HugeCountsFailFast) {
  // Refused from the header, before anything is allocated (a billion vertices
  // would take 24 GB): the test finishing at all is the check.
  const fs::path file = write("h.off", "OFF\n1000000000 1000000000 0\n");
  expect_read_error(file, "header claims 1000000000 vertices but the file has only");
  expect_read_error(write("f.off", "OFF\n3 1000000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                    "header claims 1000000000 faces but the file has only");
  expect_read_error(write("p.ply",
                          "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                          "property double x\nproperty double y\nproperty double z\nend_header\n"),
                    "header claims 4000000000 vertices but the file has only 0 bytes");
  expect_read_error(write("q.ply",
                          "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 99999999999\nproperty list uchar int "
                          "vertex_indices\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
                    "header claims 99999999999 faces");
}

TEST_F(MeshIo, NegativeCounts) {
  expect_read_error(write("n.off", "OFF\n-3 1 0\n"), "bad header: line 2: negative count");
  expect_read_error(write("n.ply", "ply\nformat ascii 1.0\nelement vertex -1\nend_header\n"), "negative count");
}

TEST_F(MeshIo, BadHeader) {
  expect_read_error(write("c.off", "OFF\nthree 1 0\n"), "line 2: expected an integer, got 'three'");
  expect_read_error(write("b.off", "OFF BINARY\n"), "binary OFF is not supported");
  expect_read_error(write("m.off", "OFF\n3\n"), "bad header: line 2: expected the counts");
  expect_read_error(write("a.ply", "ply\nformat ascii 1.0\nelement vertex 0\n"), "no 'end_header'");
  expect_read_error(write("b.ply", "ply\nelement vertex 0\nend_header\n"), "no 'format' line");
  expect_read_error(write("c.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nend_header\n0\n"),
                    "needs the properties x, y and z");
  expect_read_error(write("d.ply",
                          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float z\nelement face 0\nproperty int foo\nend_header\n0 0 0\n"),
                    "the face element has no 'vertex_indices' list");
  expect_read_error(write("e.ply", "ply\nformat text 1.0\nend_header\n"), "line 2: unknown format 'text'");
}

TEST_F(MeshIo, PlyUnknownPropertyType) {
  expect_read_error(write("t.ply", "ply\nformat ascii 1.0\nelement vertex 1\nproperty quad x\nend_header\n"),
                    "bad header: line 4: unknown property type 'quad'");
}

TEST_F(MeshIo, BadToken) {
  expect_read_error(write("t.off", "OFF\n3 1 0\n0 0 0\n1 abc 0\n0 1 0\n3 0 1 2\n"),
                    "line 4: expected a number, got 'abc'");
  expect_read_error(write("t.obj", "v 0 0 0\nv 1 0x1 0\n"), "line 2: expected a number, got '0x1'");
  expect_read_error(write("i.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2.5\n"),
                    "line 6: expected an integer, got '2.5'");
  expect_read_error(write("t.ply",
                          "ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\nproperty float y\n"
                          "property float z\nend_header\n0 1,5 0\n"),
                    "line 8: expected a number, got '1,5'");
  expect_read_error(write("t.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 zero\n"),
                    "line 4: expected a number, got 'zero'");
}

TEST_F(MeshIo, IndexOutOfRange) {
  expect_read_error(write("r.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n"),
                    "face 0 refers to vertex 7 but there are only 3 vertices");
  expect_read_error(write("n.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n"),
                    "face 0 refers to vertex -1 but there are only 3 vertices");
  expect_read_error(write("r.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 9\n"),
                    "line 5: face 1 refers to vertex 9 but there are only 3 vertices");
  expect_read_error(write("z.obj", "v 0 0 0\nf 0 1 2\n"), "line 2: vertex index 0 is invalid");
  expect_read_error(write("b.obj", "v 0 0 0\nv 1 0 0\nf -1 -2 -3\n"), "relative index -3 refers to a vertex before");
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 9; ++i) put_le(ply, float_bits(static_cast<float>(i)), 4);
  put_le(ply, 3, 1);
  for (std::uint32_t i : {0u, 1u, 3u}) put_le(ply, i, 4);
  expect_read_error(write("r.ply", ply), "face 0 refers to vertex 3 but there are only 3 vertices");
}

TEST_F(MeshIo, NonFiniteCoordinates) {
  expect_read_error(write("nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n"),
                    "vertex 1 has a non-finite coordinate");
  expect_read_error(write("inf.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 -inf\n3 0 1 2\n"),
                    "vertex 2 has a non-finite coordinate");
  expect_read_error(write("big.obj", "v 1e999 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"),
                    "vertex 0 has a non-finite coordinate");
  expect_error([&] { read_polygon_soup(path("nan.off")); }, path("nan.off"), "vertex 1 has a non-finite coordinate");
  const Mesh tiny = read_mesh(write("tiny.off", "OFF\n3 1 0\n1e-400 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"));
  EXPECT_EQ(tiny.point(Vertex(0)).x(), 0.0);
}

TEST_F(MeshIo, FaceWithTooFewVertices) {
  ReadOptions strict;
  strict.strict = true;
  const fs::path two = write("two.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n");
  expect_read_error(two, "face 0 has only 2 vertices (a face needs at least 3)", strict);
  expect_read_error(two, "no faces left after dropping the degenerate ones");
  const fs::path none = write("none.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf\n");
  expect_read_error(none, "face 1 has only 0 vertices", strict);
  LoadReport report;
  ReadOptions repair;
  repair.report = &report;
  EXPECT_EQ(read_mesh(none, repair).number_of_faces(), 1u);
  EXPECT_EQ(report.count("dropped_degenerate_faces"), 1u);
}

ReadOptions strict() {
  ReadOptions options;
  options.strict = true;
  return options;
}

// Reads with the default options (repair on) and returns what was repaired.
LoadReport repaired(const fs::path& file, Mesh& mesh, ReadOptions options = {}) {
  LoadReport report;
  options.report = &report;
  mesh = read_mesh(file, options);
  return report;
}

TEST_F(MeshIo, RepeatedVertexInFace) {
  const fs::path file = write("rep.off", off_triangle("3 0 1 1\n"));
  expect_read_error(file, "face 1 repeats vertex 1 (degenerate face)", strict());
  Mesh mesh;
  const LoadReport report = repaired(file, mesh);
  EXPECT_EQ(report.count("dropped_degenerate_faces"), 1u);
  EXPECT_EQ(report.summary(),
            "removed repeated corners from 1 face; dropped 1 degenerate face (fewer than 3 distinct corners)");
  EXPECT_EQ(mesh.number_of_faces(), 1u);
  EXPECT_EQ(mesh.number_of_vertices(), 3u);

  ReadOptions polygons = strict();
  polygons.require_triangles = false;
  expect_read_error(write(
                        "big.off", "OFF\n10 1 0\n" + std::string(10 * 6, ' ') + "\n" +
                                       [] {
                                         std::string lines;
                                         for (int i = 0; i < 10; ++i) lines += "0 0 " + std::to_string(i) + "\n";
                                         return lines;
                                       }() +
                                       "10 0 1 2 3 4 5 6 7 8 3\n"),
                    "face 0 repeats vertex 3 (degenerate face)", polygons);
}

TEST_F(MeshIo, PolygonThroughOneVertexTwiceIsSplit) {
  // A pentagon-like loop 0 1 2 0 3 4: two triangles pinched at vertex 0.
  const fs::path file = write("pinch.off", "OFF\n5 1 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n6 0 1 2 0 3 4\n");
  Mesh mesh;
  ReadOptions polygons;
  polygons.require_triangles = false;
  const LoadReport report = repaired(file, mesh, polygons);
  EXPECT_EQ(report.count("split_faces"), 1u);
  EXPECT_EQ(mesh.number_of_faces(), 2u);
  EXPECT_EQ(inspect(mesh).non_manifold_vertices, 0u);
  // The two triangles meet only at vertex 0, which is duplicated after the file's.
  EXPECT_EQ(report.count("duplicated_vertices"), 1u);
  ASSERT_EQ(mesh.number_of_vertices(), 6u);
  EXPECT_EQ(mesh.point(Vertex(5)), Point(0, 0, 0));
}

TEST_F(MeshIo, QuadWhenTrianglesRequired) {
  const fs::path file = write("quad.off", "OFF\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n");
  expect_read_error(file, "face 0 has 4 vertices; only triangle meshes are supported", strict());
  Mesh triangles;
  const LoadReport report = repaired(file, triangles);
  EXPECT_EQ(report.summary(), "triangulated 1 polygon");
  EXPECT_EQ(triangles.number_of_faces(), 2u);
  EXPECT_EQ(triangles.number_of_vertices(), 4u);
  EXPECT_TRUE(is_triangle_mesh(triangles));
  ReadOptions polygons;
  polygons.require_triangles = false;
  const Mesh mesh = read_mesh(file, polygons);
  EXPECT_EQ(mesh.number_of_faces(), 1u);
  EXPECT_FALSE(is_triangle_mesh(mesh));
}

TEST_F(MeshIo, PolygonFoldedInProjectionIsTriangulatedSoundly) {
  // Corners 4, 0 and 1 lie on one line and the outline doubles back along it: a
  // projected Delaunay triangulation of this pentagon loses a triangle and leaves
  // broken halfedge links behind (found by fuzzing the STL target).
  const fs::path file = write("fold.off", "OFF\n5 1 0\n0 -2 0\n0 0 0\n1 0 0\n3 0 1\n0 1 0\n5 0 1 2 3 4\n");
  Mesh triangles;
  const LoadReport report = repaired(file, triangles);
  EXPECT_EQ(report.summary(), "triangulated 1 polygon");
  EXPECT_TRUE(triangles.is_valid(false));
  EXPECT_EQ(triangles.number_of_faces(), 3u);
  EXPECT_TRUE(is_triangle_mesh(triangles));
}

TEST_F(MeshIo, NonManifoldEdge) {
  const fs::path file = write("nm.off", "OFF\n5 3 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n");
  expect_read_error(file, "face 2 makes a non-manifold edge or vertex", strict());
  expect_read_error(file, "edge 0-1 would get a third face", strict());
  EXPECT_EQ(read_polygon_soup(file).face_count(), 3u);
  Mesh mesh;
  const LoadReport report = repaired(file, mesh);
  EXPECT_EQ(mesh.number_of_faces(), 3u);
  EXPECT_EQ(inspect(mesh).non_manifold_vertices, 0u);
  // The edge's two ends are copied (CGAL cuts the fan of three faces apart); the
  // file's five vertices keep their ids and places, the copies come after them.
  EXPECT_EQ(report.count("duplicated_vertices"), 4u);
  ASSERT_EQ(mesh.number_of_vertices(), 9u);
  EXPECT_EQ(mesh.point(Vertex(4)), Point(0, 0, 1));
  for (std::size_t v = 5; v < 9; ++v)
    EXPECT_TRUE(mesh.point(Vertex(v)) == Point(0, 0, 0) || mesh.point(Vertex(v)) == Point(1, 0, 0)) << v;
}

TEST_F(MeshIo, NonManifoldVertex) {
  const fs::path bowtie = write("bow.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n3 0 1 2\n3 0 3 4\n");
  expect_read_error(bowtie, "vertex 0 is a non-manifold vertex", strict());
  Mesh mesh;
  const LoadReport report = repaired(bowtie, mesh);
  EXPECT_EQ(report.summary(), "duplicated 1 non-manifold vertex (the copy is appended after the file's vertices)");
  ASSERT_EQ(mesh.number_of_vertices(), 6u);
  EXPECT_EQ(mesh.point(Vertex(5)), Point(0, 0, 0));
  EXPECT_EQ(inspect(mesh).non_manifold_vertices, 0u);
}

TEST_F(MeshIo, TwoClosedFansAtOneVertexAreRefused) {
  // Two tetrahedra sharing only vertex 0: no border at all, but two rings of faces.
  const fs::path file = write("cones.off",
                              "OFF\n7 8 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n-1 0 0\n0 -1 0\n0 0 -1\n"
                              "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n3 0 5 4\n3 0 4 6\n3 0 6 5\n3 4 5 6\n");
  expect_read_error(file, "face 4 makes a non-manifold edge or vertex (at a vertex whose faces cannot form one fan)",
                    strict());
  Mesh mesh;
  const LoadReport report = repaired(file, mesh);
  EXPECT_EQ(report.count("duplicated_vertices"), 1u);
  EXPECT_EQ(report.count("reoriented_faces"), 0u);
  const MeshInfo info = inspect(mesh);
  EXPECT_EQ(info.vertices, 8u);
  EXPECT_EQ(info.components, 2u);
  EXPECT_TRUE(info.closed);
}

TEST_F(MeshIo, InconsistentOrientation) {
  const fs::path file = write("o.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n3 0 1 2\n3 1 2 3\n");
  expect_read_error(file, "face 1 makes a non-manifold edge or vertex", strict());
  expect_read_error(file, "edge 1-2 is already used in this direction by another face: inconsistent orientation",
                    strict());
  Mesh mesh;
  const LoadReport report = repaired(file, mesh);
  EXPECT_EQ(report.summary(), "reversed 1 face to orient the surface consistently");
  EXPECT_EQ(mesh.number_of_vertices(), 4u);
  EXPECT_EQ(inspect(mesh).boundary_loops, 1u);
}

TEST_F(MeshIo, DuplicateFacesAreDropped) {
  const fs::path file = write("dup.off", "OFF\n3 3 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n3 0 2 1\n3 1 2 0\n");
  expect_read_error(file, "face 2 makes a non-manifold edge or vertex", strict());
  Mesh mesh;
  const LoadReport report = repaired(file, mesh);
  EXPECT_EQ(report.count("dropped_duplicate_faces"), 2u);
  EXPECT_EQ(mesh.number_of_faces(), 1u);
}

TEST_F(MeshIo, CleanFilesAreNotTouched) {
  const fs::path file = write("ok.off", off_triangle(""));
  Mesh mesh;
  const LoadReport report = repaired(file, mesh);
  EXPECT_FALSE(report.changed());
  EXPECT_EQ(report.summary(), "");
  EXPECT_TRUE(same_connectivity(mesh, read_mesh(file, strict())));
}

TEST_F(MeshIo, FilesRepairedAlikeKeepTheirCorrespondence) {
  const std::string faces = "3 0 1 2\n3 0 3 4\n";
  const fs::path a = write("bow-a.off", "OFF\n5 2 0\n0 0 0\n1 0 0\n1 1 0\n-1 0 0\n-1 -1 0\n" + faces);
  const fs::path b = write("bow-b.off", "OFF\n5 2 0\n0 0 0.1\n1 0 0.1\n1 1 0\n-1 0 0\n-1 -1 0.2\n" + faces);
  const Mesh ma = read_mesh(a);
  const Mesh mb = read_mesh(b);
  EXPECT_TRUE(same_connectivity(ma, mb));
  EXPECT_EQ(mb.point(Vertex(5)), Point(0, 0, 0.1));
}

TEST_F(MeshIo, EmptyMesh) {
  const fs::path file = write("pts.off", "OFF\n3 0 0\n0 0 0\n1 0 0\n0 1 0\n");
  expect_read_error(file, "no faces", strict());
  Mesh points;
  const LoadReport report = repaired(file, points);
  EXPECT_TRUE(report.point_set);
  EXPECT_EQ(report.summary(), "no faces: loaded as a point set");
  EXPECT_EQ(points.number_of_vertices(), 3u);
  EXPECT_EQ(points.number_of_faces(), 0u);
  ReadOptions surfaces;
  surfaces.allow_point_set = false;
  expect_read_error(file, "no faces", surfaces);
  expect_read_error(write("c.obj", "# nothing\n"), "no vertices and no faces");
}

TEST_F(MeshIo, TruncatedBinaryPly) {
  std::string ply =
      "ply\nformat binary_little_endian 1.0\nelement vertex 3\nproperty double x\nproperty double y\n"
      "property double z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n";
  for (int i = 0; i < 9; ++i) put_le(ply, double_bits(i * 0.5), 8);
  put_le(ply, 3, 1);
  put_le(ply, 0, 4);
  put_le(ply, 1, 4);
  expect_read_error(write("t.ply", ply), "truncated: the data ends in face 0 of 1");
  expect_read_error(write("v.ply", ply.substr(0, ply.size() - 30)), "header claims 3 vertices");
}

TEST_F(MeshIo, TruncatedBinaryStl) {
  const std::vector<std::array<float, 9>> one = {{0, 0, 0, 1, 0, 0, 0, 1, 0}};
  expect_read_error(write("t.stl", binary_stl("binary", one, 10)),
                    "truncated: header claims 10 triangles (584 bytes) but the file has only 134 bytes");
  expect_read_error(write("s.stl", binary_stl("solid", one, 2)), "truncated: header claims 2 triangles");
  expect_read_error(write("h.stl", std::string("\x01\x02\x03", 3)), "truncated: a binary STL file needs at least 84");
}

TEST_F(MeshIo, TruncatedAsciiStl) {
  expect_read_error(write("a.stl", "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\n"), "truncated");
  expect_read_error(write("b.stl",
                          "solid x\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\n"
                          "vertex 0 1 0\nendloop\nendfacet\n"),
                    "truncated");
  expect_read_error(write("c.stl", "solid x\nfacet normal 0 0 1\ninner loop\n"), "line 3: expected 'outer'");
}

// ---------------------------------------------------------------------------
// Writing

TEST_F(MeshIo, FormatForWriting) {
  EXPECT_EQ(format_for_writing("a.OFF"), MeshFormat::Off);
  EXPECT_EQ(format_for_writing("dir.x/a.Obj"), MeshFormat::Obj);
  EXPECT_EQ(format_for_writing("a.PLY"), MeshFormat::PlyBinary);
  EXPECT_EQ(format_for_writing("a.stl"), MeshFormat::StlBinary);
  expect_error([] { format_for_writing("a.txt"); }, "a.txt", ".off, .obj, .ply, .stl");
  expect_error([] { format_for_writing("noext"); }, "noext", "unknown format");
  for (const MeshFormat f : {MeshFormat::Off, MeshFormat::Obj, MeshFormat::PlyAscii, MeshFormat::PlyBinary,
                             MeshFormat::StlAscii, MeshFormat::StlBinary})
    EXPECT_GT(std::strlen(format_name(f)), 2u);
}

TEST_F(MeshIo, WriteIntoMissingDirectory) {
  const fs::path file = path("missing") / "a.off";
  expect_error([&] { write_mesh(octahedron(), file); }, file, "cannot write: No such file or directory");
  EXPECT_FALSE(fs::exists(path("missing")));
}

TEST_F(MeshIo, FailedWriteKeepsPreviousFile) {
  const fs::path off = path("keep.off");
  write_mesh(grid(2), off);
  const std::string before = read_bytes(off);
  const Mesh mesh = octahedron();
  std::vector<double> values(mesh.number_of_vertices(), 1.0);
  WriteOptions options;
  options.vertex_scalar = &values;
  expect_error([&] { write_mesh(mesh, off, options); }, off, "per-vertex values can only be saved in PLY");
  EXPECT_EQ(read_bytes(off), before);

  const fs::path ply = path("keep.ply");
  write_mesh(grid(2), ply);
  const std::string ply_before = read_bytes(ply);
  std::vector<double> short_values(2, 1.0);
  options.vertex_scalar = &short_values;
  expect_error([&] { write_mesh(mesh, ply, options); }, ply, "per-vertex values 'quality': 2 values for 6 vertices");
  EXPECT_EQ(read_bytes(ply), ply_before);

  EXPECT_EQ(directory_entries().size(), 2u);
}

TEST_F(MeshIo, SavingKeepsTheReplacedFilesPermissions) {
  const fs::path off = path("private.off");
  write_mesh(grid(2), off);
  fs::permissions(off, fs::perms::owner_read | fs::perms::owner_write);
  write_mesh(octahedron(), off);
  EXPECT_EQ(fs::status(off).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
  EXPECT_EQ(read_mesh(off).number_of_vertices(), 6u);
}

TEST_F(MeshIo, SavingThroughASymlinkUpdatesItsTarget) {
  fs::create_directories(path("real"));
  const fs::path target = path("real") / "mesh.off";
  write_mesh(grid(2), target);
  const fs::path link = path("link.off"), chain = path("chain.off");
  fs::create_symlink(fs::path("real") / "mesh.off", link);  // relative to the link's folder
  fs::create_symlink(link, chain);
  write_mesh(octahedron(), chain);
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(chain)));
  EXPECT_EQ(read_mesh(target).number_of_vertices(), 6u);
  EXPECT_EQ(fs::directory_iterator(path("real"))->path().filename(), "mesh.off");  // no temporary left

  const fs::path loop_a = path("a.off"), loop_b = path("b.off");
  fs::create_symlink(loop_b, loop_a);
  fs::create_symlink(loop_a, loop_b);
  expect_error([&] { write_mesh(octahedron(), loop_a); }, loop_a, "too many levels of symbolic links");
}

TEST_F(MeshIo, FailedRenameRemovesTemporaryFile) {
  // Renaming a file over a directory fails even for root: the data has been
  // written by then, so this exercises the cleanup after a late failure.
  const fs::path target = path("out.off");
  fs::create_directory(target);
  expect_error([&] { write_mesh(octahedron(), target); }, target, "cannot write");
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_EQ(directory_entries(), std::vector<std::string>{"out.off"});
}

TEST_F(MeshIo, OverwriteReplacesFileAndLeavesNoTemporary) {
  const fs::path file = path("m.obj");
  write_mesh(grid(3), file);
  write_mesh(octahedron(), file);
  EXPECT_TRUE(same_connectivity(read_mesh(file), octahedron()));
  EXPECT_EQ(directory_entries(), std::vector<std::string>{"m.obj"});
}

long peak_rss_kb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss;
}

TEST_F(MeshIo, HugeSparseFilesAreRefusedFromTheirStart) {
  // 1 GiB of holes each: a reader that read them whole first would take 1 GiB.
  const long before = peak_rss_kb();
  const fs::path ply = path("holes.ply");
  const fs::path obj = path("holes.obj");
  const fs::path off = write("holes.off", "OFF\n300000000 1 0\n");
  for (const fs::path& file : {ply, obj, off}) {
    std::ofstream(file, std::ios::app).close();
    fs::resize_file(file, std::uintmax_t{1} << 30);
  }
  expect_read_error(ply, "bad magic: expected 'ply' on the first line");
  expect_read_error(obj, "not a text file: a NUL byte at offset 0");
  expect_read_error(off, "not a text file: a NUL byte at offset 18");
  EXPECT_LT(peak_rss_kb() - before, 100 * 1024) << "KiB more at peak";
}

TEST_F(MeshIo, BytesInMemoryReadLikeTheFile) {
  const std::string off = "OFF\n4 2 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n3 0 1 2\n";
  const fs::path file = write("quad.off", off);
  LoadReport from_file;
  LoadReport from_memory;
  ReadOptions options;
  options.report = &from_file;
  const Mesh a = read_mesh(file, options);
  options.report = &from_memory;
  const Mesh b = read_mesh_from_memory(off, "upload.off", options);
  EXPECT_EQ(a.number_of_vertices(), b.number_of_vertices());
  EXPECT_EQ(a.number_of_faces(), b.number_of_faces());
  EXPECT_EQ(from_file.summary(), from_memory.summary());
  EXPECT_FALSE(from_memory.repairs.empty());

  // The name decides where the content does not, and is the one in messages.
  EXPECT_EQ(read_mesh_from_memory("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n", "a.obj").number_of_faces(), 1u);
  const auto message = [](std::string_view bytes, const char* name) {
    try {
      read_mesh_from_memory(bytes, name);
    } catch (const FileError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(message("", "empty.off"), "empty.off: empty file");
  EXPECT_EQ(message(std::string(100, '\0'), "zeros.ply"), "zeros.ply: bad magic: expected 'ply' on the first line");
  EXPECT_EQ(message("OFF\n3 1 0\n0 0 0\n1 0 0\n", "cut.off").rfind("cut.off: ", 0), 0u);
}

// A process id that no process has now: the largest that /proc does not list.
long dead_pid() {
  for (long pid = 4194303; pid > 1000; --pid)
    if (!fs::exists("/proc/" + std::to_string(pid))) return pid;
  return -1;
}

TEST_F(MeshIo, TemporariesOfKilledSavesAreRemovedByTheNextSave) {
  const long dead = dead_pid();
  ASSERT_GT(dead, 0);
  const std::string killed = "m.off.tmp-" + std::to_string(dead) + "-1a2b";
  const std::string running = "m.off.tmp-" + std::to_string(::getpid()) + "-3c4d";  // a save of this process
  for (const std::string& name :
       {killed, running, std::string("m.off.tmp-notes"), std::string("n.off.tmp-") + std::to_string(dead) + "-5e"})
    write(name, "partial");
  write_mesh(octahedron(), path("m.off"));
  std::vector<std::string> left = directory_entries();
  std::vector<std::string> expected = {"m.off", running, "m.off.tmp-notes",
                                       "n.off.tmp-" + std::to_string(dead) + "-5e"};
  std::sort(left.begin(), left.end());
  std::sort(expected.begin(), expected.end());
  EXPECT_EQ(left, expected);
}

TEST_F(MeshIo, StlRefusesPolygons) {
  Mesh quad;
  quad.add_face(quad.add_vertex(Point(0, 0, 0)), quad.add_vertex(Point(1, 0, 0)), quad.add_vertex(Point(1, 1, 0)),
                quad.add_vertex(Point(0, 1, 0)));
  expect_error([&] { write_mesh(quad, path("q.stl")); }, path("q.stl"), "STL stores triangles only");
  EXPECT_TRUE(directory_entries().empty());
  write_mesh(quad, path("q.ply"));
  ReadOptions polygons;
  polygons.require_triangles = false;
  EXPECT_TRUE(same_connectivity(read_mesh(path("q.ply"), polygons), quad));
}

}  // namespace
