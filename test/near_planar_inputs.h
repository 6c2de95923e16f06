// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The generated inputs of issue 10 (near-degenerate and near-planar input), without Catch, so that
// the tests (near_planar_checks.h) and benchmark/near_planar_benchmark.cpp build the same ones:
//
//   cap       one triangle, its apex 1e-10 off the middle part of its long side (length 1)
//   needle    one triangle of length 1e6 and height 1e-9, its apex above 0.3 of its long side
//   fan       a planar disk, a fan of n thin triangles from one boundary vertex
//   cone      a cone of n thin triangles (apex 0.01 above the unit circle), closed by a planar fan
//             from one rim vertex
//   cylinder  a closed cylinder of n long thin quads (height 50, radius 1), caps fanned from a rim
//             vertex
//   zigzag    a double cone whose rim alternates between radius 1 and 0.99 (apexes at +-1)
//   strip     a flat strip of n long thin triangles (width 1, 0.01 per triangle pair, sheared so
//             every diagonal is NLD: unrotated, n / 2 flips and no split)
//   sub_ulp_cap_butterfly  two triangles on one edge, one of them a cap whose apex is off the
//             edge by the rounding of its coordinates only
//
// and random rotations (a uniform random unit quaternion from CGAL::Random with a fixed seed; the
// rotated coordinates are rounded to doubles, which is what makes flat parts not exactly flat).

#ifndef DELAUNAY_MESH_TEST_NEAR_PLANAR_INPUTS_H
#define DELAUNAY_MESH_TEST_NEAR_PLANAR_INPUTS_H

#include <CGAL/Random.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <fstream>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace near_planar {

const double pi = 3.14159265358979323846;

/// Points and triangles (counter-clockwise seen from outside for closed shapes).
struct Triangles
{
  std::vector<std::array<double, 3> > points;
  std::vector<std::array<std::size_t, 3> > faces;
  std::size_t add(double x, double y, double z)
  {
    points.push_back({{x, y, z}});
    return points.size() - 1;
  }
  void tri(std::size_t a, std::size_t b, std::size_t c) { faces.push_back({{a, b, c}}); }
};

inline Triangles cap(double height = 1e-10)
{
  Triangles t;
  t.add(0., 0., 0.);
  t.add(1., 0., 0.);
  t.add(0.375, height, 0.);
  t.tri(0, 1, 2);
  return t;
}

inline Triangles needle(double length = 1e6, double height = 1e-9)
{
  Triangles t;
  t.add(0., 0., 0.);
  t.add(length, 0., 0.);
  t.add(0.3 * length, height, 0.);
  t.tri(0, 1, 2);
  return t;
}

/// A regular polygon of n + 2 vertices on the unit circle in z = 0, fanned from vertex 0.
inline Triangles fan(int n = 1200)
{
  Triangles t;
  const int m = n + 2;
  for(int i = 0; i < m; ++i)
    t.add(std::cos(2 * pi * i / m), std::sin(2 * pi * i / m), 0.);
  for(int i = 1; i + 1 < m; ++i)
    t.tri(0, std::size_t(i), std::size_t(i + 1));
  return t;
}

/// The unit circle of n vertices in z = 0; the cone's apex at (0, 0, h); the base fanned from rim
/// vertex 0 (oriented downwards).
inline Triangles cone(int n = 1500, double h = 0.01)
{
  Triangles t;
  for(int i = 0; i < n; ++i)
    t.add(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0.);
  const std::size_t apex = t.add(0., 0., h);
  for(int i = 0; i < n; ++i)
    t.tri(std::size_t(i), std::size_t((i + 1) % n), apex);
  for(int i = 1; i + 1 < n; ++i)
    t.tri(0, std::size_t(i + 1), std::size_t(i));
  return t;
}

/// n sectors of radius 1 and height `height`, each quad cut by a diagonal; both caps fanned from
/// their rim vertex 0.
inline Triangles cylinder(int n = 200, double height = 50.)
{
  Triangles t;
  for(int i = 0; i < n; ++i)
    t.add(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), 0.);
  for(int i = 0; i < n; ++i)
    t.add(std::cos(2 * pi * i / n), std::sin(2 * pi * i / n), height);
  for(int i = 0; i < n; ++i) {
    const std::size_t a = std::size_t(i), b = std::size_t((i + 1) % n);
    t.tri(a, b, b + std::size_t(n));
    t.tri(a, b + std::size_t(n), a + std::size_t(n));
  }
  for(int i = 1; i + 1 < n; ++i) {
    t.tri(0, std::size_t(i + 1), std::size_t(i));
    t.tri(std::size_t(n), std::size_t(n + i), std::size_t(n + i + 1));
  }
  return t;
}

/// A closed double cone: rim of n vertices alternating between radius 1 and 0.99, apexes (0,0,+-h).
inline Triangles zigzag_cone(int n = 1000, double h = 1.)
{
  Triangles t;
  for(int i = 0; i < n; ++i) {
    const double r = (i % 2) ? 0.99 : 1.;
    t.add(r * std::cos(2 * pi * i / n), r * std::sin(2 * pi * i / n), 0.);
  }
  const std::size_t top = t.add(0., 0., h), bottom = t.add(0., 0., -h);
  for(int i = 0; i < n; ++i) {
    const std::size_t a = std::size_t(i), b = std::size_t((i + 1) % n);
    t.tri(a, b, top);
    t.tri(b, a, bottom);
  }
  return t;
}

/// n triangles (n even) between y = 0 and y = 1; pair i spans x in [0.01 i, 0.01 (i + 1)] at the
/// bottom and is shifted by 0.003 at the top, cut by its longer (NLD) diagonal.
inline Triangles strip(int n = 1000)
{
  Triangles t;
  const int pairs = n / 2;
  for(int i = 0; i <= pairs; ++i) {
    t.add(0.01 * i, 0., 0.);
    t.add(0.01 * i + 0.003, 1., 0.);
  }
  for(int i = 0; i < pairs; ++i) {
    const std::size_t b0 = std::size_t(2 * i), t0 = b0 + 1, b1 = b0 + 2, t1 = b0 + 3;
    t.tri(b0, b1, t1);
    t.tri(b0, t1, t0);
  }
  return t;
}

/// Two triangles (a, b, c) and (b, a, d) sharing the edge ab (length about 2, a and b random from
/// `seed`, in general position), where (a, b, c) is a cap below the rounding: c is the midpoint of
/// a and b computed in double, off their line by the rounding of its coordinates only (not at all if
/// the rounding happens to keep it there: the caller checks with an exact predicate). Its angle
/// at c is pi minus about 1e-16; d lies about 1 away on the other side.
inline Triangles sub_ulp_cap_butterfly(unsigned seed)
{
  CGAL::Random random(seed);
  std::array<double, 3> a, b;
  const auto coordinate = [&random] { // all 53 bits random (get_double() alone fills about 32)
    const double high = random.get_double();
    return high + std::ldexp(random.get_double(), -28);
  };
  for(int i = 0; i < 3; ++i) {
    a[i] = coordinate();
    b[i] = coordinate() + (i == 0 ? 2. : 0.);
  }
  Triangles t;
  t.add(a[0], a[1], a[2]);
  t.add(b[0], b[1], b[2]);
  t.add(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]));
  t.add(0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]) - 1., 0.5 * (a[2] + b[2]) + 0.25);
  t.tri(0, 1, 2);
  t.tri(1, 0, 3);
  return t;
}

/// A uniform random rotation (unit quaternion from three uniform numbers) about the centroid of
/// `t`, then a translation by `offset`; coordinates rounded to doubles.
inline Triangles rotated(Triangles t, unsigned seed, const std::array<double, 3>& offset = {{0., 0., 0.}})
{
  CGAL::Random random(seed);
  const double u1 = random.get_double(), u2 = random.get_double(), u3 = random.get_double();
  const double a = std::sqrt(1 - u1) * std::sin(2 * pi * u2), b = std::sqrt(1 - u1) * std::cos(2 * pi * u2),
               c = std::sqrt(u1) * std::sin(2 * pi * u3), d = std::sqrt(u1) * std::cos(2 * pi * u3);
  const double R[3][3] = {{1 - 2 * (c * c + d * d), 2 * (b * c - a * d), 2 * (b * d + a * c)},
                          {2 * (b * c + a * d), 1 - 2 * (b * b + d * d), 2 * (c * d - a * b)},
                          {2 * (b * d - a * c), 2 * (c * d + a * b), 1 - 2 * (b * b + c * c)}};
  std::array<double, 3> g{{0., 0., 0.}};
  for(const auto& p : t.points)
    for(int i = 0; i < 3; ++i)
      g[i] += p[i] / double(t.points.size());
  for(auto& p : t.points) {
    const double x = p[0] - g[0], y = p[1] - g[1], z = p[2] - g[2];
    for(int i = 0; i < 3; ++i)
      p[i] = R[i][0] * x + R[i][1] * y + R[i][2] * z + g[i] + offset[i];
  }
  return t;
}

/// Reads an ASCII OFF file of triangles (the libcgal-demo meshes); false if it is not one.
inline bool read_off_triangles(const std::string& path, Triangles& t)
{
  std::ifstream in(path);
  std::string word;
  if(!(in >> word) || word != "OFF")
    return false;
  std::size_t nv = 0, nf = 0, ne = 0;
  if(!(in >> nv >> nf >> ne))
    return false;
  t = Triangles();
  for(std::size_t i = 0; i < nv; ++i) {
    double x, y, z;
    if(!(in >> x >> y >> z))
      return false;
    t.add(x, y, z);
  }
  for(std::size_t i = 0; i < nf; ++i) {
    std::size_t k, a, b, c;
    if(!(in >> k >> a >> b >> c) || k != 3)
      return false;
    std::string rest;
    std::getline(in, rest);
    t.tri(a, b, c);
  }
  return true;
}

/// `n` flips of random interior edges of `t` that keep it a manifold triangle mesh and do not fold
/// it (the two new triangles keep the orientation of the old ones' sum of normals, and the new
/// edge does not exist yet); for "cylinder.off after random edge flips". Uses CGAL::Random(seed).
inline Triangles randomly_flipped(Triangles t, int n, unsigned seed)
{
  CGAL::Random random(seed);
  typedef std::pair<std::size_t, std::size_t> Edge;
  auto key = [](std::size_t a, std::size_t b) { return a < b ? Edge(a, b) : Edge(b, a); };
  auto cross = [&t](std::size_t a, std::size_t b, std::size_t c) {
    const auto &p = t.points[a], &q = t.points[b], &r = t.points[c];
    const double u[3] = {q[0] - p[0], q[1] - p[1], q[2] - p[2]}, v[3] = {r[0] - p[0], r[1] - p[1], r[2] - p[2]};
    return std::array<double, 3>{{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]}};
  };
  auto dot = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
  };
  for(int done = 0, tries = 0; done < n && tries < 100 * n; ++tries) {
    // faces of each edge, rebuilt per flip (the inputs are small)
    std::map<Edge, std::vector<std::size_t> > faces_of;
    for(std::size_t f = 0; f < t.faces.size(); ++f)
      for(int i = 0; i < 3; ++i)
        faces_of[key(t.faces[f][i], t.faces[f][(i + 1) % 3])].push_back(f);
    const std::size_t f = std::size_t(random.get_int(0, int(t.faces.size())));
    const int i = random.get_int(0, 3);
    const std::size_t p = t.faces[f][i], q = t.faces[f][(i + 1) % 3], r = t.faces[f][(i + 2) % 3];
    const auto& fs = faces_of[key(p, q)];
    if(fs.size() != 2)
      continue;
    const std::size_t g = fs[0] == f ? fs[1] : fs[0];
    std::size_t s = t.faces[g][0];
    for(int k = 0; k < 3; ++k)
      if(t.faces[g][k] != p && t.faces[g][k] != q)
        s = t.faces[g][k];
    if(r == s || faces_of.count(key(r, s)))
      continue;
    const auto n1 = cross(p, q, r), n2 = cross(q, p, s);
    const std::array<double, 3> sum{{n1[0] + n2[0], n1[1] + n2[1], n1[2] + n2[2]}};
    // new triangles (p, s, r) and (s, q, r): both must agree with the old orientation
    if(!(dot(cross(p, s, r), sum) > 0.) || !(dot(cross(s, q, r), sum) > 0.))
      continue;
    t.faces[f] = {{p, s, r}};
    t.faces[g] = {{s, q, r}};
    ++done;
  }
  return t;
}

} // namespace near_planar

#endif // DELAUNAY_MESH_TEST_NEAR_PLANAR_INPUTS_H
