// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The exact Delaunay predicates, written once over a kernel `K` and wrapped in CGAL's
// `Filtered_predicate` (interval arithmetic first, exact fallback) for kernels that filter.
//
//            r                     For the edge pq with apices r and s:
//           / \                       cot(alpha) = d_r / n_r,  d_r = (p-r).(q-r),
//          /   \                                               n_r = |(p-r) x (q-r)|
//         / alpha\                 so  sign(cot alpha + cot beta) = sign(d_r n_s + d_s n_r),
//        p ------- q               decided without square roots by comparing d_r^2 n_s^2 with
//         \ beta  /                d_s^2 n_r^2 when d_r and d_s have opposite signs.
//          \     /
//           \   /
//             s

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_PREDICATES_H
#define CGAL_DELAUNAY_MESH_INTERNAL_PREDICATES_H

#include <CGAL/Filtered_predicate.h>
#include <CGAL/enum.h>
#include <CGAL/number_utils.h>

#include <cmath>
#include <type_traits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Sign of the cotangent of the angle at `r` in the triangle (p, q, r): POSITIVE iff the angle is
/// acute, ZERO iff it is right.
template <class K>
struct Cotangent_sign_3_impl
{
  typedef CGAL::Sign result_type;
  typedef typename K::Point_3 Point_3;

  result_type operator()(const Point_3& p, const Point_3& q, const Point_3& r) const
  {
    return CGAL::sign((p.x() - r.x()) * (q.x() - r.x()) + (p.y() - r.y()) * (q.y() - r.y()) +
                      (p.z() - r.z()) * (q.z() - r.z()));
  }
};

/// Sign of cot(alpha) + cot(beta), alpha the angle at `r` in (p, q, r), beta the angle at `s` in
/// (q, p, s). NEGATIVE iff alpha + beta > pi (the edge pq is not locally Delaunay).
/// A degenerate triangle (zero cross product) counts as an infinite cotangent of the sign of its
/// dot product.
template <class K>
struct Cotangent_sum_sign_3_impl
{
  typedef CGAL::Sign result_type;
  typedef typename K::Point_3 Point_3;
  typedef typename K::FT FT;

  static void dot_and_squared_cross(const Point_3& p, const Point_3& q, const Point_3& r, FT& d, FT& n2)
  {
    const FT ux = p.x() - r.x(), uy = p.y() - r.y(), uz = p.z() - r.z();
    const FT vx = q.x() - r.x(), vy = q.y() - r.y(), vz = q.z() - r.z();
    d = ux * vx + uy * vy + uz * vz;
    const FT cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    n2 = cx * cx + cy * cy + cz * cz;
  }

  result_type operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    FT dr, nr2, ds, ns2;
    dot_and_squared_cross(p, q, r, dr, nr2);
    dot_and_squared_cross(p, q, s, ds, ns2);
    const CGAL::Sign sr = CGAL::sign(dr), ss = CGAL::sign(ds);
    const bool r_degenerate = CGAL::is_zero(nr2), s_degenerate = CGAL::is_zero(ns2);
    if(r_degenerate || s_degenerate) {
      if(r_degenerate && s_degenerate)
        return (sr == ss) ? sr : (sr == CGAL::ZERO ? ss : (ss == CGAL::ZERO ? sr : CGAL::ZERO));
      return r_degenerate ? (sr != CGAL::ZERO ? sr : ss) : (ss != CGAL::ZERO ? ss : sr);
    }
    if(sr == ss)
      return sr;
    if(sr == CGAL::ZERO)
      return ss;
    if(ss == CGAL::ZERO)
      return sr;
    // Opposite signs: sign(dr ns + ds nr) is the sign of the term with the larger magnitude.
    const CGAL::Comparison_result c = CGAL::compare(dr * dr * ns2, ds * ds * nr2);
    if(c == CGAL::EQUAL)
      return CGAL::ZERO;
    return (c == CGAL::LARGER) ? sr : ss;
  }
};

/// Orientation of the triangle (a, b, c) seen along the normal (q1 - q0) x (q2 - q0) of a
/// reference triangle: the sign of det(b - a, c - a, (q1 - q0) x (q2 - q0)). Unlike
/// `Coplanar_orientation_3`, it picks no projection, so it stays meaningful for points that are
/// coplanar only up to the rounding of constructed coordinates.
template <class K>
struct Orientation_along_normal_3_impl
{
  typedef CGAL::Sign result_type;
  typedef typename K::Point_3 Point_3;
  typedef typename K::FT FT;

  result_type operator()(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& q0,
                         const Point_3& q1, const Point_3& q2) const
  {
    const FT ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
    const FT vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
    const FT sx = q1.x() - q0.x(), sy = q1.y() - q0.y(), sz = q1.z() - q0.z();
    const FT tx = q2.x() - q0.x(), ty = q2.y() - q0.y(), tz = q2.z() - q0.z();
    const FT nx = sy * tz - sz * ty, ny = sz * tx - sx * tz, nz = sx * ty - sy * tx;
    return CGAL::sign((uy * vz - uz * vy) * nx + (uz * vx - ux * vz) * ny + (ux * vy - uy * vx) * nz);
  }
};

/// Sign of the dot product of the normals (x - v) x (y - v) and (x - w) x (y - w): whether moving
/// the corner v of the triangle (v, x, y) to w keeps its orientation (POSITIVE), degenerates it or
/// folds it over.
template <class K>
struct Normal_agreement_3_impl
{
  typedef CGAL::Sign result_type;
  typedef typename K::Point_3 Point_3;
  typedef typename K::FT FT;

  result_type operator()(const Point_3& v, const Point_3& w, const Point_3& x, const Point_3& y) const
  {
    const FT ax = x.x() - v.x(), ay = x.y() - v.y(), az = x.z() - v.z();
    const FT bx = y.x() - v.x(), by = y.y() - v.y(), bz = y.z() - v.z();
    const FT cx = x.x() - w.x(), cy = x.y() - w.y(), cz = x.z() - w.z();
    const FT dx = y.x() - w.x(), dy = y.y() - w.y(), dz = y.z() - w.z();
    const FT n1x = ay * bz - az * by, n1y = az * bx - ax * bz, n1z = ax * by - ay * bx;
    const FT n2x = cy * dz - cz * dy, n2y = cz * dx - cx * dz, n2z = cx * dy - cy * dx;
    return CGAL::sign(n1x * n2x + n1y * n2y + n1z * n2z);
  }
};

/// A static filter for `Normal_agreement_3` on double coordinates (same scheme as below): the dot
/// product of two cross products of rounded differences, certified against the same expression on
/// absolute values.
inline bool static_normal_agreement(const double* v, const double* w, const double* x, const double* y,
                                    CGAL::Sign& result)
{
  const double ax = x[0] - v[0], ay = x[1] - v[1], az = x[2] - v[2];
  const double bx = y[0] - v[0], by = y[1] - v[1], bz = y[2] - v[2];
  const double cx = x[0] - w[0], cy = x[1] - w[1], cz = x[2] - w[2];
  const double dx = y[0] - w[0], dy = y[1] - w[1], dz = y[2] - w[2];
  const double n1x = ay * bz - az * by, n1y = az * bx - ax * bz, n1z = ax * by - ay * bx;
  const double n2x = cy * dz - cz * dy, n2y = cz * dx - cx * dz, n2z = cx * dy - cy * dx;
  const double m1x = std::abs(ay * bz) + std::abs(az * by), m1y = std::abs(az * bx) + std::abs(ax * bz),
               m1z = std::abs(ax * by) + std::abs(ay * bx);
  const double m2x = std::abs(cy * dz) + std::abs(cz * dy), m2y = std::abs(cz * dx) + std::abs(cx * dz),
               m2z = std::abs(cx * dy) + std::abs(cy * dx);
  const double dot = n1x * n2x + n1y * n2y + n1z * n2z;
  const double bound = m1x * m2x + m1y * m2y + m1z * m2z;
  if(!(bound > 1e-120 && bound < 1e120))
    return false;
  if(dot > 1e-12 * bound) { result = CGAL::POSITIVE; return true; }
  if(dot < -1e-12 * bound) { result = CGAL::NEGATIVE; return true; }
  return false;
}

/// A static floating-point filter for `Cotangent_sum_sign_3` on kernels with `double` coordinates:
/// the expression is evaluated in double precision together with the same expression on absolute
/// values, which bounds its rounding error (each quantity below carries a relative error of at most
/// gamma_k = k u / (1 - k u), u = 2^-53, with k <= 20 here, relative to its absolute-value version;
/// the bounds used are 50 times larger). When a sign is not certain, or magnitudes leave the safe
/// range, returns false and the caller falls back to the dynamic filter.
inline bool static_cotangent_sum_sign(const double* p, const double* q, const double* r, const double* s,
                                      CGAL::Sign& result)
{
  // The dot products first: where both signs are certain and equal, so is the sign of the sum,
  // degenerate triangles included (see Cotangent_sum_sign_3_impl), and the cross products, the
  // larger part of the work, are not needed. That is the most frequent case (two acute angles).
  struct Dot { double ux, uy, uz, vx, vy, vz, d, d_abs; };
  const auto dot = [](const double* a, const double* b, const double* o) {
    Dot t;
    t.ux = a[0] - o[0]; t.uy = a[1] - o[1]; t.uz = a[2] - o[2];
    t.vx = b[0] - o[0]; t.vy = b[1] - o[1]; t.vz = b[2] - o[2];
    t.d = t.ux * t.vx + t.uy * t.vy + t.uz * t.vz;
    t.d_abs = std::abs(t.ux * t.vx) + std::abs(t.uy * t.vy) + std::abs(t.uz * t.vz);
    return t;
  };
  const Dot tr = dot(p, q, r), ts = dot(p, q, s);
  for(const double m : {tr.d_abs, ts.d_abs})
    if(!(m > 1e-120 && m < 1e120))
      return false;
  const double eps_d = 1e-14, eps_n = 1e-13, eps_c = 1e-12;
  const auto certain_sign = [eps_d](const Dot& t, CGAL::Sign& sg) {
    if(t.d > eps_d * t.d_abs) { sg = CGAL::POSITIVE; return true; }
    if(t.d < -eps_d * t.d_abs) { sg = CGAL::NEGATIVE; return true; }
    return false;
  };
  CGAL::Sign sr, ss;
  if(!certain_sign(tr, sr) || !certain_sign(ts, ss))
    return false;
  if(sr == ss) {
    result = sr;
    return true;
  }
  // Opposite signs: the squared cross products decide which term is larger.
  struct Cross { double n2, n2_abs; };
  const auto cross = [](const Dot& t) {
    const double cx = t.uy * t.vz - t.uz * t.vy, cy = t.uz * t.vx - t.ux * t.vz, cz = t.ux * t.vy - t.uy * t.vx;
    const double ax = std::abs(t.uy * t.vz) + std::abs(t.uz * t.vy), ay = std::abs(t.uz * t.vx) + std::abs(t.ux * t.vz),
                 az = std::abs(t.ux * t.vy) + std::abs(t.uy * t.vx);
    return Cross{cx * cx + cy * cy + cz * cz, ax * ax + ay * ay + az * az};
  };
  const Cross cr = cross(tr), cs = cross(ts);
  for(const double m : {cr.n2_abs, cs.n2_abs})
    if(!(m > 1e-120 && m < 1e120))
      return false;
  if(!(cr.n2 > eps_n * cr.n2_abs) || !(cs.n2 > eps_n * cs.n2_abs))
    return false; // a (nearly) degenerate triangle: let the exact path decide
  const double A = tr.d * tr.d * cs.n2, B = ts.d * ts.d * cr.n2;
  const double bound = eps_c * (tr.d_abs * tr.d_abs * cs.n2_abs + ts.d_abs * ts.d_abs * cr.n2_abs);
  if(A - B > bound) { result = sr; return true; }
  if(B - A > bound) { result = ss; return true; }
  return false;
}

/// Selects the filtered version of `Pred` for kernels with filtered predicates (Epick, Epeck).
template <class K, template <class> class Pred, bool filtered = K::Has_filtered_predicates>
struct Filtered_if_possible : public Pred<K>
{
  using Pred<K>::operator();
};

template <class K, template <class> class Pred>
struct Filtered_if_possible<K, Pred, true>
  : public CGAL::Filtered_predicate<Pred<typename K::Exact_kernel>, Pred<typename K::Approximate_kernel>,
                                    typename K::C2E, typename K::C2F>
{
  typedef CGAL::Filtered_predicate<Pred<typename K::Exact_kernel>, Pred<typename K::Approximate_kernel>,
                                   typename K::C2E, typename K::C2F>
      Base;
  using Base::operator();
};

/// `Cotangent_sum_sign_3`: a static filter first where coordinates are doubles, then the dynamic
/// filter (interval arithmetic), then exact arithmetic.
template <class K, bool double_coordinates = std::is_same<typename K::FT, double>::value>
struct Cotangent_sum_sign_3 : public Filtered_if_possible<K, Cotangent_sum_sign_3_impl>
{
  typedef Filtered_if_possible<K, Cotangent_sum_sign_3_impl> Base;
  using Base::operator();
};

template <class K>
struct Cotangent_sum_sign_3<K, true> : public Filtered_if_possible<K, Cotangent_sum_sign_3_impl>
{
  typedef Filtered_if_possible<K, Cotangent_sum_sign_3_impl> Base;
  typedef CGAL::Sign result_type;
  typedef typename K::Point_3 Point_3;

  result_type operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    const double P[3] = {p.x(), p.y(), p.z()}, Q[3] = {q.x(), q.y(), q.z()}, R[3] = {r.x(), r.y(), r.z()},
                 S[3] = {s.x(), s.y(), s.z()};
    CGAL::Sign result;
    if(static_cotangent_sum_sign(P, Q, R, S, result))
      return result;
    return Base::operator()(p, q, r, s);
  }
};

/// `Normal_agreement_3`: a static filter first where coordinates are doubles.
template <class K, bool double_coordinates = std::is_same<typename K::FT, double>::value>
struct Normal_agreement_3 : public Filtered_if_possible<K, Normal_agreement_3_impl>
{
  typedef Filtered_if_possible<K, Normal_agreement_3_impl> Base;
  using Base::operator();
};

template <class K>
struct Normal_agreement_3<K, true> : public Filtered_if_possible<K, Normal_agreement_3_impl>
{
  typedef Filtered_if_possible<K, Normal_agreement_3_impl> Base;
  typedef CGAL::Sign result_type;
  typedef typename K::Point_3 Point_3;

  result_type operator()(const Point_3& v, const Point_3& w, const Point_3& x, const Point_3& y) const
  {
    const double V[3] = {v.x(), v.y(), v.z()}, W[3] = {w.x(), w.y(), w.z()}, X[3] = {x.x(), x.y(), x.z()},
                 Y[3] = {y.x(), y.y(), y.z()};
    CGAL::Sign result;
    if(static_normal_agreement(V, W, X, Y, result))
      return result;
    return Base::operator()(v, w, x, y);
  }
};

/// Whether the triangles (p, q, r) and (q, p, s) are folded at their common edge pq: their dihedral
/// angle is below 30 degrees (they lie nearly back to back; their normals are more than 150 degrees
/// apart). With the normals n_r = (q - p) x (r - p) and n_s = (q - p) x (s - p) of the two
/// half-planes, cos(dihedral) = n_r . n_s / (|n_r| |n_s|), so the test is
/// 4 (n_r . n_s)^2 > 3 |n_r|^2 |n_s|^2 and n_r . n_s > 0, in this order: the first comparison is far
/// from equality for right angles (where the sign of n_r . n_s is not, after a rotation), so a
/// filter decides it. Degenerate triangles are never folded.
template <class K>
struct Is_folded_3_impl
{
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  typedef typename K::FT FT;

  result_type operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    const FT ex = q.x() - p.x(), ey = q.y() - p.y(), ez = q.z() - p.z();
    const FT ax = r.x() - p.x(), ay = r.y() - p.y(), az = r.z() - p.z();
    const FT bx = s.x() - p.x(), by = s.y() - p.y(), bz = s.z() - p.z();
    const FT rx = ey * az - ez * ay, ry = ez * ax - ex * az, rz = ex * ay - ey * ax;
    const FT sx = ey * bz - ez * by, sy = ez * bx - ex * bz, sz = ex * by - ey * bx;
    const FT d = rx * sx + ry * sy + rz * sz;
    const FT lr = rx * rx + ry * ry + rz * rz, ls = sx * sx + sy * sy + sz * sz;
    if(CGAL::compare(4 * d * d, 3 * lr * ls) != CGAL::LARGER)
      return false;
    return CGAL::is_positive(d);
  }
};

/// `Is_folded_3`: where coordinates are doubles, the static filter of `Normal_agreement_3` first
/// settles the usual case, a dihedral angle certainly above 90 degrees; then the filtered predicate.
template <class K, bool double_coordinates = std::is_same<typename K::FT, double>::value>
struct Is_folded_3 : public Filtered_if_possible<K, Is_folded_3_impl>
{
  typedef Filtered_if_possible<K, Is_folded_3_impl> Base;
  using Base::operator();
};

template <class K>
struct Is_folded_3<K, true> : public Filtered_if_possible<K, Is_folded_3_impl>
{
  typedef Filtered_if_possible<K, Is_folded_3_impl> Base;
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;

  result_type operator()(const Point_3& p, const Point_3& q, const Point_3& r, const Point_3& s) const
  {
    const double P[3] = {p.x(), p.y(), p.z()}, Q[3] = {q.x(), q.y(), q.z()}, R[3] = {r.x(), r.y(), r.z()},
                 S[3] = {s.x(), s.y(), s.z()};
    CGAL::Sign dot; // of ((p - r) x (q - r)) . ((p - s) x (q - s)) = n_r . n_s
    if(static_normal_agreement(R, S, P, Q, dot) && dot == CGAL::NEGATIVE)
      return false;
    return Base::operator()(p, q, r, s);
  }
};

/// Whether the normals of the triangles (a, b, c) and (d, e, f) make an angle of at most
/// acos(`cosine`): with n1 = (b - a) x (c - a) and n2 = (e - d) x (f - d),
/// n1 . n2 >= 0 and (n1 . n2)^2 >= cosine^2 |n1|^2 |n2|^2, squared quantities compared exactly (no
/// square root; `cosine` in (0, 1] enters as the number it is). A zero normal never qualifies.
/// `Filtered_predicate` constructs it from the cosine, converted exactly to each number type.
template <class K>
struct Normals_within_angle_3_impl
{
  typedef bool result_type;
  typedef typename K::Point_3 Point_3;
  typedef typename K::FT FT;

  Normals_within_angle_3_impl(const FT& cosine = FT(1)) : cosine_(cosine) {}

  result_type operator()(const Point_3& a, const Point_3& b, const Point_3& c, const Point_3& d,
                         const Point_3& e, const Point_3& f) const
  {
    const FT ux = b.x() - a.x(), uy = b.y() - a.y(), uz = b.z() - a.z();
    const FT vx = c.x() - a.x(), vy = c.y() - a.y(), vz = c.z() - a.z();
    const FT wx = e.x() - d.x(), wy = e.y() - d.y(), wz = e.z() - d.z();
    const FT xx = f.x() - d.x(), xy = f.y() - d.y(), xz = f.z() - d.z();
    const FT n1x = uy * vz - uz * vy, n1y = uz * vx - ux * vz, n1z = ux * vy - uy * vx;
    const FT n2x = wy * xz - wz * xy, n2y = wz * xx - wx * xz, n2z = wx * xy - wy * xx;
    const FT dot = n1x * n2x + n1y * n2y + n1z * n2z;
    if(CGAL::is_negative(dot))
      return false;
    const FT l1 = n1x * n1x + n1y * n1y + n1z * n1z, l2 = n2x * n2x + n2y * n2y + n2z * n2z;
    if(CGAL::is_zero(l1) || CGAL::is_zero(l2))
      return false;
    return CGAL::compare(dot * dot, cosine_ * cosine_ * l1 * l2) != CGAL::SMALLER;
  }

private:
  FT cosine_;
};

/// `Normals_within_angle_3`: the filtered predicate, built from the cosine of the angle.
template <class K, bool filtered = K::Has_filtered_predicates>
struct Normals_within_angle_3 : public Normals_within_angle_3_impl<K>
{
  explicit Normals_within_angle_3(double cosine = 1.) : Normals_within_angle_3_impl<K>(typename K::FT(cosine)) {}
};

template <class K>
struct Normals_within_angle_3<K, true>
  : public CGAL::Filtered_predicate<Normals_within_angle_3_impl<typename K::Exact_kernel>,
                                    Normals_within_angle_3_impl<typename K::Approximate_kernel>, typename K::C2E,
                                    typename K::C2F>
{
  typedef CGAL::Filtered_predicate<Normals_within_angle_3_impl<typename K::Exact_kernel>,
                                   Normals_within_angle_3_impl<typename K::Approximate_kernel>, typename K::C2E,
                                   typename K::C2F>
      Base;
  explicit Normals_within_angle_3(double cosine = 1.) : Base(cosine) {}
  using Base::operator();
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_PREDICATES_H
