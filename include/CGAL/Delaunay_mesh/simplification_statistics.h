// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the simplification returns: Simplification_statistics, and why it stopped.

#ifndef CGAL_DELAUNAY_MESH_SIMPLIFICATION_STATISTICS_H
#define CGAL_DELAUNAY_MESH_SIMPLIFICATION_STATISTICS_H

#include <cstddef>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// Why `simplify_delaunay_mesh()` stopped (`Simplification_statistics::stop`). A stop other than
/// `TARGET_REACHED` is not an error: the mesh is the Delaunay mesh reached so far.
///
/// \cgalExample{examples/simplify_with_constraints.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_statistics.h}
enum class Simplification_stop
{
  TARGET_REACHED,        ///< the mesh has the requested number of vertices
  ERROR_BOUND,           ///< the next removal would exceed the error bound
  NO_REMOVABLE_VERTEX    ///< no vertex can be removed while keeping the mesh Delaunay: after a last
                         ///< pass over every candidate of every vertex, no collapse is a type-I or
                         ///< type-II removal (a mesh with b boundary cycles keeps at least 3 b
                         ///< vertices, whatever the geometry)
};

/// \ingroup PkgDelaunayMeshRef
/// What `simplify_delaunay_mesh()` did. `input_vertices - output_vertices` equals
/// `type_I_removals + type_II_removals` (for `simplify_to_delaunay_mesh()`, after
/// `- collapsed_vertices + refinement_splits` on the left).
///
/// \cgalExample{examples/simplify_with_constraints.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_statistics.h}
struct Simplification_statistics
{
  std::size_t input_vertices = 0;   ///< vertices of the input (isolated ones excluded)
  std::size_t output_vertices = 0;  ///< vertices left (isolated ones excluded)
  std::size_t type_I_removals = 0;  ///< removals by a collapse alone (Definition 5)
  std::size_t type_II_removals = 0; ///< removals by a collapse and flips inside the hole (Definition 6)
  /// type-I removals that moved the kept vertex to a new point (`Placement::OPTIMAL` only)
  std::size_t relocations = 0;
  /// the priority of the last removal (`Removal::error`): its quadric error, plus the weighted
  /// squared Hausdorff term for a type-II removal
  double final_error = 0.;
  /// why the simplification stopped; the target was reached iff it is `Simplification_stop::TARGET_REACHED`
  Simplification_stop stop = Simplification_stop::TARGET_REACHED;
  double seconds = 0.; ///< wall-clock time of the whole call, the input checks included
  /// `simplify_to_delaunay_mesh()` only: the vertices its edge collapse removed before the
  /// refinement (0 for `simplify_delaunay_mesh()`)
  std::size_t collapsed_vertices = 0;
  /// `simplify_to_delaunay_mesh()` only: the vertices `refine_to_delaunay_mesh()` added to the
  /// collapsed mesh (0 for `simplify_delaunay_mesh()`)
  std::size_t refinement_splits = 0;
};

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_SIMPLIFICATION_STATISTICS_H
