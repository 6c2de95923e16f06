// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The named parameters that both refinements read (Algorithm 2 and Algorithm 1).

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_PARAMETERS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_PARAMETERS_H

#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>

#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <limits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// What both refinements (`refine_to_delaunay_mesh()`, `refine_to_delaunay_mesh_by_voronoi()`) read
/// of `NP`, once: the vertex point map and the traits, the visitor, the vertex origin map, the split
/// cap (none: the largest `std::size_t`) and the rounding.
template <class TriangleMesh, class NP>
struct Refinement_parameters
{
  typedef Mutable_mesh_geometry<TriangleMesh, NP> Geometry;
  typedef typename Geometry::Vertex_point_map Vertex_point_map;
  typedef typename Geometry::Traits Traits;
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef CGAL::Constant_property_map<vertex_descriptor, Split_vertex_origin<vertex_descriptor> > No_origin_map;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::visitor_t, NP,
                                                             Default_refinement_visitor>::type Visitor;
  typedef typename CGAL::internal_np::Lookup_named_param_def<internal_np::vertex_origin_map_t, NP,
                                                             No_origin_map>::type Origin_map;

  Refinement_parameters(TriangleMesh& tm, const NP& np)
      : vpm(Geometry::vertex_point_map(tm, np)), traits(Geometry::traits(np)),
        visitor(parameters::choose_parameter<Default_refinement_visitor>(
            parameters::get_parameter(np, CGAL::internal_np::visitor))),
        origin_map(parameters::choose_parameter<No_origin_map>(
            parameters::get_parameter(np, internal_np::vertex_origin_map))),
        maximum_number_of_splits(parameters::choose_parameter(
            parameters::get_parameter(np, internal_np::maximum_number_of_splits),
            (std::numeric_limits<std::size_t>::max)())),
        round_split_points(
            parameters::choose_parameter(parameters::get_parameter(np, internal_np::round_split_points), false))
  {}

  Vertex_point_map vpm;
  Traits traits;
  Visitor visitor;
  Origin_map origin_map;
  std::size_t maximum_number_of_splits;
  bool round_split_points;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_PARAMETERS_H
