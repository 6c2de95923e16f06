/*
 * Copyright (c) 2026 The Delaunay_mesh developers.
 * SPDX-License-Identifier: LGPL-3.0-or-later
 *
 * The local operations of the refinement, on CGAL's Euler operations (a split, a flip, and the
 * collapse that removes a redundant split vertex again), the room for the splits of a run, whether
 * a run can be replayed by vertex descriptors, and the count of the vertices that have faces.
 *
 *   split (a, b) at s:                 flip (p, q) to (r, s):
 *
 *         c                 c                r                r
 *        / \               /|\              / \              /|\
 *       /   \             / | \            /   \            / | \
 *      a --h-> b   =>    a--s--b          p --h-> q   =>   p  |  q
 *       \   /             \ | /            \   /            \ | /
 *        \ /               \|/              \ /              \|/
 *         d                 d                s                s
 */

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_MESH_OPERATIONS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_MESH_OPERATIONS_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/Surface_mesh/Surface_mesh_fwd.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <type_traits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Splits the edge of `h` (from a to b, with a face) at a new vertex of point `p` and joins the new
/// vertex to the apex of each incident triangle. Returns the halfedge from a to the new vertex s
/// (then `next` of it runs from s to b). `on_new_face(f, old_face)` is called for each new face and
/// `on_new_edge(e, old_edge)` for each new edge, `old_edge` pointing to the edge it was cut from, or
/// null for the two spokes s-c, s-d.
template <class TriangleMesh, class VertexPointMap, class Point, class OnNewFace, class OnNewEdge>
typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
split_edge_and_triangulate(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                           const Point& p, TriangleMesh& tm, VertexPointMap& vpm,
                           OnNewFace on_new_face, OnNewEdge on_new_edge)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  const bool has_left = !is_border(h, tm), has_right = !is_border(opposite(h, tm), tm);

  const halfedge_descriptor h_as = CGAL::Euler::split_edge(h, tm); // a -> s; h is now s -> b
  put(vpm, target(h_as, tm), p);
  const auto old_edge = edge(h, tm);
  on_new_edge(edge(h_as, tm), &old_edge);

  if(has_left) { // a, s, b, c: cut s-c
    const halfedge_descriptor h_sc = CGAL::Euler::split_face(h_as, next(h, tm), tm);
    on_new_face(face(opposite(h_sc, tm), tm), face(h_sc, tm));
    on_new_edge(edge(h_sc, tm), nullptr);
  }
  if(has_right) { // b, s, a, d: cut s-d
    const halfedge_descriptor h_bs = opposite(h, tm);
    const halfedge_descriptor h_sd =
        CGAL::Euler::split_face(h_bs, next(opposite(h_as, tm), tm), tm);
    on_new_face(face(opposite(h_sd, tm), tm), face(h_sd, tm));
    on_new_edge(edge(h_sd, tm), nullptr);
  }
  return h_as;
}

/// Collapses the edge of `g` into its target: the source v is removed, the target w keeps its
/// descriptor and its point, and of the two edges (v, a), (w, a) to the apex a of each triangle of
/// the edge, (w, a) stays (with its descriptor). The caller has checked the link condition. Each
/// triangle of the edge is first joined to its neighbour across (v, a) (`Euler::join_face()`), then
/// `Euler::join_vertex()` moves every other edge of v to w.
template <class TriangleMesh>
void collapse_into_target(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g, TriangleMesh& tm)
{
  if(!is_border(g, tm))
    CGAL::Euler::join_face(prev(g, tm), tm); // (a, v): the triangle (v, w, a) and the one across
  const auto go = opposite(g, tm);
  if(!is_border(go, tm))
    CGAL::Euler::join_face(next(go, tm), tm); // (v, b): the triangle (w, v, b) and the one across
  CGAL::Euler::join_vertex(g, tm);            // removes v, the source of g
}

/// The removed elements of a `Surface_mesh` are collected unless a live vertex that must keep its
/// index comes after a removed one (`collect_garbage()` moves the last live vertices into the
/// holes); `may_move(v)` tells the live vertices that may get a new index. Other mesh types delete
/// what they remove.
template <class TriangleMesh, class MayMove>
void collect_removed_elements(TriangleMesh&, const MayMove&)
{}

template <class P, class MayMove>
void collect_removed_elements(CGAL::Surface_mesh<P>& sm, const MayMove& may_move)
{
  typedef typename CGAL::Surface_mesh<P>::Vertex_index Vertex_index;
  if(!sm.has_garbage())
    return;
  bool hole = false; // a removed vertex before this one
  for(std::size_t i = 0; i < sm.num_vertices(); ++i) {
    const Vertex_index v(static_cast<typename Vertex_index::size_type>(i));
    if(sm.is_removed(v))
      hole = true;
    else if(hole && !may_move(v))
      return;
  }
  sm.collect_garbage();
}

/// Room in a `Surface_mesh` for `splits` more split vertices (a split adds one vertex, at most
/// three edges and two faces), so that a run grows its property arrays once, not by repeated
/// doubling, each of which copies the arrays and touches new pages (a reserve that is never used
/// touches none). Other mesh types allocate element by element, and a vector-based halfedge data
/// structure would invalidate its handles: nothing is done for them.
template <class TriangleMesh>
void reserve_for_splits(TriangleMesh&, std::size_t)
{}

template <class P>
void reserve_for_splits(CGAL::Surface_mesh<P>& sm, std::size_t splits)
{
  sm.reserve(sm.num_vertices() + splits, sm.num_edges() + 3 * splits, sm.num_faces() + 2 * splits);
}

/// Whether the descriptors of a mesh type are indices that a run, its undo and the collection of
/// the removed elements give back as they were (a `Surface_mesh` appends what it adds when it has
/// no removed elements), so that a run can be replayed by vertex descriptors (refinement.h).
template <class TriangleMesh>
struct Has_stable_indices : std::false_type
{};

template <class P>
struct Has_stable_indices<CGAL::Surface_mesh<P> > : std::true_type
{};

/// Whether `tm` holds removed elements (only a `Surface_mesh` keeps them).
template <class TriangleMesh>
bool has_garbage(const TriangleMesh&)
{
  return false;
}

template <class P>
bool has_garbage(const CGAL::Surface_mesh<P>& sm)
{
  return sm.has_garbage();
}

/// The vertices of `tm` that have faces (isolated vertices are not part of the surface; a
/// `Surface_mesh` may also hold removed ones, which `vertices(tm)` does not list).
template <class TriangleMesh>
std::size_t number_of_vertices_with_faces(const TriangleMesh& tm)
{
  std::size_t n = 0;
  for(const auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<TriangleMesh>::null_halfedge())
      ++n;
  return n;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_MESH_OPERATIONS_H
