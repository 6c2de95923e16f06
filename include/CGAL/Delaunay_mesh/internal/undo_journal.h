// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The undo journal of the drivers that flip and split (refinement.h, sample_insertion.h): every
// change they make to the caller's mesh, so that an exception thrown after the first change gives
// the mesh back as it came in — the same vertices with the same points, the same triangles.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_UNDO_JOURNAL_H
#define CGAL_DELAUNAY_MESH_INTERNAL_UNDO_JOURNAL_H

#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>

#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

template <class TriangleMesh>
class Undo_journal
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;

public:
  /// One split as it is made: the new vertex `s`, one end `a` of the edge it cut, and the spokes
  /// (the edges from `s` to the apices of the cut edge's triangles, at most two) in the order made.
  struct Split
  {
    vertex_descriptor s, a;
    std::array<edge_descriptor, 2> spokes;
    int n_spokes = 0;

    void add_spoke(edge_descriptor e)
    {
      CGAL_assertion(n_spokes < 2);
      spokes[std::size_t(n_spokes++)] = e;
    }
  };

  /// `e` was flipped.
  void flipped(edge_descriptor e)
  {
    Change c;
    c.kind = Kind::FLIP;
    c.flipped = e;
    changes_.push_back(c);
  }

  /// A split was made.
  void split(const Split& s)
  {
    Change c;
    c.kind = Kind::SPLIT;
    c.split = s;
    changes_.push_back(c);
  }

  /// Splits the edge of `h` at `p` with `split_edge_and_triangulate()` (whose `on_new_face` and
  /// `on_new_edge` callbacks these are) and records the split. Returns the new vertex.
  template <class VertexPointMap, class Point, class OnNewFace, class OnNewEdge>
  vertex_descriptor split_edge(halfedge_descriptor h, const Point& p, TriangleMesh& tm, VertexPointMap& vpm,
                               OnNewFace on_new_face, OnNewEdge on_new_edge)
  {
    Split change;
    const halfedge_descriptor h_as =
        split_edge_and_triangulate(h, p, tm, vpm, on_new_face, [&](edge_descriptor e_new, const edge_descriptor* e_old) {
          on_new_edge(e_new, e_old);
          if(!e_old)
            change.add_spoke(e_new); // s-c or s-d
        });
    change.s = target(h_as, tm);
    change.a = source(h_as, tm);
    split(change);
    return change.s;
  }

  /// Undoes every change, last first, and forgets them: a flip by flipping the edge back (a
  /// quadrilateral has two diagonals), a split by removing its spokes and then its vertex.
  void roll_back(TriangleMesh& tm)
  {
    for(auto it = changes_.rbegin(); it != changes_.rend(); ++it) {
      if(it->kind == Kind::FLIP) {
        CGAL::Euler::flip_edge(halfedge(it->flipped, tm), tm);
        continue;
      }
      const Split& s = it->split;
      for(int i = s.n_spokes - 1; i >= 0; --i)
        CGAL::Euler::join_face(halfedge(s.spokes[std::size_t(i)], tm), tm);
      const auto sa = halfedge(s.s, s.a, tm);
      CGAL_assertion(sa.second);
      CGAL::Euler::join_vertex(sa.first, tm); // removes s, the source
    }
    changes_.clear();
  }

  /// Forgets every change (they stay made) and gives the memory back.
  void release()
  {
    changes_.clear();
    changes_.shrink_to_fit();
  }

  bool empty() const { return changes_.empty(); }
  std::size_t size() const { return changes_.size(); }

private:
  enum class Kind { FLIP, SPLIT };

  struct Change
  {
    Kind kind = Kind::FLIP;
    edge_descriptor flipped; // FLIP
    Split split;             // SPLIT
  };

  std::vector<Change> changes_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_UNDO_JOURNAL_H
