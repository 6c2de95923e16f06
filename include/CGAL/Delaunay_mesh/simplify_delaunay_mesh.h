// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Simplification of a Delaunay mesh that keeps it Delaunay: Liu, Xu, Fan, He, "Efficient
// Construction and Simplification of Delaunay Meshes", ACM TOG 34(6), 2015, Algorithm 3.

#ifndef CGAL_DELAUNAY_MESH_SIMPLIFY_DELAUNAY_MESH_H
#define CGAL_DELAUNAY_MESH_SIMPLIFY_DELAUNAY_MESH_H

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>
#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/internal/simplification.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/simplification_visitor.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <functional>
#include <vector>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// Removes vertices of the Delaunay mesh `tm` in the order of least error, each by a
/// collapse onto a neighbour, as long as the mesh stays a Delaunay mesh (Algorithm 3 of Liu, Xu,
/// Fan and He 2015). A type-I vertex is removed by the collapse alone (error: the Garland-Heckbert quadric
/// error); a type-II vertex (interior, on no feature edge) by the collapse followed by flips of the
/// diagonals of the hole (error: plus the weighted squared Hausdorff term of eq. 3). With the
/// default `Placement::HALF_EDGE` no point is
/// moved or created: every vertex left is an input vertex with its input point, so exact kernels
/// work unchanged; type-II flips do change the surface, within the error reported. With
/// `Placement::OPTIMAL` a type-I collapse may move the kept vertex to the optimum of the quadric,
/// halfway from it, or to the best point of the collapsed edge (see `Placement`): the error is lower, the kept
/// vertices are no longer all input points, and every test is still exact, on the double
/// coordinates stored for the new point. The mesh stays a valid 2-manifold with its
/// genus and boundary cycles; a boundary vertex, or a vertex on exactly two constrained edges, is
/// removed only along them (and, with `Placement::OPTIMAL`, its neighbour moves only along that
/// edge); constrained vertices are kept, with their points.
///
/// Every collapse is checked with the exact predicates of the traits, so the result, and each
/// intermediate mesh, is a Delaunay mesh.
///
/// No fold-over is created, even on thin parts (plates, extruded profiles) where a Delaunay
/// collapse could lay a new triangle back to back with a neighbour. An interior edge is *folded*
/// when its two triangles make a dihedral angle below 30 degrees (their normals are more than 150
/// degrees apart), as decided exactly by the traits' `Is_folded_3`. A removal is refused if
///  - a new triangle does not agree with an old triangle of the removed star with which it shares
///    a side of the hole (the dot product of their normals is not positive, `Normal_agreement_3`):
///    for a collapse \f$v \to w\f$, the triangle \f$(v, a, b)\f$ it comes from, and at the two edges
///    \f$(w, a)\f$ where two edges merge, also the vanishing triangle \f$(v, w, a)\f$; or
///  - an edge whose triangles change (a side of the hole, against the triangle outside it, or an edge
///    inside the hole) is folded while none of the edges it replaces was (the same side, or the
///    spoke \f$(v, x)\f$ for \f$(w, x)\f$, or one of two merged edges; a diagonal flipped inside the
///    hole is new and must not be folded).
///
/// So the number of folded edges never grows, and a mesh without one keeps none. On thin parts this
/// can stop the simplification earlier than a version that folds would
/// (`Simplification_stop::NO_REMOVABLE_VERTEX`; see \ref Delaunay_mesh_folds "No fold-overs").
///
/// The evaluation is lazy: a vertex enters the priority queue with a lower
/// bound of its error, and at the top of the queue its candidate collapses are tested (removability
/// test included) in the order of their error, only as long as no other vertex can come first; it
/// then goes back with the error of its first untested candidate. So the removals come in the order
/// of least error (up to ties), and most candidates are never tested. A `Surface_mesh` keeps the
/// removed elements until `collect_garbage()`: count with `tm.number_of_vertices()`, not
/// `num_vertices(tm)`, and copy or collect the garbage before writing it.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm a Delaunay mesh, simplified in place
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{target_number_of_vertices}
///     \cgalParamDescription{stop at this many vertices (`Delaunay_mesh::parameters::target_number_of_vertices()`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{levels}
///     \cgalParamDescription{vertex counts at which the visitor's `on_level()` sees the mesh, in one
///                           pass (`Delaunay_mesh::parameters::levels()`); the target defaults to the smallest}
///     \cgalParamType{`std::vector<std::size_t>`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{callbacks on each removal and level}
///     \cgalParamType{a model of `DelaunaySimplificationVisitor`, e.g. `Simplification_recorder`}
///     \cgalParamDefault{`Default_simplification_visitor`}
///   \cgalParamNEnd
///   \cgalParamNBegin{placement}
///     \cgalParamDescription{where the vertex kept by a type-I collapse goes
///                           (`Delaunay_mesh::parameters::placement()`): `Placement::HALF_EDGE` keeps its
///                           point (every output vertex is an input vertex, bit for bit, and the recorded
///                           sequence replays without constructions); `Placement::OPTIMAL` moves it to the
///                           quadric optimum or the best point of the edge when that keeps the mesh
///                           Delaunay and unfolded (lower error; the new points have double coordinates,
///                           recorded in `Removal::point`, so `replay_simplification()` rebuilds every level
///                           bit for bit too). Levels, constraints and `maximum_error` work with both.}
///     \cgalParamType{`Placement`}
///     \cgalParamDefault{`Placement::HALF_EDGE`}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_error}
///     \cgalParamDescription{stop before a removal of larger quadric error (`Delaunay_mesh::parameters::maximum_error()`)}
///     \cgalParamType{`double`}
///     \cgalParamDefault{no bound}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_is_constrained_map}
///     \cgalParamDescription{vertices that must be kept}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `vertex_descriptor` as key and `bool` as value type}
///     \cgalParamDefault{no constrained vertex}
///   \cgalParamNEnd
///   \cgalParamNBegin{edge_is_constrained_map}
///     \cgalParamDescription{feature edges: a vertex on exactly two of them is removed only along them, any other vertex on one is kept}
///     \cgalParamType{a class model of `ReadablePropertyMap` with `edge_descriptor` as key and `bool` as value type}
///     \cgalParamDefault{no constrained edge}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadWritePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a model of `DelaunayMeshTraits_3`, or a \cgal kernel}
///     \cgalParamDefault{`Delaunay_mesh_traits_3<K>`, `K` the kernel of the point type}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a Delaunay mesh (`is_delaunay_mesh(tm, np)`) that passes `validate_input_mesh()`:
///      both are checked first
/// \post `tm` is a Delaunay mesh with no more folded edges than the input (none if it had none),
///       whose vertices are input vertices (with their input points for `Placement::HALF_EDGE`;
///       for `Placement::OPTIMAL`, the `relocations` kept ones moved to new points), and
///       `Simplification_statistics::output_vertices` is at least the target
///
/// \returns what was done, and why it stopped (`Simplification_statistics`)
/// \throws Invalid_input before any modification if `validate_input_mesh()` rejects `tm`, or with
///         `Input_problem::NOT_A_DELAUNAY_MESH` naming the first NLD edge if `tm` is not a Delaunay mesh
/// \throws std::invalid_argument before any modification if the target is below 4 or above the
///         number of vertices
///
/// <b>Complexity:</b> with n the number of vertices and d the largest vertex degree met: O(n) for the
/// checks and the quadrics, then O(log n) per priority-queue operation; each removal updates the
/// entries of the 1-ring of the kept vertex, and each exact evaluation tests at most d collapses with
/// O(d) exact predicates each (a type-II test also simulates flips in the hole). For bounded degrees,
/// O(n log n) in all. `Placement::OPTIMAL` costs more time than `Placement::HALF_EDGE` (each moved
/// candidate tests both stars); measured times against \cgal's Garland-Heckbert edge collapse:
/// \ref Delaunay_mesh_perf_simplify "Performance of the simplification".
///
/// \sa `refine_to_delaunay_mesh()` (to get a Delaunay mesh first), `replay_simplification()`
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalExample{examples/simplify_with_constraints.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplify_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Simplification_statistics simplify_delaunay_mesh(TriangleMesh& tm,
                                                 const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef internal::Mutable_mesh_geometry<TriangleMesh, NamedParameters> G;
  typedef CGAL::Constant_property_map<typename GT::vertex_descriptor, bool> No_vertex_constraint;
  typedef CGAL::Constant_property_map<typename GT::edge_descriptor, bool> No_edge_constraint;

  const auto vpm = G::vertex_point_map(tm, np);
  const auto traits = G::traits(np);
  const auto vcm = choose_parameter(get_parameter(np, CGAL::internal_np::vertex_is_constrained),
                                    No_vertex_constraint(false));
  const auto ecm = choose_parameter(get_parameter(np, CGAL::internal_np::edge_is_constrained),
                                    No_edge_constraint(false));
  std::vector<std::size_t> levels =
      choose_parameter(get_parameter(np, internal_np::levels), std::vector<std::size_t>());
  std::sort(levels.begin(), levels.end(), std::greater<std::size_t>());
  const std::size_t default_target = levels.empty() ? std::size_t(4) : levels.back();
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::target_number_of_vertices), default_target);
  auto visitor = choose_parameter<Default_simplification_visitor>(get_parameter(np, CGAL::internal_np::visitor));
  const double max_error = choose_parameter(get_parameter(np, internal_np::maximum_error),
                                            std::numeric_limits<double>::infinity());
  const Placement placement = choose_parameter(get_parameter(np, internal_np::placement), Placement::HALF_EDGE);

  internal::check_input_mesh(tm, vpm, traits);
  internal::for_each_nld_edge(tm, vpm, traits, [](const auto&, std::size_t i) -> bool {
    throw Invalid_input(Input_problem::NOT_A_DELAUNAY_MESH, i,
                        "simplify_delaunay_mesh() needs a Delaunay mesh (see refine_to_delaunay_mesh())");
  });
  const std::size_t n_vertices = internal::number_of_vertices_with_faces(tm);
  if(target < 4 || target > n_vertices)
    throw std::invalid_argument("Delaunay_mesh: the target of " + std::to_string(target) +
                                " vertices is not between 4 and the " + std::to_string(n_vertices) +
                                " vertices of the mesh");

  internal::Delaunay_simplification<TriangleMesh, std::remove_const_t<decltype(vpm)>, std::remove_const_t<decltype(traits)>,
                                    std::remove_const_t<decltype(vcm)>, std::remove_const_t<decltype(ecm)>, decltype(visitor)>
      simplification(tm, vpm, traits, vcm, ecm, visitor, placement);
  const Simplification_statistics stats = simplification.run(target, max_error, levels);
  CGAL_expensive_postcondition(is_delaunay_mesh(tm, parameters::vertex_point_map(vpm).geom_traits(traits)));
  return stats;
}

/// \ingroup PkgDelaunayMeshRef
/// Replays on `tm` the removals of `sequence` until `tm` has `target_vertices` live vertices (or
/// the sequence ends), without any optimisation: the result is the level of that size of the
/// simplification that recorded `sequence` (with a `Simplification_recorder`), a Delaunay mesh.
///
/// No predicate is evaluated: the collapses and flips of the record are applied as they are, and a
/// kept vertex that was moved (`Removal::moved`, `Placement::OPTIMAL`) gets the recorded point.
///
/// \pre `tm` is the mesh the sequence was recorded from (same vertices, in the same order, and same
///      faces), or a copy of it.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh to simplify in place
/// \param sequence the removals, recorded by a `Simplification_recorder`
/// \param target_vertices the number of live vertices to stop at (nothing is done if `tm` has at most as many)
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadWritePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \returns the number of removals replayed
/// \throws std::invalid_argument if a removal does not fit `tm` (it was recorded on another mesh): a
///         vertex of the record is not in `tm`, or the edge to collapse or flip does not exist. The
///         removals before it have been applied.
///
/// <b>Complexity:</b> O(n) to list the vertices, plus O(d) per replayed removal (d the degree of the
/// vertices involved): linear in the size of `tm` for bounded degrees.
///
/// \cgalExample{examples/simplify_progressive.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplify_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
std::size_t replay_simplification(TriangleMesh& tm, const Simplification_sequence& sequence,
                                  std::size_t target_vertices,
                                  const NamedParameters& np = parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef internal::Mutable_mesh_geometry<TriangleMesh, NamedParameters> G;
  auto vpm = G::vertex_point_map(tm, np);
  std::vector<typename GT::vertex_descriptor> vertex(vertices(tm).begin(), vertices(tm).end());
  std::size_t live = internal::number_of_vertices_with_faces(tm);
  const auto edge_between = [&](std::size_t a, std::size_t b) {
    if(a >= vertex.size() || b >= vertex.size())
      throw std::invalid_argument("Delaunay_mesh: replay_simplification(): a vertex of the sequence is not in the mesh");
    const auto h = halfedge(vertex[a], vertex[b], tm);
    if(!h.second)
      throw std::invalid_argument("Delaunay_mesh: replay_simplification(): the sequence does not fit this mesh");
    return h.first;
  };
  std::size_t replayed = 0;
  typedef typename boost::property_traits<decltype(vpm)>::value_type Point;
  for(const Removal& r : sequence.removals) {
    if(live <= target_vertices)
      break;
    const auto h = edge_between(r.removed, r.kept);
    const Point point = r.moved ? Point(r.point[0], r.point[1], r.point[2]) : Point(get(vpm, vertex[r.kept]));
    const auto kept = CGAL::Euler::collapse_edge(edge(h, tm), tm);
    put(vpm, kept, point);
    vertex[r.kept] = kept;
    for(const auto& f : r.flips)
      CGAL::Euler::flip_edge(edge_between(f[0], f[1]), tm);
    --live;
    ++replayed;
  }
  return replayed;
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_SIMPLIFY_DELAUNAY_MESH_H
