// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Planar regions of the input: maximal sets of input faces connected through flat edges (two
// triangles exactly coplanar, on opposite sides of their common edge). Every triangle of the
// refined mesh lies in one region and inherits its id; an edge is flippable only between two
// triangles of the same region. Coplanarity is decided once, exactly, on the input points, so no
// decision ever depends on the rounding of a constructed point.
//
// With a tolerance (parameters::cosine_of_maximum_angle), these exact regions are then grown into
// near-planar regions: from a seed (the first face, in the order of faces(tm), not yet taken), a
// neighbouring exact region joins across an edge when its normal is within the angle of the
// seed's normal and of the normal of the face across that edge (Normals_within_angle_3, exact on
// the input points). Every face of a region is then within the angle of its seed, so the region's
// faces all turn the same way along the seed's normal (the reference of the flips).

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_PLANAR_REGIONS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_PLANAR_REGIONS_H

#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>

#include <CGAL/Polygon_mesh_processing/connected_components.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/property_map.hpp>

#include <algorithm>
#include <cstdint>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Writes in `region` (a face property map of `std::int32_t`) the id of each face's planar region,
/// and returns the number of regions: the connected components of the faces across the flat edges
/// (`PMP::connected_components()` with every other edge as a constraint). The ids are 0, 1, ... in
/// the order of the first face of each region in `faces(tm)`.
template <class TriangleMesh, class VertexPointMap, class Traits, class RegionMap>
std::size_t compute_planar_regions(const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                                   RegionMap& region)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  // Each edge decided once (the components would ask twice, once from each face).
  auto non_flat = get(CGAL::dynamic_edge_property_t<bool>(), tm);
  for(const edge_descriptor e : edges(tm)) {
    const auto h = halfedge(e, tm);
    put(non_flat, e, is_border_edge(h, tm) || !is_flat_edge(h, tm, vpm, traits));
  }
  // Indices of our own: the mesh's (a Surface_mesh with removed faces, a Polyhedron_3 without
  // ids) need not be 0 .. n-1.
  auto face_index = get(CGAL::dynamic_face_property_t<std::size_t>(), tm);
  std::size_t i = 0;
  for(const auto f : faces(tm))
    put(face_index, f, i++);
  return std::size_t(CGAL::Polygon_mesh_processing::connected_components(
      tm, region, CGAL::parameters::edge_is_constrained_map(non_flat).face_index_map(face_index)));
}

/// Grows the exact planar regions of `region` (ids 0 .. n_exact - 1, as computed above, faces in
/// the order of `faces(tm)`) into near-planar regions for the angle of cosine `cosine`, rewriting
/// `region`; an exact region for which `excluded(id)` holds stays alone. Returns the number of
/// regions; the first face of each region in the order of `faces(tm)` is its seed.
template <class TriangleMesh, class VertexPointMap, class Traits, class RegionMap, class Excluded>
std::size_t grow_near_planar_regions(const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                                     double cosine, std::size_t n_exact, const Excluded& excluded, RegionMap& region)
{
  typedef typename boost::graph_traits<TriangleMesh>::face_descriptor face_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  std::vector<std::vector<face_descriptor> > members(n_exact);
  for(const face_descriptor f : faces(tm))
    members[std::size_t(get(region, f))].push_back(f);
  const auto within = traits.normals_within_angle_3_object(cosine);
  auto corners = [&](face_descriptor f, int i) -> typename boost::property_traits<VertexPointMap>::value_type {
    halfedge_descriptor h = halfedge(f, tm);
    for(; i > 0; --i)
      h = next(h, tm);
    return get(vpm, target(h, tm));
  };
  auto normals_within = [&](face_descriptor f, face_descriptor g) {
    return within(corners(f, 0), corners(f, 1), corners(f, 2), corners(g, 0), corners(g, 1), corners(g, 2));
  };

  std::vector<std::int32_t> merged(n_exact, -1);
  std::vector<face_descriptor> stack;
  std::int32_t n = 0;
  for(const face_descriptor seed : faces(tm)) {
    const std::size_t r0 = std::size_t(get(region, seed));
    if(merged[r0] >= 0)
      continue;
    const std::int32_t id = n++;
    merged[r0] = id;
    if(excluded(r0))
      continue;
    stack.assign(members[r0].begin(), members[r0].end());
    while(!stack.empty()) {
      const face_descriptor f = stack.back();
      stack.pop_back();
      for(const halfedge_descriptor h : CGAL::halfedges_around_face(halfedge(f, tm), tm)) {
        const halfedge_descriptor o = opposite(h, tm);
        if(is_border(o, tm))
          continue;
        const face_descriptor g = face(o, tm);
        const std::size_t r = std::size_t(get(region, g));
        if(merged[r] >= 0 || excluded(r) || !normals_within(seed, g) || !normals_within(f, g))
          continue;
        merged[r] = id;
        stack.insert(stack.end(), members[r].begin(), members[r].end());
      }
    }
  }
  for(const face_descriptor f : faces(tm))
    put(region, f, merged[std::size_t(get(region, f))]);
  return std::size_t(n);
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_PLANAR_REGIONS_H
