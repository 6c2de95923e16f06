// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A Delaunay mesh of a given number of vertices that approximates a triangle mesh: Garland-Heckbert
// edge collapse below the target, refine_to_delaunay_mesh(), then the Delaunay removals of
// simplify_delaunay_mesh() (Liu et al. 2015, Algorithm 3) down to the target. Needs Eigen.

#ifndef CGAL_DELAUNAY_MESH_SIMPLIFY_TO_DELAUNAY_MESH_H
#define CGAL_DELAUNAY_MESH_SIMPLIFY_TO_DELAUNAY_MESH_H

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/garland_heckbert_collapse.h>
#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <chrono>
#include <cmath>
#include <cstddef>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

namespace internal {

/// The fixed trials of `simplify_to_delaunay_mesh()`: one edge collapse of the input passes these
/// multiples of the target and is copied at each; the copies at the second and later ones are also
/// made by a collapse started again from the copy at the first (see the function). Below the
/// target, the vertices the refinement adds leave the Delaunay removals a choice. Measured on the
/// 20 (mesh, target) pairs of `simplify_benchmark` (the user manual, section "A Delaunay mesh of N
/// vertices"), with chained collapses only: with {1, 0.7} the median Hausdorff error was 1.46 times
/// GH's from D and 1.32 times from the input, with {1, 0.7, 0.5} 1.35 and 1.28 times; adding 1.4
/// made it worse (the estimate that picks the trial then chose worse ones more often).
constexpr double collapse_ratios[] = {1.0, 0.7, 0.5};

/// The refinement of a trial may make at most this many splits per vertex of the target (plus
/// `trial_extra_splits`); beyond, the trial is dropped. A collapsed CAD mesh can be made of long
/// needles whose refinement cascades: on blade at 823 vertices, more than 100,000 splits for each
/// trial. The largest refinement of a trial kept on the 20 pairs of `simplify_benchmark` made 5.6
/// splits per target vertex (fandisk at 50 %, from its Delaunay mesh).
constexpr double trial_splits_per_target_vertex = 8.;
constexpr std::size_t trial_extra_splits = 1000;

/// After the fixed trials, one more at the naive point: the collapse to the N' whose refinement has
/// just above N vertices (the route "collapse to N', then refine", tuned, lands just below N). The
/// collapse of the fixed trials goes on through a ladder of counts, each
/// `naive_point_ladder` times the one before, down to `naive_point_smallest_ratio` N, copied at
/// each; N' is guessed as `naive_point_margin` N n / R from the last fixed trial (n collapsed
/// vertices refined to R), the nearest count of the ladder is tried, and the guess is made again
/// from it, larger, while its refinement has fewer than N vertices (at most `naive_point_guesses`
/// trials).
constexpr double naive_point_margin = 1.08;
constexpr double naive_point_ladder = 0.9;
constexpr double naive_point_smallest_ratio = 0.1;
constexpr int naive_point_guesses = 3;

/// The removed elements of a `Surface_mesh` are collected (every vertex may move); other mesh types
/// delete what they remove.
template <class TriangleMesh>
void collect_all_removed_elements(TriangleMesh& tm)
{
  collect_removed_elements(tm, [](const auto&) { return true; });
}

/// Removes the vertices of `tm` that have no face.
template <class TriangleMesh>
void remove_isolated_vertices(TriangleMesh& tm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  std::vector<typename GT::vertex_descriptor> isolated;
  for(const auto v : vertices(tm))
    if(halfedge(v, tm) == GT::null_halfedge())
      isolated.push_back(v);
  for(const auto v : isolated)
    remove_vertex(v, tm);
  collect_all_removed_elements(tm);
}

/// A copy of `tm` with double coordinates (read through `vpm`).
template <class TriangleMesh, class VPM>
Collapse_mesh copy_in_doubles(const TriangleMesh& tm, VPM vpm)
{
  Collapse_mesh m;
  CGAL::copy_face_graph(tm, m, CGAL::parameters::vertex_point_map(vpm));
  return m;
}

} // namespace internal

/// \ingroup PkgDelaunayMeshRef
/// Makes `tm` a Delaunay mesh of `target_number_of_vertices` vertices that approximates it: the
/// route of \ref Delaunay_mesh_simplify_to "A Delaunay mesh of N vertices" in the user manual.
/// `tm` need not be a Delaunay mesh: any triangle mesh that passes `validate_input_mesh()` will do
/// (its isolated vertices are not counted, and the result has none).
///
/// The trials: one run of \cgal's Garland-Heckbert edge collapse
/// (`Surface_mesh_simplification::edge_collapse()` with `GarlandHeckbert_plane_policies`, whose
/// placement is refused where a normal would turn by more than 90 degrees) takes a copy of `tm`
/// with double coordinates down to \f$\rho N\f$ vertices and is copied there, for \f$\rho\f$ = 1,
/// 0.7 and 0.5; a second collapse, started again from the copy at N (with the quadrics of its own
/// faces), gives two more at 0.7 N and 0.5 N; and one more is taken at the naive point, the count
/// whose refinement has just above N vertices, guessed from the splits of the trial at 0.5 N (the
/// first collapse goes on through a ladder of counts down to 0.1 N for it).
/// `refine_to_delaunay_mesh()` makes each trial a Delaunay mesh of the same surface, with more
/// vertices; `simplify_delaunay_mesh()` (Algorithm 3 of Liu, Xu, Fan and He 2015) removes the
/// vertices of least error until N are left, keeping it a Delaunay mesh (a trial whose refinement
/// needs more than 8 N + 1000 splits, a cascade on the needles of a collapsed CAD mesh, is dropped).
/// The trial kept is the one
/// nearest to `tm`, measured by the largest distance of a vertex or a face centroid of either
/// surface to the other (trials that reached N first); where no trial gives a Delaunay mesh with at
/// least N vertices (the refinement failed on a collapsed mesh, or added too few vertices), `tm`
/// itself is refined (if it is not a Delaunay mesh) and simplified.
///
/// The collapse is not restricted by the Delaunay condition and moves vertices to the quadric
/// optimum; the refinement then costs vertices only where the collapsed mesh needs them. At equal
/// size this is closer to the input than `simplify_delaunay_mesh()` alone on most meshes, and
/// than the route "collapse to the best N', then refine" (whose result is one of the trials), and
/// it costs about the time of one Garland-Heckbert collapse of `tm` plus six refinements and
/// simplifications of meshes of about N vertices (measured in
/// \ref Delaunay_mesh_perf_simplify "Performance of the simplification").
///
/// What it does not keep, unlike `simplify_delaunay_mesh()` with `Placement::HALF_EDGE`: the
/// vertices are new points (doubles), not the input vertices; no removal sequence is recorded (no
/// visitor, no levels); there are no constraints and no error bound (those named parameters are
/// refused at compile time); the collapse may fold a thin part over, so the output may have more
/// folded edges than `tm`. It keeps: the result is a Delaunay mesh (exact test), a valid
/// 2-manifold with the genus and the boundary cycles of `tm`, with N vertices unless even `tm`'s
/// own simplification stops short (`Simplification_stop::NO_REMOVABLE_VERTEX`).
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`, default constructible and with an internal
///         `vertex_point` property map of the traits' point type (`Surface_mesh`, `Polyhedron_3`)
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh to approximate, replaced by the result
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{target_number_of_vertices}
///     \cgalParamDescription{N, the number of vertices of the result (`Delaunay_mesh::parameters::target_number_of_vertices()`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{4}
///   \cgalParamNEnd
///   \cgalParamNBegin{placement}
///     \cgalParamDescription{the placement of the Delaunay removals (`Delaunay_mesh::parameters::placement()`)}
///     \cgalParamType{`Placement`}
///     \cgalParamDefault{`Placement::OPTIMAL`}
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
/// \returns what was done (`Simplification_statistics`): `collapsed_vertices` and
///          `refinement_splits` of the trial kept, the removals of its last phase, and
///          `input_vertices - collapsed_vertices + refinement_splits - type_I_removals -
///          type_II_removals == output_vertices`
/// \throws Invalid_input before any modification if `validate_input_mesh()` rejects `tm`
/// \throws std::invalid_argument before any modification if the target is below 4 or above the
///         number of vertices of `tm`
/// \throws what `refine_to_delaunay_mesh()` throws on `tm`, where it is the last resort (`tm` is
///         then unchanged)
///
/// \note This header needs Eigen 3.3 or later (link with `CGAL::Eigen3_support`), as \cgal's
///       Garland-Heckbert policies do.
///
/// \sa `simplify_delaunay_mesh()` (which keeps input vertices bit for bit, constraints, levels and
///     a replayable sequence), `refine_to_delaunay_mesh()`
/// \cgalExample{examples/simplify_to_delaunay_mesh.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/simplify_to_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Simplification_statistics simplify_to_delaunay_mesh(TriangleMesh& tm,
                                                    const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  using parameters::is_default_parameter;
  static_assert(is_default_parameter<NamedParameters, internal_np::levels_t>::value &&
                    is_default_parameter<NamedParameters, CGAL::internal_np::visitor_t>::value,
                "simplify_to_delaunay_mesh() records no removals: no levels and no visitor "
                "(simplify_delaunay_mesh() has both)");
  static_assert(is_default_parameter<NamedParameters, internal_np::maximum_error_t>::value &&
                    is_default_parameter<NamedParameters, CGAL::internal_np::vertex_is_constrained_t>::value &&
                    is_default_parameter<NamedParameters, CGAL::internal_np::edge_is_constrained_t>::value,
                "simplify_to_delaunay_mesh() takes no error bound and no constraints "
                "(simplify_delaunay_mesh() does)");
  typedef internal::Mutable_mesh_geometry<TriangleMesh, NamedParameters> G;
  const auto start = std::chrono::steady_clock::now();
  const auto vpm = G::vertex_point_map(tm, np);
  const auto traits = G::traits(np);
  const Placement placement = choose_parameter(get_parameter(np, internal_np::placement), Placement::OPTIMAL);
  const std::size_t target = choose_parameter(get_parameter(np, internal_np::target_number_of_vertices), std::size_t(4));

  internal::check_input_mesh(tm, vpm, traits);
  const std::size_t n_vertices = internal::number_of_vertices_with_faces(tm);
  if(target < 4 || target > n_vertices)
    throw std::invalid_argument("Delaunay_mesh: the target of " + std::to_string(target) +
                                " vertices is not between 4 and the " + std::to_string(n_vertices) +
                                " vertices of the mesh");

  const auto simplify_to_target = [&](TriangleMesh& m) {
    Simplification_statistics s =
        simplify_delaunay_mesh(m, parameters::target_number_of_vertices(target).placement(placement).geom_traits(traits));
    internal::collect_all_removed_elements(m);
    return s;
  };

  const internal::Collapse_mesh reference = internal::copy_in_doubles(tm, vpm);
  const internal::Surface_distance to_reference(reference);
  std::unique_ptr<TriangleMesh> best;
  Simplification_statistics best_stats;
  double best_distance = std::numeric_limits<double>::infinity();
  bool best_reached = false;
  // One trial on `collapsed`, `reference` collapsed to fewer vertices: refined, then simplified to
  // the target, kept if nearer than the best so far. Returns the number of vertices of the refined
  // trial (0 if the refinement failed).
  const auto try_trial = [&](const internal::Collapse_mesh& collapsed) -> std::size_t {
    std::unique_ptr<TriangleMesh> trial(new TriangleMesh());
    CGAL::copy_face_graph(collapsed, *trial);
    Refinement_statistics refinement;
    try {
      const std::size_t cap =
          std::size_t(internal::trial_splits_per_target_vertex * double(target)) + internal::trial_extra_splits;
      refinement = refine_to_delaunay_mesh(*trial, parameters::maximum_number_of_splits(cap, parameters::geom_traits(traits)));
    } catch(const Invalid_input&) { // e.g. a zero-area triangle after the collapse
      return 0;
    } catch(const std::runtime_error&) { // the cap above, or the refinement's other limits
      return 0;
    }
    internal::collect_all_removed_elements(*trial);
    const std::size_t refined = internal::number_of_vertices_with_faces(*trial);
    if(refined < target)
      return refined; // too few to choose from
    Simplification_statistics s;
    try {
      s = simplify_to_target(*trial);
    } catch(const std::invalid_argument&) { // not expected on a refined mesh: the trial is dropped
      return refined;
    }
    const bool reached = (s.stop == Simplification_stop::TARGET_REACHED);
    if(best && best_reached && !reached)
      return refined; // it cannot win
    // Against a best that reached the target as this one, only "nearer or not" counts: the
    // estimate stops at the first point farther than the best's distance.
    const double bound =
        (best && reached == best_reached) ? best_distance : std::numeric_limits<double>::infinity();
    const internal::Collapse_mesh result = internal::copy_in_doubles(*trial, get(CGAL::vertex_point, *trial));
    const double distance = to_reference.estimate_to(internal::Surface_distance(result), bound);
    if(!best || (reached && !best_reached) || (reached == best_reached && distance < best_distance)) {
      best = std::move(trial);
      best_distance = distance;
      best_reached = reached;
      best_stats = s;
      best_stats.input_vertices = n_vertices;
      best_stats.collapsed_vertices = n_vertices - internal::number_of_vertices_with_faces(collapsed);
      best_stats.refinement_splits = refinement.splits;
    }
    return refined;
  };
  // One collapse of the input, copied at the counts of the fixed trials and of the ladder below
  // them, where the trial at the naive point is looked for.
  std::vector<std::size_t> counts;
  std::size_t fixed = 0; // the counts of the fixed trials come first
  const auto add_count = [&](double rho) {
    const std::size_t c = (std::max)(std::size_t(4), std::size_t(std::ceil(rho * double(target))));
    if(c < n_vertices && (counts.empty() || c < counts.back()))
      counts.push_back(c);
  };
  for(const double rho : internal::collapse_ratios) {
    add_count(rho);
    fixed = counts.size();
  }
  for(double rho = internal::collapse_ratios[std::size(internal::collapse_ratios) - 1] * internal::naive_point_ladder;
      rho >= internal::naive_point_smallest_ratio; rho *= internal::naive_point_ladder)
    add_count(rho);
  const internal::Collapse_snapshots snapshots = internal::garland_heckbert_collapse(reference, counts);
  // The trials at the fixed ratios.
  std::size_t last_count = 0, last_refined = 0; // the last trial that was refined
  for(std::size_t i = 0; i < (std::min)(fixed, snapshots.meshes.size()); ++i) {
    const std::size_t refined = try_trial(snapshots.meshes[i]);
    if(refined > 0) {
      last_count = snapshots.counts[i];
      last_refined = refined;
    }
  }
  // The trials of the collapse started again from the mesh at N: with the quadrics of that mesh's
  // faces (those of the input are forgotten), it goes elsewhere; its trials often win.
  if(fixed > 1 && !snapshots.meshes.empty()) {
    internal::Collapse_mesh again = snapshots.meshes[0];
    for(std::size_t i = 1; i < fixed; ++i) {
      internal::Collapse_snapshots next = internal::garland_heckbert_collapse(again, {snapshots.counts[i]});
      if(next.meshes.empty())
        break; // no edge may collapse
      again = std::move(next.meshes[0]);
      try_trial(again);
    }
  }
  // The trial at the naive point: the collapse whose refinement lands just above the target (the
  // size "collapse to N', then refine", tuned, needs), its count guessed from the last trial's
  // splits per vertex and guessed again, larger, while a guess leaves fewer than N vertices.
  std::size_t tried_below = snapshots.meshes.size(); // the ladder's trials are at indices >= this
  for(int k = 0; k < internal::naive_point_guesses && last_refined > target && fixed < tried_below; ++k) {
    const double guess = internal::naive_point_margin * double(target) * double(last_count) / double(last_refined);
    std::size_t i = fixed; // the ladder's count nearest the guess, above the last one tried
    for(std::size_t j = fixed + 1; j < tried_below; ++j)
      if(std::abs(double(snapshots.counts[j]) - guess) < std::abs(double(snapshots.counts[i]) - guess))
        i = j;
    const std::size_t refined = try_trial(snapshots.meshes[i]);
    if(refined >= target || refined == 0)
      break; // a trial at the naive point was made, or its refinement failed
    tried_below = i; // too few: a larger count, from this one
    last_count = snapshots.counts[i];
    last_refined = refined;
  }
  if(!best) { // the last resort: tm itself (exact points), refined if need be, then simplified
    best.reset(new TriangleMesh());
    CGAL::copy_face_graph(tm, *best, CGAL::parameters::vertex_point_map(vpm));
    std::size_t splits = 0;
    if(!is_delaunay_mesh(*best, parameters::geom_traits(traits))) {
      splits = refine_to_delaunay_mesh(*best, parameters::geom_traits(traits)).splits;
      internal::collect_all_removed_elements(*best);
    }
    best_stats = simplify_to_target(*best);
    best_stats.input_vertices = n_vertices;
    best_stats.collapsed_vertices = 0;
    best_stats.refinement_splits = splits;
  }
  internal::remove_isolated_vertices(*best);
  CGAL::clear(tm);
  CGAL::copy_face_graph(*best, tm, CGAL::parameters::default_values(), CGAL::parameters::vertex_point_map(vpm));
  best_stats.output_vertices = internal::number_of_vertices_with_faces(tm);
  best_stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return best_stats;
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_SIMPLIFY_TO_DELAUNAY_MESH_H
