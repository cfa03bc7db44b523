// SPDX-License-Identifier: GPL-3.0-or-later
// meshqa bench --load: where the time of reading a mesh goes (file, parse, build,
// check), beside CGAL's own reader on the same file in the same process, the two
// interleaved so that a busy machine slows both alike.
#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cstdio>

#include "commands.h"
#include "meshqa/error.h"
#include "meshqa/io.h"
#include "meshqa/mesh.h"
#include "terminal.h"

namespace meshqa::cli {
namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}

std::string ms(double seconds) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.0f", seconds * 1e3);
  return buffer;
}

struct Runs {
  std::vector<double> read, parse, build, check, total, cgal;
};

}  // namespace

int run_load_bench(const std::vector<std::string>& files, int repeat) {
  std::vector<std::vector<std::string>> rows = {{"file", "vertices", "faces", "read ms", "parse ms", "build ms",
                                                 "check ms", "meshqa ms", "CGAL read_polygon_mesh ms",
                                                 "CGAL / meshqa"}};
  for (const std::string& file : files) {
    Runs runs;
    std::size_t vertices = 0, faces = 0;
    for (int r = 0; r < repeat; ++r) {
      LoadTimings t;
      ReadOptions options;
      options.timings = &t;
      const Mesh mesh = read_mesh(file, options);
      vertices = mesh.number_of_vertices();
      faces = mesh.number_of_faces();
      runs.read.push_back(t.read);
      runs.parse.push_back(t.parse);
      runs.build.push_back(t.build);
      runs.check.push_back(t.check);
      runs.total.push_back(t.total());

      Mesh theirs;
      const auto start = std::chrono::steady_clock::now();
      const bool ok = CGAL::IO::read_polygon_mesh(file, theirs);
      runs.cgal.push_back(ok ? std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() : -1);
    }
    const double cgal = median(runs.cgal);
    char ratio[32];
    std::snprintf(ratio, sizeof ratio, "%.2f", cgal / median(runs.total));
    rows.push_back({file, std::to_string(vertices), std::to_string(faces), ms(median(runs.read)),
                    ms(median(runs.parse)), ms(median(runs.build)), ms(median(runs.check)), ms(median(runs.total)),
                    cgal < 0 ? "failed" : ms(cgal), cgal < 0 ? "-" : ratio});
  }
  std::printf("median of %d interleaved runs, one thread\n", repeat);
  std::fputs(format_table(rows).c_str(), stdout);
  return 0;
}

}  // namespace meshqa::cli
