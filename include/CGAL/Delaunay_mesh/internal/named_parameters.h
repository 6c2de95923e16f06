// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading the vertex point map and the traits from a named-parameter pack.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_NAMED_PARAMETERS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_NAMED_PARAMETERS_H

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/parameters.h>

#include <CGAL/boost/graph/named_params_helper.h>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The vertex point map, the kernel and the `DelaunayMeshTraits_3` model selected by `NP`.
template <class TriangleMesh, class NP>
struct Mesh_geometry
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NP>::const_type Vertex_point_map;
  typedef typename boost::property_traits<Vertex_point_map>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel Kernel;
  typedef Delaunay_mesh_traits_3<Kernel> Default_traits;
  typedef typename CGAL::internal_np::Lookup_named_param_def<CGAL::internal_np::geom_traits_t, NP,
                                                        Default_traits>::type Given_traits;
  // geom_traits(Epick()) as PMP users write it: a kernel becomes Delaunay_mesh_traits_3<kernel>
  typedef Traits_from_geom_traits<Given_traits> Traits_maker;
  typedef typename Traits_maker::type Traits;

  static Vertex_point_map vertex_point_map(const TriangleMesh& tm, const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                            get_const_property_map(CGAL::vertex_point, tm));
  }

  static Traits traits(const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return Traits_maker::make(choose_parameter<Default_traits>(get_parameter(np, CGAL::internal_np::geom_traits)));
  }
};

/// The mutable variant, for the functions that modify the mesh.
template <class TriangleMesh, class NP>
struct Mutable_mesh_geometry : public Mesh_geometry<TriangleMesh, NP>
{
  typedef typename CGAL::GetVertexPointMap<TriangleMesh, NP>::type Vertex_point_map;
  static Vertex_point_map vertex_point_map(TriangleMesh& tm, const NP& np)
  {
    using parameters::choose_parameter;
    using parameters::get_parameter;
    return choose_parameter(get_parameter(np, CGAL::internal_np::vertex_point),
                            get_property_map(CGAL::vertex_point, tm));
  }
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_NAMED_PARAMETERS_H
