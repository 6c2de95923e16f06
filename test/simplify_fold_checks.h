// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Fold-overs made by simplify_delaunay_mesh() on thin parts (issue 15, item 2), templated on the
// mesh type (and through it on the kernel):
//
//  - an exact dihedral-angle census, INDEPENDENT of the package's predicates: for an interior edge
//    pq with apices r (face p q r) and s (face q p s), the half-plane normals
//        n_r = (q - p) x (r - p),   n_s = (q - p) x (s - p)
//    give cos(dihedral) = n_r . n_s / (|n_r| |n_s|) (dihedral pi: flat, 0: the faces lie back to
//    back), so "dihedral < theta" for theta <= pi/2 is  n_r . n_s > 0  and
//    (n_r . n_s)^2 > cos^2(theta) |n_r|^2 |n_s|^2, evaluated over Exact_rational for
//    cos^2 = 0 (90 degrees), 1/4 (60 degrees) and 3/4 (30 degrees). A FOLDED edge is one of
//    dihedral angle below 30 degrees (its faces nearly back to back, their normals more than
//    150 degrees apart), the package's definition (simplify_delaunay_mesh() never increases their
//    number); the other two counts are for information;
//  - thin closed solids generated here: an extruded 60-tooth gear, a 0.001-thick plate with
//    13 x 13 holes, a cylinder of height 0.01; each cap is a constrained Delaunay triangulation of
//    the outline (plus interior points), the walls are rectangles cut by a diagonal; optionally
//    under a random rotation (CGAL::Random, fixed seed), then rounded to doubles;
//  - the test body: refine to a Delaunay mesh, check that it has no folded edge, simplify (with
//    every post-condition of simplify_checks.h: Delaunay by the independent checker, valid,
//    Euler characteristic, boundary cycles and components kept, input points only), and count the
//    folded edges of the output.

#ifndef DELAUNAY_MESH_TEST_SIMPLIFY_FOLD_CHECKS_H
#define DELAUNAY_MESH_TEST_SIMPLIFY_FOLD_CHECKS_H

#include "simplify_checks.h"

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Random.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <deque>
#include <iostream>
#include <map>
#include <string>
#include <vector>

namespace dmt {

// ------------------------------------------------------------------------------------------------
// The exact dihedral census.
// ------------------------------------------------------------------------------------------------

struct Dihedral_census
{
  std::size_t interior_edges = 0;
  std::size_t below_90 = 0; // dihedral angle < 90 degrees (sharp, not necessarily folded)
  std::size_t below_60 = 0; // < 60 degrees
  std::size_t below_30 = 0; // < 30 degrees: folded, nearly back to back
  std::size_t degenerate = 0;
  std::string first_fold;
  std::size_t folded() const { return below_30; }
};

inline std::ostream& operator<<(std::ostream& os, const Dihedral_census& c)
{
  return os << c.below_30 << " folded (dihedral < 30 deg; " << c.below_60 << " below 60 deg, " << c.below_90
            << " below 90 deg), of " << c.interior_edges << " interior edges";
}

template <class Mesh>
Dihedral_census dihedral_census(const Mesh& tm)
{
  const auto vpm = default_vpm(tm);
  Dihedral_census c;
  for(const auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    const auto o = opposite(h, tm);
    if(is_border(h, tm) || is_border(o, tm))
      continue;
    ++c.interior_edges;
    const EPoint p = to_exact(get(vpm, source(h, tm))), q = to_exact(get(vpm, target(h, tm)));
    const EPoint r = to_exact(get(vpm, target(next(h, tm), tm))), s = to_exact(get(vpm, target(next(o, tm), tm)));
    const EVector nr = CGAL::cross_product(q - p, r - p), ns = CGAL::cross_product(q - p, s - p);
    const ET d = nr * ns, lr = nr * nr, ls = ns * ns;
    if(CGAL::is_zero(lr) || CGAL::is_zero(ls)) {
      ++c.degenerate;
      continue;
    }
    if(!CGAL::is_positive(d))
      continue;
    ++c.below_90;
    const ET d2 = d * d, l2 = lr * ls;
    if(d2 * 4 > l2)
      ++c.below_60;
    if(d2 * 4 > l2 * 3) {
      if(c.below_30 == 0)
        c.first_fold = point_string(get(vpm, source(h, tm))) + " - " + point_string(get(vpm, target(h, tm)));
      ++c.below_30;
    }
  }
  return c;
}

// ------------------------------------------------------------------------------------------------
// Thin solids: a planar region (outline CCW, holes CW) triangulated by a constrained Delaunay
// triangulation, extruded between z0 and z1.
// ------------------------------------------------------------------------------------------------

typedef std::array<double, 2> P2;
typedef std::vector<P2> Loop;

inline Soup extrude_region(const std::vector<Loop>& loops, const std::vector<P2>& interior, double z0, double z1)
{
  typedef CGAL::Triangulation_vertex_base_with_info_2<std::size_t, Epick> Vb;
  typedef CGAL::Constrained_triangulation_face_base_2<Epick> Fb;
  typedef CGAL::Triangulation_data_structure_2<Vb, Fb> Tds;
  typedef CGAL::Constrained_Delaunay_triangulation_2<Epick, Tds, CGAL::Exact_predicates_tag> CDT;
  typedef CDT::Face_handle Face_handle;

  CDT cdt;
  std::vector<P2> points;
  std::vector<std::vector<std::size_t> > loop_ids;
  for(const Loop& loop : loops) {
    std::vector<CDT::Vertex_handle> vh;
    loop_ids.emplace_back();
    for(const P2& p : loop) {
      vh.push_back(cdt.insert(Epick::Point_2(p[0], p[1])));
      vh.back()->info() = points.size();
      loop_ids.back().push_back(points.size());
      points.push_back(p);
    }
    for(std::size_t i = 0; i < vh.size(); ++i)
      cdt.insert_constraint(vh[i], vh[(i + 1) % vh.size()]);
  }
  for(const P2& p : interior) {
    const auto v = cdt.insert(Epick::Point_2(p[0], p[1]));
    v->info() = points.size();
    points.push_back(p);
  }
  REQUIRE(cdt.number_of_vertices() == points.size()); // no duplicate, no Steiner point

  // Nesting levels: 0 outside, +1 across each constraint; the region is the odd levels.
  std::map<Face_handle, int> level;
  std::deque<std::pair<Face_handle, int> > frontier{{cdt.infinite_face(), 0}};
  while(!frontier.empty()) {
    const auto seed = frontier.front();
    frontier.pop_front();
    if(level.count(seed.first))
      continue;
    std::vector<Face_handle> stack{seed.first};
    level[seed.first] = seed.second;
    while(!stack.empty()) {
      const Face_handle f = stack.back();
      stack.pop_back();
      for(int i = 0; i < 3; ++i) {
        const Face_handle n = f->neighbor(i);
        if(level.count(n))
          continue;
        if(f->is_constrained(i)) {
          frontier.push_back({n, seed.second + 1});
        } else {
          level[n] = seed.second;
          stack.push_back(n);
        }
      }
    }
  }

  Soup s;
  const std::size_t n = points.size();
  for(const P2& p : points)
    s.add(p[0], p[1], z1); // top: index i
  for(const P2& p : points)
    s.add(p[0], p[1], z0); // bottom: index n + i
  for(auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if(level[f] % 2 != 1)
      continue;
    const std::size_t a = f->vertex(0)->info(), b = f->vertex(1)->info(), c = f->vertex(2)->info();
    s.tri(a, b, c);             // counter-clockwise seen from +z
    s.tri(n + a, n + c, n + b); // seen from -z
  }
  // Walls: the region lies left of each loop edge A -> B (outline CCW, holes CW), so the top has
  // the directed edge A -> B; the wall rectangle is (B, A, A', B').
  for(const auto& ids : loop_ids)
    for(std::size_t i = 0; i < ids.size(); ++i) {
      const std::size_t A = ids[i], B = ids[(i + 1) % ids.size()];
      s.tri(B, A, n + A);
      s.tri(B, n + A, n + B);
    }
  return s;
}

inline Loop regular_polygon(double cx, double cy, double r, int k, bool ccw, double phase = 0.)
{
  const double pi = 3.14159265358979323846;
  Loop l;
  for(int i = 0; i < k; ++i) {
    const double a = phase + 2 * pi * (ccw ? i : -i) / k;
    l.push_back({{cx + r * std::cos(a), cy + r * std::sin(a)}});
  }
  return l;
}

inline std::vector<P2> disk_grid(double radius, double spacing)
{
  std::vector<P2> g;
  const int m = int(radius / spacing) + 1;
  for(int i = -m; i <= m; ++i)
    for(int j = -m; j <= m; ++j) {
      const double x = i * spacing, y = j * spacing;
      if(x * x + y * y < radius * radius)
        g.push_back({{x, y}});
    }
  return g;
}

/// An extruded spur gear: `teeth` trapezoidal teeth between the radii 0.85 and 1, `thickness` thick.
inline Soup gear(int teeth = 60, double thickness = 0.02)
{
  const double pi = 3.14159265358979323846;
  const double r_root = 0.85, r_tip = 1.;
  Loop outline;
  for(int t = 0; t < teeth; ++t) {
    const double a = 2 * pi * t / teeth, p = 2 * pi / teeth;
    for(const auto& rf : {std::make_pair(r_root, 0.), std::make_pair(r_root, 0.4), std::make_pair(r_tip, 0.5),
                          std::make_pair(r_tip, 0.9)})
      outline.push_back({{rf.first * std::cos(a + rf.second * p), rf.first * std::sin(a + rf.second * p)}});
  }
  return extrude_region({outline}, disk_grid(0.78, 0.06), -thickness / 2, thickness / 2);
}

/// A square plate [0,1]^2, `thickness` thick, with n x n octagonal holes.
inline Soup holed_plate(int n = 13, double thickness = 0.001)
{
  const double cell = 1. / n, half = cell / 2;
  Loop outline;
  const int k = 2 * n; // perimeter points every half cell
  for(int i = 0; i < k; ++i) outline.push_back({{i * half, 0.}});
  for(int i = 0; i < k; ++i) outline.push_back({{1., i * half}});
  for(int i = 0; i < k; ++i) outline.push_back({{1. - i * half, 1.}});
  for(int i = 0; i < k; ++i) outline.push_back({{0., 1. - i * half}});
  std::vector<Loop> loops{outline};
  for(int i = 0; i < n; ++i)
    for(int j = 0; j < n; ++j)
      loops.push_back(regular_polygon((i + 0.5) * cell, (j + 0.5) * cell, 0.35 * cell, 8, false));
  std::vector<P2> interior; // cell corners and edge midpoints off the outline
  for(int i = 1; i < k; ++i)
    for(int j = 1; j < k; ++j)
      if(i % 2 == 0 || j % 2 == 0)
        interior.push_back({{i * half, j * half}});
  return extrude_region(loops, interior, -thickness / 2, thickness / 2);
}

/// A closed cylinder of radius 1 and height `height`, 64 segments.
inline Soup flat_cylinder(double height = 0.01, int segments = 64)
{
  return extrude_region({regular_polygon(0., 0., 1., segments, true)}, disk_grid(0.9, 0.125), -height / 2, height / 2);
}

/// The soup rotated by a uniformly random rotation (unit quaternion of Shoemake's method from
/// `rng`), coordinates rounded to doubles.
inline Soup randomly_rotated(Soup s, CGAL::Random& rng)
{
  const double pi = 3.14159265358979323846;
  const double u1 = rng.get_double(), u2 = rng.get_double(), u3 = rng.get_double();
  const double a = std::sqrt(1 - u1) * std::sin(2 * pi * u2), b = std::sqrt(1 - u1) * std::cos(2 * pi * u2);
  const double c = std::sqrt(u1) * std::sin(2 * pi * u3), d = std::sqrt(u1) * std::cos(2 * pi * u3);
  const double R[3][3] = {{1 - 2 * (b * b + c * c), 2 * (a * b - c * d), 2 * (a * c + b * d)},
                          {2 * (a * b + c * d), 1 - 2 * (a * a + c * c), 2 * (b * c - a * d)},
                          {2 * (a * c - b * d), 2 * (b * c + a * d), 1 - 2 * (a * a + b * b)}};
  for(auto& p : s.points) {
    const std::array<double, 3> q = p;
    for(int i = 0; i < 3; ++i)
      p[i] = R[i][0] * q[0] + R[i][1] * q[1] + R[i][2] * q[2];
  }
  return s;
}

// ------------------------------------------------------------------------------------------------
// The test body.
// ------------------------------------------------------------------------------------------------

struct Fold_run
{
  Dihedral_census input, output;
  DM::Simplification_statistics stats;
};

/// Builds `soup`, refines it, checks that it has no folded edge, simplifies it to `target` with
/// every post-condition of simplify_checks.h, and checks that the output has no folded edge.
template <class Mesh>
Fold_run simplify_thin_part(const Soup& soup, std::size_t target, const std::string& what)
{
  INFO(what);
  Mesh tm = build_mesh<Mesh>(soup);
  REQUIRE(CGAL::is_closed(tm));
  REQUIRE(CGAL::Polygon_mesh_processing::is_outward_oriented(tm));
  DM::refine_to_delaunay_mesh(tm);
  collect_garbage_if_any(tm);
  Fold_run run;
  run.input = dihedral_census(tm);
  std::cout << what << ": refined to " << live_vertices(tm) << " V; input: " << run.input << std::endl;
  REQUIRE(run.input.degenerate == 0);
  REQUIRE(run.input.folded() == 0);
  run.stats = simplify_and_check(tm, target, what);
  run.output = dihedral_census(tm);
  std::cout << "  output: " << run.output << std::endl;
  INFO("first folded edge: " << run.output.first_fold);
  CHECK(run.output.degenerate == 0);
  CHECK(run.output.folded() == 0);
  return run;
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_SIMPLIFY_FOLD_CHECKS_H
