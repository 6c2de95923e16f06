// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Queries: is an edge locally Delaunay, is a mesh a Delaunay mesh, and the classification of the
// non-locally-Delaunay (NLD) edges of a mesh.

#ifndef CGAL_DELAUNAY_MESH_IS_DELAUNAY_MESH_H
#define CGAL_DELAUNAY_MESH_IS_DELAUNAY_MESH_H

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/parameters.h>

#include <CGAL/Named_function_parameters.h>
#include <boost/graph/graph_traits.hpp>

#include <cstddef>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// The class of an edge with respect to the local Delaunay condition (`classify_edge()`).
/// `refine_to_delaunay_mesh()` flips the `FLIPPABLE_NLD` edges and splits the others.
/// \cgalInclude{CGAL/Delaunay_mesh/is_delaunay_mesh.h}
enum class Edge_class
{
  LOCALLY_DELAUNAY,  ///< interior edge with alpha + beta <= pi, or boundary edge with alpha <= pi/2
  FLIPPABLE_NLD,     ///< interior NLD edge whose two triangles are coplanar and whose flip is valid
  NON_FLIPPABLE_NLD, ///< any other interior NLD edge
  BOUNDARY_NLD       ///< boundary edge whose opposite angle exceeds pi/2
};

/// \ingroup PkgDelaunayMeshRef
/// Numbers of NLD edges of each class (`count_non_locally_delaunay_edges()`,
/// `Refinement_statistics::nld_before`).
/// \cgalInclude{CGAL/Delaunay_mesh/is_delaunay_mesh.h}
struct NLD_edge_counts
{
  std::size_t flippable = 0;     ///< edges of class `Edge_class::FLIPPABLE_NLD`
  std::size_t non_flippable = 0; ///< edges of class `Edge_class::NON_FLIPPABLE_NLD`
  std::size_t boundary = 0;      ///< edges of class `Edge_class::BOUNDARY_NLD`
  /// the number of NLD edges
  std::size_t total() const { return flippable + non_flippable + boundary; }
};

/// \ingroup PkgDelaunayMeshRef
/// Returns whether the edge `e` of the triangle mesh `tm` is locally Delaunay: for an interior edge,
/// the two angles facing it sum to at most pi (cot alpha + cot beta >= 0); for a boundary edge, the
/// angle facing it is at most pi/2. The test is exact on the stored coordinates (the traits'
/// `Cotangent_sum_sign_3`, or `Cotangent_sign_3` for a boundary edge); cocircular points (a sum
/// of exactly pi, or a right angle) count as locally Delaunay.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param e an edge of `tm`
/// \param tm a triangle mesh (the faces incident to `e` must be triangles)
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a model of `DelaunayMeshTraits_3`, or a \cgal kernel}
///     \cgalParamDefault{`Delaunay_mesh_traits_3<K>`, `K` the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre the faces incident to `e` are triangles (a zero-area triangle is allowed: its angle of pi,
///      or 0, counts with the sign of the dot product)
///
/// <b>Complexity:</b> constant (one predicate).
///
/// \sa `classify_edge()`, `is_delaunay_mesh()`
/// \cgalExample{examples/check_delaunay.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/is_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
bool is_locally_delaunay(typename boost::graph_traits<TriangleMesh>::edge_descriptor e,
                         const TriangleMesh& tm,
                         const NamedParameters& np = parameters::default_values())
{
  typedef internal::Mesh_geometry<TriangleMesh, NamedParameters> G;
  return internal::delaunay_sign(internal::face_halfedge(e, tm), tm, G::vertex_point_map(tm, np),
                                 G::traits(np)) != CGAL::NEGATIVE;
}

/// \ingroup PkgDelaunayMeshRef
/// Returns the class of the edge `e` of `tm` (see `Edge_class`). Coplanarity is decided exactly on
/// the stored coordinates: an interior NLD edge is `FLIPPABLE_NLD` when its two triangles are exactly
/// coplanar and form a strictly convex quadrilateral whose other diagonal is not an edge yet.
///
/// (`refine_to_delaunay_mesh()` decides flippability from the input's planar regions instead, which
/// can differ on split points rounded by an inexact kernel.)
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param e an edge of `tm`
/// \param tm a triangle mesh
/// \param np optional named parameters, as for `is_locally_delaunay()`: `vertex_point_map`, `geom_traits`
///
/// \pre the faces incident to `e` are triangles
///
/// <b>Complexity:</b> constant (at most four predicates).
///
/// \cgalExample{examples/check_delaunay.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/is_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Edge_class classify_edge(typename boost::graph_traits<TriangleMesh>::edge_descriptor e,
                         const TriangleMesh& tm,
                         const NamedParameters& np = parameters::default_values())
{
  typedef internal::Mesh_geometry<TriangleMesh, NamedParameters> G;
  const auto vpm = G::vertex_point_map(tm, np);
  const auto traits = G::traits(np);
  const auto h = internal::face_halfedge(e, tm);
  if(internal::delaunay_sign(h, tm, vpm, traits) != CGAL::NEGATIVE)
    return Edge_class::LOCALLY_DELAUNAY;
  if(is_border_edge(h, tm))
    return Edge_class::BOUNDARY_NLD;
  if(internal::is_flat_edge(h, tm, vpm, traits) && internal::is_flip_valid_in_plane(h, tm, vpm, traits))
    return Edge_class::FLIPPABLE_NLD;
  return Edge_class::NON_FLIPPABLE_NLD;
}

/// \ingroup PkgDelaunayMeshRef
/// Counts the NLD edges of `tm` by class (`classify_edge()` of every edge).
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the triangle mesh
/// \param np optional named parameters, as for `is_locally_delaunay()`: `vertex_point_map`, `geom_traits`
///
/// \pre every face of `tm` is a triangle (`validate_input_mesh()` checks this and more)
///
/// <b>Complexity:</b> linear in the number of edges.
///
/// \cgalExample{examples/check_delaunay.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/is_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
NLD_edge_counts count_non_locally_delaunay_edges(const TriangleMesh& tm,
                                                 const NamedParameters& np = parameters::default_values())
{
  NLD_edge_counts counts;
  for(const auto e : edges(tm)) {
    switch(classify_edge(e, tm, np)) {
      case Edge_class::FLIPPABLE_NLD: ++counts.flippable; break;
      case Edge_class::NON_FLIPPABLE_NLD: ++counts.non_flippable; break;
      case Edge_class::BOUNDARY_NLD: ++counts.boundary; break;
      case Edge_class::LOCALLY_DELAUNAY: break;
    }
  }
  return counts;
}

/// \ingroup PkgDelaunayMeshRef
/// Returns whether every edge of `tm` is locally Delaunay (`is_locally_delaunay()`), decided exactly
/// on the stored coordinates: whether `tm` is a Delaunay mesh. It stops at the first NLD edge.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the triangle mesh
/// \param np optional named parameters, as for `is_locally_delaunay()`: `vertex_point_map`, `geom_traits`
///
/// \pre every face of `tm` is a triangle (`validate_input_mesh()` checks this and more)
///
/// <b>Complexity:</b> linear in the number of edges.
///
/// \cgalExample{examples/refine_surface_mesh.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/is_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
bool is_delaunay_mesh(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  typedef internal::Mesh_geometry<TriangleMesh, NamedParameters> G;
  const auto vpm = G::vertex_point_map(tm, np);
  const auto traits = G::traits(np);
  return internal::for_each_nld_edge(tm, vpm, traits, [](const auto&, std::size_t) { return false; }) == 0;
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_IS_DELAUNAY_MESH_H
