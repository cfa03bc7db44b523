// SPDX-License-Identifier: GPL-3.0-or-later
// The samples MEPP's MSDM takes of the window around a vertex, in their own
// translation unit so that the walk can be compiled for vector units (see
// CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "rank_pairing.h"
#include "sphere_walk.h"
#include "surface_graph.h"

namespace meshqa {

// The samples of one window in walk order: a field's value and position.
struct WindowSamples {
  std::vector<double> value;
  SamplePoints at;
  std::size_t size() const { return value.size(); }
  void resize(std::size_t n) {
    value.resize(n);
    at.x.resize(n), at.y.resize(n), at.z.resize(n);
  }
};

// Per edge slot of a graph (SurfaceGraph::neighbour), the neighbour's position and
// field value, so that the vector walk reads the neighbours of a vertex from
// contiguous memory rather than gathering them.
struct NeighbourCopy {
  std::vector<double> x, y, z, field;
};
NeighbourCopy copy_neighbours(const SurfaceGraph& graph, const std::vector<double>& field);

// One window: the ball of a radius around `centre` on a mesh with a field, and
// that mesh's neighbour copy (without one, the plain code walks).
struct WindowQuery {
  const SurfaceGraph* graph;
  const std::vector<double>* field;
  const NeighbourCopy* neighbours;
  std::uint32_t centre;
  WindowSamples* out;
};

// Samples windows, one sample per edge of walk_ball(graph, centre, radius,
// EdgeRule::MeppOutward, …), in its order, as MEPP: the end vertex (its position and
// field value) when it lies in the ball, else the point where the edge leaves the
// ball, with the field interpolated linearly along the edge. Keeps its scratch: use
// one per thread.
class WindowSampler {
 public:
  static constexpr int kMaxWindows = 4;  // windows sampled together

  // Which code walks: AVX-512 where the processor has it, else plain code (both give
  // the same samples, to the bit; tests compare them).
  enum class Kernel { Widest, Scalar };
  explicit WindowSampler(Kernel kernel = Kernel::Widest) : kernel_(kernel) {}

  // Samples `count` windows of one radius into their `out` (kMaxWindows at a time).
  void sample(const WindowQuery* queries, int count, double radius);

  // A walked edge that leaves the ball: its sample, and the edge's ends.
  struct Exit {
    std::uint32_t sample, from, to;
  };

 private:
  Kernel kernel_;
  WalkBuffers walks_[kMaxWindows];
  std::vector<Exit> exits_[kMaxWindows];
};

}  // namespace meshqa
