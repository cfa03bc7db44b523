// SPDX-License-Identifier: GPL-3.0-or-later
// One mesh reader, from bytes to a repaired Surface_mesh, as `read_mesh` runs it:
// the start check, the format reader, the soup checks and the repair. The name
// (and so the extension that picks the reader where the content does not) comes
// from the executable: fuzz_read_off reads "fuzz.off", and so on.
//
// Anything but a FileError naming the data is a finding, as is a mesh that breaks
// what read_mesh promises: a valid halfedge structure, finite coordinates,
// triangles only, and no repair when strict.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "fuzz_common.h"
#include "meshqa/error.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"

namespace {

void check_mesh(const meshqa::Mesh& mesh, const meshqa::LoadReport& report) {
  meshqa::fuzz::require(mesh.number_of_vertices() > 0, "an empty mesh was returned");
  meshqa::fuzz::require(mesh.is_valid(false), "the mesh's halfedge structure is not valid");
  meshqa::fuzz::require(report.point_set == (mesh.number_of_faces() == 0), "point set flag and faces disagree");
  for (const meshqa::Vertex v : mesh.vertices()) {
    const meshqa::Point& p = mesh.point(v);
    meshqa::fuzz::require(std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()),
                          "a coordinate is not finite");
  }
  for (const meshqa::Face f : mesh.faces())
    meshqa::fuzz::require(mesh.degree(f) == 3, "a face is not a triangle although triangles were required");
  (void)report.summary();
}

void read_once(std::string_view bytes, bool strict) {
  meshqa::LoadReport report;
  meshqa::ReadOptions options;
  options.strict = strict;
  options.report = &report;
  try {
    check_mesh(meshqa::read_mesh_from_memory(bytes, meshqa::fuzz::file_name(), options), report);
    if (strict) meshqa::fuzz::require(!report.changed(), "a strict read repaired the mesh");
  } catch (const meshqa::FileError& e) {
    meshqa::fuzz::require_names_file(e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  read_once(bytes, false);
  read_once(bytes, true);
  return 0;
}
