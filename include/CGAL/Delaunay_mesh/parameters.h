// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Package-specific named parameters, split rules and processing orders.

#ifndef CGAL_DELAUNAY_MESH_PARAMETERS_H
#define CGAL_DELAUNAY_MESH_PARAMETERS_H

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/named_params_helper.h>

#include <cstddef>
#include <initializer_list>
#include <iterator>
#include <limits>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// The rule that chooses where a non-flippable non-locally-Delaunay (NLD) edge is split
/// (named parameter `split_rule` of `refine_to_delaunay_mesh()`).
///
/// \sa \ref Delaunay_mesh_split_rules "Split rules" in the user manual
/// \cgalExample{examples/refine_with_named_parameters.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
enum class Split_rule
{
  /// The default. Each split weighs a few candidate points of the sub-edge — its middle, the point
  /// of \f$ I_s \f$ nearest to it, distances that make an isosceles triangle at a vertex, and
  /// distances \f$ 2^k \f$ from the ends of the input edge (Dyer's rings) — by a look-ahead: how
  /// many of the six edges the split makes or changes would be NLD afterwards, and how unbalanced
  /// the halves are. After a bounded number of splits outside the candidate pools on one input
  /// edge, only the pools' candidates (eq. 1-2 of Liu et al. 2015) are used there; runs whose splits
  /// cascade are stopped and replaced by a last resort whose runs are all bounded (see
  /// \ref Delaunay_mesh_termination "Termination"); where a run finishes with more than 5 splits per
  /// NLD edge to split, the paper's rule and the midpoint rule are tried too, capped at the best so
  /// far. Its default order is `Processing_order::PRIORITY`.
  ADAPTIVE,
  /// Liu et al. 2015, Algorithm 2: unfold the butterfly of the edge, intersect the interval
  /// \f$ I_0 \f$ (both halves Delaunay) with as many of \f$ I_1 \dots I_4 \f$ (neighbour edges stay
  /// Delaunay) as possible, giving \f$ I_s \f$, and split at the candidate sample of the input edge
  /// nearest to a target inside \f$ I_s \f$: a distance that makes an isosceles triangle at a
  /// vertex if one fits, else the point of \f$ I_s \f$ nearest the middle of \f$ I_0 \f$. When no
  /// candidate lies in \f$ I_s \f$, the target itself is used (termination is then not bounded by
  /// the pools: `parameters::maximum_number_of_splits()`).
  GEOMETRY_AWARE,
  /// Dyer, Zhang, Möller 2007: split at distance \f$ 2^k \f$ (the power of two nearest half the
  /// edge length) from an endpoint that is an input vertex; at the midpoint if neither is.
  DYER,
  /// The middle of the sub-edge if it lies in \f$ I_s \f$, else the end of \f$ I_s \f$ nearest to
  /// it (for comparison; bounded like `ADAPTIVE`).
  MIDPOINT
};

/// \ingroup PkgDelaunayMeshRef
/// The order in which non-flippable NLD edges are taken from the work list (named parameter
/// `processing_order` of `refine_to_delaunay_mesh()`).
///
/// \cgalExample{examples/refine_with_named_parameters.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
enum class Processing_order
{
  STACK, ///< last in, first out (the paper's choice; the default of all rules but `Split_rule::ADAPTIVE`)
  QUEUE, ///< first in, first out (for comparison)
  /// the NLD edge with the largest \f$ -(\cot\alpha + \cot\beta)\,|e|^4 \f$ first (\f$ -\cot\alpha \f$
  /// for a boundary edge), as measured when it enters the work list: long edges whose opposite angles
  /// exceed \f$ \pi \f$ the most are split before the short ones their neighbours' splits make (the
  /// `Split_rule::ADAPTIVE`'s order in its runs; see \ref Delaunay_mesh_split_rules)
  PRIORITY,
  /// `STACK`, then, if that run made splits, `PRIORITY` capped at one split fewer; the smaller
  /// result is kept (the stack run made again when it was the smaller, replayed from its recorded
  /// changes on a `Surface_mesh`; with `Split_rule::ADAPTIVE`,
  /// when the stack run won with more than 2 splits per NLD edge, the other runs of the last resort
  /// and the paper's and the midpoint rule are tried first). Neither order needs fewer
  /// splits on every mesh; this costs about two runs (\ref Delaunay_mesh_order "Processing order"
  /// in the user manual). The second run is made only with a visitor that declares
  /// `on_restart()` (the default visitor does); another visitor sees the `PRIORITY` run alone.
  /// The default of `Split_rule::ADAPTIVE`.
  BEST_OF_PRIORITY_AND_STACK
};

/// \ingroup PkgDelaunayMeshRef
/// The construction run by `refine_to_delaunay_mesh_by_voronoi()` (named parameter `construction`):
/// the three constructions of Liu et al. 2015, Section 4.
///
/// \sa \ref Delaunay_mesh_voronoi "Delaunay meshes from geodesic Voronoi diagrams" in the user manual
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
enum class Construction
{
  /// Algorithm 1: samples taken from the candidate pools one by one, each where a Voronoi cell
  /// leaves the 1-ring of its generator, until Theorem 1's condition holds
  GEODESIC_VORONOI,
  /// Theorem 2: every candidate sample of every edge (the Delaunay mesh sampling criterion)
  NAIVE_SAMPLING,
  /// Algorithm 2, i.e. `refine_to_delaunay_mesh()`
  EDGE_REFINEMENT
};

/// \ingroup PkgDelaunayMeshRef
/// Where a vertex inserted by `refine_to_delaunay_mesh()` lies: on the input edge from `source` to
/// `target` (both input vertices, kept by the refinement), at the point
/// `source + t * (target - source)`, with `0 < t < 1`. The point stored in the mesh is the traits'
/// `Construct_point_on_segment_3` applied to the input points of `source`, `target` and `t`, so it
/// can be recomputed bit for bit (and lies exactly on the segment with an exact kernel). One
/// exception, with exact constructions only: a vertex placed at the exact foot of an input vertex
/// on the edge (see \ref Delaunay_mesh_termination "Termination") has an exact parameter that a
/// double need not express; `t` is then a double approximation of it (within a few ulps), and the point is the exact foot.
///
/// It is the value type of the named parameter `vertex_origin_map` of `refine_to_delaunay_mesh()`
/// and the argument of the visitor's `on_split()`.
///
/// \tparam VertexDescriptor `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///
/// \cgalExample{examples/refine_polyhedron_epeck.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
template <typename VertexDescriptor>
struct Split_vertex_origin
{
  VertexDescriptor source{}; ///< the input vertex at `t = 0`
  VertexDescriptor target{}; ///< the input vertex at `t = 1`
  double t = 0.;             ///< the parameter of the point on the input edge, in (0, 1)
};

/// \ingroup PkgDelaunayMeshRef
/// Where `simplify_delaunay_mesh()` puts the vertex that survives a type-I collapse of an edge
/// (v, w) (named parameter `placement`).
///
/// \sa \ref Delaunay_mesh_placement "Placement" in the user manual
/// \cgalExample{examples/simplify_with_constraints.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
enum class Placement
{
  /// The default, the paper's half-edge collapse: w keeps its point. Every vertex left is an input
  /// vertex with its input point (bit for bit, with any kernel), and the recorded removals replay
  /// without any construction.
  HALF_EDGE,
  /// The point of least quadric error among the optimum of \f$ Q_v + Q_w \f$ (when it is well
  /// defined), the midpoint of that optimum and w, the best point of the segment [v, w], and w,
  /// whose collapse keeps the mesh Delaunay and unfolded, decided by the exact predicates on the
  /// double coordinates stored for the new point. A vertex on a boundary or feature line moves only along its edge of that line,
  /// a fixed vertex or a corner of lines never; type-II removals stay half-edge collapses, and
  /// compete with the type-I collapse of the same vertex on their error with the flips' term. Vertices
  /// may thus get new points (with double coordinates, recorded in `Removal::point`).
  OPTIMAL
};

namespace internal_np {
// Tags of the package's own named parameters; lookup works like CGAL's own.
enum split_rule_t { split_rule };
enum processing_order_t { processing_order };
enum vertex_origin_map_t { vertex_origin_map };
enum maximum_number_of_splits_t { maximum_number_of_splits };
enum round_split_points_t { round_split_points };
enum right_angle_points_t { right_angle_points };
enum remove_redundant_splits_t { remove_redundant_splits };
enum target_number_of_vertices_t { target_number_of_vertices };
enum maximum_error_t { maximum_error };
enum levels_t { levels };
enum construction_t { construction };
enum placement_t { placement };
enum cosine_of_maximum_angle_t { cosine_of_maximum_angle }; // issue 10: near-planar regions
} // namespace internal_np

/// Named parameters of the package, and the pack type that chains them with \cgal's own.
///
/// Every function of this namespace starts a pack of type `Named_parameters`, on which any
/// package parameter and any of the \cgal parameters read by the package can be appended, in any
/// order, with \cgal's spelling:
/// \code
/// namespace DMP = CGAL::Delaunay_mesh::parameters;
/// auto np = DMP::split_rule(Split_rule::DYER).processing_order(Processing_order::QUEUE).vertex_point_map(vpm);
/// auto np2 = DMP::vertex_point_map(vpm).maximum_number_of_splits(1000).visitor(v);
/// \endcode
/// A `Named_parameters` is a `CGAL::Named_function_parameters`, so it can be passed wherever a
/// \cgal pack is (to the package's functions and to \cgal's). A chain that starts from
/// `CGAL::parameters::` has only \cgal's members (their list is closed in \cgal 5.5): start it
/// here instead, or nest it, as each package parameter also comes as `NAME(value, np)`, which adds
/// the parameter to any pack `np`:
/// \code
/// auto np3 = DMP::split_rule(Split_rule::DYER, CGAL::parameters::vertex_point_map(vpm).geom_traits(k));
/// \endcode
/// The other \cgal functions (`default_values()`, `stream_precision()`, ...) are reachable through
/// this namespace too.
///
/// \cgalExample{examples/refine_with_named_parameters.cpp}
namespace parameters {

// CGAL's own parameters (`default_values()`, the lookup helpers...) are reachable through this
// namespace too; the ones declared below hide CGAL's functions of the same names here (qualified
// lookup finds a namespace's own declarations before those of its using-directives).
using namespace CGAL::parameters;

/// \ingroup PkgDelaunayMeshRef
/// A pack of named parameters that can be extended by the package's parameters and by the \cgal
/// parameters the package reads (`vertex_point_map`, `geom_traits`, `visitor`,
/// `vertex_is_constrained_map`, `edge_is_constrained_map`), each member returning a
/// `Named_parameters` again. It derives from `CGAL::Named_function_parameters<T, Tag, Base>`, so
/// \cgal's lookup (`get_parameter()`, `choose_parameter()`) and \cgal's functions accept it.
///
/// \tparam T the type of the last parameter's value
/// \tparam Tag the tag of the last parameter
/// \tparam Base the rest of the pack
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
template <typename T, typename Tag, typename Base = CGAL::internal_np::No_property>
struct Named_parameters : public CGAL::Named_function_parameters<T, Tag, Base>
{
  /// the \cgal pack this is
  typedef CGAL::Named_function_parameters<T, Tag, Base> Cgal_pack;
  /// this type
  typedef Named_parameters<T, Tag, Base> Self;

  /// a pack of one parameter
  explicit Named_parameters(const T& value) : Cgal_pack(value) {}
  /// a parameter in front of the pack `base`
  Named_parameters(const T& value, const Base& base) : Cgal_pack(value, base) {}

#ifndef DOXYGEN_RUNNING
#define CGAL_DELAUNAY_MESH_CHAIN(NAME, TAG)                                                           \
  template <typename V>                                                                             \
  Named_parameters<V, TAG, Self> NAME(const V& value) const                                         \
  {                                                                                                 \
    return Named_parameters<V, TAG, Self>(value, *this);                                            \
  }
  CGAL_DELAUNAY_MESH_CHAIN(split_rule, internal_np::split_rule_t)
  CGAL_DELAUNAY_MESH_CHAIN(processing_order, internal_np::processing_order_t)
  CGAL_DELAUNAY_MESH_CHAIN(vertex_origin_map, internal_np::vertex_origin_map_t)
  CGAL_DELAUNAY_MESH_CHAIN(maximum_number_of_splits, internal_np::maximum_number_of_splits_t)
  CGAL_DELAUNAY_MESH_CHAIN(round_split_points, internal_np::round_split_points_t)
  CGAL_DELAUNAY_MESH_CHAIN(right_angle_points, internal_np::right_angle_points_t)
  CGAL_DELAUNAY_MESH_CHAIN(remove_redundant_splits, internal_np::remove_redundant_splits_t)
  CGAL_DELAUNAY_MESH_CHAIN(target_number_of_vertices, internal_np::target_number_of_vertices_t)
  CGAL_DELAUNAY_MESH_CHAIN(maximum_error, internal_np::maximum_error_t)
  CGAL_DELAUNAY_MESH_CHAIN(construction, internal_np::construction_t)
  CGAL_DELAUNAY_MESH_CHAIN(placement, internal_np::placement_t)
  CGAL_DELAUNAY_MESH_CHAIN(cosine_of_maximum_angle, internal_np::cosine_of_maximum_angle_t)
  CGAL_DELAUNAY_MESH_CHAIN(vertex_point_map, CGAL::internal_np::vertex_point_t)
  CGAL_DELAUNAY_MESH_CHAIN(geom_traits, CGAL::internal_np::geom_traits_t)
  CGAL_DELAUNAY_MESH_CHAIN(visitor, CGAL::internal_np::visitor_t)
  CGAL_DELAUNAY_MESH_CHAIN(vertex_is_constrained_map, CGAL::internal_np::vertex_is_constrained_t)
  CGAL_DELAUNAY_MESH_CHAIN(edge_is_constrained_map, CGAL::internal_np::edge_is_constrained_t)
#undef CGAL_DELAUNAY_MESH_CHAIN
  /// `levels(range)`: the vertex counts as a `std::vector<std::size_t>`, from any range of integers
  template <typename Range>
  Named_parameters<std::vector<std::size_t>, internal_np::levels_t, Self> levels(const Range& counts) const
  {
    return Named_parameters<std::vector<std::size_t>, internal_np::levels_t, Self>(
        std::vector<std::size_t>(std::begin(counts), std::end(counts)), *this);
  }
  Named_parameters<std::vector<std::size_t>, internal_np::levels_t, Self>
  levels(std::initializer_list<std::size_t> counts) const
  {
    return Named_parameters<std::vector<std::size_t>, internal_np::levels_t, Self>(std::vector<std::size_t>(counts),
                                                                                  *this);
  }
#endif
};

#define CGAL_DELAUNAY_MESH_NAMED_PARAMETER(NAME, TAG)                                                 \
  template <typename T>                                                                             \
  Named_parameters<T, TAG> NAME(const T& value)                                                     \
  {                                                                                                 \
    return Named_parameters<T, TAG>(value);                                                         \
  }                                                                                                 \
  template <typename T, typename T2, typename Tag2, typename Base2>                                 \
  Named_parameters<T, TAG, CGAL::Named_function_parameters<T2, Tag2, Base2> >                       \
  NAME(const T& value, const CGAL::Named_function_parameters<T2, Tag2, Base2>& base)                \
  {                                                                                                 \
    return Named_parameters<T, TAG, CGAL::Named_function_parameters<T2, Tag2, Base2> >(value, base);  \
  }

/// \ingroup PkgDelaunayMeshRef
/// `split_rule(Split_rule r [, np])`: the split rule of `refine_to_delaunay_mesh()` (default
/// `Split_rule::ADAPTIVE`).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(split_rule, internal_np::split_rule_t)
/// \ingroup PkgDelaunayMeshRef
/// `processing_order(Processing_order o [, np])`: the order of the work list of
/// `refine_to_delaunay_mesh()` (default `Processing_order::PRIORITY` with `Split_rule::ADAPTIVE`,
/// `Processing_order::STACK` with the other rules).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(processing_order, internal_np::processing_order_t)
/// \ingroup PkgDelaunayMeshRef
/// `vertex_origin_map(map [, np])`: a writable vertex property map whose value type is
/// `Split_vertex_origin<vertex_descriptor>`; `refine_to_delaunay_mesh()` writes in it the origin of
/// every inserted vertex (and nothing for the input vertices).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(vertex_origin_map, internal_np::vertex_origin_map_t)
/// \ingroup PkgDelaunayMeshRef
/// `maximum_number_of_splits(std::size_t n [, np])`: a cap on the number of splits of
/// `refine_to_delaunay_mesh()`; the split that would exceed it throws `Split_limit_exceeded`
/// instead (default: no cap).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(maximum_number_of_splits, internal_np::maximum_number_of_splits_t)
/// \ingroup PkgDelaunayMeshRef
/// `round_split_points(bool b [, np])`: if `true`, `refine_to_delaunay_mesh()` stores for every
/// inserted vertex the point with double coordinates nearest to its exact position on its input
/// edge (each coordinate rounded to nearest, ties to even), and takes every decision on what is
/// stored; the result is a Delaunay mesh whose coordinates can be written to a file of doubles as
/// they are (default `false`: the traits' `Construct_point_on_segment_3`, exact with an
/// exact-constructions kernel).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(round_split_points, internal_np::round_split_points_t)
/// \ingroup PkgDelaunayMeshRef
/// `right_angle_points(bool b [, np])`: with rounded split points (a kernel that constructs in
/// double, or `round_split_points(true)`) and `Split_rule::ADAPTIVE`, whether
/// `refine_to_delaunay_mesh()` may move the split point of an interior NLD edge whose two apexes
/// have the same foot on it off the edge, by at most \f$ (2^{16} + 4) \f$ ulps, so that the four
/// angles at it stay right or acute (default `true`; such vertices are counted in
/// `Refinement_statistics::right_angle_splits`). With `false`, every split point is within the
/// rounding of its construction from its input edge (5 ulps per coordinate with `Epick`, half an ulp
/// with `round_split_points(true)`), at the price of more splits on symmetric tessellations (the
/// user manual, section \ref Delaunay_mesh_rounding "Rounding").
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(right_angle_points, internal_np::right_angle_points_t)
/// \ingroup PkgDelaunayMeshRef
/// `remove_redundant_splits(bool b [, np])`: whether `refine_to_delaunay_mesh()`, once the mesh is
/// a Delaunay mesh, removes again every inserted vertex that it does not need: a vertex s on an
/// input edge goes if collapsing it into its neighbour along that edge leaves every edge locally
/// Delaunay, makes no triangle degenerate or turned over and folds no edge (the exact type-I test
/// of `simplify_delaunay_mesh()`), or does so after flips inside the two planar regions of the edge
/// (type II); the surface stays the input surface, the input vertices stay as they are. Default: `true` with `Split_rule::ADAPTIVE`, `false` with the other rules (kept as
/// their authors defined them). Removed vertices are counted in
/// `Refinement_statistics::removed_splits`; a visitor is told of each by `on_removal()` (a visitor
/// without it, other than the default one, turns the removal off). See the user manual, section
/// \ref Delaunay_mesh_redundant_splits "Redundant splits".
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(remove_redundant_splits, internal_np::remove_redundant_splits_t)

/// \ingroup PkgDelaunayMeshRef
/// `target_number_of_vertices(std::size_t n [, np])`: `simplify_delaunay_mesh()` stops at `n`
/// vertices (4 <= `n` <= the vertices of the mesh; default 4, or the smallest of the `levels()`).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(target_number_of_vertices, internal_np::target_number_of_vertices_t)
/// \ingroup PkgDelaunayMeshRef
/// `maximum_error(double e [, np])`: `simplify_delaunay_mesh()` stops before a removal whose error
/// (`Removal::error`: the quadric error, plus the Hausdorff term for a type-II removal) exceeds `e`
/// (default: no bound).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(maximum_error, internal_np::maximum_error_t)

/// \ingroup PkgDelaunayMeshRef
/// `vertex_point_map(map [, np])`: \cgal's `vertex_point_map` parameter, starting a `Named_parameters`.
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(vertex_point_map, CGAL::internal_np::vertex_point_t)
/// \ingroup PkgDelaunayMeshRef
/// `geom_traits(traits [, np])`: \cgal's `geom_traits` parameter, starting a `Named_parameters`: a
/// model of `DelaunayMeshTraits_3`, or a \cgal kernel, from which the package builds
/// `Delaunay_mesh_traits_3<Kernel>`.
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(geom_traits, CGAL::internal_np::geom_traits_t)
/// \ingroup PkgDelaunayMeshRef
/// `visitor(v [, np])`: \cgal's `visitor` parameter, starting a `Named_parameters`.
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(visitor, CGAL::internal_np::visitor_t)
/// \ingroup PkgDelaunayMeshRef
/// `vertex_is_constrained_map(map [, np])`: \cgal's parameter, starting a `Named_parameters`.
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(vertex_is_constrained_map, CGAL::internal_np::vertex_is_constrained_t)
/// \ingroup PkgDelaunayMeshRef
/// `edge_is_constrained_map(map [, np])`: \cgal's parameter, starting a `Named_parameters`.
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(edge_is_constrained_map, CGAL::internal_np::edge_is_constrained_t)
/// \ingroup PkgDelaunayMeshRef
/// `construction(Construction c [, np])`: the construction of `refine_to_delaunay_mesh_by_voronoi()`
/// (default `Construction::GEODESIC_VORONOI`).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(construction, internal_np::construction_t)
/// \ingroup PkgDelaunayMeshRef
/// `placement(Placement p [, np])`: where `simplify_delaunay_mesh()` puts the vertex that survives a
/// collapse (default `Placement::HALF_EDGE`).
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(placement, internal_np::placement_t)

/// \ingroup PkgDelaunayMeshRef
/// `cosine_of_maximum_angle(double c [, np])`: lets `refine_to_delaunay_mesh()` flip the edges of
/// nearly planar parts of the input, as if they were flat: input faces whose normals make an
/// angle of at most `acos(c)` with the normal of their region's first face, and with their
/// neighbour's across the edge that joins them, form one planar region (decided exactly on the
/// stored coordinates; `c` in (0, 1], off by default). The output then lies within
/// `Refinement_statistics::largest_surface_deviation` of the input instead of on it (see
/// \ref Delaunay_mesh_near_planar "Near-planar regions").
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
CGAL_DELAUNAY_MESH_NAMED_PARAMETER(cosine_of_maximum_angle, internal_np::cosine_of_maximum_angle_t)

#undef CGAL_DELAUNAY_MESH_NAMED_PARAMETER

/// \ingroup PkgDelaunayMeshRef
/// `levels(counts [, np])`: `simplify_delaunay_mesh()` calls the visitor's `on_level()` when the
/// mesh reaches each of these vertex counts, in one pass (in any order; a count above the vertices
/// of the input, or one the run does not reach, is skipped silently). `counts` is a braced list
/// (`levels({2000, 1000})`) or any range of integers, stored as a `std::vector<std::size_t>`.
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
template <typename Range>
Named_parameters<std::vector<std::size_t>, internal_np::levels_t> levels(const Range& counts)
{
  return Named_parameters<std::vector<std::size_t>, internal_np::levels_t>(
      std::vector<std::size_t>(std::begin(counts), std::end(counts)));
}
/// \ingroup PkgDelaunayMeshRef
/// `levels({n1, n2, ...})`
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
inline Named_parameters<std::vector<std::size_t>, internal_np::levels_t> levels(std::initializer_list<std::size_t> counts)
{
  return Named_parameters<std::vector<std::size_t>, internal_np::levels_t>(std::vector<std::size_t>(counts));
}
/// \ingroup PkgDelaunayMeshRef
/// `levels(counts, np)`: adds the levels to the pack `np`
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
template <typename Range, typename T2, typename Tag2, typename Base2>
Named_parameters<std::vector<std::size_t>, internal_np::levels_t, CGAL::Named_function_parameters<T2, Tag2, Base2> >
levels(const Range& counts, const CGAL::Named_function_parameters<T2, Tag2, Base2>& base)
{
  return Named_parameters<std::vector<std::size_t>, internal_np::levels_t,
                          CGAL::Named_function_parameters<T2, Tag2, Base2> >(
      std::vector<std::size_t>(std::begin(counts), std::end(counts)), base);
}
/// \ingroup PkgDelaunayMeshRef
/// `levels({n1, n2, ...}, np)`
/// \cgalInclude{CGAL/Delaunay_mesh/parameters.h}
template <typename T2, typename Tag2, typename Base2>
Named_parameters<std::vector<std::size_t>, internal_np::levels_t, CGAL::Named_function_parameters<T2, Tag2, Base2> >
levels(std::initializer_list<std::size_t> counts, const CGAL::Named_function_parameters<T2, Tag2, Base2>& base)
{
  return Named_parameters<std::vector<std::size_t>, internal_np::levels_t,
                          CGAL::Named_function_parameters<T2, Tag2, Base2> >(std::vector<std::size_t>(counts), base);
}

} // namespace parameters
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_PARAMETERS_H
