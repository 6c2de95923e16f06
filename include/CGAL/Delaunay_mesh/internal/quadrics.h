// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Garland-Heckbert plane quadrics (Liu et al. 2015, Section 5.3): Q_v sums the squared-distance
// quadrics of the planes of v's faces, so that v'^T Q_v v' measures how far v' is from them.
// The error only ranks removals; no decision about the Delaunay property depends on it.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_QUADRICS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_QUADRICS_H

#include <array>
#include <cmath>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// A symmetric 4x4 matrix stored as its upper triangle.
class Quadric
{
public:
  Quadric() { q_.fill(0.); }

  /// The quadric of the plane of the triangle (p, q, r); zero for a degenerate triangle.
  static Quadric of_triangle(const std::array<double, 3>& p, const std::array<double, 3>& q,
                             const std::array<double, 3>& r)
  {
    const double ux = q[0] - p[0], uy = q[1] - p[1], uz = q[2] - p[2];
    const double vx = r[0] - p[0], vy = r[1] - p[1], vz = r[2] - p[2];
    double a = uy * vz - uz * vy, b = uz * vx - ux * vz, c = ux * vy - uy * vx;
    const double n = std::sqrt(a * a + b * b + c * c);
    Quadric Q;
    if(!(n > 0.))
      return Q;
    a /= n; b /= n; c /= n;
    const double d = -(a * p[0] + b * p[1] + c * p[2]);
    const double v[4] = {a, b, c, d};
    int k = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i; j < 4; ++j)
        Q.q_[k++] = v[i] * v[j];
    return Q;
  }

  Quadric& operator+=(const Quadric& o)
  {
    for(int k = 0; k < 10; ++k)
      q_[k] += o.q_[k];
    return *this;
  }
  friend Quadric operator+(Quadric a, const Quadric& b) { return a += b; }

  /// x^T Q x for the homogeneous point (x, 1).
  double error(const std::array<double, 3>& x) const
  {
    const double v[4] = {x[0], x[1], x[2], 1.};
    double e = 0.;
    int k = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i; j < 4; ++j, ++k)
        e += (i == j ? 1. : 2.) * q_[k] * v[i] * v[j];
    return (std::max)(e, 0.);
  }

private:
  std::array<double, 10> q_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_QUADRICS_H
