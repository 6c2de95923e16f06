// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Topological and geometric invariants that a refinement or simplification must keep: Euler
// characteristic, boundary cycles, components, isolated vertices, boundary length, area, exact
// per-plane vector area.

#ifndef DELAUNAY_MESH_TEST_MESH_INVARIANTS_H
#define DELAUNAY_MESH_TEST_MESH_INVARIANTS_H

#include "mesh_loading.h"

#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/Polygon_mesh_processing/measure.h>

#include <boost/property_map/property_map.hpp>

#include <iterator>
#include <map>
#include <set>
#include <tuple>
#include <vector>

namespace dmt {

// ------------------------------------------------------------------------------------------------
// Topological and geometric invariants.
// ------------------------------------------------------------------------------------------------

template <class Mesh>
std::size_t count_boundary_cycles(const Mesh& tm)
{
  std::vector<typename boost::graph_traits<Mesh>::halfedge_descriptor> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(tm, std::back_inserter(cycles));
  return cycles.size();
}

template <class Mesh>
std::size_t count_components(const Mesh& tm)
{
  std::map<typename boost::graph_traits<Mesh>::face_descriptor, std::size_t> component;
  return CGAL::Polygon_mesh_processing::connected_components(tm, boost::make_assoc_property_map(component));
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

#endif // DELAUNAY_MESH_TEST_MESH_INVARIANTS_H
