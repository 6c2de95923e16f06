// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The butterfly W(e) of an edge e = (a, b) unfolded into the plane (Liu et al. 2015, Figure 7a):
//
//                 x1        x2
//                   \  t1  /  \ t2 /          a = (0, 0), b = (L, 0)
//                    c ------------            c above the axis (triangle a b c),
//                  /   \       /               d below it (triangle b a d),
//                 /      \   /                 x_i the far vertex of the triangle t_i
//        a = (0,0) ----------- b = (L,0)       across the wing edge w_i:
//                 \        /                     w1 = (a, c), w2 = (c, b),
//                   \    /                       w3 = (b, d), w4 = (d, a).
//                     d
//                  t4   t3
//
// Each triangle is laid out isometrically, so every angle of the butterfly is the angle of the mesh.
// Lengths are computed in double precision: the unfolding only proposes where to split; whether
// the result is Delaunay is decided afterwards by the exact predicates.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_BUTTERFLY_H
#define CGAL_DELAUNAY_MESH_INTERNAL_BUTTERFLY_H

#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

struct Point_2d
{
  double x = 0., y = 0.;
};

/// What becomes of a wing edge when e is split.
enum class Wing_kind
{
  ABSENT,      ///< no such wing (the side of e is a border)
  INTERIOR,    ///< a non-flippable interior edge, with far vertex x_i
  BOUNDARY     ///< a boundary edge
};

struct Butterfly
{
  double L = 0.;
  Point_2d c, d;                  // apices; d is unused when e is a boundary edge
  bool has_d = false;
  std::array<Wing_kind, 4> wing{{Wing_kind::ABSENT, Wing_kind::ABSENT, Wing_kind::ABSENT, Wing_kind::ABSENT}};
  std::array<Point_2d, 4> x;      // far vertices of t1..t4, valid for INTERIOR wings
  // Ring distances: where the wing's apex is a split vertex on an input edge from the wing's end
  // (a or b), the abscissa x of s that makes the triangle (a, s, apex) or (s, b, apex) isosceles
  // at that end; NaN otherwise.
  std::array<double, 4> ring{{std::nan(""), std::nan(""), std::nan(""), std::nan("")}};
};

/// The point X of the plane with |XP|^2 = dp2 and |XQ|^2 = dq2, on the left of the directed line PQ
/// if `left`, on its right otherwise.
inline Point_2d lay_out_triangle(const Point_2d& P, const Point_2d& Q, double dp2, double dq2, bool left)
{
  const double ux = Q.x - P.x, uy = Q.y - P.y;
  const double l2 = ux * ux + uy * uy;
  const double l = std::sqrt(l2);
  const double along = (l2 + dp2 - dq2) / (2. * l);
  const double across = std::sqrt((std::max)(0., dp2 - along * along));
  const double nx = -uy / l, ny = ux / l; // left normal
  const double s = left ? across : -across;
  return Point_2d{P.x + along * ux / l + s * nx, P.y + along * uy / l + s * ny};
}

/// Lays out a, b, c (and d) from their 3D points.
inline void unfold_core(Butterfly& w, const std::array<double, 3>& a, const std::array<double, 3>& b,
                        const std::array<double, 3>& c, const std::array<double, 3>* d)
{
  w.L = std::sqrt(squared_distance_3d(a, b));
  const Point_2d A{0., 0.}, B{w.L, 0.};
  w.c = lay_out_triangle(A, B, squared_distance_3d(a, c), squared_distance_3d(b, c), true);
  w.has_d = (d != nullptr);
  if(d)
    w.d = lay_out_triangle(A, B, squared_distance_3d(a, *d), squared_distance_3d(b, *d), false);
}

/// The four wings w1..w4 of the butterfly (the figure above): the end of e that the wing edge
/// joins to an apex, and that apex.
struct Wing
{
  bool end_is_a;  ///< the wing's end on e is a (else b)
  bool apex_is_c; ///< the wing's apex is c (else d)
};
constexpr std::array<Wing, 4> wings{{{true, true}, {false, true}, {false, false}, {true, false}}};

/// The butterfly of the edge of `h` (a = source, b = target, c the apex of the face of `h`, d that
/// of the opposite face if any), unfolded from the double coordinates `xyz(v)`. The ring distance
/// of wing i is set where `on_input_edge_from(apex, end)`: its apex is a split vertex on an input
/// edge that has the wing's end as an end point.
template <class TriangleMesh, class Xyz, class OnInputEdgeFrom>
Butterfly unfold_butterfly(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm,
                           const Xyz& xyz, const OnInputEdgeFrom& on_input_edge_from)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  const halfedge_descriptor ho = opposite(h, tm);
  const bool has_d = !is_border(ho, tm);
  const vertex_descriptor va = source(h, tm), vb = target(h, tm), vc = target(next(h, tm), tm);
  const vertex_descriptor vd = has_d ? target(next(ho, tm), tm) : vc;
  const auto a = xyz(va), b = xyz(vb), c = xyz(vc);
  std::array<double, 3> d{};
  if(has_d)
    d = xyz(vd);
  Butterfly w;
  unfold_core(w, a, b, c, has_d ? &d : nullptr);
  const Point_2d A{0., 0.}, B{w.L, 0.};
  // the wing edges, in the order of `wings`: (a, c), (c, b), (b, d), (d, a)
  const std::array<halfedge_descriptor, 4> wing_edge{{prev(h, tm), next(h, tm), prev(ho, tm), next(ho, tm)}};
  for(std::size_t i = 0; i < (has_d ? 4u : 2u); ++i) {
    const Wing& wing = wings[i];
    const vertex_descriptor end = wing.end_is_a ? va : vb, apex = wing.apex_is_c ? vc : vd;
    const Point_2d &P = wing.end_is_a ? A : B, &inner = wing.end_is_a ? B : A, &Q = wing.apex_is_c ? w.c : w.d;
    if(on_input_edge_from(apex, end)) {
      const double r = wing.end_is_a ? std::sqrt(Q.x * Q.x + Q.y * Q.y)
                                     : std::sqrt((w.L - Q.x) * (w.L - Q.x) + Q.y * Q.y);
      w.ring[i] = wing.end_is_a ? r : w.L - r;
    }
    const halfedge_descriptor go = opposite(wing_edge[i], tm);
    if(is_border(go, tm)) {
      w.wing[i] = Wing_kind::BOUNDARY;
      continue;
    }
    // A wing inside a planar region is counted too: although a flip could repair it, the flip
    // reshapes the region around s (measured: the user manual, section "Measurements behind the
    // design choices").
    w.wing[i] = Wing_kind::INTERIOR;
    // the wing edge runs between the 3D points of P and Q (in either direction)
    const auto x = xyz(target(next(go, tm), tm));
    const double cross = (Q.x - P.x) * (inner.y - P.y) - (Q.y - P.y) * (inner.x - P.x);
    w.x[i] = lay_out_triangle(P, Q, squared_distance_3d(x, xyz(end)), squared_distance_3d(x, xyz(apex)), cross < 0.);
  }
  return w;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_BUTTERFLY_H
