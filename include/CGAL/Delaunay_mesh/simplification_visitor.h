// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The statistics of a simplification, and progressive Delaunay meshes: the record of one removal, the visitor of the simplification, and a
// recorded removal sequence that rebuilds any level without re-running the optimisation.

#ifndef CGAL_DELAUNAY_MESH_SIMPLIFICATION_VISITOR_H
#define CGAL_DELAUNAY_MESH_SIMPLIFICATION_VISITOR_H

#include <array>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// Why `simplify_delaunay_mesh()` stopped (`Simplification_statistics::stop`). A stop other than
/// `TARGET_REACHED` is not an error: the mesh is the Delaunay mesh reached so far.
///
/// \cgalExample{examples/simplify_with_constraints.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_visitor.h}
enum class Simplification_stop
{
  TARGET_REACHED,        ///< the mesh has the requested number of vertices
  ERROR_BOUND,           ///< the next removal would exceed the error bound
  NO_REMOVABLE_VERTEX    ///< no vertex can be removed while keeping the mesh Delaunay (a mesh with
                         ///< b boundary cycles keeps at least 3 b vertices, whatever the geometry)
};

/// \ingroup PkgDelaunayMeshRef
/// What `simplify_delaunay_mesh()` did. `input_vertices - output_vertices` equals
/// `type_I_removals + type_II_removals`.
///
/// \cgalExample{examples/simplify_with_constraints.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_visitor.h}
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
};

/// \ingroup PkgDelaunayMeshRef
/// One vertex removal of `simplify_delaunay_mesh()`. Vertices are named by their position in the
/// order of `vertices(tm)` when the simplification started (isolated vertices included), so a
/// record stays meaningful on any copy of that mesh.
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_visitor.h}
struct Removal
{
  std::size_t removed = 0;  ///< the vertex removed
  std::size_t kept = 0;     ///< the neighbour it was collapsed onto (which keeps its point unless `moved`)
  /// whether `kept` was moved to `point` (`Placement::OPTIMAL`; never for type 2)
  bool moved = false;
  /// the new point of `kept` when `moved`: the coordinates stored in the mesh, exactly
  std::array<double, 3> point{{0., 0., 0.}};
  int type = 1;             ///< 1: collapse only (Definition 5); 2: collapse and flips (Definition 6)
  /// for type 2, the edges flipped after the collapse, in order, each as its two end vertices
  /// before the flip
  std::vector<std::array<std::size_t, 2> > flips;
  double error = 0.;        ///< the priority (quadric error, plus the weighted squared Hausdorff term for type 2)
};

/// \ingroup PkgDelaunayMeshRef
/// The removals of one simplification run, in order: `replay_simplification()` rebuilds from the
/// same input any intermediate level (each a Delaunay mesh). Fill it with a `Simplification_recorder`.
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplification_visitor.h}
struct Simplification_sequence
{
  std::vector<Removal> removals; ///< the removals, in the order they were made
};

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
