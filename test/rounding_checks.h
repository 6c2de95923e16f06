// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Where the refinement stores its split points, checked independently (exact rationals): with an
// exact kernel exactly on the input edge; with `round_split_points(true)` the nearest double point
// to that exact point; with a kernel that constructs in double within 5 * 2^-53 * max(|a_i|, |b_i|)
// per coordinate. And the statistics report the largest deviation. Issue 15, item 1: a bumpy grid
// of edges ~4e-6 far from the origin, where one ulp is 1.5 % of an edge.

#ifndef DELAUNAY_MESH_TEST_ROUNDING_CHECKS_H
#define DELAUNAY_MESH_TEST_ROUNDING_CHECKS_H

#include "refine_checks.h"

#include <CGAL/Random.h>

#include <cmath>
#include <limits>

namespace dmt {

/// An n x n grid of edge h with bumps of height ~h, translated by `offset` (exact doubles after
/// the translation: the coordinates are rounded once, here, and the mesh is what they are).
/// Not CGAL::make_grid(): its squares all get the same diagonal, these alternate ((i + j) % 2);
/// make_grid() would be another input than the one the issue-15 checks were written and run on.
inline Soup translated_bumpy_grid(int n, double h, const std::array<double, 3>& offset, unsigned seed)
{
  CGAL::Random random(seed);
  Soup s;
  for(int j = 0; j < n; ++j)
    for(int i = 0; i < n; ++i)
      s.add(i * h + offset[0], j * h + offset[1],
            h * (0.8 * std::sin(i * 1.3) * std::cos(j * 0.7) + 0.3 * random.get_double()) + offset[2]);
  for(int j = 0; j + 1 < n; ++j)
    for(int i = 0; i + 1 < n; ++i) {
      const std::size_t a = std::size_t(j * n + i), b = a + 1, c = a + std::size_t(n), d = c + 1;
      if((i + j) % 2) {
        s.tri(a, b, d);
        s.tri(a, d, c);
      } else {
        s.tri(a, b, c);
        s.tri(b, d, c);
      }
    }
  return s;
}

/// `s` under a random rotation about its centroid, then translated by `offset`.
inline Soup rotated_and_translated(Soup s, unsigned seed, const std::array<double, 3>& offset)
{
  CGAL::Random random(seed);
  // A random unit quaternion gives a uniform rotation.
  double q[4];
  double norm = 0.;
  for(double& c : q) {
    c = random.get_double(-1., 1.);
    norm += c * c;
  }
  for(double& c : q)
    c /= std::sqrt(norm);
  const double w = q[0], x = q[1], y = q[2], z = q[3];
  const double R[3][3] = {{1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)},
                          {2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)},
                          {2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)}};
  std::array<double, 3> c{{0., 0., 0.}};
  for(const auto& p : s.points)
    for(int i = 0; i < 3; ++i)
      c[i] += p[i] / double(s.points.size());
  for(auto& p : s.points) {
    const double d[3] = {p[0] - c[0], p[1] - c[1], p[2] - c[2]};
    for(int i = 0; i < 3; ++i)
      p[i] = R[i][0] * d[0] + R[i][1] * d[1] + R[i][2] * d[2] + offset[i];
  }
  return s;
}

/// Refines `soup` into a `Mesh` (with or without `round_split_points`) and checks every new vertex
/// against the exact point of its input edge, and the statistics against what is measured here.
template <class Mesh>
void check_split_point_storage(const Soup& soup, bool round, const std::string& what)
{
  typedef Mesh_types<Mesh> MT;
  typedef typename MT::Point Point;
  INFO(what << (round ? ", round_split_points(true)" : ""));
  Mesh tm = build_mesh<Mesh>(soup);
  Snapshot<Mesh> input = take_snapshot(tm);
  input.exact = input.exact && !round; // rounded points leave the input's planes by up to half an ulp
  auto origins = get(CGAL::dynamic_vertex_property_t<typename MT::Origin>(), tm);
  typename Recording_visitor<typename MT::VD>::Log log;
  Recording_visitor<typename MT::VD> visitor(&log);
  const DM::Refinement_statistics stats =
      DM::refine_to_delaunay_mesh(tm, DMP::round_split_points(round, DMP::vertex_origin_map(origins)).visitor(visitor));
  REQUIRE(stats.splits > 0);
  std::vector<typename MT::VD> inserted;
  for(const auto& record : log.split_log)
    inserted.push_back(record.first);
  REQUIRE(inserted.size() == stats.splits);
  // Input vertices bit for bit, topology, and (exactly with an exact kernel) the area on every
  // supporting plane. Far from the origin an ulp is ~1.5 % of an edge of the grid: areas and lengths
  // measured in double are only good to ~1e-3 there.
  check_surface_kept(tm, input, what, 1e-3);
  const Exact_report report = exact_delaunay_report(tm);
  CHECK(report.degenerate_faces == 0);
  CHECK(report.nld() == 0);

  const double u = std::ldexp(1., -53);
  const ET half(0.5);
  double largest = 0.;
  std::size_t exactly_on_edge = 0;
  for(const typename MT::VD v : inserted) {
    const typename MT::Origin o = get(origins, v);
    const EPoint a = to_exact(get(CGAL::vertex_point, tm, o.source));
    const EPoint b = to_exact(get(CGAL::vertex_point, tm, o.target));
    const EPoint x = a + ET(o.t) * (b - a); // the exact point the vertex stands for
    const Point& stored = get(CGAL::vertex_point, tm, v);
    const EPoint p = to_exact(stored);
    largest = (std::max)(largest, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, x))));
    if(p == x)
      ++exactly_on_edge;
    if(is_exact_construction_point<Point>() && !round) {
      // exactly on its input edge, strictly between its ends: at a + t (b - a), or (issue 10) at
      // the exact foot of an apex, whose parameter o.t is then the double nearest to the exact one
      CHECK(CGAL::collinear(a, p, b));
      CHECK(CGAL::collinear_are_strictly_ordered_along_line(a, p, b));
      const double t_exact = CGAL::to_double(((p - a) * (b - a)) / (b - a).squared_length());
      CHECK((p == x || std::abs(t_exact - o.t) <= 4 * std::numeric_limits<double>::epsilon() * std::abs(o.t)));
      continue;
    }
    for(int i = 0; i < 3; ++i) {
      const double pi = CGAL::to_double(p[i]);
      REQUIRE(ET(pi) == p[i]); // a double
      const ET err = CGAL::abs(p[i] - x[i]);
      if(round) { // nearest: no double on either side is closer
        const double below = std::nextafter(pi, -std::numeric_limits<double>::infinity());
        const double above = std::nextafter(pi, std::numeric_limits<double>::infinity());
        CHECK(err <= CGAL::abs(ET(below) - x[i]));
        CHECK(err <= CGAL::abs(ET(above) - x[i]));
        CHECK(err <= half * (ET(above) - ET(pi)) + half * (ET(pi) - ET(below)));
      } else {
        const double m = (std::max)(std::abs(CGAL::to_double(a[i])), std::abs(CGAL::to_double(b[i])));
        CHECK(err <= ET(5. * u * m) + ET(std::numeric_limits<double>::denorm_min() * 4));
      }
    }
  }
  INFO("largest deviation measured " << largest << ", reported " << stats.largest_split_point_deviation << "; "
                                     << exactly_on_edge << " of " << inserted.size() << " exactly on their edge");
  if(is_exact_construction_point<Point>() && !round) {
    CHECK(stats.largest_split_point_deviation == 0.);
  } else {
    // The statistic is measured with error-free transformations: it agrees to about 1e-15.
    CHECK(std::abs(stats.largest_split_point_deviation - largest) <= 1e-9 * largest + 1e-300);
    // Relative to the shortest edge at the vertex (a split point near another vertex has short edges).
    CHECK(stats.largest_relative_split_point_deviation > 0.);
    CHECK(stats.largest_relative_split_point_deviation < 0.5);
  }
}

/// The grid of issue 15 and a real mesh far from the origin, each also rotated.
template <class Mesh>
void rounding_cases(bool round, const std::string& tag)
{
  const std::array<double, 3> far{{1e8, -1e8, 3e8}};
  check_split_point_storage<Mesh>(translated_bumpy_grid(31, 4e-6, far, 1), round, tag + " bumpy grid at 3e8");
  check_split_point_storage<Mesh>(rotated_and_translated(translated_bumpy_grid(31, 4e-6, {{0., 0., 0.}}, 2), 7, far),
                                  round, tag + " rotated bumpy grid at 3e8");
  Soup elephant;
  {
    const Mesh m = load_mesh<Mesh>("elephant.off");
    std::map<typename Mesh_types<Mesh>::VD, std::size_t> index;
    for(const auto v : vertices(m)) {
      const auto& p = get(CGAL::vertex_point, m, v);
      index[v] = elephant.add(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    }
    for(const auto f : faces(m)) {
      std::vector<std::size_t> t;
      for(const auto v : vertices_around_face(halfedge(f, m), m))
        t.push_back(index[v]);
      elephant.faces.push_back(t);
    }
  }
  check_split_point_storage<Mesh>(rotated_and_translated(elephant, 3, {{1e6, -2e6, 3e6}}), round,
                                  tag + " elephant rotated, at 3e6");
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_ROUNDING_CHECKS_H
