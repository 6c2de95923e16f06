// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The traits' predicates and construction against the independent exact checker of test_utils.h,
// on Epick, Epeck and Simple_cartesian<Exact_rational>: exact zeros (cocircular, right angle),
// one-ulp perturbations around them, random and nearly degenerate inputs.

#include "test_utils.h"

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/internal/rounding.h>
#include <CGAL/Delaunay_mesh/internal/vertex_queue.h>

#include <map>
#include <set>

#include <cmath>
#include <random>
#include <sstream>

namespace DM = CGAL::Delaunay_mesh;
using dmt::EK;
using dmt::Epeck;
using dmt::Epick;

typedef std::array<double, 3> D3;

namespace {

template <class K>
typename K::Point_3 P(const D3& a)
{
  return typename K::Point_3(a[0], a[1], a[2]);
}

template <class K>
CGAL::Sign sum_sign(const D3& p, const D3& q, const D3& r, const D3& s)
{
  const DM::Delaunay_mesh_traits_3<K> tr;
  return tr.cotangent_sum_sign_3_object()(P<K>(p), P<K>(q), P<K>(r), P<K>(s));
}

template <class K>
CGAL::Sign cot_sign(const D3& p, const D3& q, const D3& r)
{
  const DM::Delaunay_mesh_traits_3<K> tr;
  return tr.cotangent_sign_3_object()(P<K>(p), P<K>(q), P<K>(r));
}

CGAL::Sign independent_sum_sign(const D3& p, const D3& q, const D3& r, const D3& s)
{
  return dmt::exact_interior_delaunay_sign(P<EK>(p), P<EK>(q), P<EK>(r), P<EK>(s));
}

CGAL::Sign independent_cot_sign(const D3& p, const D3& q, const D3& r)
{
  return dmt::exact_boundary_delaunay_sign(P<EK>(p), P<EK>(q), P<EK>(r));
}

bool degenerate(const D3& p, const D3& q, const D3& r)
{
  return dmt::exact_degenerate(P<EK>(p), P<EK>(q), P<EK>(r));
}

std::string str(const D3& a)
{
  std::ostringstream os;
  os.precision(17);
  os << "(" << a[0] << ", " << a[1] << ", " << a[2] << ")";
  return os.str();
}

/// All three kernels agree with the independent checker on (p, q, r, s); returns the sign.
/// Counts disagreements in `bad`.
CGAL::Sign check_sum(const D3& p, const D3& q, const D3& r, const D3& s, std::size_t& bad, std::string& first)
{
  const CGAL::Sign ref = independent_sum_sign(p, q, r, s);
  const CGAL::Sign a = sum_sign<Epick>(p, q, r, s), b = sum_sign<Epeck>(p, q, r, s), c = sum_sign<EK>(p, q, r, s);
  if(a != ref || b != ref || c != ref) {
    if(bad++ == 0)
      first = str(p) + " " + str(q) + " " + str(r) + " " + str(s) + ": independent " + std::to_string(int(ref)) +
              ", Epick " + std::to_string(int(a)) + ", Epeck " + std::to_string(int(b)) + ", exact rational " +
              std::to_string(int(c));
  }
  return ref;
}

CGAL::Sign check_cot(const D3& p, const D3& q, const D3& r, std::size_t& bad, std::string& first)
{
  const CGAL::Sign ref = independent_cot_sign(p, q, r);
  const CGAL::Sign a = cot_sign<Epick>(p, q, r), b = cot_sign<Epeck>(p, q, r), c = cot_sign<EK>(p, q, r);
  if(a != ref || b != ref || c != ref) {
    if(bad++ == 0)
      first = str(p) + " " + str(q) + " " + str(r) + ": independent " + std::to_string(int(ref)) + ", Epick " +
              std::to_string(int(a)) + ", Epeck " + std::to_string(int(b)) + ", exact rational " +
              std::to_string(int(c));
  }
  return ref;
}

D3 ulp_shift(D3 a, int dx, int dy, int dz)
{
  const int d[3] = {dx, dy, dz};
  for(int i = 0; i < 3; ++i)
    for(int k = 0; k < std::abs(d[i]); ++k)
      a[i] = std::nextafter(a[i], d[i] > 0 ? HUGE_VAL : -HUGE_VAL);
  return a;
}

/// Perturbs every coordinate of r and of s by -1, 0, +1 ulp (729 configurations) and checks
/// all kernels against the independent checker. Returns how many configurations had each sign.
std::array<std::size_t, 3> perturb_sum(const D3& p, const D3& q, const D3& r, const D3& s, std::size_t& bad,
                                       std::string& first)
{
  std::array<std::size_t, 3> signs{{0, 0, 0}};
  for(int i = 0; i < 27; ++i)
    for(int j = 0; j < 27; ++j) {
      const D3 rr = ulp_shift(r, i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1);
      const D3 ss = ulp_shift(s, j % 3 - 1, (j / 3) % 3 - 1, j / 9 - 1);
      ++signs[check_sum(p, q, rr, ss, bad, first) + 1];
    }
  return signs;
}

double angle_at(const D3& a, const D3& b, const D3& apex)
{
  double u[3], v[3];
  for(int i = 0; i < 3; ++i) {
    u[i] = a[i] - apex[i];
    v[i] = b[i] - apex[i];
  }
  const double d = u[0] * v[0] + u[1] * v[1] + u[2] * v[2];
  const double nu = std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]);
  const double nv = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  return std::acos((std::max)(-1., (std::min)(1., d / (nu * nv))));
}

} // namespace

TEST_CASE("a square's diagonal is cocircular: sign ZERO, locally Delaunay", "[predicates]")
{
  const D3 p{{0, 0, 0}}, q{{1, 1, 0}}, r{{0, 1, 0}}, s{{1, 0, 0}};
  std::size_t bad = 0;
  std::string first;
  CHECK(check_sum(p, q, r, s, bad, first) == CGAL::ZERO);
  CHECK(check_sum(q, p, s, r, bad, first) == CGAL::ZERO);
  // the other diagonal of the same square
  CHECK(check_sum(r, s, q, p, bad, first) == CGAL::ZERO);
  // the same square in a tilted plane (integer coordinates: (x, 3y, 4y))
  CHECK(check_sum({{0, 0, 0}}, {{5, 3, 4}}, {{0, 3, 4}}, {{5, 0, 0}}, bad, first) == CGAL::ZERO);
  INFO(first);
  CHECK(bad == 0);
}

TEST_CASE("non-planar cocircular butterfly (apex rotated about the edge): sign ZERO", "[predicates]")
{
  // p, q, r, s0 on the circle x^2 + y^2 = 25^2 in z = 0; s is s0 rotated about the line pq by the
  // angle of the (3, 4, 5) triangle, which keeps the angle at s: cot(alpha) + cot(beta) = 0 exactly.
  const D3 p{{-15, -20, 0}}, q{{15, -20, 0}}, r{{0, 25, 0}}, s0{{0, -25, 0}}, s{{0, -23, -4}};
  std::size_t bad = 0;
  std::string first;
  CHECK(check_sum(p, q, r, s0, bad, first) == CGAL::ZERO);
  CHECK(check_sum(p, q, r, s, bad, first) == CGAL::ZERO);
  CHECK(check_sum(q, p, s, r, bad, first) == CGAL::ZERO);
  // moving r towards the edge makes the edge non-Delaunay, away from it makes it Delaunay
  CHECK(check_sum(p, q, {{0, 24, 0}}, s, bad, first) == CGAL::NEGATIVE);
  CHECK(check_sum(p, q, {{0, 26, 0}}, s, bad, first) == CGAL::POSITIVE);
  INFO(first);
  CHECK(bad == 0);
}

TEST_CASE("right angle at the apex of a boundary edge: sign ZERO", "[predicates]")
{
  std::size_t bad = 0;
  std::string first;
  CHECK(check_cot({{1, 0, 0}}, {{0, 1, 0}}, {{0, 0, 0}}, bad, first) == CGAL::ZERO);
  CHECK(check_cot({{3, 4, 0}}, {{-4, 3, 5}}, {{0, 0, 0}}, bad, first) == CGAL::ZERO);
  CHECK(check_cot({{4, 5, 1}}, {{-3, 4, 6}}, {{1, 1, 1}}, bad, first) == CGAL::ZERO); // same, translated
  CHECK(check_cot({{2, 0, 0}}, {{0, 0, 0}}, {{1, 0.5, 0}}, bad, first) == CGAL::NEGATIVE);
  CHECK(check_cot({{2, 0, 0}}, {{0, 0, 0}}, {{1, 1.5, 0}}, bad, first) == CGAL::POSITIVE);
  // one-ulp perturbations of the apex of a right angle: the sign must follow the exact value
  std::array<std::size_t, 3> signs{{0, 0, 0}};
  const D3 p{{3, 4, 0}}, q{{-4, 3, 5}};
  for(int i = 0; i < 27; ++i) {
    const D3 r = ulp_shift({{0.1, 0.2, 0.3}}, i % 3 - 1, (i / 3) % 3 - 1, i / 9 - 1);
    D3 pp = p, qq = q;
    for(int c = 0; c < 3; ++c) {
      pp[c] += 0.1 * (c + 1);
      qq[c] += 0.1 * (c + 1);
    }
    ++signs[check_cot(pp, qq, r, bad, first) + 1];
  }
  INFO(first);
  CHECK(bad == 0);
  CHECK(signs[0] + signs[1] + signs[2] == 27);
}

TEST_CASE("one-ulp perturbations around cocircular configurations", "[predicates]")
{
  std::size_t bad = 0;
  std::string first;
  std::array<std::size_t, 3> total{{0, 0, 0}};
  auto add = [&](const std::array<std::size_t, 3>& s) {
    for(int i = 0; i < 3; ++i)
      total[i] += s[i];
  };
  // exact cocircular configurations: the signs around them must be mixed
  add(perturb_sum({{-15, -20, 0}}, {{15, -20, 0}}, {{0, 25, 0}}, {{0, -23, -4}}, bad, first));
  add(perturb_sum({{0, 0, 0}}, {{1, 1, 0}}, {{0, 1, 0}}, {{1, 0, 0}}, bad, first));
  add(perturb_sum({{0.1, 0.1, 0.1}}, {{1.1, 1.1, 0.1}}, {{0.1, 1.1, 0.1}}, {{1.1, 0.1, 0.1}}, bad, first));
  // nearly cocircular: four points of a circle in a random plane, rounded to doubles
  std::mt19937_64 rng(20260101);
  std::uniform_real_distribution<double> U(-1., 1.);
  for(int k = 0; k < 8; ++k) {
    D3 c{{U(rng) * 100, U(rng) * 100, U(rng) * 100}}, u{{U(rng), U(rng), U(rng)}}, w{{U(rng), U(rng), U(rng)}};
    // orthonormalise u, w
    auto dot = [](const D3& a, const D3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    double nu = std::sqrt(dot(u, u));
    for(double& x : u)
      x /= nu;
    const double uw = dot(u, w);
    for(int i = 0; i < 3; ++i)
      w[i] -= uw * u[i];
    double nw = std::sqrt(dot(w, w));
    for(double& x : w)
      x /= nw;
    const double R = 1. + k;
    auto on_circle = [&](double a) {
      return D3{{c[0] + R * (std::cos(a) * u[0] + std::sin(a) * w[0]),
                 c[1] + R * (std::cos(a) * u[1] + std::sin(a) * w[1]),
                 c[2] + R * (std::cos(a) * u[2] + std::sin(a) * w[2])}};
    };
    add(perturb_sum(on_circle(0.1), on_circle(2.9), on_circle(1.3 + 0.1 * k), on_circle(4.4 + 0.2 * k), bad,
                    first));
  }
  INFO(first);
  CHECK(bad == 0);
  // the perturbations really straddle the degeneracy
  CHECK(total[0] > 0);
  CHECK(total[2] > 0);
}

TEST_CASE("random and nearly degenerate inputs: Epick, Epeck and exact rationals agree", "[predicates]")
{
  std::mt19937_64 rng(42);
  std::uniform_real_distribution<double> U(-1., 1.);
  auto rnd = [&]() { return D3{{U(rng), U(rng), U(rng)}}; };
  std::size_t bad = 0, bad_cot = 0, semantic = 0, tested_semantic = 0;
  std::string first, first_cot;
  for(int k = 0; k < 20000; ++k) {
    const D3 p = rnd(), q = rnd(), r = rnd(), s = rnd();
    if(degenerate(p, q, r) || degenerate(q, p, s))
      continue;
    const CGAL::Sign sg = check_sum(p, q, r, s, bad, first);
    check_cot(p, q, r, bad_cot, first_cot);
    // the independent checker means what it says: compare with the angles when far from pi
    const double sum = angle_at(p, q, r) + angle_at(q, p, s);
    if(std::abs(sum - M_PI) > 1e-6) {
      ++tested_semantic;
      if((sum > M_PI) != (sg == CGAL::NEGATIVE))
        ++semantic;
    }
    const double a = angle_at(p, q, r);
    if(std::abs(a - M_PI / 2) > 1e-6 && ((a > M_PI / 2) != (independent_cot_sign(p, q, r) == CGAL::NEGATIVE)))
      ++semantic;
  }
  // nearly degenerate: r and s on the circle through p, q, and the midpoint-based apex, rounded;
  // also slivers (apex almost on the edge) and almost right angles (apex on the Thales sphere)
  for(int k = 0; k < 20000; ++k) {
    const D3 p = rnd(), q = rnd();
    D3 m, e;
    for(int i = 0; i < 3; ++i) {
      m[i] = 0.5 * (p[i] + q[i]);
      e[i] = 0.5 * (q[i] - p[i]);
    }
    const double el = std::sqrt(e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
    D3 n = rnd();
    const double ne = (n[0] * e[0] + n[1] * e[1] + n[2] * e[2]) / (el * el);
    for(int i = 0; i < 3; ++i)
      n[i] -= ne * e[i];
    const double nl = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    for(double& x : n)
      x *= el / nl; // |n| = |e|: m + cos(a) e + sin(a) n is on the Thales sphere of pq
    const double a = 0.2 + 2.7 * (U(rng) * 0.5 + 0.5);
    const D3 r{{m[0] + std::cos(a) * e[0] + std::sin(a) * n[0], m[1] + std::cos(a) * e[1] + std::sin(a) * n[1],
                m[2] + std::cos(a) * e[2] + std::sin(a) * n[2]}};
    // s: the reflection of r through m (cocircular with p, q, r in the same plane), rounded
    const D3 s{{2 * m[0] - r[0], 2 * m[1] - r[1], 2 * m[2] - r[2]}};
    // a sliver apex: very close to the edge
    const double t = 0.5 + 0.4 * U(rng), eps = std::ldexp(1., -30 - int(k % 20));
    const D3 sl{{p[0] + t * (q[0] - p[0]) + eps * n[0], p[1] + t * (q[1] - p[1]) + eps * n[1],
                 p[2] + t * (q[2] - p[2]) + eps * n[2]}};
    if(degenerate(p, q, r) || degenerate(q, p, s) || degenerate(q, p, sl))
      continue;
    check_sum(p, q, r, s, bad, first);
    check_sum(p, q, r, sl, bad, first);
    check_cot(p, q, r, bad_cot, first_cot);
    check_cot(p, q, sl, bad_cot, first_cot);
  }
  INFO("sum: " << first);
  INFO("cot: " << first_cot);
  CHECK(bad == 0);
  CHECK(bad_cot == 0);
  CHECK(tested_semantic > 10000);
  CHECK(semantic == 0);
}

// With Epeck, the traits decide on the doubles (by Epick's predicates) only where every point holds
// doubles exactly; constructed split points, whose exact values are not doubles, keep the lazy
// kernel's own predicates. Both paths against the independent checker, on points of both kinds.
TEST_CASE("Epeck traits: the shortcut through doubles is taken only on double points, and agrees", "[predicates]")
{
  const DM::Delaunay_mesh_traits_3<Epeck> tr;
  const auto on_segment = tr.construct_point_on_segment_3_object();
  const Epeck::Point_3 o = P<Epeck>({{0, 0, 0}}), x = P<Epeck>({{3, 0, 0}});
  CHECK(DM::internal::holds_doubles(o));
  CHECK(!DM::internal::holds_doubles(on_segment(o, x, 1. / 3.))); // 3 (1/3 rounded) is not a double
  CHECK(DM::internal::holds_doubles(on_segment(o, P<Epeck>({{2, 4, 6}}), 0.5))); // (1, 2, 3)

  // the normals of (a, b, c) and (d, e, f) within the angle of cosine k, exactly
  const auto normals_within = [](const dmt::EPoint& a, const dmt::EPoint& b, const dmt::EPoint& c,
                                 const dmt::EPoint& d, const dmt::EPoint& e, const dmt::EPoint& f, double k) {
    const dmt::EVector n1 = CGAL::cross_product(b - a, c - a), n2 = CGAL::cross_product(e - d, f - d);
    const dmt::ET dot = n1 * n2;
    return !CGAL::is_negative(dot) && !CGAL::is_zero(n1 * n1) && !CGAL::is_zero(n2 * n2) &&
           dot * dot >= dmt::ET(k) * dmt::ET(k) * (n1 * n1) * (n2 * n2);
  };
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(-1., 1.), T(0.05, 0.95);
  auto rnd = [&]() { return P<Epeck>({{U(rng), U(rng), U(rng)}}); };
  std::size_t bad = 0, lazy = 0, doubles = 0;
  std::string first;
  const auto check = [&](const Epeck::Point_3& p, const Epeck::Point_3& q, const Epeck::Point_3& r,
                         const Epeck::Point_3& s) {
    const dmt::EPoint ep = dmt::to_exact(p), eq = dmt::to_exact(q), er = dmt::to_exact(r), es = dmt::to_exact(s);
    if(dmt::exact_degenerate(ep, eq, er) || dmt::exact_degenerate(eq, ep, es))
      return;
    const bool all_doubles =
        DM::internal::holds_doubles(p) && DM::internal::holds_doubles(q) && DM::internal::holds_doubles(r) && DM::internal::holds_doubles(s);
    ++(all_doubles ? doubles : lazy);
    const CGAL::Sign sum = tr.cotangent_sum_sign_3_object()(p, q, r, s), cot = tr.cotangent_sign_3_object()(p, q, r);
    const CGAL::Sign along = tr.orientation_along_normal_3_object()(p, q, r, q, p, s);
    const CGAL::Sign agree = tr.normal_agreement_3_object()(p, s, q, r);
    if(sum != dmt::exact_interior_delaunay_sign(ep, eq, er, es) || cot != dmt::exact_boundary_delaunay_sign(ep, eq, er) ||
       along != CGAL::sign(CGAL::determinant(eq - ep, er - ep, CGAL::cross_product(ep - eq, es - eq))) ||
       agree != CGAL::sign(CGAL::cross_product(eq - ep, er - ep) * CGAL::cross_product(eq - es, er - es)) ||
       tr.collinear_3_object()(p, q, r) != CGAL::collinear(ep, eq, er) ||
       tr.normals_within_angle_3_object(0.5)(p, q, r, q, p, s) != normals_within(ep, eq, er, eq, ep, es, 0.5) ||
       tr.coplanar_3_object()(p, q, r, s) != CGAL::coplanar(ep, eq, er, es))
      if(bad++ == 0)
        first = "sum " + std::to_string(int(sum)) + ", cot " + std::to_string(int(cot)) + ", all doubles " +
                std::to_string(int(all_doubles));
  };
  for(int k = 0; k < 3000; ++k) {
    const Epeck::Point_3 a = rnd(), b = rnd(), c = rnd(), d = rnd();
    // split points of the edges ab and cd, at parameters that are not dyadic
    const Epeck::Point_3 sab = on_segment(a, b, T(rng)), scd = on_segment(c, d, T(rng));
    check(a, b, c, d);     // doubles only
    check(a, sab, c, d);   // a constructed end of the edge
    check(a, b, scd, d);   // a constructed apex
    check(sab, b, scd, c); // both
    // a right angle at the constructed apex: the foot of c on ab, seen from the edge (c, foot)
    const dmt::EPoint ea = dmt::to_exact(a), eb = dmt::to_exact(b), ec = dmt::to_exact(c);
    const dmt::ET t = ((ec - ea) * (eb - ea)) / ((eb - ea) * (eb - ea));
    const Epeck::Point_3 foot = a + Epeck::FT(CGAL::to_double(t)) * (b - a);
    check(c, a, foot, b);
    check(c, b, foot, a);
  }
  INFO(first);
  CHECK(bad == 0);
  CHECK(lazy > 5000);
  CHECK(doubles > 1000);
}

// The nearest double to a + t (b - a): the error-free transformations decide almost every case
// away from the subnormals, and where they decide, they give the double that exact rational
// rounding gives (ties, exact points, cancellation in b - a and in a + t (b - a), powers of two,
// large and tiny coordinates).
TEST_CASE("nearest double on a segment: error-free transformations agree with exact rounding", "[predicates]")
{
  typedef CGAL::Exact_rational ET;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(-1., 1.), T(0., 1.);
  std::uniform_int_distribution<int> E(-60, 60), K(0, 7);
  std::size_t decided = 0, wrong = 0, cases = 0; // (decided and cases: above the subnormal range)
  std::string first;
  const auto check = [&](double a, double b, double t) {
    const bool normal_range = (std::min)(std::abs(a), std::abs(b)) > 1e-200;
    cases += normal_range;
    const ET x = ET(a) + ET(t) * (ET(b) - ET(a)); // a value, not an expression template
    const double exact = DM::internal::nearest_double(x);
    double r = 0.;
    if(DM::internal::nearest_double_on_segment_by_doubles(a, b, t, r)) {
      decided += normal_range;
      if(r != exact && wrong++ == 0) {
        std::ostringstream os;
        os.precision(17);
        os << "a " << a << " b " << b << " t " << t << ": " << r << " instead of " << exact;
        first = os.str();
      }
    }
  };
  for(int k = 0; k < 200000; ++k) {
    const double scale = std::ldexp(1., E(rng));
    double a = U(rng) * scale, b = U(rng) * scale, t = T(rng);
    switch(K(rng)) {
    case 0: b = a + std::ldexp(U(rng), E(rng) - 60); break;       // nearly equal ends
    case 1: t = 0.5; break;                                       // midpoints, often exact
    case 2: t = std::ldexp(double(k % 1024), -10); break;         // dyadic parameters
    case 3: a = std::ldexp(1., E(rng)); b = -a; break;            // powers of two, across 0
    case 4: b = std::nextafter(a, HUGE_VAL); break;               // adjacent doubles: ties at t = 0.5
    case 5: a = std::ldexp(U(rng), 900); b = std::ldexp(U(rng), 900); break; // large
    case 6: a = std::ldexp(U(rng), -900); b = std::ldexp(U(rng), -900); break; // small
    default: break;
    }
    check(a, b, t);
  }
  INFO(first);
  CHECK(wrong == 0);
  CHECK(decided > cases * 19 / 20); // all but near-ties, exact zeros and such
  // the three coordinates at once, as the refinement calls it
  std::size_t wrong_points = 0;
  for(int k = 0; k < 20000; ++k) {
    const std::array<double, 3> a{{U(rng), U(rng), U(rng)}}, b{{U(rng), U(rng), U(rng)}};
    const double t = T(rng);
    const std::array<double, 3> p = DM::internal::nearest_double_point_on_segment(a, b, t);
    for(int i = 0; i < 3; ++i)
    {
      const ET x = ET(a[i]) + ET(t) * (ET(b[i]) - ET(a[i]));
      if(p[i] != DM::internal::nearest_double(x))
        ++wrong_points;
    }
  }
  CHECK(wrong_points == 0);
}

TEST_CASE("construct_point_on_segment_3: a + t (b - a), exactly on the segment with Epeck", "[predicates]")
{
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> U(-10., 10.), T(0., 1.);
  const DM::Delaunay_mesh_traits_3<Epeck> tr;
  const DM::Delaunay_mesh_traits_3<Epick> ti;
  std::size_t off_segment = 0, not_formula = 0;
  for(int k = 0; k < 2000; ++k) {
    const D3 a{{U(rng), U(rng), U(rng)}}, b{{U(rng), U(rng), U(rng)}};
    double t = T(rng);
    if(t == 0.)
      t = 0.5;
    const Epeck::Point_3 pa = P<Epeck>(a), pb = P<Epeck>(b);
    const Epeck::Point_3 s = tr.construct_point_on_segment_3_object()(pa, pb, t);
    if(!CGAL::collinear(pa, s, pb) || !CGAL::collinear_are_strictly_ordered_along_line(pa, s, pb))
      ++off_segment;
    // the exact value is a + t (b - a) with t the double given
    const dmt::EPoint ea = dmt::to_exact(pa), eb = dmt::to_exact(pb);
    if(dmt::to_exact(s) != ea + dmt::ET(t) * (eb - ea))
      ++not_formula;
    // Epick: the double computation a + t (b - a)
    const Epick::Point_3 si = ti.construct_point_on_segment_3_object()(P<Epick>(a), P<Epick>(b), t);
    for(int c = 0; c < 3; ++c)
      if(si[c] != a[c] + t * (b[c] - a[c]))
        ++not_formula;
  }
  CHECK(off_segment == 0);
  CHECK(not_formula == 0);
  const Epeck::Point_3 m = tr.construct_point_on_segment_3_object()(P<Epeck>({{0, 0, 0}}), P<Epeck>({{2, 4, 6}}), 0.5);
  CHECK(m == Epeck::Point_3(1, 2, 3));
}

// The simplification's queue against a plain ordered set, on random pushes (insertions and key
// changes), erases and pops: the same least element (key, then index) every time, and the same
// membership, through many rebuilds.
TEST_CASE("Vertex_queue agrees with an ordered set", "[queue]")
{
  const std::size_t n = 500;
  CGAL::Delaunay_mesh::internal::Vertex_queue q(n);
  std::set<std::pair<double, std::size_t> > ref;
  std::map<std::size_t, double> key_of;
  std::mt19937 rng(7);
  std::uniform_int_distribution<std::size_t> pick(0, n - 1);
  std::uniform_int_distribution<int> op(0, 9), small(0, 20);
  std::size_t pops = 0;
  for(int step = 0; step < 200000; ++step) {
    const int o = op(rng);
    const std::size_t i = pick(rng);
    if(o < 6) { // push: insert or change the key (coarse keys, so that ties happen)
      const double k = double(small(rng));
      if(key_of.count(i))
        ref.erase({key_of[i], i});
      key_of[i] = k;
      ref.insert({k, i});
      q.push(i, k);
    } else if(o < 8) {
      if(key_of.count(i)) {
        ref.erase({key_of[i], i});
        key_of.erase(i);
      }
      q.erase(i);
    } else {
      REQUIRE(q.empty() == ref.empty());
      if(!ref.empty()) {
        REQUIRE(q.top() == ref.begin()->second);
        REQUIRE(q.top_key() == ref.begin()->first);
        key_of.erase(ref.begin()->second);
        ref.erase(ref.begin());
        q.pop();
        ++pops;
      }
    }
    REQUIRE(q.contains(i) == (key_of.count(i) == 1));
  }
  CHECK(pops > 10000);
  while(!ref.empty()) {
    REQUIRE(!q.empty());
    REQUIRE(q.top() == ref.begin()->second);
    ref.erase(ref.begin());
    q.pop();
  }
  CHECK(q.empty());
}
