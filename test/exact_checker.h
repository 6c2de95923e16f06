// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The tests' exact checker of the local Delaunay condition, INDEPENDENT of the package's
// predicates: the butterfly of each edge is unfolded into the plane of one triangle and an
// in-circle determinant is evaluated exactly over Simple_cartesian<Exact_rational>. Also the
// exact conversion of any kernel's points and their bit-for-bit comparison.

#ifndef DELAUNAY_MESH_TEST_EXACT_CHECKER_H
#define DELAUNAY_MESH_TEST_EXACT_CHECKER_H

#include <catch2/catch.hpp>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dmt {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Exact_rational ET;
typedef CGAL::Simple_cartesian<ET> EK;
typedef EK::Point_3 EPoint;
typedef EK::Vector_3 EVector;

// ------------------------------------------------------------------------------------------------
// Exact conversion of any kernel's point to Simple_cartesian<Exact_rational>.
// ------------------------------------------------------------------------------------------------

template <class P>
EPoint to_exact(const P& p)
{
  typedef typename CGAL::Kernel_traits<P>::Kernel K;
  if constexpr(std::is_same<K, EK>::value) {
    return p;
  } else if constexpr(std::is_same<K, Epeck>::value) {
    typedef typename Epeck::Exact_kernel XK;
    const CGAL::Cartesian_converter<XK, EK> convert;
    return convert(CGAL::exact(p));
  } else {
    // double coordinates (Epick, Simple_cartesian<double>): exact conversion of each double
    return EPoint(ET(CGAL::to_double(p.x())), ET(CGAL::to_double(p.y())), ET(CGAL::to_double(p.z())));
  }
}

template <class P>
constexpr bool is_exact_construction_point()
{
  typedef typename CGAL::Kernel_traits<P>::Kernel K;
  return std::is_same<K, Epeck>::value || std::is_same<K, EK>::value;
}

/// Bit-for-bit identity of two points (double coordinates), exact identity otherwise.
template <class P>
bool identical_points(const P& a, const P& b)
{
  if constexpr(is_exact_construction_point<P>()) {
    return to_exact(a) == to_exact(b);
  } else {
    for(int i = 0; i < 3; ++i) {
      const double x = CGAL::to_double(a[i]), y = CGAL::to_double(b[i]);
      std::uint64_t bx, by;
      std::memcpy(&bx, &x, sizeof(double));
      std::memcpy(&by, &y, sizeof(double));
      if(bx != by)
        return false;
    }
    return true;
  }
}

template <class P>
std::string point_string(const P& p)
{
  std::ostringstream os;
  os.precision(17);
  os << "(" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ", " << CGAL::to_double(p.z()) << ")";
  return os.str();
}

// ------------------------------------------------------------------------------------------------
// The independent exact local-Delaunay test.
//
// For the edge pq with apices r and s, put p at the origin and q on the x axis, scaled by |pq|:
//   q = (Q, 0) with Q = |q-p|^2,  r = (Xr, +sqrt(Nr)),  s = (Xs, -sqrt(Ns)),
//   Xr = (r-p).(q-p),  Nr = |(r-p) x (q-p)|^2   (same for s).
// This is the butterfly unfolded into the plane of (p, q, r) (rotating s about pq), scaled by |pq|.
// With p at the origin the 3x3 in-circle determinant of (q, r, s) is
//   D = Q * ( sqrt(Nr) * (Xs^2 + Ns - Q Xs) + sqrt(Ns) * (Xr^2 + Nr - Q Xr) )
// and D < 0 iff s is strictly inside the circle through p, q, r, i.e. iff pq is not locally
// Delaunay. We return sign(D / Q): NEGATIVE = not locally Delaunay, ZERO = cocircular.
// For a boundary edge with apex r, the angle at r is obtuse iff r is strictly inside the circle of
// diameter pq, i.e. iff  Xr^2 + Nr - Q Xr < 0  (this is Q (p-r).(q-r)).
// ------------------------------------------------------------------------------------------------

/// Sign of a*sqrt(u) + b*sqrt(v), for u, v >= 0, exactly.
inline CGAL::Sign sign_of_root_sum(const ET& a, const ET& u, const ET& b, const ET& v)
{
  const CGAL::Sign su = CGAL::is_zero(u) ? CGAL::ZERO : CGAL::sign(a);
  const CGAL::Sign sv = CGAL::is_zero(v) ? CGAL::ZERO : CGAL::sign(b);
  if(su == sv || sv == CGAL::ZERO)
    return su;
  if(su == CGAL::ZERO)
    return sv;
  // opposite signs: compare the squares of the two terms
  const ET lhs = a * a * u, rhs = b * b * v;
  if(lhs == rhs)
    return CGAL::ZERO;
  return lhs > rhs ? su : sv;
}

struct Unfolded_apex
{
  ET X, N; // (r-p).(q-p) and |(r-p)x(q-p)|^2
};

inline Unfolded_apex unfold(const EPoint& p, const EPoint& q, const EPoint& r)
{
  const EVector e = q - p, w = r - p;
  const EVector c = CGAL::cross_product(w, e);
  return Unfolded_apex{w * e, c * c};
}

/// NEGATIVE iff the interior edge pq (apices r and s) is not locally Delaunay. Requires both
/// triangles non-degenerate (check `exact_degenerate` first).
inline CGAL::Sign exact_interior_delaunay_sign(const EPoint& p, const EPoint& q, const EPoint& r, const EPoint& s)
{
  const ET Q = (q - p) * (q - p);
  const Unfolded_apex ur = unfold(p, q, r), us = unfold(p, q, s);
  const ET A = us.X * us.X + us.N - Q * us.X; // multiplies sqrt(Nr)
  const ET B = ur.X * ur.X + ur.N - Q * ur.X; // multiplies sqrt(Ns)
  return sign_of_root_sum(A, ur.N, B, us.N);
}

/// NEGATIVE iff the boundary edge pq with apex r is not locally Delaunay (obtuse angle at r).
inline CGAL::Sign exact_boundary_delaunay_sign(const EPoint& p, const EPoint& q, const EPoint& r)
{
  const ET Q = (q - p) * (q - p);
  const Unfolded_apex ur = unfold(p, q, r);
  return CGAL::sign(ur.X * ur.X + ur.N - Q * ur.X);
}

/// Whether the triangle (p, q, r) has exactly zero area.
inline bool exact_degenerate(const EPoint& p, const EPoint& q, const EPoint& r)
{
  const EVector c = CGAL::cross_product(q - p, r - p);
  return CGAL::is_zero(c * c);
}

/// Whether the quadrilateral p r q s (triangles pqr and qps) is planar and strictly convex, so the
/// diagonal pq can be replaced by rs without changing the surface.
inline bool exact_flip_is_planar_and_convex(const EPoint& p, const EPoint& q, const EPoint& r, const EPoint& s)
{
  const EVector n = CGAL::cross_product(q - p, r - p);
  if(!CGAL::is_zero(n * (s - p)))
    return false; // not coplanar
  // r and s strictly on opposite sides of the line pq, p and q strictly on opposite sides of rs
  const EVector ns = CGAL::cross_product(q - p, s - p);
  if(CGAL::sign(n * ns) != CGAL::NEGATIVE)
    return false;
  const EVector m1 = CGAL::cross_product(s - r, p - r), m2 = CGAL::cross_product(s - r, q - r);
  return CGAL::sign(m1 * m2) == CGAL::NEGATIVE;
}

/// |det(q-p, r-p, s-p)| / L^3, L the longest distance from p: a scale-free planarity measure (double).
template <class P>
double relative_volume(const P& p, const P& q, const P& r, const P& s)
{
  double u[3][3];
  const P* o[3] = {&q, &r, &s};
  double L = 0.;
  for(int i = 0; i < 3; ++i) {
    double l2 = 0.;
    for(int c = 0; c < 3; ++c) {
      u[i][c] = CGAL::to_double((*o[i])[c]) - CGAL::to_double(p[c]);
      l2 += u[i][c] * u[i][c];
    }
    L = (std::max)(L, std::sqrt(l2));
  }
  const double det = u[0][0] * (u[1][1] * u[2][2] - u[1][2] * u[2][1]) -
                     u[0][1] * (u[1][0] * u[2][2] - u[1][2] * u[2][0]) +
                     u[0][2] * (u[1][0] * u[2][1] - u[1][1] * u[2][0]);
  return L > 0. ? std::abs(det) / (L * L * L) : 0.;
}

// ------------------------------------------------------------------------------------------------
// Mesh-level exact report.
// ------------------------------------------------------------------------------------------------

struct Exact_report
{
  std::size_t edges = 0;
  std::size_t interior_nld = 0;
  std::size_t flippable_nld = 0;     // interior NLD, planar strictly convex quad, diagonal rs absent
  std::size_t non_flippable_nld = 0; // interior NLD, otherwise
  std::size_t boundary_nld = 0;
  std::size_t cocircular = 0;        // interior edges with sign ZERO
  std::size_t right_angle = 0;       // boundary edges with sign ZERO
  std::size_t degenerate_faces = 0;
  std::size_t nld() const { return interior_nld + boundary_nld; }
  bool delaunay() const { return nld() == 0 && degenerate_faces == 0; }
  std::string first_problem;
};

template <class Mesh>
typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type default_vpm(const Mesh& tm)
{
  return get(CGAL::vertex_point, tm);
}

/// Sign of the local Delaunay condition of edge `e` by the independent exact test; degenerate
/// triangles are reported through `degenerate`.
template <class Mesh, class VPM>
CGAL::Sign exact_edge_sign(typename boost::graph_traits<Mesh>::edge_descriptor e, const Mesh& tm, const VPM& vpm,
                           bool* degenerate = nullptr)
{
  auto h = halfedge(e, tm);
  if(is_border(h, tm))
    h = opposite(h, tm);
  const EPoint p = to_exact(get(vpm, source(h, tm)));
  const EPoint q = to_exact(get(vpm, target(h, tm)));
  const EPoint r = to_exact(get(vpm, target(next(h, tm), tm)));
  if(is_border(opposite(h, tm), tm)) {
    if(degenerate)
      *degenerate = exact_degenerate(p, q, r);
    return exact_boundary_delaunay_sign(p, q, r);
  }
  const EPoint s = to_exact(get(vpm, target(next(opposite(h, tm), tm), tm)));
  if(degenerate)
    *degenerate = exact_degenerate(p, q, r) || exact_degenerate(q, p, s);
  return exact_interior_delaunay_sign(p, q, r, s);
}

template <class Mesh, class VPM>
Exact_report exact_delaunay_report(const Mesh& tm, const VPM& vpm)
{
  Exact_report rep;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    if(exact_degenerate(to_exact(get(vpm, source(h, tm))), to_exact(get(vpm, target(h, tm))),
                        to_exact(get(vpm, target(next(h, tm), tm))))) {
      if(rep.degenerate_faces++ == 0)
        rep.first_problem = "degenerate face at " + point_string(get(vpm, target(h, tm)));
    }
  }
  for(auto e : edges(tm)) {
    ++rep.edges;
    auto h = halfedge(e, tm);
    if(is_border(h, tm))
      h = opposite(h, tm);
    const bool border = is_border(opposite(h, tm), tm);
    bool degenerate = false;
    const CGAL::Sign sg = exact_edge_sign(e, tm, vpm, &degenerate);
    if(degenerate)
      continue; // reported per face
    if(sg == CGAL::ZERO)
      ++(border ? rep.right_angle : rep.cocircular);
    if(sg != CGAL::NEGATIVE)
      continue;
    if(rep.nld() == 0 && rep.first_problem.empty())
      rep.first_problem = std::string(border ? "boundary" : "interior") + " NLD edge " +
                          point_string(get(vpm, source(h, tm))) + " - " + point_string(get(vpm, target(h, tm)));
    if(border) {
      ++rep.boundary_nld;
      continue;
    }
    ++rep.interior_nld;
    const auto vr = target(next(h, tm), tm);
    const auto vs = target(next(opposite(h, tm), tm), tm);
    const bool flippable = vr != vs && !halfedge(vr, vs, tm).second &&
                           exact_flip_is_planar_and_convex(to_exact(get(vpm, source(h, tm))),
                                                           to_exact(get(vpm, target(h, tm))),
                                                           to_exact(get(vpm, vr)), to_exact(get(vpm, vs)));
    ++(flippable ? rep.flippable_nld : rep.non_flippable_nld);
  }
  return rep;
}

template <class Mesh>
Exact_report exact_delaunay_report(const Mesh& tm)
{
  return exact_delaunay_report(tm, default_vpm(tm));
}

/// Checks, edge by edge, that the package's queries agree with the independent checker:
/// `is_locally_delaunay`, `classify_edge`, `count_non_locally_delaunay_edges`, `is_delaunay_mesh`.
/// Returns the number of disagreeing edges (and CHECKs the mesh-level agreements).
template <class Mesh>
std::size_t cross_check_queries(const Mesh& tm, const std::string& what)
{
  namespace DM = CGAL::Delaunay_mesh;
  const auto vpm = default_vpm(tm);
  std::size_t disagreements = 0;
  std::string first;
  for(auto e : edges(tm)) {
    bool degenerate = false;
    const CGAL::Sign mine = exact_edge_sign(e, tm, vpm, &degenerate);
    if(degenerate)
      continue; // the package defines its own convention for degenerate triangles
    const bool ld = DM::is_locally_delaunay(e, tm);
    const DM::Edge_class c = DM::classify_edge(e, tm);
    auto h = halfedge(e, tm);
    if(is_border(h, tm))
      h = opposite(h, tm);
    const bool border = is_border(opposite(h, tm), tm);
    bool ok = (ld == (mine != CGAL::NEGATIVE)) && ((c == DM::Edge_class::LOCALLY_DELAUNAY) == ld);
    if(ok && !ld) {
      if(border)
        ok = (c == DM::Edge_class::BOUNDARY_NLD);
      else {
        const auto vr = target(next(h, tm), tm);
        const auto vs = target(next(opposite(h, tm), tm), tm);
        const bool flippable = vr != vs && !halfedge(vr, vs, tm).second &&
                               exact_flip_is_planar_and_convex(to_exact(get(vpm, source(h, tm))),
                                                               to_exact(get(vpm, target(h, tm))),
                                                               to_exact(get(vpm, vr)), to_exact(get(vpm, vs)));
        ok = (c == (flippable ? DM::Edge_class::FLIPPABLE_NLD : DM::Edge_class::NON_FLIPPABLE_NLD));
      }
    }
    if(!ok && disagreements++ == 0)
      first = "edge " + point_string(get(vpm, source(h, tm))) + " - " + point_string(get(vpm, target(h, tm))) +
              ": independent sign " + std::to_string(int(mine)) + ", is_locally_delaunay " + std::to_string(ld) +
              ", class " + std::to_string(int(c));
  }
  const Exact_report rep = exact_delaunay_report(tm, vpm);
  const DM::NLD_edge_counts counts = DM::count_non_locally_delaunay_edges(tm);
  INFO(what << ": first disagreement: " << first);
  CHECK(disagreements == 0);
  CHECK(counts.flippable == rep.flippable_nld);
  CHECK(counts.non_flippable == rep.non_flippable_nld);
  CHECK(counts.boundary == rep.boundary_nld);
  if(rep.degenerate_faces == 0)
    CHECK(DM::is_delaunay_mesh(tm) == rep.delaunay());
  return disagreements;
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_EXACT_CHECKER_H
