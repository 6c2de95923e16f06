// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Small hand-built models as polygon soups (exact doubles), from the paper's figures and from
// the cases the tests need; their NLD counts are asserted in the tests.

#ifndef DELAUNAY_MESH_TEST_HAND_BUILT_MESHES_H
#define DELAUNAY_MESH_TEST_HAND_BUILT_MESHES_H

#include "mesh_loading.h"

#include <CGAL/Random.h>

#include <array>
#include <algorithm>
#include <cmath>
#include <vector>

namespace dmt {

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
/// Not CGAL::make_grid(): its triangulated grid cuts every square along the same diagonal, and the
/// random diagonals are what makes the NLD edges the tests count.
inline Soup tilted_grid_with_ridge(int n, unsigned seed)
{
  Soup s;
  CGAL::Random random(seed);
  auto coin = [&random]() { return random.get_bool(); };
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
/// Not CGAL::make_grid(): the grid closes up in both directions (make_grid() makes a disk).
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

/// The triangles of `rows` bands between circles of `around` points each (circle j holds the points
/// j * around to j * around + around - 1; every other circle turned by half a step), `circles`
/// circles in all: rows + 1 for an open band, rows (even) for a closed one, whose last band joins
/// the first circle.
inline void offset_rows(Soup& s, int around, int rows, int circles)
{
  auto id = [around, circles](int i, int j) {
    return std::size_t((j % circles) * around + (i % around + around) % around);
  };
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < around; ++i) {
      if(j % 2 == 0) {
        s.tri(id(i, j), id(i + 1, j), id(i, j + 1));
        s.tri(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
      } else {
        s.tri(id(i, j), id(i + 1, j), id(i + 1, j + 1));
        s.tri(id(i, j), id(i + 1, j + 1), id(i, j + 1));
      }
    }
}

/// Rows of squashed triangles on a cylinder of radius 1 (the tessellation of the anisotropy
/// benchmark): `around` points per circle, every other circle turned by half a step, circles
/// (sqrt 3 / 2) (2 pi / around) / tau apart, `rows` bands of triangles, open at both ends. Every
/// chord of a circle is a non-flippable NLD edge for tau > about 2 (apex angle 2 atan(tau / sqrt 3)),
/// and its two apexes lie on the plane of symmetry through its middle, up to the rounding of
/// cos and sin: with exact points one split at the middle of each chord makes a Delaunay mesh.
inline Soup squashed_cylinder(int around, int rows, double tau)
{
  Soup s;
  const double pi = 3.14159265358979323846;
  const double h = std::sqrt(3.) / 2. * (2. * pi / around) / tau;
  for(int j = 0; j <= rows; ++j)
    for(int i = 0; i < around; ++i) {
      const double u = 2. * pi * (i + 0.5 * (j % 2)) / around;
      s.add(std::cos(u), std::sin(u), h * j);
    }
  offset_rows(s, around, rows, rows + 1);
  return s;
}

/// Rows of squashed triangles on a torus of radii 3 and 1, the tessellation of the anisotropy
/// benchmark (benchmark/anisotropy_benchmark.cpp) with about `target` vertices: triangles of base
/// b along the circles around the axis and height (sqrt 3 / 2) b / tau across them (tau measured
/// on the circle of radius 3), every other circle turned by half a step, an even number of circles.
inline Soup squashed_torus(double tau, double target)
{
  Soup s;
  const double pi = 3.14159265358979323846, s3 = std::sqrt(3.) / 2.;
  const double along = 6. * pi, across = 2. * pi;
  const double b = std::sqrt(along * across * tau / (s3 * target));
  const int around = (std::max)(3, int(std::lround(along / b)));
  int rows = int(std::lround(across / (s3 * (along / around) / tau)));
  rows = (std::max)(4, rows + rows % 2);
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < around; ++i) {
      const double u = 2. * pi * (i + 0.5 * (j % 2)) / around, v = 2. * pi * j / rows;
      s.add((3. + std::cos(v)) * std::cos(u), (3. + std::cos(v)) * std::sin(u), std::sin(v));
    }
  offset_rows(s, around, rows, rows);
  return s;
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_HAND_BUILT_MESHES_H
