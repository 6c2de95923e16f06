// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The coordinates of a point in double precision, for the heuristics that only propose (split
// parameters, unfoldings, lengths, quadric errors); every decision is taken by exact predicates.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_DOUBLE_COORDINATES_H
#define CGAL_DELAUNAY_MESH_INTERNAL_DOUBLE_COORDINATES_H

#include <CGAL/Delaunay_mesh/internal/kernel_requirements.h>

#include <CGAL/number_utils.h>

#include <array>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// (x, y, z) of `p`, each the double nearest to the coordinate (`CGAL::to_double()`).
template <class Point_3>
std::array<double, 3> double_coordinates(const Point_3& p)
{
  if constexpr(Has_interval_approximation<Point_3>::value)
    if(holds_doubles(p)) // a lazy exact point holding doubles: those, without a lazy number per coordinate
      return held_doubles(p);
  return {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
}

/// |pq|^2 in double precision.
inline double squared_distance_3d(const std::array<double, 3>& p, const std::array<double, 3>& q)
{
  const double dx = p[0] - q[0], dy = p[1] - q[1], dz = p[2] - q[2];
  return dx * dx + dy * dy + dz * dz;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_DOUBLE_COORDINATES_H
