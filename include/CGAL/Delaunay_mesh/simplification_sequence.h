// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Progressive Delaunay meshes: the record of one removal of the simplification, and a recorded
// removal sequence that rebuilds any level without re-running the optimisation
// (replay_simplification() in simplify_delaunay_mesh.h).

#ifndef CGAL_DELAUNAY_MESH_SIMPLIFICATION_SEQUENCE_H
#define CGAL_DELAUNAY_MESH_SIMPLIFICATION_SEQUENCE_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// The two kinds of vertex removal of Liu et al. 2015.
enum class Removal_type
{
  TYPE_I = 1, ///< a half-edge collapse that leaves every edge locally Delaunay (Definition 5)
  TYPE_II = 2 ///< a collapse followed by edge flips in the hole, which make it Delaunay (Definition 6);
              ///< once the simplification is stuck, the flips may also reach beyond the hole
};

/// \ingroup PkgDelaunayMeshRef
/// One vertex removal of `simplify_delaunay_mesh()`. Vertices are named by their position in the
/// order of `vertices(tm)` when the simplification started (isolated vertices included), so a
/// record stays meaningful on any copy of that mesh.
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_sequence.h}
struct Removal
{
  std::size_t removed = 0;  ///< the vertex removed
  std::size_t kept = 0;     ///< the neighbour it was collapsed onto (which keeps its point unless `moved`)
  /// whether `kept` was moved to `point` (`Placement::OPTIMAL`; never for a type-II removal)
  bool moved = false;
  /// the new point of `kept` when `moved`: the coordinates stored in the mesh, exactly
  std::array<double, 3> point{{0., 0., 0.}};
  Removal_type type = Removal_type::TYPE_I; ///< collapse only, or collapse and flips
  /// for a type-II removal, the edges flipped after the collapse, in order, each as its two end vertices
  /// before the flip
  std::vector<std::array<std::size_t, 2> > flips;
  double error = 0.;        ///< the priority (quadric error, plus the weighted squared Hausdorff term for type II)
};

/// \ingroup PkgDelaunayMeshRef
/// The removals of one simplification run, in order: `replay_simplification()` rebuilds from the
/// same input any intermediate level (each a Delaunay mesh). Fill it with a `Simplification_recorder`.
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_sequence.h}
struct Simplification_sequence
{
  std::vector<Removal> removals; ///< the removals, in the order they were made
};

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_SIMPLIFICATION_SEQUENCE_H
