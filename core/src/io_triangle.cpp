// SPDX-License-Identifier: GPL-3.0-or-later
// One triangle added to a Surface_mesh exactly as CGAL::Euler::add_face adds it: the
// same checks, the same new edges, the same next links (patches relinked where a
// vertex's fans meet) and the same vertex halfedges, so that every walk around a
// vertex meets its neighbours in the same order, which the MEPP-faithful metrics
// depend on. CGAL's version copies the corners into three heap vectors and sorts
// them, per face: that was more than half of building a mesh. The tests compare the
// two on every connectivity array.
#include <array>
#include <cstddef>

#include "io_internal.h"

namespace meshqa::detail {
namespace {

bool on_border(const Mesh& m, Halfedge h) { return !m.face(h).is_valid(); }

// Some halfedge pointing at v lies on the border (v has a free gap).
bool has_border_gap(const Mesh& m, Vertex v) {
  const Halfedge start = m.halfedge(v);
  Halfedge h = start;
  do {
    if (on_border(m, h)) return true;
    h = m.opposite(m.next(h));
  } while (h != start);
  return false;
}

// v's halfedge becomes a border halfedge pointing at v where it has one.
void prefer_border_halfedge(Mesh& m, Vertex v) {
  Halfedge h = m.halfedge(v);
  if (!h.is_valid()) return;
  if (m.target(h) != v) {
    h = m.opposite(h);
    m.set_halfedge(v, h);
  }
  const Halfedge start = h;
  do {
    if (on_border(m, h)) {
      m.set_halfedge(v, h);
      return;
    }
    h = m.opposite(m.next(h));
  } while (h != start);
}

// The next links to set once every check has passed, in the order they are found.
class NextLinks {
 public:
  void add(Halfedge from, Halfedge to) { links_[size_++] = {from, to}; }
  void apply(Mesh& m) const {
    for (std::size_t i = 0; i < size_; ++i) m.set_next(links_[i].first, links_[i].second);
  }

 private:
  std::array<std::pair<Halfedge, Halfedge>, 18> links_;  // at most 3 per corner in each of two passes
  std::size_t size_ = 0;
};

}  // namespace

Face add_triangle(Mesh& m, Vertex a, Vertex b, Vertex c) {
  const Vertex v[3] = {a, b, c};
  if (a == b || b == c || a == c) return Mesh::null_face();
  Halfedge side[3];  // side[i] runs from v[i] to v[i + 1]
  bool fresh[3];
  for (int i = 0; i < 3; ++i) {
    if (m.halfedge(v[i]).is_valid() && !has_border_gap(m, v[i])) return Mesh::null_face();
    side[i] = m.halfedge(v[i], v[(i + 1) % 3]);
    fresh[i] = !side[i].is_valid();
    if (!fresh[i] && !on_border(m, side[i])) return Mesh::null_face();
  }

  NextLinks links;
  // Two existing sides that do not follow each other: the patch between them moves
  // into a free gap around their common vertex.
  for (int i = 0; i < 3; ++i) {
    const int ii = (i + 1) % 3;
    if (fresh[i] || fresh[ii]) continue;
    const Halfedge inner_prev = side[i], inner_next = side[ii];
    if (m.next(inner_prev) == inner_next) continue;
    Halfedge border_prev = m.opposite(inner_next);
    do {
      border_prev = m.opposite(m.next(border_prev));
    } while (!on_border(m, border_prev) || border_prev == inner_prev);
    const Halfedge border_next = m.next(border_prev);
    if (border_next == inner_next) return Mesh::null_face();
    links.add(border_prev, m.next(inner_prev));
    links.add(m.prev(inner_next), border_next);
    links.add(inner_prev, inner_next);
  }

  for (int i = 0; i < 3; ++i) {
    if (!fresh[i]) continue;
    side[i] = m.add_edge(v[i], v[(i + 1) % 3]);
    m.set_face(m.opposite(side[i]), Mesh::null_face());
  }
  const Face f = m.add_face();
  m.set_halfedge(f, side[2]);

  for (int i = 0; i < 3; ++i) {
    const int ii = (i + 1) % 3;
    const Vertex corner = v[ii];
    const Halfedge inner_prev = side[i], inner_next = side[ii];
    if (fresh[i] || fresh[ii]) {
      const Halfedge outer_prev = m.opposite(inner_next), outer_next = m.opposite(inner_prev);
      if (fresh[i] && !fresh[ii]) {
        const Halfedge border_prev = m.prev(inner_next);
        links.add(border_prev, outer_next);
        m.set_halfedge(corner, border_prev);
      } else if (!fresh[i] && fresh[ii]) {
        links.add(outer_prev, m.next(inner_prev));
        m.set_halfedge(corner, outer_prev);
      } else {
        // Both sides new: the corner's free gap, if it has faces already.
        Halfedge gap = m.halfedge(corner);
        if (gap.is_valid() && !on_border(m, gap)) {
          const Halfedge start = gap;
          Halfedge h = start;
          do {
            if (on_border(m, h)) break;
            h = m.opposite(m.next(h));
          } while (h != start);
          gap = on_border(m, h) ? h : Mesh::null_halfedge();
        }
        if (!gap.is_valid()) {
          m.set_halfedge(corner, outer_prev);
          links.add(outer_prev, outer_next);
        } else {
          links.add(gap, outer_next);
          links.add(outer_prev, m.next(gap));
        }
      }
      links.add(inner_prev, inner_next);
    }
    m.set_face(side[i], f);
  }
  links.apply(m);
  for (const Vertex corner : v) prefer_border_halfedge(m, corner);
  return f;
}

}  // namespace meshqa::detail
