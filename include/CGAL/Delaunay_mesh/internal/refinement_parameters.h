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
/// of `NP` besides the geometry: the visitor, the vertex origin map, the split cap and the rounding.
template <class TriangleMesh, class NP>
struct Refinement_parameters : public Mutable_mesh_geometry<TriangleMesh, NP>
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  typedef CGAL::Constant_property_map<vertex_descriptor, Split_vertex_origin<vertex_descriptor> > No_origin_map;

  static auto visitor(const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return choose_parameter<Default_refinement_visitor>(get_parameter(np, CGAL::internal_np::visitor));
  }
  static auto origin_map(const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return choose_parameter<No_origin_map>(get_parameter(np, internal_np::vertex_origin_map));
  }
  /// no cap: the largest `std::size_t`
  static std::size_t maximum_number_of_splits(const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return choose_parameter(get_parameter(np, internal_np::maximum_number_of_splits),
                            (std::numeric_limits<std::size_t>::max)());
  }
  static bool round_split_points(const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return choose_parameter(get_parameter(np, internal_np::round_split_points), false);
  }
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_PARAMETERS_H
