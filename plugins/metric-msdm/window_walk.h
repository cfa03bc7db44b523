// SPDX-License-Identifier: GPL-3.0-or-later
// The samples of MSDM's local windows: MEPP's depth-first walk of the ball around a
// vertex (walk_ball with the outward rule), one sample per walked edge. Walks the
// window of a vertex on both meshes at once; in its own translation unit so that it
// can be compiled for vector units (see CMakeLists.txt).
#pragma once

#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "rank_pairing.h"
#include "sphere_walk.h"
#include "surface_graph.h"

namespace meshqa {

class Progress;

// The samples of one window in walk order: curvature and position.
struct WindowSamples {
  SampleArray value;
  SamplePoints at;
  std::size_t size() const { return value.size(); }
};

// One mesh's side of the windows: its graph, its curvature field and, for the
// vector walk, a copy of each neighbour's position and curvature per edge slot (see
// SlotPositions).
class WindowMesh {
 public:
  // Which code walks: AVX-512 lanes where the processor has them (and no vertex
  // lists a neighbour twice), or plain code; both give the same samples and
  // curvatures, which the tests compare.
  enum class Kernel { Widest, Scalar };
  explicit WindowMesh(const SurfaceGraph& graph, Kernel kernel = Kernel::Widest);

  // The curvature field the windows sample (kept by reference); needed before
  // WindowWalker::collect.
  void set_field(const std::vector<double>& field);

  const SurfaceGraph& graph() const { return graph_; }
  const std::vector<double>& field() const { return *field_; }
  bool vectorised() const { return vectorised_; }
  const SlotPositions& slots() const { return slots_; }
  const double* slot_value() const { return slot_value_.data(); }

 private:
  const SurfaceGraph& graph_;
  const std::vector<double>* field_ = nullptr;
  bool vectorised_ = false;
  SlotPositions slots_;             // empty for plain code
  std::vector<double> slot_value_;  // the same
};

// MSDM's curvature field of both meshes (numbered alike): mean_absolute_curvature
// of each with MEPP's outward edges, the two walks of a vertex taking turns in the
// vector lanes where both meshes have them (the same values to the bit).
std::pair<std::vector<double>, std::vector<double>> mean_absolute_curvature_of_both(const WindowMesh& a,
                                                                                    const WindowMesh& b, double radius,
                                                                                    Progress& progress);

// Per-thread scratch of the window walks. Reuse one per thread.
class WindowWalker {
 public:
  // The windows of radius `radius` around vertex `centre` of both meshes (numbered
  // alike), in MEPP's walk order.
  void collect(const WindowMesh& a, const WindowMesh& b, std::uint32_t centre, double radius, WindowSamples& out_a,
               WindowSamples& out_b);

  // Stamps and a stack of one walk; the stack has room for every vertex and for
  // one full vector store past it.
  struct Buffers {
    std::vector<std::uint32_t> seen, stack;
    std::uint32_t epoch = 0;
    std::uint32_t begin(std::size_t n);
  };

 private:
  WalkBuffers plain_;
  Buffers vector_a_, vector_b_;
};

}  // namespace meshqa
