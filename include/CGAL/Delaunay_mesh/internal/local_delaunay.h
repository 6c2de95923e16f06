/*
 * Copyright (c) 2026 The Delaunay_mesh developers.
 * SPDX-License-Identifier: LGPL-3.0-or-later
 *
 * The local Delaunay test of one edge and the validity of a flip, on the stored coordinates.
 *
 *             r = target(next(h))
 *            / \
 *           /   \          h runs from p to q inside face(h);
 *          /  h  \         opposite(h) runs from q to p inside the other face.
 *         p ----> q
 *          \     /
 *           \   /
 *            \ /
 *             s = target(next(opposite(h)))
 */

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_LOCAL_DELAUNAY_H
#define CGAL_DELAUNAY_MESH_INTERNAL_LOCAL_DELAUNAY_H

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/enum.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The halfedge of `e` that has a face (the one of `halfedge(e)` unless it is a border halfedge).
template <class TriangleMesh>
typename boost::graph_traits<TriangleMesh>::halfedge_descriptor
face_halfedge(typename boost::graph_traits<TriangleMesh>::edge_descriptor e, const TriangleMesh& tm)
{
  const auto h = halfedge(e, tm);
  return is_border(h, tm) ? opposite(h, tm) : h;
}

/// Sign of cot(alpha) + cot(beta) for an interior edge, of cot(alpha) for a boundary edge (with `h`
/// the halfedge that has a face). NEGATIVE means: not locally Delaunay.
template <class TriangleMesh, class VertexPointMap, class Traits>
CGAL::Sign delaunay_sign(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                         const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits)
{
  const auto ho = opposite(h, tm);
  if(is_border(h, tm))
    h = ho;
  const auto& p = get(vpm, source(h, tm));
  const auto& q = get(vpm, target(h, tm));
  const auto& r = get(vpm, target(next(h, tm), tm));
  if(is_border_edge(h, tm))
    return traits.cotangent_sign_3_object()(p, q, r);
  const auto& s = get(vpm, target(next(opposite(h, tm), tm), tm));
  return traits.cotangent_sum_sign_3_object()(p, q, r, s);
}

/// Whether the interior edge of `h` can be flipped without changing the surface, given that its two
/// triangles lie in the plane of the reference triangle (q0, q1, q2), oriented like the mesh: the new
/// edge rs does not exist yet and the quadrilateral p s q r is strictly convex, i.e. both new
/// triangles (p, s, r) and (s, q, r) are positively oriented along the reference normal.
template <class TriangleMesh, class VertexPointMap, class Traits, class Point>
bool is_flip_valid_in_plane(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                            const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                            const Point& q0, const Point& q1, const Point& q2)
{
  const auto vr = target(next(h, tm), tm);
  const auto vs = target(next(opposite(h, tm), tm), tm);
  if(vr == vs || halfedge(vr, vs, tm).second)
    return false;
  const auto& p = get(vpm, source(h, tm));
  const auto& q = get(vpm, target(h, tm));
  const auto& r = get(vpm, vr);
  const auto& s = get(vpm, vs);
  const auto orient = traits.orientation_along_normal_3_object();
  return orient(p, s, r, q0, q1, q2) == CGAL::POSITIVE && orient(s, q, r, q0, q1, q2) == CGAL::POSITIVE;
}

/// The same, for two triangles that are exactly coplanar: the reference is the triangle of `h`.
template <class TriangleMesh, class VertexPointMap, class Traits>
bool is_flip_valid_in_plane(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                            const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits)
{
  return is_flip_valid_in_plane(h, tm, vpm, traits, get(vpm, source(h, tm)), get(vpm, target(h, tm)),
                                get(vpm, target(next(h, tm), tm)));
}

/// The flip test for triangles that need not be coplanar (the hole of a type-II removal,
/// removability.h): whether flipping the diagonal pq of the triangles (p, q, r) and (q, p, s) to rs
/// gives two proper triangles (p, s, r) and (s, q, r) that turn the same way as each other and as
/// the triangles they replace ((p, s, r) along (p, q, r), (s, q, r) along (q, p, s)), by the exact
/// `Collinear_3` and `Orientation_along_normal_3`. That rs is not an edge already is the caller's
/// test (on its own triangulation).
template <class Traits, class Point>
bool is_flip_valid(const Point& p, const Point& q, const Point& r, const Point& s, const Traits& traits)
{
  const auto collinear = traits.collinear_3_object();
  const auto along = traits.orientation_along_normal_3_object();
  return !collinear(p, s, r) && !collinear(s, q, r) && along(p, s, r, s, q, r) == CGAL::POSITIVE &&
         along(p, s, r, p, q, r) == CGAL::POSITIVE && along(s, q, r, q, p, s) == CGAL::POSITIVE;
}

/// Whether the two triangles of the interior edge of `h` are coplanar with zero dihedral angle
/// (on the stored coordinates, exactly).
template <class TriangleMesh, class VertexPointMap, class Traits>
bool is_flat_edge(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h,
                  const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits)
{
  const auto& p = get(vpm, source(h, tm));
  const auto& q = get(vpm, target(h, tm));
  const auto& r = get(vpm, target(next(h, tm), tm));
  const auto& s = get(vpm, target(next(opposite(h, tm), tm), tm));
  return traits.coplanar_3_object()(p, q, r, s) &&
         traits.coplanar_orientation_3_object()(p, q, r, s) == CGAL::NEGATIVE;
}

/// The one loop over the local Delaunay condition of every edge: calls `on_nld(e, i)` for each NLD
/// edge `e`, `i` its position in `edges(tm)`, in that order, while `on_nld` returns true, and
/// returns how many NLD edges it saw (the last one included if `on_nld` stopped it).
template <class TriangleMesh, class VertexPointMap, class Traits, class OnNld>
std::size_t for_each_nld_edge(const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits, OnNld on_nld)
{
  std::size_t i = 0, seen = 0;
  for(const auto e : edges(tm)) {
    if(delaunay_sign(face_halfedge(e, tm), tm, vpm, traits) == CGAL::NEGATIVE) {
      ++seen;
      if(!on_nld(e, i))
        break;
    }
    ++i;
  }
  return seen;
}

/// The number of NLD edges of `tm`.
template <class TriangleMesh, class VertexPointMap, class Traits>
std::size_t number_of_nld_edges(const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits)
{
  return for_each_nld_edge(tm, vpm, traits, [](const auto&, std::size_t) { return true; });
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_LOCAL_DELAUNAY_H
