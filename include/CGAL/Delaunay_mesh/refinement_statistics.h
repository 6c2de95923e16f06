// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the refinement returns: Refinement_statistics.

#ifndef CGAL_DELAUNAY_MESH_REFINEMENT_STATISTICS_H
#define CGAL_DELAUNAY_MESH_REFINEMENT_STATISTICS_H

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>

#include <cstddef>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// What `refine_to_delaunay_mesh()` did (its return value).
///
/// \cgalExample{examples/refine_surface_mesh.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/refinement_statistics.h}
struct Refinement_statistics
{
  std::size_t input_vertices = 0;     ///< vertices of the input (isolated ones included)
  std::size_t input_edges = 0;        ///< edges of the input
  NLD_edge_counts nld_before;         ///< the input's NLD edges by class
  std::size_t flips = 0;              ///< edge flips performed (all inside planar regions)
  /// vertices inserted (interior and boundary splits) that the output keeps: the output has
  /// `input_vertices + splits` vertices
  std::size_t splits = 0;
  std::size_t boundary_splits = 0;    ///< of which on boundary edges
  /// inserted vertices removed again once the mesh was Delaunay, because the mesh stays Delaunay
  /// without them (`parameters::remove_redundant_splits()`); the refinement made
  /// `splits + removed_splits` splits
  std::size_t removed_splits = 0;
  std::size_t candidate_misses = 0;   ///< splits whose candidate sample fell outside the chosen interval
  /// splits whose rounded point was moved off its input edge, by at most \f$2^{16} + 4\f$ ulps of the
  /// edge's largest coordinate, so that the right angles of a symmetric tessellation survive the
  /// rounding (`Split_rule::ADAPTIVE` with rounded split points only; see \ref Delaunay_mesh_rounding "Rounding")
  std::size_t right_angle_splits = 0;
  std::size_t nld_after = 0;          ///< NLD edges of the output, counted exactly (0 on success)
  /// the largest distance between the point stored for a new vertex and the exact point
  /// `source + t (target - source)` of its input edge (`Split_vertex_origin`) that it stands for:
  /// 0 with an exact-constructions kernel, at most half an ulp per coordinate with
  /// `round_split_points(true)`, at most \f$ 5 \cdot 2^{-53} \max(|a_i|, |b_i|) \f$ per coordinate
  /// with a kernel that constructs in double (see \ref Delaunay_mesh_rounding "Rounding")
  double largest_split_point_deviation = 0.;
  /// the largest ratio of that distance to the length of the shortest edge at the vertex
  double largest_relative_split_point_deviation = 0.;
  /// with `parameters::cosine_of_maximum_angle()`: the largest distance a flip moved the surface,
  /// i.e. the gap, along the normal of its planar region, between the old and the new diagonal
  /// where they cross (0 for flips between exactly coplanar triangles, and without the parameter)
  double largest_flip_deviation = 0.;
  /// with `parameters::cosine_of_maximum_angle()`: a bound on the distance of the output surface
  /// from the input surface: the largest thickness, along its normal, of a planar region in which a
  /// flip moved the surface (0 if none did; see \ref Delaunay_mesh_near_planar "Near-planar regions")
  double largest_surface_deviation = 0.;
  double seconds = 0.;                ///< wall-clock time of the whole call, validation included
};

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_REFINEMENT_STATISTICS_H
