// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Planar regions of the input: maximal sets of input faces connected through flat edges (two
// triangles exactly coplanar, on opposite sides of their common edge). Every triangle of the
// refined mesh lies in one region and inherits its id; an edge is flippable only between two
// triangles of the same region. Coplanarity is decided once, exactly, on the input points, so no
// decision ever depends on the rounding of a constructed point.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_PLANAR_REGIONS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_PLANAR_REGIONS_H

#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Writes in `region` (a face property map of `std::int32_t`) the id of each face's planar region;
/// `face_id` must already hold 0, 1, ... in the order of `faces(tm)`. Returns the number of regions.
template <class TriangleMesh, class VertexPointMap, class Traits, class FaceIdMap, class RegionMap>
std::size_t compute_planar_regions(const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                                   const FaceIdMap& face_id, RegionMap& region)
{
  std::vector<std::int32_t> parent(faces(tm).size());
  std::iota(parent.begin(), parent.end(), 0);
  auto find = [&parent](std::int32_t i) {
    while(parent[i] != i) {
      parent[i] = parent[parent[i]];
      i = parent[i];
    }
    return i;
  };

  for(const auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    if(is_border_edge(h, tm) || !is_flat_edge(h, tm, vpm, traits))
      continue;
    const std::int32_t i = find(get(face_id, face(h, tm))), j = find(get(face_id, face(opposite(h, tm), tm)));
    if(i != j)
      parent[(std::max)(i, j)] = (std::min)(i, j);
  }

  std::vector<std::int32_t> compact(parent.size(), -1);
  std::int32_t n = 0;
  for(const auto f : faces(tm)) {
    const std::int32_t root = find(get(face_id, f));
    if(compact[root] < 0)
      compact[root] = n++;
    put(region, f, compact[root]);
  }
  return std::size_t(n);
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_PLANAR_REGIONS_H
