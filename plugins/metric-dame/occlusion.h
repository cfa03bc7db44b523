// SPDX-License-Identifier: GPL-3.0-or-later
// Does a ray meet the mesh? Any-hit queries against the faces of a mesh through a
// bounding-volume hierarchy: visibility needs millions of them, and a yes/no
// answer in plain doubles is all it needs (a ray that grazes an edge may count
// either way).
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <vector>

#include "meshqa/mesh_fwd.h"

namespace meshqa {

class OcclusionTester {
 public:
  using Vec3 = std::array<double, 3>;

  // Which code tests a packet against boxes and triangles: a ray against four boxes
  // or four triangles at a time in AVX lanes where the processor has them (eight
  // triangles with AVX-512), or one ray against one at a time. All compute the same
  // operations in the same order, so they give the same answers.
  enum class Kernel { Widest, Scalar };

  // Indexes every face of the mesh (face indices must be dense: no removed faces),
  // building large subtrees on several threads when `parallel`.
  explicit OcclusionTester(const Mesh& mesh, Kernel kernel = Kernel::Widest, bool parallel = true);

  // True when the ray origin + t·direction, t > 0, meets a face other than `skip`.
  // Safe to call from many threads at once.
  bool blocked(const Vec3& origin, const Vec3& direction, std::uint32_t skip) const;

  // The faces in the order of the hierarchy's leaves: rays from faces taken in this
  // order walk much the same nodes one after another, which keeps them in cache.
  std::vector<std::uint32_t> faces_in_leaf_order() const;

  // The same for up to kPacket rays from one origin at once (bit i for directions[i]),
  // sharing the walk through the hierarchy.
  static constexpr int kPacket = 64;
  std::uint64_t blocked_rays(const Vec3& origin, const Vec3* directions, int count, std::uint32_t skip) const;

 private:
  // Up to four children side by side, their boxes as coordinate arrays: one visit
  // tests all of them, and they arrive from memory together.
  static constexpr int kChildren = 4;
  struct alignas(64) Node {
    double lo[3][kChildren], hi[3][kChildren];
    std::uint32_t first[kChildren] = {};  // leaf child: its first quad in leaf order; inner child: its node
    std::uint32_t count[kChildren] = {};  // quads of a leaf child, 0 for an inner child
    int children = 0;
  };
  struct Triangle {
    Vec3 a, ab, ac;  // a corner and the two sides from it
    std::uint32_t face = 0;
  };
  // Four triangles of one leaf side by side, as coordinate arrays, so that one ray
  // is tested against all four in vector lanes. A leaf's last quad is filled with
  // triangles of no area (no ray meets them) and face kNoFace.
  static constexpr int kQuad = 4;
  static constexpr std::uint32_t kNoFace = UINT32_MAX;
  struct alignas(64) Quad {
    double a[3][kQuad] = {}, ab[3][kQuad] = {}, ac[3][kQuad] = {};
    std::uint32_t face[kQuad] = {kNoFace, kNoFace, kNoFace, kNoFace};
    Triangle triangle(int lane) const;
  };

  struct Box {
    Vec3 lo{kEmptyLo, kEmptyLo, kEmptyLo}, hi{-kEmptyLo, -kEmptyLo, -kEmptyLo};
    void add(const Vec3& p);
    void add(const Triangle& t);  // its three corners
    void merge(const Box& other);
    double area() const;  // half the surface area; 0 when empty
  };
  static constexpr double kEmptyLo = 1e308;

  struct Draft;
  static std::unique_ptr<Draft> draft(std::vector<std::uint32_t>& ids, std::uint32_t begin, std::uint32_t end,
                                      const std::vector<Vec3>& centroids, const std::vector<Box>& bounds, int depth,
                                      bool parallel);
  void lay_out(const Draft& draft, std::uint32_t node, const std::vector<std::uint32_t>& ids,
               const std::vector<Triangle>& by_face);
  void prefetch_child(const Node& node, int child) const;
  static std::uint32_t split(std::vector<std::uint32_t>& ids, std::uint32_t begin, std::uint32_t end,
                             const std::vector<Vec3>& centroids, const std::vector<Box>& bounds, const Box& centres,
                             bool by_area);
  struct Packet;       // the rays of one blocked_rays call, laid out for the lanes
  struct ScalarLanes;  // box and triangle tests, one ray at a time
  struct AvxLanes;     // the same, a ray against four boxes or four triangles at a time
  struct Avx512Lanes;  // AvxLanes, but a ray against the eight triangles of two quads at a time
  template <class Lanes>
  std::uint64_t traverse(const Packet& packet, std::uint64_t all, std::uint32_t skip) const;
  std::uint64_t traverse_avx(const Packet& packet, std::uint64_t all, std::uint32_t skip) const;
  std::uint64_t traverse_avx512(const Packet& packet, std::uint64_t all, std::uint32_t skip) const;

  bool vector_;  // AVX lanes
  bool wide_;    // and AVX-512 lanes for the triangles

  std::vector<Node> nodes_;
  std::vector<Quad> quads_;  // in leaf order
};

}  // namespace meshqa
