// SPDX-License-Identifier: GPL-3.0-or-later
// The samples of MSDM2's local windows: around a vertex of the walked mesh, the
// nested walk of walk_nested_balls over the windows of every scale at once, one
// sample per reached vertex and per walked edge that leaves a window. In its own
// translation unit so that it can be compiled for vector units (see CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "sample_array.h"
#include "sphere_walk.h"
#include "surface_graph.h"

namespace meshqa {

// What the windows read of each walked vertex, side by side in one row (the walks
// go from vertex to vertex): its matched point on the other mesh, then at every
// scale its own curvature and the other mesh's curvature at the matched point.
class WindowFields {
 public:
  WindowFields(std::size_t vertices, int scales)
      : stride_(3 + 2 * static_cast<std::size_t>(scales)), data_(stride_ * vertices) {}
  std::size_t stride() const { return stride_; }
  const double* data() const { return data_.data(); }
  double* row(std::uint32_t v) { return &data_[stride_ * v]; }
  const double* row(std::uint32_t v) const { return &data_[stride_ * v]; }
  // Where in a row each value sits.
  static std::size_t own_column(int scale) { return 3 + 2 * static_cast<std::size_t>(scale); }
  static std::size_t matched_column(int scale) { return own_column(scale) + 1; }
  static const double* match(const double* row) { return row; }
  static double own(const double* row, int scale) { return row[own_column(scale)]; }
  static double matched(const double* row, int scale) { return row[matched_column(scale)]; }
  static double& own(double* row, int scale) { return row[own_column(scale)]; }
  static double& matched(double* row, int scale) { return row[matched_column(scale)]; }

 private:
  std::size_t stride_;
  std::vector<double> data_;
};

// The samples of one window: the walked mesh's curvature and its squared distance
// to the centre, and the same for the other mesh's curvature at the matched points
// (distance to the centre's matched point).
struct Msdm2Window {
  SampleArray own, own_d2, matched, matched_d2;
  std::size_t size() const { return own.size(); }
};

// One direction's windows: the walked graph, what its vertices read, the window
// radius of each scale (ascending) and, for the vector walk, each neighbour's
// position per edge slot.
class WindowSource {
 public:
  // Which code walks: AVX-512 lanes where the processor has them (and no vertex
  // lists a neighbour twice, and at most 32 scales), or plain code; both give the
  // same samples, which the tests compare.
  enum class Kernel { Widest, Scalar };
  WindowSource(const SurfaceGraph& graph, const WindowFields& fields, std::vector<double> radii,
               Kernel kernel = Kernel::Widest);

  const SurfaceGraph& graph() const { return graph_; }
  const WindowFields& fields() const { return fields_; }
  const std::vector<double>& radii() const { return radii_; }
  bool vectorised() const { return vectorised_; }
  const SlotPositions& slots() const { return slots_; }

 private:
  const SurfaceGraph& graph_;
  const WindowFields& fields_;
  std::vector<double> radii_;
  bool vectorised_ = false;
  SlotPositions slots_;  // empty for plain code
};

// Per-thread scratch of the window walks. Reuse one per thread.
class NestedWindowWalker {
 public:
  NestedWindowWalker();
  ~NestedWindowWalker();
  NestedWindowWalker(const NestedWindowWalker&) = delete;
  NestedWindowWalker& operator=(const NestedWindowWalker&) = delete;

  // The windows around `centre`, windows[k] of radii()[k], each in the order in
  // which walk_nested_balls reaches its samples.
  void collect(const WindowSource& source, std::uint32_t centre, std::vector<Msdm2Window>& windows);

  // The same for two centres; the vector code walks them taking turns.
  void collect(const WindowSource& source, std::uint32_t first, std::uint32_t second,
               std::vector<Msdm2Window>& first_windows, std::vector<Msdm2Window>& second_windows);

  struct LaneBuffers;  // one walk of the vector code

 private:
  NestedWalkBuffers plain_;
  std::unique_ptr<LaneBuffers> first_, second_;
};

}  // namespace meshqa
