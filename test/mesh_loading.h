// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Loading the test meshes (CGAL's data/meshes, DELAUNAY_MESH_TEST_DATA_DIR) and building meshes
// from polygon soups.

#ifndef DELAUNAY_MESH_TEST_MESH_LOADING_H
#define DELAUNAY_MESH_TEST_MESH_LOADING_H

#include "exact_checker.h"

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/OFF.h>

#include <array>
#include <string>
#include <vector>

#ifndef DELAUNAY_MESH_TEST_DATA_DIR
#error "DELAUNAY_MESH_TEST_DATA_DIR must be defined (the directory of the test meshes)"
#endif

namespace dmt {

inline std::string data_file(const std::string& name)
{
  return std::string(DELAUNAY_MESH_TEST_DATA_DIR) + "/" + name;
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

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_MESH_LOADING_H
