// SPDX-License-Identifier: GPL-3.0-or-later
// Test helpers: small meshes built in code, the bundled meshes, the built plugins.
#pragma once

#include <string>

#include "meshqa/mesh.h"

namespace meshqa {
class PluginRegistry;
}

namespace meshqa::test {

// Regular grid of (n+1)×(n+1) vertices on [0, size]² at height z, two triangles per cell.
Mesh grid(int n, double size = 1.0, double z = 0.0);
// Icosahedron subdivided `levels` times, vertices projected on the sphere of given radius.
Mesh sphere(int levels, double radius = 1.0);
// Reads a bundled mesh from tests/data.
Mesh data_mesh(const std::string& name);
std::string data_path(const std::string& name);
// Every plugin module the build made, loaded once.
const PluginRegistry& built_plugins();

}  // namespace meshqa::test
