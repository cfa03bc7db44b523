// SPDX-License-Identifier: GPL-3.0-or-later
// The viewer's only doors to the mesh type: everything that needs CGAL's headers
// is done behind these functions, so that the widgets compile without them.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "meshqa/mesh_fwd.h"
#include "meshqa/parameters.h"

namespace meshqa {
class Filter;
class Progress;
}  // namespace meshqa

namespace meshqa::viewer {

using MeshPtr = std::shared_ptr<const Mesh>;

// Reads a mesh file; polygons are accepted (they are drawn fanned, and plugins that
// need triangles say so). Throws meshqa::FileError.
MeshPtr load_mesh(const std::string& path);
// The same, saying in `changes` what loading repaired or did not keep ("" when the
// file was read as it is); strict refuses a file that needs repair.
MeshPtr load_mesh(const std::string& path, std::string& changes, bool strict = false);

// Runs a filter through the core's run_filter (requirements checked first).
MeshPtr apply_filter(const Filter& filter, const Mesh& input, const ParamValues& params, Progress& progress);

// Writes atomically; scalar (one value per vertex) becomes a PLY vertex property
// named scalar_name. Throws meshqa::FileError.
void save_mesh(const Mesh& mesh, const std::string& path, const std::vector<double>* scalar = nullptr,
               const std::string& scalar_name = "quality");

std::size_t vertex_count(const Mesh& mesh);
std::size_t face_count(const Mesh& mesh);

// Positions in vertex order (x y z each), for comparing versions exactly.
std::vector<double> vertex_positions(const Mesh& mesh);

}  // namespace meshqa::viewer
