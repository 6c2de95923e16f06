// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Where a split point is stored, and how far that is from the exact point it stands for.
//
// A vertex inserted on the input edge (a, b) at parameter t stands for the exact point
// x = a + t (b - a) of the input surface. What the mesh stores is
//   - x itself with an exact-constructions kernel (Epeck): deviation 0;
//   - x rounded to the nearest double, coordinate by coordinate, with `round_split_points(true)`:
//     |p_i - x_i| <= ulp(p_i) / 2;
//   - fl(a_i + fl(t fl(b_i - a_i))) with a kernel that constructs in double (Epick):
//     |p_i - x_i| <= 5 u max(|a_i|, |b_i|), u = 2^-53 (the three roundings of the expression).
// `Split_point_deviation` measures |p - x| from the double coordinates of p, a, b and t with
// error-free transformations (TwoSum, TwoProduct), so that the measure is accurate to a relative
// 2^-50 or so even when |p - x| is a fraction of an ulp of the coordinates: it reports, and the
// refinement checks, the bounds above on every new vertex.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_ROUNDING_H
#define CGAL_DELAUNAY_MESH_INTERNAL_ROUNDING_H

#include <CGAL/Exact_rational.h>
#include <CGAL/number_utils.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The double nearest to `x` (ties to even), for any number type `FT` whose `to_interval()`
/// contains `x` and whose comparisons with doubles are exact (`Lazy_exact_nt`, `Gmpq`,
/// `boost::multiprecision` rationals, `Interval_nt` only when the interval is a point).
template <class FT>
double nearest_double(const FT& x)
{
  const std::pair<double, double> range = CGAL::to_interval(x);
  double lo = range.first, hi = range.second;
  if(lo == hi)
    return lo;
  // Narrow [lo, hi] to two consecutive doubles by exact comparisons (with a lazy number the first
  // one computes the exact value; the later ones are then decided by its tight interval).
  for(;;) {
    const double mid = lo * 0.5 + hi * 0.5;
    if(!(mid > lo && mid < hi))
      break;
    const CGAL::Comparison_result c = CGAL::compare(x, FT(mid));
    if(c == CGAL::EQUAL)
      return mid;
    (c == CGAL::SMALLER ? hi : lo) = mid;
  }
  if(CGAL::compare(x, FT(lo)) == CGAL::EQUAL)
    return lo;
  if(CGAL::compare(x, FT(hi)) == CGAL::EQUAL)
    return hi;
  // lo < x < hi, consecutive doubles: compare 2x with lo + hi (exact in FT).
  const CGAL::Comparison_result c = CGAL::compare(FT(2) * x, FT(lo) + FT(hi));
  if(c == CGAL::SMALLER)
    return lo;
  if(c == CGAL::LARGER)
    return hi;
  int e = 0;
  const double m = std::frexp(lo, &e) * std::ldexp(1., std::numeric_limits<double>::digits);
  return std::fmod(m, 2.) == 0. ? lo : hi; // ties to the even significand
}

/// s + err == a + b exactly (Knuth's TwoSum).
inline void two_sum(double a, double b, double& s, double& err)
{
  s = a + b;
  const double bb = s - a;
  err = (a - (s - bb)) + (b - bb);
}

/// p + err == a * b exactly (unless the product underflows).
inline void two_product(double a, double b, double& p, double& err)
{
  p = a * b;
  err = std::fma(a, b, -p);
}

/// The double nearest to x = a + t (b - a) in `r`, where error-free transformations decide it:
/// x = r0 + s_err + m_err + n + n_err exactly (b - a = d + d_err, t d = m + m_err,
/// t d_err = n + n_err, a + m = r0 + s_err); the four small terms are summed in double, within
/// 4 u times the sum of their magnitudes, and TwoSum of r0 and that sum gives r and x - r up to
/// that error. r is the nearest double if that distance, widened by the error, stays below half
/// the smaller gap from r to its neighbours; if it is certainly more than half the gap on its
/// side, the neighbour there is tried in the same way. False (nothing decided) near a tie and for
/// magnitudes where a product could underflow or overflow; the caller then rounds exactly.
inline bool nearest_double_on_segment_by_doubles(double a, double b, double t, double& r)
{
  const double big = 1e280, small = 1e-280;
  for(const double v : {a, b, t})
    if(!(std::abs(v) < big) || (v != 0. && std::abs(v) < small))
      return false;
  double d, d_err, m, m_err, n, n_err, r0, s_err;
  two_sum(b, -a, d, d_err);
  two_product(t, d, m, m_err);
  two_product(t, d_err, n, n_err);
  two_sum(a, m, r0, s_err);
  for(const double v : {d_err, m_err, n, n_err, s_err})
    if(v != 0. && !(std::abs(v) > small))
      return false; // a product or a sum near the subnormals: not exact for sure
  if(s_err == 0. && m_err == 0. && n == 0. && n_err == 0.) {
    r = r0;
    return std::abs(r) > small && std::abs(r) < big; // x == r0
  }
  // x = r0 + rest exactly, rest being the small terms, summed in double within err; then
  // r + delta = r0 + (their sum) exactly, so x - r = delta up to err
  const double u = std::ldexp(1., -std::numeric_limits<double>::digits);
  const double rest = ((s_err + m_err) + n) + n_err;
  // (plus what a product rounded in the subnormals could have lost, a few denorm_min at most)
  double err = 4. * u * (std::abs(s_err) + std::abs(m_err) + std::abs(n) + std::abs(n_err)) +
               8. * std::numeric_limits<double>::denorm_min();
  double delta;
  two_sum(r0, rest, r, delta);
  if(!(std::abs(r) > small && std::abs(r) < big))
    return false;
  const double inf = std::numeric_limits<double>::infinity();
  for(int step = 0; step < 3; ++step) {
    // half the smaller of the two gaps around r (they differ at a power of two): x may lie on
    // either side of r when |delta| <= err
    const double up = std::nextafter(r, inf), down = std::nextafter(r, -inf);
    const double half_gap = 0.5 * (std::min)(up - r, r - down);
    if(std::abs(delta) + err < half_gap)
      return true;
    if(!(std::abs(delta) - err > 0.5 * (delta > 0. ? up - r : r - down)))
      return false; // near a tie: undecided
    // x is nearer to the neighbour on the side of delta: move there (the gap is a double, and
    // delta - gap is rounded once more)
    const double next = delta > 0. ? up : down;
    delta -= next - r;
    err += 2. * u * std::abs(delta);
    r = next;
    if(!(std::abs(r) > small && std::abs(r) < big))
      return false;
  }
  return false;
}

/// The nearest double point to a + t (b - a), computed exactly from double coordinates (by
/// error-free transformations where they decide it, else with rationals).
inline std::array<double, 3> nearest_double_point_on_segment(const std::array<double, 3>& a,
                                                             const std::array<double, 3>& b, double t)
{
  typedef CGAL::Exact_rational ET;
  std::array<double, 3> p;
  for(int i = 0; i < 3; ++i) {
    if(nearest_double_on_segment_by_doubles(a[i], b[i], t, p[i]))
      continue;
    const ET x = ET(a[i]) + ET(t) * (ET(b[i]) - ET(a[i])); // a value, not an expression template
    p[i] = nearest_double(x);
  }
  return p;
}

/// p_i - (a_i + t (b_i - a_i)) for one coordinate, to a relative accuracy of a few u even when the
/// result is far below the ulp of the coordinates.
inline double coordinate_deviation(double p, double a, double b, double t)
{
  double d, d_err, m, m_err, q, q_err;
  two_sum(b, -a, d, d_err);    // b - a = d + d_err
  two_product(t, d, m, m_err); // t d = m + m_err
  two_sum(p, -a, q, q_err);    // p - a = q + q_err
  // p - x = (q - m) + q_err - m_err - t d_err; q and m agree to within a few ulps, so q - m is
  // exact (Sterbenz) and the small terms are added last.
  return (q - m) + ((q_err - m_err) - t * d_err);
}

/// |p - x| and the bound of the construction on it, for one split point (see the top of the file).
struct Split_point_deviation
{
  double distance = 0.; ///< |p - x|
  double bound = 0.;    ///< the guaranteed bound on |p - x| for the way p was made

  /// `rounded`: p is x rounded to nearest; otherwise p was constructed in double arithmetic.
  Split_point_deviation(const std::array<double, 3>& p, const std::array<double, 3>& a,
                        const std::array<double, 3>& b, double t, bool rounded)
  {
    const double u = std::ldexp(1., -std::numeric_limits<double>::digits);
    std::array<double, 3> e, bc;
    for(int i = 0; i < 3; ++i) {
      e[i] = coordinate_deviation(p[i], a[i], b[i], t);
      double& bi = bc[i];
      if(rounded) { // half an ulp of p_i: the gap to the next double away from 0, halved
        const double mag = std::abs(p[i]);
        bi = 0.5 * (std::nextafter(mag, std::numeric_limits<double>::infinity()) - mag);
      } else {
        bi = 5. * u * (std::max)(std::abs(a[i]), std::abs(b[i])) +
             4. * std::numeric_limits<double>::denorm_min(); // subnormal results round absolutely
      }
    }
    distance = std::hypot(e[0], e[1], e[2]); // hypot: no overflow with coordinates near 1e300
    bound = std::hypot(bc[0], bc[1], bc[2]) * (1. + 8. * u); // the measure is accurate to a few u
  }
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_ROUNDING_H
