// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The input check that refine_to_delaunay_mesh(), refine_to_delaunay_mesh_by_voronoi() and
// simplify_delaunay_mesh() run before they modify anything, for callers who want it on its own.

#ifndef CGAL_DELAUNAY_MESH_VALIDATE_INPUT_MESH_H
#define CGAL_DELAUNAY_MESH_VALIDATE_INPUT_MESH_H

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/parameters.h>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// Checks that `tm` can be given to `refine_to_delaunay_mesh()` and throws `Invalid_input` naming
/// the first problem found otherwise. The checks, in this order: the mesh has a face
/// (`EMPTY_MESH`); the halfedge structure is valid (`INVALID_HALFEDGE_GRAPH`, the checks of
/// `CGAL::is_valid_polygon_mesh()` except that isolated vertices are allowed); every face is a
/// triangle (`NOT_TRIANGLE_MESH`); then, vertex by vertex in the order of `vertices(tm)`, its
/// coordinates are finite (`NON_FINITE_COORDINATE`, isolated vertices included) and it is manifold
/// (`NON_MANIFOLD_VERTEX`: its faces form one fan) and has no two edges to the same neighbour
/// (`MULTIPLE_EDGE`); last, face by face, no other face has its three vertices (`DUPLICATE_FACE`,
/// e.g. a triangle doubled into a closed "pillow") and its points are not exactly collinear
/// (`ZERO_AREA_FACE`, decided by the traits' `Collinear_3`). Isolated vertices are allowed (and
/// left alone). `refine_to_delaunay_mesh()` and `simplify_delaunay_mesh()` run the same checks first.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh to check (not modified)
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a model of `DelaunayMeshTraits_3`, or a \cgal kernel}
///     \cgalParamDefault{`Delaunay_mesh_traits_3<K>`, `K` the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws Invalid_input naming the problem and the offending element (`Invalid_input::element_index()`)
///
/// <b>Complexity:</b> linear in the size of `tm`.
///
/// \cgalExample{examples/check_delaunay.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/validate_input_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
void validate_input_mesh(const TriangleMesh& tm, const NamedParameters& np = parameters::default_values())
{
  typedef internal::Mesh_geometry<TriangleMesh, NamedParameters> G;
  internal::check_input_mesh(tm, G::vertex_point_map(tm, np), G::traits(np));
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_VALIDATE_INPUT_MESH_H
