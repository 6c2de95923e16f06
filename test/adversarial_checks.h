// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Adversarial inputs, generated, the same for every kernel (test_adversarial_sm_epick.cpp and
// test_adversarial_sm_epeck.cpp run them all, so each input goes through both kernels): needles
// and caps, nearly coplanar neighbours, long thin strips, tiny and huge-with-offset scales, a
// vertex of valence 1200, many components, genus 6, a mesh that is already Delaunay (nothing
// changes), a planar one (flips only). Every refinement is checked by refine_and_check()
// (refine_checks.h): exactly Delaunay by the independent checker, input vertices bit for bit, new
// vertices on their input edges (exactly with Epeck), Euler characteristic, boundary cycles,
// components, area; some results are simplified and checked (simplify_checks.h).

#ifndef DELAUNAY_MESH_TEST_ADVERSARIAL_CHECKS_H
#define DELAUNAY_MESH_TEST_ADVERSARIAL_CHECKS_H

#include "simplify_checks.h"

#include <CGAL/Random.h>

#include <cmath>
#include <map>
#include <set>
#include <string>
#include <tuple>

namespace dmt {
namespace adversarial {

const double pi = 3.14159265358979323846;

/// Rounds to a multiple of 2^-20 (exact, reproducible doubles).
inline double r20(double x) { return std::round(x * 1048576.) / 1048576.; }

/// A bipyramid over a regular n-gon of radius 1 with apexes at (ax, 0, +-height): for a large
/// height every face is a needle (apex angle about 2 pi / (n height)); an apex near the rim
/// (ax close to 1) with a small height makes caps.
inline Soup needle_bipyramid(int n, double height, double ax = 0.)
{
  std::vector<std::array<double, 2> > eq;
  for(int i = 0; i < n; ++i)
    eq.push_back({{r20(std::cos(2 * pi * i / n)), r20(std::sin(2 * pi * i / n))}});
  return bipyramid(eq, {{ax, 0., height}}, {{ax, 0., -height}});
}

/// A bipyramid over a pentagon with two equator vertices 0.01 apart and apexes at
/// (0.3, 0.1, +-10): needles at the short edge and along the tall faces.
inline Soup needle_bipyramid_irregular()
{
  std::vector<std::array<double, 2> > eq;
  for(double a : {0., 0.01, 0.02, 2.5, 4.0})
    eq.push_back({{r20(std::cos(a)), r20(std::sin(a))}});
  return bipyramid(eq, {{0.3, 0.1, 10.}}, {{0.3, 0.1, -10.}});
}

/// A bipyramid over the square [-1,1]^2 whose apexes lie eps from the middle of two equator edges:
/// angles within about eps of pi (caps) facing those edges, and needles next to them.
inline Soup cap_bipyramid(double eps)
{
  return bipyramid({{{-1., -1.}}, {{1., -1.}}, {{1., 1.}}, {{-1., 1.}}}, {{1. - eps, 0., eps}},
                   {{0., 1. - eps, -eps}});
}

/// A k x k grid (spacing 1/8) in z = 0 whose interior vertices are jittered in the plane and lifted
/// by +-(1 to 2) 2^-40 (so neighbouring triangles are nearly, not exactly, coplanar), with
/// pseudo-random diagonals.
/// Not CGAL::make_grid(): it cuts every square along the same diagonal, and the random diagonals
/// give the NLD edges between nearly coplanar triangles the test is about.
inline Soup nearly_coplanar_grid(int k, unsigned seed)
{
  Soup s;
  CGAL::Random random(seed);
  auto next_bit = [&random]() { return random.get_bool(); };
  auto id = [k](int i, int j) { return std::size_t(i * (k + 1) + j); };
  for(int i = 0; i <= k; ++i)
    for(int j = 0; j <= k; ++j) {
      const bool interior = i > 0 && j > 0 && i < k && j < k;
      double m = 1.;
      for(int b = 0; b < 8; ++b)
        m += next_bit() * std::ldexp(1., -b - 1);
      const double z = interior ? ((next_bit() ? m : -m) * std::ldexp(1., -40)) : 0.;
      // jittered in the plane too (a square's diagonal would be cocircular, hence Delaunay)
      const double dx = interior ? (int(next_bit()) * 2 + int(next_bit()) - 1.5) / 8. : 0.;
      const double dy = interior ? (int(next_bit()) * 2 + int(next_bit()) - 1.5) / 8. : 0.;
      s.add((i + dx) / 8., (j + dy) / 8., z);
    }
  for(int i = 0; i < k; ++i)
    for(int j = 0; j < k; ++j) {
      if(next_bit()) {
        s.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        s.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        s.tri(id(i, j), id(i + 1, j), id(i, j + 1));
        s.tri(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
  return s;
}

/// A closed double cone over an n-gon in z = 0 (radius 1, every other vertex pulled in by
/// `zigzag`) with apexes at (0, 0, +-h): two vertices of valence n.
inline Soup double_cone(int n, double h, double zigzag)
{
  std::vector<std::array<double, 2> > eq;
  for(int i = 0; i < n; ++i) {
    const double r = (i % 2) ? 1. - zigzag : 1.;
    eq.push_back({{r20(r * std::cos(2 * pi * i / n)), r20(r * std::sin(2 * pi * i / n))}});
  }
  return bipyramid(eq, {{0., 0., h}}, {{0., 0., -h}});
}

/// A planar disk: a regular n-gon fanned from its centre (valence n), already Delaunay for n >= 4.
inline Soup planar_fan(int n)
{
  Soup s;
  const std::size_t c = s.add(0., 0., 0.);
  for(int i = 0; i < n; ++i)
    s.add(r20(std::cos(2 * pi * i / n)), r20(std::sin(2 * pi * i / n)), 0.);
  for(int i = 0; i < n; ++i)
    s.tri(c, 1 + std::size_t(i), 1 + std::size_t((i + 1) % n));
  return s;
}

/// A planar grid in the plane z = x + y (dyadic coordinates: exactly planar) with its interior
/// vertices jittered by multiples of 1/16 and pseudo-random diagonals: its NLD edges are all
/// flippable, its boundary edges face angles of at most 90 degrees: flips only, no split.
/// Not CGAL::make_grid(): the random interior diagonals are the flippable NLD edges, and the
/// boundary squares need the diagonal that keeps the boundary angles at most 90 degrees.
inline Soup planar_jittered_grid(int k, unsigned seed)
{
  Soup s;
  CGAL::Random random(seed);
  auto rnd = [&random](int m) { return random.get_int(0, m); }; // in [0, m)
  auto id = [k](int i, int j) { return std::size_t(i * (k + 1) + j); };
  for(int i = 0; i <= k; ++i)
    for(int j = 0; j <= k; ++j) {
      const bool interior = i > 0 && j > 0 && i < k && j < k;
      const double x = i + (interior ? (rnd(5) - 2) / 16. : 0.);
      const double y = j + (interior ? (rnd(5) - 2) / 16. : 0.);
      s.add(x, y, x + y);
    }
  for(int i = 0; i < k; ++i)
    for(int j = 0; j < k; ++j) {
      // boundary squares get the diagonal that keeps the angle facing the boundary at most 90 degrees
      const bool border = i == 0 || j == 0 || i == k - 1 || j == k - 1;
      if(border || rnd(2)) {
        s.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        s.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        s.tri(id(i, j), id(i + 1, j), id(i, j + 1));
        s.tri(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
  return s;
}

/// The boundary of a plate of (2g+1) x 3 x 1 unit voxels with g square holes (at x = 1, 3, ...,
/// 2g-1 in the middle row): a closed surface of genus g, each unit square cut by a diagonal, then
/// bent by z += 0.15 sin(x) cos(y) so that it is nowhere flat.
inline Soup genus_plate(int g)
{
  const int nx = 2 * g + 1, ny = 3;
  std::set<std::tuple<int, int, int> > voxels;
  for(int x = 0; x < nx; ++x)
    for(int y = 0; y < ny; ++y)
      if(!(y == 1 && x % 2 == 1))
        voxels.emplace(x, y, 0);
  Soup s;
  std::map<std::tuple<int, int, int>, std::size_t> index;
  auto vid = [&](int x, int y, int z) {
    const auto key = std::make_tuple(x, y, z);
    auto it = index.find(key);
    if(it != index.end())
      return it->second;
    const double bx = x * 1.25, by = y * 1.25, bz = z * 1.25;
    const std::size_t v = s.add(bx, by, r20(bz + 0.15 * std::sin(bx) * std::cos(by)));
    index.emplace(key, v);
    return v;
  };
  // each face of a voxel whose neighbour across it is empty, oriented outwards
  const int dirs[6][3] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  for(const auto& v : voxels) {
    const int x = std::get<0>(v), y = std::get<1>(v), z = std::get<2>(v);
    for(const auto& d : dirs) {
      if(voxels.count(std::make_tuple(x + d[0], y + d[1], z + d[2])))
        continue;
      // the four corners of the face, counter-clockwise seen from outside
      int axis = d[0] ? 0 : (d[1] ? 1 : 2);
      const int sign = d[0] + d[1] + d[2];
      int base[3] = {x, y, z};
      if(sign > 0)
        base[axis] += 1;
      const int u = (axis + 1) % 3, w = (axis + 2) % 3;
      int c[4][3];
      for(int k = 0; k < 4; ++k)
        for(int a = 0; a < 3; ++a)
          c[k][a] = base[a];
      c[1][u] += 1;
      c[2][u] += 1;
      c[2][w] += 1;
      c[3][w] += 1;
      std::size_t q[4];
      for(int k = 0; k < 4; ++k)
        q[k] = vid(c[k][0], c[k][1], c[k][2]);
      if(sign > 0) {
        s.tri(q[0], q[1], q[2]);
        s.tri(q[0], q[2], q[3]);
      } else {
        s.tri(q[0], q[2], q[1]);
        s.tri(q[0], q[3], q[2]);
      }
    }
  }
  return s;
}

/// `s` scaled by `factor` about the origin, then translated by `offset` on every axis.
inline Soup scaled(const Soup& s, double factor, double offset)
{
  Soup t = s;
  for(auto& p : t.points)
    for(double& c : p)
      c = c * factor + offset;
  return t;
}

/// Many small components: `n` copies of a toy model, a butterfly and an obtuse strip.
inline Soup many_components(int n)
{
  Soup s;
  for(int i = 0; i < n; ++i) {
    const double dx = 5. * (i % 10), dy = 5. * (i / 10);
    s.append(toy_model(), dx, dy, 0.);
    s.append(butterfly(), dx, dy, 10.);
    s.append(obtuse_strip(3, 0.25, 0.125), dx, dy, 20.);
  }
  return s;
}

/// Whether `a` and `b` have the same vertices (points, bit for bit) and the same faces.
template <class Mesh>
bool same_mesh(const Mesh& a, const Mesh& b)
{
  return Surface_state<Mesh>(a) == Surface_state<Mesh>(b);
}

// ------------------------------------------------------------------------------------------------
// The test bodies.
// ------------------------------------------------------------------------------------------------

template <class Mesh>
void needles_and_caps(const std::string& tag)
{
  {
    Mesh tm = build_mesh<Mesh>(needle_bipyramid_irregular());
    refine_and_check(tm, tag + " irregular needle bipyramid");
    collect_garbage_if_any(tm);
    simplify_and_check(tm, 6, tag + " irregular needle bipyramid, simplified");
  }
  for(double eps : {1e-3, 1e-6}) {
    Mesh tm = build_mesh<Mesh>(cap_bipyramid(eps));
    const Exact_report rep = exact_delaunay_report(tm);
    CHECK(rep.non_flippable_nld >= 2);
    refine_and_check(tm, tag + " cap bipyramid, eps " + std::to_string(eps));
  }
  for(double w : {1e-3, 1e-5}) { // boundary caps: every boundary edge faces an angle near pi
    Mesh tm = build_mesh<Mesh>(obtuse_strip(12, w, 0.125));
    const auto st = refine_and_check(tm, tag + " obtuse strip, width " + std::to_string(w));
    CHECK(st.boundary_splits >= 11);
  }
}

template <class Mesh>
void nearly_coplanar(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(nearly_coplanar_grid(8, 7u));
  const Exact_report rep = exact_delaunay_report(tm);
  INFO("NLD before: flippable " << rep.flippable_nld << ", non-flippable " << rep.non_flippable_nld);
  CHECK(rep.flippable_nld == 0); // no two neighbours are coplanar
  CHECK(rep.non_flippable_nld > 0);
  const auto st = refine_and_check(tm, tag + " nearly coplanar grid (+-2^-40)");
  CHECK(st.splits > 0);
}

template <class Mesh>
void long_thin_strip(const std::string& tag)
{
  // 2 x 200 triangles 400 units long and 0.01 wide, folded every other vertex
  Mesh tm = build_mesh<Mesh>(obtuse_strip(200, 0.01, 0.005));
  refine_and_check(tm, tag + " long thin strip (400 x 0.01)");
}

template <class Mesh>
void extreme_scales(const std::string& tag)
{
  const Soup torus_soup = torus(16, 6, 3., 1.);
  {
    Mesh tm = build_mesh<Mesh>(scaled(torus_soup, 1e-7, 0.));
    refine_and_check(tm, tag + " torus scaled by 1e-7");
  }
  {
    Mesh tm = build_mesh<Mesh>(scaled(torus_soup, 1e5, 1e6));
    refine_and_check(tm, tag + " torus scaled by 1e5, offset 1e6");
    collect_garbage_if_any(tm);
    simplify_and_check(tm, 20, tag + " torus scaled by 1e5, offset 1e6, simplified");
  }
  {
    // Tiny features far from the origin: the coordinates' ulp (1.2e-10) is 1e-3 of the features.
    Mesh tm = build_mesh<Mesh>(scaled(toy_model(), 1e-7, 1e6));
    typedef typename Mesh_types<Mesh>::Point Point;
    if constexpr(is_exact_construction_point<Point>()) {
      refine_and_check(tm, tag + " toy model scaled by 1e-7, offset 1e6"); // exact: area kept exactly
    } else {
      // Epick rounds each split point to that ulp: the output is exactly Delaunay on its stored
      // points, input vertices are kept, but the area is kept only to rounding (measured 1.2e-6
      // relative), so the 1e-9 of check_surface_kept() does not apply.
      const Snapshot<Mesh> s = take_snapshot(tm);
      REQUIRE_NOTHROW(DM::refine_to_delaunay_mesh(tm));
      const Exact_report rep = exact_delaunay_report(tm);
      CHECK(rep.delaunay());
      CHECK(DM::is_delaunay_mesh(tm));
      for(std::size_t i = 0; i < s.vertices.size(); ++i)
        CHECK(identical_points(get(default_vpm(tm), s.vertices[i]), s.points[i]));
      CHECK(topology(tm).euler() == s.topo.euler());
      CHECK(close_rel(CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm)), s.area, 1e-4));
    }
  }
}

template <class Mesh>
void high_valence(const std::string& tag)
{
  {
    Mesh tm = build_mesh<Mesh>(double_cone(1200, 3., 0.)); // two vertices of valence 1200, needles
    refine_and_check(tm, tag + " double cone, 1200 sectors, height 3");
  }
  {
    // a planar fan with a zigzag rim: every spoke to an inner rim vertex faces two obtuse angles,
    // and is flipped (the centre loses half its valence)
    Soup fan = planar_fan(1200);
    for(std::size_t i = 2; i < fan.points.size(); i += 2)
      for(int c = 0; c < 2; ++c)
        fan.points[i][c] = r20(fan.points[i][c] * 0.99);
    Mesh tm = build_mesh<Mesh>(fan);
    CHECK(exact_delaunay_report(tm).flippable_nld > 0);
    const auto st = refine_and_check(tm, tag + " planar fan, 1200 sectors, zigzag rim");
    CHECK(st.flips > 0);
  }
}

/// Termination: a zigzag rim out of the plane (a double cone of valence 120, height 0.05) makes the
/// splits of the paper's rule cascade (beyond 25,000 splits); the default rule finishes: about
/// 11,500 splits with a visitor (the local rule alone), about 1,800 without (its last resort). On
/// the same cone of valence 1200 a cap below what the default rule needs stops it, and the input
/// comes back exactly (that it finishes without a cap: `cascade_1200_finishes()`).
template <class Mesh>
void cascade_finishes(const std::string& tag)
{
  {
    // with a visitor (refine_and_check's): the local rule alone, one run
    Mesh tm = build_mesh<Mesh>(double_cone(120, 0.05, 0.01));
    const auto st = refine_and_check(tm, tag + " zigzag double cone, 120 sectors, default rule",
                                     DMP::maximum_number_of_splits(50000));
    INFO(tag << " zigzag double cone, 120 sectors, local rule: " << st.splits << " splits");
    CHECK(st.splits < 20000);
  }
  {
    // without: the last resort (the run cascades) finds a much smaller Delaunay mesh
    Mesh tm = build_mesh<Mesh>(double_cone(120, 0.05, 0.01));
    const Snapshot<Mesh> s = take_snapshot(tm);
    const auto st = DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(50000));
    INFO(tag << " zigzag double cone, 120 sectors, last resort: " << st.splits << " splits");
    CHECK(st.splits < 5000);
    CHECK(DM::is_delaunay_mesh(tm));
    CHECK(exact_delaunay_report(tm).nld() == 0);
    check_surface_kept(tm, s, tag + " zigzag double cone, 120 sectors, last resort");
  }
  {
    Mesh tm = build_mesh<Mesh>(double_cone(1200, 0.05, 0.01));
    const Surface_state<Mesh> before(tm);
    bool capped = false;
    try {
      DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(3000));
    } catch(const DM::Split_limit_exceeded&) {
      capped = true;
    } catch(const DM::Precision_limit_reached&) {
      capped = true;
    }
    if(!capped)
      CHECK(DM::is_delaunay_mesh(tm));
    else
      CHECK(Surface_state<Mesh>(tm) == before);
  }
}

/// Termination on the zigzag cone of valence 1200, height 0.05 (issue 9): the local rule is stopped
/// at 8 splits per NLD edge, the last resort's Dyer run finishes and bounds the others. Measured:
/// 270,602 splits with Epick (16-22 s), 289,587 with Epeck (73-304 s, too long for a test:
/// benchmark/RESULTS.md); before, the default rule did not finish. Delaunay, the surface kept.
template <class Mesh>
void cascade_1200_finishes(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(double_cone(1200, 0.05, 0.01));
  const Snapshot<Mesh> s = take_snapshot(tm);
  const auto st = DM::refine_to_delaunay_mesh(tm); // no cap
  INFO(tag << " zigzag double cone, 1200 sectors: " << st.splits << " splits");
  CHECK(st.splits > 0);
  CHECK(st.splits < 400000);
  CHECK(DM::is_delaunay_mesh(tm));
  CHECK(exact_delaunay_report(tm).nld() == 0);
  check_surface_kept(tm, s, tag + " zigzag double cone, 1200 sectors");
}

/// Resource safety: the paper's rule (GEOMETRY_AWARE, kept as it is) still cascades on that cone.
/// The cap stops it with Split_limit_exceeded, and the refinement is rolled back: the input comes
/// back exactly, and the memory used is bounded by the cap (each split adds 1 vertex, 3 edges,
/// 2 faces and one journal entry of constant size), never by the cascade.
template <class Mesh>
void split_cap_on_an_exploding_mesh(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(double_cone(1200, 0.05, 0.01));
  const Surface_state<Mesh> before(tm);
  const std::size_t cap = 3000;
  bool capped = false;
  try {
    DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(cap, DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE)));
  } catch(const DM::Split_limit_exceeded& e) {
    capped = true;
    CHECK(e.limit() == cap);
  } catch(const DM::Precision_limit_reached&) {
    capped = true; // Epick: the cascade can run out of double parameters first; rolled back too
  }
  INFO(tag << " zigzag double cone, GEOMETRY_AWARE, cap " << cap);
  CHECK(capped);
  CHECK(Surface_state<Mesh>(tm) == before);
  CHECK(topology(tm).vertices == 1202);
  CHECK(is_valid_ignoring_isolated(tm));
}

template <class Mesh>
void components(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(many_components(60));
  CHECK(count_components(tm) == 180);
  CHECK(count_boundary_cycles(tm) == 120);
  refine_and_check(tm, tag + " 180 components");
  collect_garbage_if_any(tm);
  // the simplification keeps every component (and boundary cycle), whatever the target
  simplify_and_check(tm, 4 * 180, tag + " 180 components, simplified");
}

template <class Mesh>
void high_genus(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(genus_plate(6));
  CHECK(topology(tm).euler() == 2 - 2 * 6);
  CHECK(count_boundary_cycles(tm) == 0);
  refine_and_check(tm, tag + " genus-6 plate");
  CHECK(topology(tm).euler() == -10);
  collect_garbage_if_any(tm);
  const std::size_t n = live_vertices(tm);
  simplify_and_check(tm, n / 2, tag + " genus-6 plate, simplified to half");
  CHECK(topology(tm).euler() == -10);
}

template <class Mesh>
void already_delaunay(const std::string& tag)
{
  const Mesh input = build_mesh<Mesh>(planar_fan(1200));
  REQUIRE(exact_delaunay_report(input).nld() == 0);
  Mesh tm = input;
  const auto st = refine_and_check(tm, tag + " planar fan of 1200 triangles (already Delaunay)");
  CHECK(st.splits == 0);
  CHECK(st.flips == 0);
  CHECK(st.nld_before.total() == 0);
  CHECK(same_mesh(tm, input)); // same vertices, points and faces
  CHECK(num_halfedges(tm) == num_halfedges(input));
}

template <class Mesh>
void planar_everywhere(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(planar_jittered_grid(12, 3u));
  const Exact_report rep = exact_delaunay_report(tm);
  REQUIRE(rep.boundary_nld == 0);
  CHECK(rep.non_flippable_nld == 0);
  REQUIRE(rep.flippable_nld > 0);
  const auto st = refine_and_check(tm, tag + " planar jittered grid");
  CHECK(st.splits == 0);
  CHECK(st.flips >= rep.flippable_nld);
  CHECK(topology(tm).vertices == topology(build_mesh<Mesh>(planar_jittered_grid(12, 3u))).vertices);
}

} // namespace adversarial
} // namespace dmt

#endif // DELAUNAY_MESH_TEST_ADVERSARIAL_CHECKS_H
