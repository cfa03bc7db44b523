// SPDX-License-Identifier: GPL-3.0-or-later
#include "test_meshes.h"

#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "meshqa/io.h"
#include "meshqa/registry.h"

namespace meshqa::test {

Mesh grid(int n, double size, double z) {
  Mesh mesh;
  auto index = [n](int i, int j) { return Vertex(static_cast<Mesh::size_type>(j * (n + 1) + i)); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) mesh.add_vertex(Point(size * i / n, size * j / n, z));
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      mesh.add_face(index(i, j), index(i + 1, j), index(i + 1, j + 1));
      mesh.add_face(index(i, j), index(i + 1, j + 1), index(i, j + 1));
    }
  return mesh;
}

Mesh sphere(int levels, double radius) {
  const double t = (1.0 + std::sqrt(5.0)) / 2.0;
  std::vector<std::array<double, 3>> p = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                                          {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  auto project = [](std::array<double, 3> v) {
    double l = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    return std::array<double, 3>{v[0] / l, v[1] / l, v[2] / l};
  };
  for (auto& v : p) v = project(v);
  for (int level = 0; level < levels; ++level) {
    std::map<std::pair<int, int>, int> midpoints;
    auto midpoint = [&](int a, int b) {
      auto key = std::minmax(a, b);
      auto it = midpoints.find(key);
      if (it != midpoints.end()) return it->second;
      p.push_back(project({(p[a][0] + p[b][0]) / 2, (p[a][1] + p[b][1]) / 2, (p[a][2] + p[b][2]) / 2}));
      return midpoints[key] = static_cast<int>(p.size() - 1);
    };
    std::vector<std::array<int, 3>> finer;
    for (auto [a, b, c] : f) {
      int ab = midpoint(a, b), bc = midpoint(b, c), ca = midpoint(c, a);
      finer.insert(finer.end(), {{a, ab, ca}, {b, bc, ab}, {c, ca, bc}, {ab, bc, ca}});
    }
    f.swap(finer);
  }
  Mesh mesh;
  for (auto& v : p) mesh.add_vertex(Point(radius * v[0], radius * v[1], radius * v[2]));
  for (auto [a, b, c] : f) mesh.add_face(Vertex(a), Vertex(b), Vertex(c));
  return mesh;
}

std::string data_path(const std::string& name) { return std::string(MESHQA_TEST_DATA_DIR) + "/" + name; }

Mesh data_mesh(const std::string& name) { return read_mesh(data_path(name)); }

const PluginRegistry& built_plugins() {
  static const PluginRegistry* registry = [] {
    auto* r = new PluginRegistry;  // never destroyed: plugins may outlive static destruction
    r->load_directory(MESHQA_PLUGIN_DIR);
    return r;
  }();
  return *registry;
}

}  // namespace meshqa::test
