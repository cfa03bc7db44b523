// SPDX-License-Identifier: GPL-3.0-or-later
#include "render/render_data.h"

#include <algorithm>
#include <cmath>

namespace meshqa::viewer {
namespace {

void compute_bbox(RenderData& data) {
  if (data.positions.empty()) return;
  for (int a = 0; a < 3; ++a) data.bbox_min[a] = data.bbox_max[a] = data.positions[a];
  for (std::size_t i = 0; i < data.positions.size(); i += 3)
    for (int a = 0; a < 3; ++a) {
      data.bbox_min[a] = std::min(data.bbox_min[a], data.positions[i + a]);
      data.bbox_max[a] = std::max(data.bbox_max[a], data.positions[i + a]);
    }
}

// Sum of the (area-weighted) face normals around each vertex, normalised.
void compute_normals(RenderData& data) {
  std::vector<double> sum(data.positions.size(), 0.0);
  const float* p = data.positions.data();
  for (std::size_t t = 0; t < data.triangles.size(); t += 3) {
    const std::uint32_t i = data.triangles[t], j = data.triangles[t + 1], k = data.triangles[t + 2];
    const double e1[3] = {p[3 * j] - p[3 * i], p[3 * j + 1] - p[3 * i + 1], p[3 * j + 2] - p[3 * i + 2]};
    const double e2[3] = {p[3 * k] - p[3 * i], p[3 * k + 1] - p[3 * i + 1], p[3 * k + 2] - p[3 * i + 2]};
    const double n[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    for (std::uint32_t v : {i, j, k})
      for (int a = 0; a < 3; ++a) sum[3 * v + a] += n[a];
  }
  data.normals = unit_normals(sum);
}

}  // namespace

std::vector<float> unit_normals(const std::vector<double>& sums) {
  std::vector<float> normals(sums.size());
  for (std::size_t v = 0; v + 2 < sums.size(); v += 3) {
    const double len = std::sqrt(sums[v] * sums[v] + sums[v + 1] * sums[v + 1] + sums[v + 2] * sums[v + 2]);
    for (int a = 0; a < 3; ++a) normals[v + a] = len > 0 ? static_cast<float>(sums[v + a] / len) : (a == 2 ? 1.f : 0.f);
  }
  return normals;
}

float RenderData::radius() const {
  float sq = 0;
  for (int a = 0; a < 3; ++a) sq += (bbox_max[a] - bbox_min[a]) * (bbox_max[a] - bbox_min[a]);
  return std::sqrt(sq) / 2;
}

std::shared_ptr<RenderData> render_data_from_arrays(std::vector<float> positions,
                                                    std::vector<std::uint32_t> triangles) {
  auto data = std::make_shared<RenderData>();
  data->positions = std::move(positions);
  data->triangles = std::move(triangles);
  compute_bbox(*data);
  compute_normals(*data);
  return data;
}

}  // namespace meshqa::viewer
