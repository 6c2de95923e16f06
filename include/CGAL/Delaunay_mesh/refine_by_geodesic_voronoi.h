// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Delaunay meshes from geodesic Voronoi diagrams: Liu, Xu, Fan, He, "Efficient Construction and
// Simplification of Delaunay Meshes", ACM TOG 34(6), 2015, Section 4.1 — Theorem 2 (the naive
// construction) and Algorithm 1 (the GVD-based construction), beside Algorithm 2
// (`refine_to_delaunay_mesh()`).

#ifndef CGAL_DELAUNAY_MESH_REFINE_BY_GEODESIC_VORONOI_H
#define CGAL_DELAUNAY_MESH_REFINE_BY_GEODESIC_VORONOI_H

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/internal/refinement_parameters.h>
#include <CGAL/Delaunay_mesh/internal/sample_insertion.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/internal/voronoi_sampling.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/assertions.h>
#include <CGAL/property_map.h>
#include <CGAL/Real_timer.h>

#include <boost/graph/graph_traits.hpp>

#include <cstddef>
#include <limits>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// What `refine_to_delaunay_mesh_by_voronoi()` did: the fields of `Refinement_statistics`
/// (`splits` counts every inserted vertex, the construction's samples and the repair's splits),
/// plus the construction's own numbers.
///
/// \cgalInclude{CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h}
struct Voronoi_refinement_statistics : public Refinement_statistics
{
  Construction construction = Construction::GEODESIC_VORONOI; ///< the construction run
  std::size_t samples = 0;       ///< vertices inserted from the construction's sample set S
  /// vertices inserted by the repair pass (an NLD edge left after the samples and the flips:
  /// split at the pool candidate nearest its middle); 0 when the sample set alone gives a Delaunay mesh
  std::size_t repair_splits = 0;
  double candidate_pool_size = 0.; ///< the candidates of all edges, \f$ \sum_e |C_e| \f$: the samples of Theorem 2
  double rho_v = 0.;               ///< \f$ \rho_v \f$ of eq. 1
  double rho_e = 0.;               ///< \f$ \rho_e \f$ of eq. 2
  std::size_t cells_examined = 0;  ///< Algorithm 1: cells taken from its queue
  /// generators whose cell still leaves its 1-ring after the construction (Theorem 1's condition,
  /// `voronoi_cells_outside_one_rings()` on the final sample set); Algorithm 1 leaves one only where
  /// the pool of the edge crossed is used up, which can happen at the mesh boundary
  std::size_t cells_outside = 0;
  double sampling_seconds = 0.;    ///< time spent choosing S (validation excluded)
};

/// \ingroup PkgDelaunayMeshRef
/// Turns the triangle mesh `tm` into a Delaunay mesh with exactly the same surface by one of the
/// three constructions of Liu et al. 2015, chosen by the named parameter `construction`:
///
/// - `Construction::GEODESIC_VORONOI` (default), Algorithm 1: the generators are the input vertices;
///   while the geodesic Voronoi cell \f$ C(s) \f$ of a generator leaves the open 1-ring
///   \f$ N_1(s) \f$ of `s` in the input mesh (Theorem 1), the candidate sample closest to `s` on an
///   edge of \f$ \partial N_1(s) \f$ that the cell crosses is added (the pools \f$ C_e \f$ of
///   eq. 1-2), and `s` and the new generator are checked again.
/// - `Construction::NAIVE_SAMPLING`, Theorem 2: every candidate of every edge,
///   \f$ \lceil (l_e - 2\rho_v)/\rho_e \rceil + 1 \f$ samples on an edge of length \f$ l_e \f$. Huge
///   (the total is `Voronoi_refinement_statistics::candidate_pool_size`, known before anything
///   changes), but the theorem's guarantee holds for closed meshes.
/// - `Construction::EDGE_REFINEMENT`, Algorithm 2: `refine_to_delaunay_mesh()` with the same
///   named parameters.
///
/// The Delaunay mesh is then the dual of the final Voronoi diagram, built as the package builds
/// meshes: every sample is inserted as a split of its input edge, and the non-locally-Delaunay
/// edges inside the planar regions of the input are flipped (Lawson). A repair pass follows, counted
/// apart (`Voronoi_refinement_statistics::repair_splits`): every NLD edge left is split at the pool
/// candidate nearest its middle, with flips, until none is left. So the result passes
/// `is_delaunay_mesh()` in every case, whatever the theory covers.
///
/// How "\f$ C(s) \f$ crosses an edge" is decided: on an edge \f$ e' \f$ of \f$ \partial N_1(s) \f$ the
/// geodesic distance to every generator of the two faces of \f$ e' \f$, `s` included, is the
/// Euclidean one (a straight segment in a face), so the part of \f$ e' \f$ strictly closer to `s` than
/// to all of them is an interval computed exactly (interval arithmetic, then rationals), from the
/// input points and the exact sample points; generators farther away can only shorten it. No rounded
/// geodesic distance takes part in a decision, and an empty interval on every edge proves Theorem
/// 1's condition for the exact sample points (see \ref Delaunay_mesh_voronoi). What rounding can
/// still change: with a kernel that constructs in double (`Epick`) the stored sample points are
/// rounded, so the flips and the final Delaunay test see points a few ulps off the ones the
/// condition was proven for; and Theorem 1 covers closed meshes only. The repair pass catches both.
///
/// Input vertices keep their descriptors and their points bit for bit; every new vertex lies on an
/// input edge (`Split_vertex_origin`, exactly with an exact-constructions kernel).
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh, modified in place
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{construction}
///     \cgalParamDescription{which construction (`Delaunay_mesh::parameters::construction()`)}
///     \cgalParamType{`Construction`}
///     \cgalParamDefault{`Construction::GEODESIC_VORONOI`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadWritePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a model of `DelaunayMeshTraits_3`}
///     \cgalParamDefault{`Delaunay_mesh_traits_3<K>`, `K` the kernel of the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{callbacks on flips and splits (samples and repairs alike)}
///     \cgalParamType{a model of `DelaunayRefinementVisitor`}
///     \cgalParamDefault{`Default_refinement_visitor`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_origin_map}
///     \cgalParamDescription{receives the input edge and parameter of every inserted vertex}
///     \cgalParamType{a class model of `WritablePropertyMap` with `vertex_descriptor` as key type and
///                    `Split_vertex_origin<vertex_descriptor>` as value type; `source` to `target` is
///                    the direction of `halfedge(e, tm)` of the input edge `e`}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_splits}
///     \cgalParamDescription{a cap on the number of inserted vertices}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{no cap}
///     \cgalParamExtra{`Split_limit_exceeded` is thrown when the samples or the repairs would exceed it;
///                     with `NAIVE_SAMPLING`, before any change when the pools alone exceed it}
///   \cgalParamNEnd
///   \cgalParamNBegin{round_split_points}
///     \cgalParamDescription{store every new point as the double point nearest to its exact position
///                           (as for `refine_to_delaunay_mesh()`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
/// With `EDGE_REFINEMENT` the parameters of `refine_to_delaunay_mesh()` apply as well.
///
/// \pre `tm` passes `validate_input_mesh()` (checked first)
/// \post `is_delaunay_mesh(tm, np)` holds and `Refinement_statistics::nld_after` is 0
///
/// \returns what was done (`Voronoi_refinement_statistics`)
/// \throws Invalid_input before any modification if `validate_input_mesh()` rejects `tm`
/// \throws Split_limit_exceeded if the cap on splits is reached
/// \throws Precision_limit_reached when rounded split points (`Epick`, or `round_split_points(true)`)
///         make a zero-area triangle or an NLD edge that can be neither flipped nor split
/// \throws any exception thrown by the visitor
///
/// <b>Exception safety:</b> strong, as for `refine_to_delaunay_mesh()`: the sample set is chosen
/// without touching `tm`, and every split and flip made after is journaled and undone, last first,
/// before an exception leaves the function: `tm` has the input's vertices, points and triangles.
///
/// <b>Complexity:</b> Algorithm 1 examines O(n + |S|) cells, each in time linear in the samples of
/// the edges around it; the naive construction inserts \f$ \sum_e |C_e| = O(K n) \f$ vertices,
/// \f$ K = l_{max} / (l_{min} \sin^2\theta_{min}) \f$ (Theorem 2). Measured in
/// \ref Delaunay_mesh_voronoi.
///
/// \sa `refine_to_delaunay_mesh()`, `voronoi_cells_outside_one_rings()`, `is_delaunay_mesh()`
/// \cgalInclude{CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Voronoi_refinement_statistics refine_to_delaunay_mesh_by_voronoi(TriangleMesh& tm,
                                                                 const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef internal::Refinement_parameters<TriangleMesh, NamedParameters> P;

  Voronoi_refinement_statistics stats;
  stats.construction = choose_parameter(get_parameter(np, internal_np::construction), Construction::GEODESIC_VORONOI);
  if(stats.construction == Construction::EDGE_REFINEMENT) {
    const Refinement_statistics r = refine_to_delaunay_mesh(tm, np);
    static_cast<Refinement_statistics&>(stats) = r;
    stats.samples = r.splits;
    return stats;
  }

  CGAL::Real_timer timer;
  timer.start();
  P in(tm, np);
  const typename P::Vertex_point_map& vpm = in.vpm;
  const typename P::Traits& traits = in.traits;
  const std::size_t cap = in.maximum_number_of_splits;

  internal::check_input_mesh(tm, vpm, traits); // throws before anything is modified
  stats.input_vertices = std::size_t(vertices(tm).size());
  stats.input_edges = std::size_t(edges(tm).size());
  stats.nld_before = count_non_locally_delaunay_edges(tm, parameters::vertex_point_map(vpm).geom_traits(traits));

  // The sample set S, on the unmodified mesh.
  CGAL::Real_timer sampling_timer;
  sampling_timer.start();
  internal::Voronoi_sampling<TriangleMesh, typename P::Vertex_point_map> sampling(tm, vpm);
  stats.candidate_pool_size = sampling.pool_size();
  stats.rho_v = sampling.candidates().rho_v();
  stats.rho_e = sampling.candidates().rho_e();
  if(stats.construction == Construction::NAIVE_SAMPLING) {
    if(stats.candidate_pool_size > double(cap))
      throw Split_limit_exceeded(cap);
    sampling.add_all_candidates();
  } else {
    std::size_t unfixable = 0;
    if(!sampling.run_algorithm_1(cap, stats.cells_examined, unfixable))
      throw Split_limit_exceeded(cap);
  }
  stats.cells_outside = sampling.violations().size();
  stats.samples = sampling.number_of_samples();
  stats.sampling_seconds = sampling_timer.time();

  // Its dual: splits, flips, repair (journaled: undone if anything throws).
  internal::Sample_insertion<TriangleMesh, typename P::Vertex_point_map, typename P::Traits, typename P::Visitor,
                             typename P::Origin_map>
      insertion(tm, vpm, traits, in.visitor, in.origin_map, cap, in.round_split_points);
  const internal::Sample_insertion_result r = insertion.run(sampling);
  stats.splits = r.sample_splits + r.repair_splits;
  stats.repair_splits = r.repair_splits;
  stats.boundary_splits = r.boundary_splits;
  stats.flips = r.flips;
  stats.largest_split_point_deviation = r.largest_deviation;
  stats.largest_relative_split_point_deviation = r.largest_relative_deviation;
  in.visitor.on_progress(stats.splits, 0);
  stats.nld_after = internal::number_of_nld_edges(tm, vpm, traits);
  CGAL_postcondition(stats.nld_after == 0); // the repair leaves no NLD edge
  stats.seconds = timer.time();
  return stats;
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_REFINE_BY_GEODESIC_VORONOI_H
