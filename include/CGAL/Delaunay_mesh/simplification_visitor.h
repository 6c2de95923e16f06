// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The visitors of the simplification: the default (no-op) one and the recorder of a progressive
// Delaunay mesh (its statistics: simplification_statistics.h; its removals:
// simplification_sequence.h).

#ifndef CGAL_DELAUNAY_MESH_SIMPLIFICATION_VISITOR_H
#define CGAL_DELAUNAY_MESH_SIMPLIFICATION_VISITOR_H

#include <CGAL/Delaunay_mesh/simplification_sequence.h>
#include <CGAL/Delaunay_mesh/simplification_statistics.h>

#include <cstddef>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// The default visitor of `simplify_delaunay_mesh()`: every callback does nothing. Derive from it
/// and hide what you need; a visitor is copied, keep its state behind a pointer.
///
/// \cgalModels `DelaunaySimplificationVisitor`
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_visitor.h}
struct Default_simplification_visitor
{
  /// called after each removal
  void on_removal(const Removal& /*removal*/) {}
  /// called when the mesh reaches one of the vertex counts given by `parameters::levels()`; the
  /// mesh is then a Delaunay mesh with `vertices` live vertices (a `Surface_mesh` may hold removed
  /// elements: copy it, or use `collect_garbage()` on a copy)
  template <class TriangleMesh>
  void on_level(std::size_t /*vertices*/, const TriangleMesh& /*tm*/) {}
};

/// \ingroup PkgDelaunayMeshRef
/// A visitor that appends every removal to a `Simplification_sequence`, for
/// `replay_simplification()`. Copies of it share the sequence. To record and do more, derive a
/// visitor from it and call its `on_removal()` from yours.
///
/// \cgalModels `DelaunaySimplificationVisitor`
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_visitor.h}
struct Simplification_recorder : public Default_simplification_visitor
{
  Simplification_sequence* sequence; ///< where the removals are appended (not owned)
  /// records into `s`, which must outlive the simplification
  explicit Simplification_recorder(Simplification_sequence& s) : sequence(&s) {}
  /// appends `removal` to `sequence->removals`
  void on_removal(const Removal& removal) { sequence->removals.push_back(removal); }
};

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_SIMPLIFICATION_VISITOR_H
