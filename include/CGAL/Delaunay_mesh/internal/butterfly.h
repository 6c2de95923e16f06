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

#include <CGAL/number_utils.h>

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

inline double squared_distance_3d(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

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

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_BUTTERFLY_H
