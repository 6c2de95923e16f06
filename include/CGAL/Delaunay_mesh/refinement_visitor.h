// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The default (no-op) visitor of the refinement (its statistics: refinement_statistics.h).

#ifndef CGAL_DELAUNAY_MESH_REFINEMENT_VISITOR_H
#define CGAL_DELAUNAY_MESH_REFINEMENT_VISITOR_H

#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refinement_statistics.h>

#include <cstddef>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// The default visitor of `refine_to_delaunay_mesh()`: every callback does nothing. Derive from it
/// and hide the callbacks you need. A visitor is passed by value: keep its state behind a pointer
/// or reference.
///
/// It has no `on_restart()`: a visitor derived from it sees exactly one run of the refinement
/// unless it declares `void on_restart()` itself (see `DelaunayRefinementVisitor`). It has no
/// `on_removal()` either: under a visitor derived from it the redundant split vertices are kept
/// unless it declares `void on_removal(vertex_descriptor)`
/// (`parameters::remove_redundant_splits()`).
///
/// \cgalModels `DelaunayRefinementVisitor`
///
/// \cgalExample{examples/refine_with_named_parameters.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/refinement_visitor.h}
struct Default_refinement_visitor
{
  /// called after the edge of `h` was flipped; `h` is the new edge
  template <class HalfedgeDescriptor>
  void on_flip(HalfedgeDescriptor /*h*/) {}
  /// called after vertex `v` was inserted at `origin`
  template <class VertexDescriptor>
  void on_split(VertexDescriptor /*v*/, const Split_vertex_origin<VertexDescriptor>& /*origin*/) {}
  /// called from time to time: `splits` done so far, `pending` edges still in the work list
  void on_progress(std::size_t /*splits*/, std::size_t /*pending*/) {}
};

namespace internal {

/// Whether the visitor declares the optional callback `on_restart()` of `DelaunayRefinementVisitor`.
template <class Visitor, class = void>
struct Has_on_restart : std::false_type
{};
template <class Visitor>
struct Has_on_restart<Visitor, decltype(std::declval<Visitor&>().on_restart(), void())> : std::true_type
{};

/// Whether the refinement may undo a run and start another under this visitor: the default visitor
/// sees nothing, and one with `on_restart()` is told.
template <class Visitor>
struct Accepts_restarts
    : std::integral_constant<bool, std::is_same<Visitor, Default_refinement_visitor>::value ||
                                       Has_on_restart<Visitor>::value>
{};

/// Whether the visitor declares the optional callback `on_removal(v)` of `DelaunayRefinementVisitor`
/// (for the vertex descriptor `VertexDescriptor`).
template <class Visitor, class VertexDescriptor, class = void>
struct Has_on_removal : std::false_type
{};
template <class Visitor, class VertexDescriptor>
struct Has_on_removal<Visitor, VertexDescriptor,
                      decltype(std::declval<Visitor&>().on_removal(std::declval<VertexDescriptor>()), void())>
    : std::true_type
{};

/// Whether the refinement may remove the redundant split vertices at the end under this visitor
/// (`parameters::remove_redundant_splits()`): the default visitor sees nothing, and one with
/// `on_removal()` is told.
template <class Visitor, class VertexDescriptor>
struct Accepts_removals
    : std::integral_constant<bool, std::is_same<Visitor, Default_refinement_visitor>::value ||
                                       Has_on_removal<Visitor, VertexDescriptor>::value>
{};

/// Calls `visitor.on_removal(v)` if the visitor has it.
template <class Visitor, class VertexDescriptor>
void notify_removal(Visitor& visitor, VertexDescriptor v)
{
  if constexpr(Has_on_removal<Visitor, VertexDescriptor>::value)
    visitor.on_removal(v);
}

/// Calls `visitor.on_restart()` if the visitor has it.
template <class Visitor>
void notify_restart(Visitor& visitor)
{
  if constexpr(Has_on_restart<Visitor>::value)
    visitor.on_restart();
}

} // namespace internal

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_REFINEMENT_VISITOR_H
