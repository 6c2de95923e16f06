// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Garland-Heckbert plane quadrics (Liu et al. 2015, Section 5.3): Q_v sums the squared-distance
// quadrics of the planes of v's faces (and of the boundary planes of its boundary edges), so that
// v'^T Q_v v' measures how far v' is from them.
// The error only ranks removals; no decision about the Delaunay property depends on it.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_QUADRICS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_QUADRICS_H

#include <algorithm>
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
    return of_plane(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx, p, 1.);
  }

  /// The quadric of the plane through the boundary edge (p, q) of the triangle (p, q, r) that is
  /// perpendicular to the triangle, times `weight`: the boundary constraint of Garland and
  /// Heckbert (1997), which makes moving a boundary vertex off its boundary line cost as moving
  /// it off the surface does; zero for a degenerate triangle.
  static Quadric of_boundary_edge(const std::array<double, 3>& p, const std::array<double, 3>& q,
                                  const std::array<double, 3>& r, double weight)
  {
    const double e[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double f[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    const double n[3] = {e[1] * f[2] - e[2] * f[1], e[2] * f[0] - e[0] * f[2], e[0] * f[1] - e[1] * f[0]};
    return of_plane(e[1] * n[2] - e[2] * n[1], e[2] * n[0] - e[0] * n[2], e[0] * n[1] - e[1] * n[0], p, weight);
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

  /// The point x minimizing x^T Q x, if the 3x3 system A x = -b is well conditioned: its
  /// determinant is at least 1e-8 times the product of the norms of A's rows (so a quadric of one
  /// or two planes, or of nearly parallel ones, has no optimum: its minima form a plane or a line).
  bool optimum(std::array<double, 3>& x) const
  {
    const double a00 = q_[0], a01 = q_[1], a02 = q_[2], a11 = q_[4], a12 = q_[5], a22 = q_[7];
    const double b0 = -q_[3], b1 = -q_[6], b2 = -q_[8];
    const double c00 = a11 * a22 - a12 * a12, c01 = a02 * a12 - a01 * a22, c02 = a01 * a12 - a02 * a11;
    const double det = a00 * c00 + a01 * c01 + a02 * c02;
    const double r0 = std::sqrt(a00 * a00 + a01 * a01 + a02 * a02);
    const double r1 = std::sqrt(a01 * a01 + a11 * a11 + a12 * a12);
    const double r2 = std::sqrt(a02 * a02 + a12 * a12 + a22 * a22);
    if(!(std::abs(det) > 1e-8 * r0 * r1 * r2))
      return false;
    const double c11 = a00 * a22 - a02 * a02, c12 = a01 * a02 - a00 * a12, c22 = a00 * a11 - a01 * a01;
    x[0] = (c00 * b0 + c01 * b1 + c02 * b2) / det;
    x[1] = (c01 * b0 + c11 * b1 + c12 * b2) / det;
    x[2] = (c02 * b0 + c12 * b1 + c22 * b2) / det;
    return std::isfinite(x[0]) && std::isfinite(x[1]) && std::isfinite(x[2]);
  }

  /// The parameter t in [0, 1] of the point p + t (q - p) of least error (0.5 when the error is
  /// constant along the segment).
  double segment_optimum(const std::array<double, 3>& p, const std::array<double, 3>& q) const
  {
    // e(t) = e(p) + 2 t d^T (A p + b) + t^2 d^T A d, with d = q - p
    const double d[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]};
    const double A[3][3] = {{q_[0], q_[1], q_[2]}, {q_[1], q_[4], q_[5]}, {q_[2], q_[5], q_[7]}};
    const double b[3] = {q_[3], q_[6], q_[8]};
    double dAd = 0., g = 0.;
    for(int i = 0; i < 3; ++i) {
      double Ad = 0., Ap = 0.;
      for(int j = 0; j < 3; ++j) {
        Ad += A[i][j] * d[j];
        Ap += A[i][j] * p[j];
      }
      dAd += d[i] * Ad;
      g += d[i] * (Ap + b[i]);
    }
    if(!(dAd > 1e-300))
      return 0.5;
    return (std::min)(1., (std::max)(0., -g / dAd));
  }

private:
  /// `weight` times the quadric of the plane through `p` with normal (a, b, c) (normalized here);
  /// zero for a zero normal.
  static Quadric of_plane(double a, double b, double c, const std::array<double, 3>& p, double weight)
  {
    Quadric Q;
    const double n = std::sqrt(a * a + b * b + c * c);
    if(!(n > 0.))
      return Q;
    a /= n;
    b /= n;
    c /= n;
    const double v[4] = {a, b, c, -(a * p[0] + b * p[1] + c * p[2])};
    int k = 0;
    for(int i = 0; i < 4; ++i)
      for(int j = i; j < 4; ++j)
        Q.q_[k++] = weight * v[i] * v[j];
    return Q;
  }

  std::array<double, 10> q_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_QUADRICS_H
