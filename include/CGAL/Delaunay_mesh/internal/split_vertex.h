// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the refinement drivers record of a vertex they insert on an input edge.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_VERTEX_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_VERTEX_H

#include <CGAL/Delaunay_mesh/parameters.h>

#include <boost/property_map/property_map.hpp>

#include <cstdint>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The input edge a vertex lies on (its index in the driver's table; -1 for an input vertex) and
/// its parameter t along that edge (0 at the edge's source, 1 at its target).
struct Split_vertex_data
{
  std::int32_t input_edge = -1;
  double t = 0.;
  bool right_angle = false; // moved off its edge to make right angles representable (refinement.h)
};

/// Records that the new vertex `s` lies on the input edge `e_in`, from `source` to `target`, at
/// parameter `t`: in the driver's `vertex_data` and in the caller's `origin_map`. Returns the
/// origin, for the visitor.
template <class VertexDescriptor, class VertexDataMap, class OriginMap>
Split_vertex_origin<VertexDescriptor> record_split_vertex(VertexDescriptor s, std::int32_t e_in, VertexDescriptor source,
                                                          VertexDescriptor target, double t,
                                                          VertexDataMap& vertex_data, OriginMap& origin_map)
{
  Split_vertex_data vd;
  vd.input_edge = e_in;
  vd.t = t;
  put(vertex_data, s, vd);
  Split_vertex_origin<VertexDescriptor> origin;
  origin.source = source;
  origin.target = target;
  origin.t = t;
  put(origin_map, s, origin);
  return origin;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_VERTEX_H
