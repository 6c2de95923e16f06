// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared test code, templated on the mesh type (and through it on the kernel):
//  - an exact checker of the local Delaunay condition that is INDEPENDENT of the package's predicates
//    (the butterfly of each edge is unfolded into the plane of one triangle and an in-circle
//    determinant is evaluated exactly over Simple_cartesian<Exact_rational>);
//  - mesh loading, hand-built meshes, topological and geometric invariants (Euler characteristic,
//    boundary cycles, components, area, exact per-plane vector area).
//
// It does not include refine_to_delaunay_mesh.h (see refine_checks.h), so that the query and
// predicate tests build on their own.

#ifndef DELAUNAY_MESH_TEST_UTILS_H
#define DELAUNAY_MESH_TEST_UTILS_H

#include <catch2/catch.hpp>

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/OFF.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#ifndef DELAUNAY_MESH_TEST_DATA_DIR
#error "DELAUNAY_MESH_TEST_DATA_DIR must be defined (the directory of the test meshes)"
#endif

namespace dmt {

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Exact_rational ET;
typedef CGAL::Simple_cartesian<ET> EK;
typedef EK::Point_3 EPoint;
typedef EK::Vector_3 EVector;

inline std::string data_file(const std::string& name)
{
  return std::string(DELAUNAY_MESH_TEST_DATA_DIR) + "/" + name;
}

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

// ------------------------------------------------------------------------------------------------
// Loading and building meshes.
// ------------------------------------------------------------------------------------------------

template <class Mesh>
Mesh load_mesh(const std::string& name)
{
  Mesh tm;
  const std::string path = data_file(name);
  INFO("loading " << path);
  REQUIRE(CGAL::IO::read_OFF(path, tm));
  REQUIRE(!faces(tm).empty());
  REQUIRE(CGAL::is_triangle_mesh(tm));
  REQUIRE(CGAL::is_valid_polygon_mesh(tm));
  return tm;
}

/// A polygon soup: points and faces (vertex indices, counter-clockwise seen from outside).
struct Soup
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::vector<std::size_t> > faces;
  std::vector<std::array<double, 3> > isolated; // extra vertices without faces, added last
  std::size_t add(double x, double y, double z)
  {
    points.push_back({{x, y, z}});
    return points.size() - 1;
  }
  void tri(std::size_t a, std::size_t b, std::size_t c) { faces.push_back({a, b, c}); }
  /// Appends `o` translated by (dx, dy, dz) (a separate connected component).
  void append(const Soup& o, double dx, double dy, double dz)
  {
    const std::size_t base = points.size();
    for(const auto& p : o.points)
      add(p[0] + dx, p[1] + dy, p[2] + dz);
    for(const auto& f : o.faces) {
      std::vector<std::size_t> g;
      for(std::size_t i : f)
        g.push_back(i + base);
      faces.push_back(g);
    }
  }
  /// Orients every triangle so that its normal points away from `c` (for star-shaped closed shapes).
  void orient_away_from(double cx, double cy, double cz)
  {
    for(auto& f : faces) {
      const auto &a = points[f[0]], &b = points[f[1]], &d = points[f[2]];
      const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
      const double vx = d[0] - a[0], vy = d[1] - a[1], vz = d[2] - a[2];
      const double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
      const double gx = (a[0] + b[0] + d[0]) / 3 - cx, gy = (a[1] + b[1] + d[1]) / 3 - cy,
                   gz = (a[2] + b[2] + d[2]) / 3 - cz;
      if(nx * gx + ny * gy + nz * gz < 0)
        std::swap(f[1], f[2]);
    }
  }
};

template <class Mesh>
bool is_valid_ignoring_isolated(const Mesh& tm);

/// Builds a mesh from a soup with CGAL::Euler::add_face (REQUIREs every face to be accepted);
/// the soup's `isolated` points become vertices without faces, after all the others.
template <class Mesh>
Mesh build_mesh(const Soup& soup)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor VD;
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  Mesh tm;
  auto vpm = get(CGAL::vertex_point, tm);
  std::vector<VD> vs;
  for(const auto& p : soup.points) {
    const VD v = add_vertex(tm);
    put(vpm, v, Point(p[0], p[1], p[2]));
    vs.push_back(v);
  }
  std::size_t i = 0;
  for(const auto& f : soup.faces) {
    std::vector<VD> fv;
    for(std::size_t k : f)
      fv.push_back(vs[k]);
    INFO("face #" << i);
    REQUIRE(CGAL::Euler::add_face(fv, tm) != boost::graph_traits<Mesh>::null_face());
    ++i;
  }
  for(const auto& p : soup.isolated) {
    const VD v = add_vertex(tm);
    put(vpm, v, Point(p[0], p[1], p[2]));
  }
  REQUIRE(is_valid_ignoring_isolated(tm));
  return tm;
}

// ------------------------------------------------------------------------------------------------
// Hand-built models (small, exact doubles). Their NLD counts are asserted in the tests.
// ------------------------------------------------------------------------------------------------

/// Closed bipyramid over a polygon in z = 0, apexes (ax, ay, +-h*) : a toy model of the spirit of
/// Figure 8 of the paper (closed, non-planar, with a few non-flippable NLD edges).
inline Soup bipyramid(const std::vector<std::array<double, 2> >& equator, const std::array<double, 3>& top,
                      const std::array<double, 3>& bottom)
{
  Soup s;
  const std::size_t n = equator.size();
  for(const auto& q : equator)
    s.add(q[0], q[1], 0.);
  const std::size_t t = s.add(top[0], top[1], top[2]);
  const std::size_t b = s.add(bottom[0], bottom[1], bottom[2]);
  for(std::size_t i = 0; i < n; ++i) {
    const std::size_t j = (i + 1) % n;
    s.tri(i, j, t);
    s.tri(j, i, b);
  }
  return s;
}

/// The toy model: two non-flippable NLD edges sharing a vertex, nothing else NLD (checked in tests).
inline Soup toy_model()
{
  // a square equator; the top apex is close to the equator edge x = 1 and the bottom apex close to
  // the edge y = 1: each of these two edges faces a very obtuse angle at one apex and an angle of
  // about 67 degrees at the other one.
  return bipyramid({{{-1., -1.}}, {{1., -1.}}, {{1., 1.}}, {{-1., 1.}}}, {{0.875, 0., 0.125}},
                   {{0., 0.875, -0.125}});
}

/// A "butterfly": two non-coplanar triangles (a, b, c) and (b, a, d) whose common edge ab faces obtuse
/// angles at c and d, surrounded by four neighbour triangles on ac, cb, bd, da. An open disk.
inline Soup butterfly()
{
  Soup s;
  const std::size_t a = s.add(-1., 0., 0.), b = s.add(1., 0., 0.);
  const std::size_t c = s.add(0., 0.5, 0.25), d = s.add(0., -0.5, 0.375);
  s.tri(a, b, c);
  s.tri(b, a, d);
  // neighbours: apexes outside each wing edge, out of plane. Splitting ab at any t in about
  // [0.33, 0.67] makes the whole mesh Delaunay (checked by a sweep when the model was designed).
  const std::size_t e1 = s.add(-1., 1.5, 0.5);   // on edge c-a side
  const std::size_t e2 = s.add(1., 1.5, 0.25);   // on edge b-c side
  const std::size_t e3 = s.add(1., -1.5, 0.5);   // on edge d-b side
  const std::size_t e4 = s.add(-1., -1.5, 0.25); // on edge a-d side
  s.tri(c, e1, a);
  s.tri(b, e2, c);
  s.tri(d, e3, b);
  s.tri(a, e4, d);
  return s;
}

/// A box [0,k] x [0,H] x [0,H] whose four long faces are "fan" triangulated between the k+1 points
/// of their two long edges (thin triangles, flippable NLD edges only); the two square end faces
/// have one diagonal each (cocircular).
inline Soup badly_triangulated_box(int k, double H)
{
  Soup s;
  // points on the four long edges: (i, y, z) with (y, z) in {(0,0), (H,0), (H,H), (0,H)}
  const double yz[4][2] = {{0., 0.}, {H, 0.}, {H, H}, {0., H}};
  std::vector<std::vector<std::size_t> > line(4);
  for(int l = 0; l < 4; ++l)
    for(int i = 0; i <= k; ++i)
      line[l].push_back(s.add(double(i), yz[l][0], yz[l][1]));
  // long face between line l and line l+1: fan from line[l][0] to all of line[l+1], and from
  // line[l+1][k] to all of line[l]
  for(int l = 0; l < 4; ++l) {
    const auto& B = line[l];
    const auto& T = line[(l + 1) % 4];
    for(int j = 0; j < k; ++j)
      s.tri(B[0], T[j], T[j + 1]);
    for(int i = 0; i < k; ++i)
      s.tri(B[i], B[i + 1], T[k]);
  }
  // end caps
  s.tri(line[0][0], line[1][0], line[2][0]);
  s.tri(line[0][0], line[2][0], line[3][0]);
  s.tri(line[0][k], line[1][k], line[2][k]);
  s.tri(line[0][k], line[2][k], line[3][k]);
  s.orient_away_from(k / 2., H / 2., H / 2.);
  return s;
}

/// An open strip of 2n triangles between b_i = (2i, 0, 0) and t_i = (2i+1, w, z_i): every boundary
/// edge faces an obtuse angle (boundary NLD), the interior edges are locally Delaunay.
/// Non-planar when `fold` != 0 (z_i alternates between 0 and fold).
inline Soup obtuse_strip(int n, double w, double fold)
{
  Soup s;
  std::vector<std::size_t> b, t;
  for(int i = 0; i <= n; ++i)
    b.push_back(s.add(2. * i, 0., 0.));
  for(int i = 0; i < n; ++i)
    t.push_back(s.add(2. * i + 1., w, (i % 2) ? fold : 0.));
  for(int i = 0; i < n; ++i) {
    s.tri(b[i], b[i + 1], t[i]);
    if(i + 1 < n)
      s.tri(t[i], b[i + 1], t[i + 1]);
  }
  return s;
}

/// A grid in the tilted plane x + y + z = 0 (integer coordinates, exactly planar) whose squares get
/// random diagonals (flippable NLD edges), with a ridge of obtuse triangles out of the plane along
/// one side (boundary NLD edges).
inline Soup tilted_grid_with_ridge(int n, unsigned seed)
{
  Soup s;
  unsigned state = seed;
  auto coin = [&state]() {
    state = state * 1103515245u + 12345u;
    return (state >> 16) & 1u;
  };
  auto id = [n](int i, int j) { return std::size_t(i * (n + 1) + j); };
  for(int i = 0; i <= n; ++i)
    for(int j = 0; j <= n; ++j)
      s.add(double(i), double(j), double(-i - j));
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j) {
      if(coin()) {
        s.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        s.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        s.tri(id(i, j), id(i + 1, j), id(i, j + 1));
        s.tri(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
  const std::size_t base = s.points.size();
  for(int j = 0; j <= n; ++j)
    s.add(n + 0.5, j + 0.5, -(n + 0.5) - (j + 0.5) + 0.3);
  for(int j = 0; j < n; ++j) {
    s.tri(id(n, j), base + j, id(n, j + 1));
    s.tri(id(n, j + 1), base + j, base + j + 1);
  }
  return s;
}

/// A torus (genus 1) from an n x m grid of quads, each cut by a diagonal. Radii R, r. Coordinates
/// rounded to multiples of 2^-20 (exact doubles, reproducible).
inline Soup torus(int n, int m, double R, double r)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  auto round20 = [](double x) { return std::round(x * 1048576.) / 1048576.; };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      const double u = 2 * pi * i / n, v = 2 * pi * j / m;
      s.add(round20((R + r * std::cos(v)) * std::cos(u)), round20((R + r * std::cos(v)) * std::sin(u)),
            round20(r * std::sin(v)));
    }
  auto id = [n, m](int i, int j) { return std::size_t(((i % n + n) % n) * m + ((j % m + m) % m)); };
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < m; ++j) {
      // outward orientation: u increases counter-clockwise around z, v around the tube
      s.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
      s.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
    }
  return s;
}

// ------------------------------------------------------------------------------------------------
// Topological and geometric invariants.
// ------------------------------------------------------------------------------------------------

template <class Mesh>
std::size_t count_boundary_cycles(const Mesh& tm)
{
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor HD;
  std::set<HD> seen;
  std::size_t cycles = 0;
  for(HD h : halfedges(tm)) {
    if(!is_border(h, tm) || seen.count(h))
      continue;
    ++cycles;
    HD g = h;
    do {
      seen.insert(g);
      g = next(g, tm);
    } while(g != h);
  }
  return cycles;
}

template <class Mesh>
std::size_t count_components(const Mesh& tm)
{
  typedef typename boost::graph_traits<Mesh>::face_descriptor FD;
  std::set<FD> seen;
  std::size_t components = 0;
  for(FD f : faces(tm)) {
    if(seen.count(f))
      continue;
    ++components;
    std::vector<FD> stack(1, f);
    seen.insert(f);
    while(!stack.empty()) {
      const FD g = stack.back();
      stack.pop_back();
      for(auto h : CGAL::halfedges_around_face(halfedge(g, tm), tm)) {
        const auto o = opposite(h, tm);
        if(is_border(o, tm))
          continue;
        const FD n = face(o, tm);
        if(seen.insert(n).second)
          stack.push_back(n);
      }
    }
  }
  return components;
}

template <class Mesh>
std::size_t count_isolated_vertices(const Mesh& tm)
{
  std::size_t n = 0;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) == boost::graph_traits<Mesh>::null_halfedge())
      ++n;
  return n;
}

template <class Mesh>
double boundary_length(const Mesh& tm)
{
  const auto vpm = default_vpm(tm);
  double len = 0.;
  for(auto h : halfedges(tm))
    if(is_border(h, tm)) {
      const auto& p = get(vpm, source(h, tm));
      const auto& q = get(vpm, target(h, tm));
      const double dx = CGAL::to_double(q.x()) - CGAL::to_double(p.x());
      const double dy = CGAL::to_double(q.y()) - CGAL::to_double(p.y());
      const double dz = CGAL::to_double(q.z()) - CGAL::to_double(p.z());
      len += std::sqrt(dx * dx + dy * dy + dz * dz);
    }
  return len;
}

/// Exact per-plane vector area: for each oriented supporting plane (normal scaled so that its first
/// non-zero coordinate is +-1, and the offset), the exact sum of the faces' cross products. Equal
/// before and after iff every plane is covered by the same (oriented) area: splits and planar flips
/// keep it exactly when the constructed points are exact (Epeck).
typedef std::tuple<ET, ET, ET, ET> Plane_key;
typedef std::map<Plane_key, std::array<ET, 3> > Plane_areas;

template <class Mesh>
Plane_areas exact_plane_areas(const Mesh& tm)
{
  const auto vpm = default_vpm(tm);
  Plane_areas areas;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const EPoint p = to_exact(get(vpm, source(h, tm)));
    const EPoint q = to_exact(get(vpm, target(h, tm)));
    const EPoint r = to_exact(get(vpm, target(next(h, tm), tm)));
    const EVector c = CGAL::cross_product(q - p, r - p);
    ET lead = !CGAL::is_zero(c.x()) ? c.x() : (!CGAL::is_zero(c.y()) ? c.y() : c.z());
    if(CGAL::is_zero(lead))
      continue; // degenerate faces are reported elsewhere
    if(lead < 0)
      lead = -lead;
    const ET nx = c.x() / lead, ny = c.y() / lead, nz = c.z() / lead;
    const ET d = nx * p.x() + ny * p.y() + nz * p.z();
    auto& a = areas[Plane_key(nx, ny, nz, d)];
    a[0] += c.x();
    a[1] += c.y();
    a[2] += c.z();
  }
  return areas;
}

/// CGAL::is_valid_polygon_mesh() on the mesh without its isolated vertices (CGAL 5.5 counts an
/// isolated vertex as an invalid halfedge structure).
template <class Mesh>
bool is_valid_ignoring_isolated(const Mesh& tm)
{
  if(count_isolated_vertices(tm) == 0)
    return CGAL::is_valid_polygon_mesh(tm);
  Mesh copy = tm;
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> isolated;
  for(auto v : vertices(copy))
    if(halfedge(v, copy) == boost::graph_traits<Mesh>::null_halfedge())
      isolated.push_back(v);
  for(auto v : isolated)
    remove_vertex(v, copy);
  return CGAL::is_valid_polygon_mesh(copy);
}

struct Topology
{
  std::size_t vertices = 0, edges = 0, faces = 0, boundary_cycles = 0, components = 0, isolated = 0;
  long euler() const { return long(vertices) - long(edges) + long(faces); }
};

template <class Mesh>
Topology topology(const Mesh& tm)
{
  Topology t;
  // iterate rather than num_vertices() & co: a Surface_mesh with garbage counts removed elements
  t.vertices = std::size_t(std::distance(vertices(tm).begin(), vertices(tm).end()));
  t.edges = std::size_t(std::distance(edges(tm).begin(), edges(tm).end()));
  t.faces = std::size_t(std::distance(faces(tm).begin(), faces(tm).end()));
  t.boundary_cycles = count_boundary_cycles(tm);
  t.components = count_components(tm);
  t.isolated = count_isolated_vertices(tm);
  return t;
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_UTILS_H
