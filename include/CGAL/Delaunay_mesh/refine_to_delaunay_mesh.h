// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Construction of a Delaunay mesh with the input's surface: Liu, Xu, Fan, He, "Efficient
// Construction and Simplification of Delaunay Meshes", ACM TOG 34(6), 2015, Algorithm 2.

#ifndef CGAL_DELAUNAY_MESH_REFINE_TO_DELAUNAY_MESH_H
#define CGAL_DELAUNAY_MESH_REFINE_TO_DELAUNAY_MESH_H

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/internal/refinement_parameters.h>
#include <CGAL/Delaunay_mesh/internal/refinement.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>
#include <CGAL/Delaunay_mesh/validate_input_mesh.h>

#include <CGAL/Named_function_parameters.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh/Surface_mesh.h>
#include <CGAL/assertions.h>
#include <CGAL/property_map.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cstddef>
#include <exception>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

namespace internal {

/// Between two runs of one call: the elements an undone run removed are collected, so that the
/// next run, and the result, are made on a mesh without removed elements (CGAL packages such as
/// Heat_method_3 index a `Surface_mesh`'s vertices 0 ... n - 1). Only when every removed vertex
/// comes after every live one (always so unless the caller's input had removed elements of its
/// own): the vertices then keep their indices (collect_removed_elements(), mesh_operations.h).
template <class TriangleMesh>
void collect_undone_elements(TriangleMesh& tm)
{
  collect_removed_elements(tm, [](const auto&) { return false; });
}

/// Before each run of one call after the first: the removed elements of the undone runs are
/// collected, and the visitor is told that the mesh is the input again.
template <class TriangleMesh, class Visitor>
void restart(TriangleMesh& tm, Visitor& visitor)
{
  collect_undone_elements(tm);
  notify_restart(visitor);
}

/// What the runs of one call share: the input edges with their candidate pools (computed by the
/// first run, lent to the next ones: every run starts on the same input mesh) and the changes of
/// the stack run of `BEST_OF_PRIORITY_AND_STACK`, so that, when it wins, it is replayed rather than
/// made again (`Delaunay_refinement::replay()`; on a `Surface_mesh`).
template <class Refinement>
struct Shared_runs
{
  typename Refinement::Input_edges input_edges;
  std::vector<typename Refinement::Operation> stack_log;
  bool stack_recorded = false;

  /// Lends the input edges to `run`; with `stack`, `run` is the stack run and records its changes.
  void share(Refinement& run, bool stack = false)
  {
    run.share_input_edges(&input_edges);
    if(!stack)
      return;
    stack_recorded = run.can_record();
    if(stack_recorded)
      run.record_operations(&stack_log);
  }

  /// The stack run, whose statistics were `stack`, made again by `run`: replayed where it was
  /// recorded and the mesh allows it, run otherwise.
  void make_stack_run_again(Refinement& run, const Refinement_statistics& stack)
  {
    share(run);
    if(stack_recorded && run.can_record())
      run.replay(stack_log, stack);
    else
      run.run();
  }
};

/// `Processing_order::BEST_OF_PRIORITY_AND_STACK` with a rule other than `Split_rule::ADAPTIVE`:
/// the stack run; if it made splits, it is undone and the priority run follows, capped at one split
/// fewer; if that one does not finish below the cap, the stack run is made again: replayed from its
/// recorded changes on a `Surface_mesh` (`Delaunay_refinement::replay()`), run again otherwise.
template <class Refinement, class TriangleMesh, class VPM, class Traits, class Visitor, class OriginMap>
Refinement_statistics best_of_two_orders(TriangleMesh& tm, VPM vpm, const Traits& traits, Visitor visitor,
                                         OriginMap origin_map, Refinement_options options)
{
  options.order = Processing_order::STACK;
  options.keep_journal = true;
  Refinement_statistics s;
  Shared_runs<Refinement> shared;
  {
    Refinement stack_run(tm, vpm, traits, visitor, origin_map, options); // the caller's cap ends the call
    shared.share(stack_run, true);
    s = stack_run.run();
    if(s.splits == 0)
      return stack_run.keep(); // flips only: the output as it is
    stack_run.undo();
  }
  Refinement_options o = options;
  o.order = Processing_order::PRIORITY;
  o.keep_journal = false;
  o.maximum_number_of_splits = (std::min)(o.maximum_number_of_splits, s.splits - 1);
  restart(tm, visitor);
  bool stack_again = false; // the priority run was not smaller, or did not finish (rolled back)
  try {
    Refinement priority_run(tm, vpm, traits, visitor, origin_map, o);
    shared.share(priority_run);
    priority_run.run();
    s = priority_run.keep();
  } catch(const Split_limit_exceeded&) {
    stack_again = true;
  } catch(const Precision_limit_reached&) {
    stack_again = true;
  } catch(const Work_limit_reached&) {
    stack_again = true;
  }
  if(stack_again) {
    options.keep_journal = false;
    restart(tm, visitor);
    Refinement again(tm, vpm, traits, visitor, origin_map, options);
    shared.make_stack_run_again(again, s);
    s = again.keep();
  }
  return s;
}

/// The last resort of `Split_rule::ADAPTIVE` (see \ref Delaunay_mesh_split_rules), with the
/// default visitor. With `compare_orders` (`Processing_order::BEST_OF_PRIORITY_AND_STACK`) the
/// first trial below, the local rule with the stack order (stopped), is made first, and the local
/// rule's run then capped at one split fewer; when that run stops at the cap, the stack run is kept
/// (made again, by a replay where possible) if it took at most `stack_win_splits_per_nld_edge` splits per NLD edge, and Dyer's
/// rule and the protected adaptive rule below are tried first otherwise. The local rule runs first otherwise, and is stopped (the mesh given back by the undo
/// journal) as soon as it makes more than `cascade_splits_per_nld_edge` splits per NLD edge of the
/// input to split — its splits cascade, a thing of CAD meshes with long thin fans and of zigzag
/// cones (on which meshes: the user manual, section "Split rules") — or when it stops at the rounding limit of an
/// inexact kernel. Then, in this order: the local rule with the stack order (unless the caller's
/// order is the stack), stopped in the same way; Dyer's rule; the midpoint rule with the stack
/// order; the adaptive rule protecting small angles at input vertices by Dyer points; the local
/// rule again, unstopped; each capped at one
/// split fewer than the best so far. The smallest result is kept (re-run if it was not the last one
/// made). Every run is finite: the stopped ones by their stop, Dyer's by Dyer et al.'s argument (or
/// by the best before it), the others by the cap of the best so far. If no run before them finished
/// (Dyer's stopped at the rounding limit) and the caller set no cap, the last two stop at
/// `trial_splits_per_nld_edge` splits per NLD edge. A visitor of the caller's without
/// `on_restart()` sees exactly one run, that of the local rule, unstopped; one with it sees every
/// run, each announced by `on_restart()` (the operations it was told of before were undone). A run
/// stopped by the safety net (`Work_limit_reached`) or at the rounding limit counts as not finished:
/// the next one is tried, and the first such exception is thrown if no run finishes.
constexpr double cascade_splits_per_nld_edge = 8.;
constexpr double trial_splits_per_nld_edge = 64.;
/// With `Processing_order::BEST_OF_PRIORITY_AND_STACK`, when the stack run wins (the priority run
/// stops at its cap), its result is kept without the later trials only if it took at most this many
/// splits per NLD edge of the input to split; above, the priority run may have been stopped before
/// it would cascade, so Dyer's rule, the protected rule and the rivals are tried (5 of the 116
/// libcgal-demo meshes get there, and the anisotropic cylinders of the benchmark, on which Dyer's
/// exact midpoints need one split per NLD edge with an exact kernel).
constexpr double stack_win_splits_per_nld_edge = 2.;
/// When the first run of `Split_rule::ADAPTIVE` finishes with more than this many splits per NLD
/// edge of the input to split (more than twice the paper's Table 1 level, about 2.3), or when the
/// stack run wins without being final, the paper's rule and the midpoint rule (the rivals) are
/// tried too, each capped at one split fewer than the best so far (they run on 7 of the 116
/// libcgal-demo meshes and win on 4; measured in the user manual, section "Split rules").
constexpr double rival_splits_per_nld_edge = 5.;

/// Whether the run of `s` took more than `k` splits per NLD edge of the input to split.
inline bool more_splits_per_nld_edge_than(const Refinement_statistics& s, double k)
{
  return double(s.splits) > k * double(s.nld_before.non_flippable + s.nld_before.boundary);
}

template <class Refinement, class TriangleMesh, class VPM, class Traits, class Visitor, class OriginMap>
Refinement_statistics adaptive_portfolio(TriangleMesh& tm, VPM vpm, const Traits& traits, Visitor visitor,
                                         OriginMap origin_map, const Refinement_options& user,
                                         bool compare_orders)
{
  if(!Accepts_restarts<Visitor>::value) { // one run, seen by the visitor
    Refinement only(tm, vpm, traits, visitor, origin_map, user);
    only.run();
    return only.keep();
  }
  std::exception_ptr failure; // the first run stopped at the rounding limit or by the safety net
  const auto keep_first_failure = [&failure] {
    if(!failure)
      failure = std::current_exception(); // that run was rolled back; the others may do without it
  };
  // The trials: {rule, order, protect_angle, stopped at 8 N}; 10 degrees of protection. The first
  // one changes only the order: the stack follows a cascade where it starts, which on regular
  // meshes keeps the splits consistent (measured: the user manual, section "Processing order").
  // The rivals, the paper's rule and the midpoint rule with the stack, follow where the local rule
  // finished but was not small (a finished first run, above `rival_splits_per_nld_edge`, or a stack
  // win), and the midpoint rule also after a cascade; the last entry stands for the first run, for
  // its re-run.
  struct Trial
  {
    Split_rule rule;
    Processing_order order;
    double protect_angle;
    bool stopped;
  };
  enum { STACK_RUN = 0, DYER_RUN, PROTECTED_RUN, UNSTOPPED_RUN, PAPER_RIVAL, MIDPOINT_RIVAL, FIRST_RUN };
  const Trial trials[FIRST_RUN + 1] = {{Split_rule::ADAPTIVE, Processing_order::STACK, 0., true},
                                       {Split_rule::DYER, Processing_order::STACK, 0., false},
                                       {Split_rule::ADAPTIVE, user.order, 10. * 3.14159265358979323846 / 180., false},
                                       {Split_rule::ADAPTIVE, user.order, 0., false},
                                       {Split_rule::GEOMETRY_AWARE, Processing_order::STACK, 0., false},
                                       {Split_rule::MIDPOINT, Processing_order::STACK, 0., false},
                                       {Split_rule::ADAPTIVE, user.order, 0., true}};
  Refinement_statistics best;
  int best_trial = -1;
  bool best_is_in_the_mesh = false;
  // BEST_OF_PRIORITY_AND_STACK: the first trial, the stack run (stopped), is made before the first
  // run, which is then capped at one split fewer. The first run usually needs fewer splits: it is
  // then the last one made, and the stack run costs one run.
  CGAL_precondition(!compare_orders || user.order == Processing_order::PRIORITY);
  const bool stack_first = compare_orders;
  Shared_runs<Refinement> shared;
  if(stack_first) {
    Refinement_options o = user;
    o.order = Processing_order::STACK;
    o.cascade_splits_per_nld_edge = cascade_splits_per_nld_edge;
    o.keep_journal = true;
    try {
      Refinement stack_run(tm, vpm, traits, visitor, origin_map, o);
      shared.share(stack_run, true);
      best = stack_run.run();
      if(best.splits == 0)
        return stack_run.keep(); // flips only: the output as it is
      best_trial = STACK_RUN;
      stack_run.undo();
    } catch(const Split_limit_exceeded&) { // the caller's cap
    } catch(const Precision_limit_reached&) {
      keep_first_failure();
    } catch(const Work_limit_reached&) {
      keep_first_failure();
    } catch(const Cascade_detected&) {
    }
  }
  bool lost_to_the_stack = false;
  bool not_small = false; // the first run finished, with more than rival_splits_per_nld_edge
  {
    Refinement_options local = user;
    local.cascade_splits_per_nld_edge = cascade_splits_per_nld_edge;
    if(best_trial >= 0)
      local.maximum_number_of_splits = (std::min)(local.maximum_number_of_splits, best.splits - 1);
    if(stack_first)
      restart(tm, visitor);
    local.keep_journal = true; // the journal is written anyway; kept, it can undo a large result
    try {
      Refinement first(tm, vpm, traits, visitor, origin_map, local);
      shared.share(first);
      const Refinement_statistics s = first.run();
      if(!more_splits_per_nld_edge_than(s, rival_splits_per_nld_edge))
        return first.keep();
      best = s;
      best_trial = FIRST_RUN;
      first.undo();
      not_small = true;
    } catch(const Split_limit_exceeded&) {
      if(best_trial >= 0)
        lost_to_the_stack = true; // or the caller's cap, which the stack run kept to
      else if(!compare_orders)
        throw; // the caller's cap
    } catch(const Precision_limit_reached&) {
      keep_first_failure();
    } catch(const Work_limit_reached&) {
      keep_first_failure();
    } catch(const Cascade_detected&) { // rolled back
    }
  }
  const bool stack_win_is_final =
      lost_to_the_stack && !more_splits_per_nld_edge_than(best, stack_win_splits_per_nld_edge);
  // Which trials follow: none after a final stack win; the rivals after a finished first run that
  // was not small; after a lost priority run, Dyer's rule, the protected rule and the rivals (the
  // unstopped local rule would repeat the lost run under the same cap); after a cascade or a
  // failure, the stack run (unless made or moot), Dyer's rule, the midpoint rival (before the two
  // slow ones, which it then caps: with exact points on the anisotropic torus it is the smallest),
  // the protected and the unstopped rule.
  std::vector<int> to_try;
  if(not_small)
    to_try = {PAPER_RIVAL, MIDPOINT_RIVAL};
  else if(lost_to_the_stack && !stack_win_is_final)
    to_try = {DYER_RUN, PROTECTED_RUN, PAPER_RIVAL, MIDPOINT_RIVAL};
  else if(!lost_to_the_stack) {
    if(!stack_first && user.order != Processing_order::STACK)
      to_try.push_back(STACK_RUN);
    to_try.insert(to_try.end(), {DYER_RUN, MIDPOINT_RIVAL, PROTECTED_RUN, UNSTOPPED_RUN});
  }
  for(std::size_t i = 0; i < to_try.size(); ++i) {
    const int k = to_try[i];
    const bool last = i + 1 == to_try.size();
    const Trial& t = trials[k];
    Refinement_options o = user;
    o.rule = t.rule;
    o.order = t.order;
    o.protect_angle = t.protect_angle;
    o.keep_journal = !last;
    if(best_trial >= 0)
      o.maximum_number_of_splits = (std::min)(o.maximum_number_of_splits, best.splits == 0 ? 0 : best.splits - 1);
    if(t.stopped)
      o.cascade_splits_per_nld_edge = cascade_splits_per_nld_edge;
    else if(t.rule != Split_rule::DYER && best_trial < 0 &&
            user.maximum_number_of_splits == (std::numeric_limits<std::size_t>::max)())
      o.cascade_splits_per_nld_edge = trial_splits_per_nld_edge; // Dyer's run failed, and no cap bounds these
    restart(tm, visitor);
    Refinement trial(tm, vpm, traits, visitor, origin_map, o);
    shared.share(trial);
    try {
      best = trial.run();
      best_trial = k;
      best_is_in_the_mesh = last;
      if(!last)
        trial.undo();
      else
        best = trial.keep();
    } catch(const Split_limit_exceeded&) { // no better than the best so far, or the caller's cap
      if(best_trial < 0 && last)
        throw;
    } catch(const Precision_limit_reached&) {
      keep_first_failure();
    } catch(const Work_limit_reached&) {
      keep_first_failure();
    } catch(const Cascade_detected&) {
    }
  }
  if(best_trial < 0) {
    if(failure)
      std::rethrow_exception(failure);
    throw Split_limit_exceeded(user.maximum_number_of_splits);
  }
  if(!best_is_in_the_mesh) {
    Refinement_options o = user;
    o.rule = trials[best_trial].rule;
    o.order = trials[best_trial].order;
    o.protect_angle = trials[best_trial].protect_angle;
    restart(tm, visitor);
    Refinement final_run(tm, vpm, traits, visitor, origin_map, o);
    if(best_trial == STACK_RUN)
      shared.make_stack_run_again(final_run, best); // (best holds that run's statistics)
    else {
      shared.share(final_run);
      final_run.run();
    }
    best = final_run.keep();
  }
  return best;
}

} // namespace internal

/// \ingroup PkgDelaunayMeshRef
/// Turns the triangle mesh `tm` into a Delaunay mesh with exactly the same surface: every interior
/// edge gets opposite angles summing to at most pi and every boundary edge an opposite angle of at
/// most pi/2, decided by the exact predicates of the traits on the coordinates actually stored.
///
/// The algorithm is Algorithm 2 of Liu et al. 2015. Non-locally-Delaunay (NLD) edges whose two
/// triangles lie in one plane are flipped (geometry unchanged); every other NLD edge is split at a
/// point of the input edge that contains it, chosen by the split rule among the candidate samples of
/// that input edge (eq. 1-2 of the paper), after which the NLD edges of the planar region around the
/// new vertex are flipped and the new non-flippable NLD edges are pushed on the work list. Boundary
/// NLD edges are split where both halves get an opposite angle of at most pi/2.
///
/// Input vertices keep their descriptors and their points bit for bit. Every new vertex lies on an
/// input edge and its point is constructed from that edge's two input points and a parameter
/// (`Split_vertex_origin`); with an exact kernel it lies exactly on the edge. Flippability is read
/// from the input: two triangles are coplanar when they lie in the same planar region of the input
/// (input faces connected through edges whose two triangles are exactly coplanar), never from a
/// tolerance on constructed points (unless `cosine_of_maximum_angle` asks for one, on the input's
/// normals). With an inexact kernel
/// the new points are rounded: the output is then Delaunay, exactly, on the rounded coordinates it
/// stores, and lies within rounding of the input surface.
///
/// The split rule is `Split_rule::ADAPTIVE` unless `split_rule` says otherwise: candidate points of
/// the edge weighed by a look-ahead (how many of the six edges the split makes or changes would be
/// NLD), its work list ordered by `Processing_order::PRIORITY` and, by default, the same rule with
/// `Processing_order::STACK` too, the smaller result kept (`BEST_OF_PRIORITY_AND_STACK`), with a last resort on runs whose
/// splits cascade (the first run stopped at 8 splits per NLD edge to split, then up to five more
/// runs, the smallest result kept; see \ref Delaunay_mesh_split_rules "Split rules").
///
/// Termination (\ref Delaunay_mesh_termination "Termination"): with `ADAPTIVE` and `MIDPOINT`, after
/// 8 splits of one input edge at points outside its candidate pool (eq. 1-2), that edge is split only
/// at pool candidates, each usable once, while a sub-edge to split holds one; past that (a sub-edge
/// with no candidate left), Dyer's power-of-two rule is used. With the default visitor every run of
/// `ADAPTIVE` is moreover bounded: by its stop, by Dyer's rule (which terminates) or by the best run
/// before it. `GEOMETRY_AWARE` is not bounded. `parameters::maximum_number_of_splits()` is the
/// safety net in every case.
///
/// \tparam TriangleMesh a model of `MutableFaceGraph`
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the mesh, modified in place
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamType{a class model of `ReadWritePropertyMap` with `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
///                    as key type and `%Point_3` as value type}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///     \cgalParamExtra{the points of the inserted vertices are written into this map only: with
///                     another map than the mesh's own, the mesh's own points of the new vertices are
///                     left as the mesh default-constructs them (for a `Surface_mesh`, whatever its
///                     `v:point` property holds, e.g. uninitialised values), so every later call on
///                     `tm` must be given the same map}
///   \cgalParamNEnd
///   \cgalParamNBegin{geom_traits}
///     \cgalParamDescription{an instance of a model of `DelaunayMeshTraits_3`, or a \cgal kernel (e.g.
///                           `geom_traits(CGAL::Epick())`), from which `Delaunay_mesh_traits_3<Kernel>` is built}
///     \cgalParamDefault{`Delaunay_mesh_traits_3<K>`, `K` the kernel of the point type}
///   \cgalParamNEnd
///   \cgalParamNBegin{visitor}
///     \cgalParamDescription{callbacks on flips, splits and progress}
///     \cgalParamType{a model of `DelaunayRefinementVisitor`}
///     \cgalParamDefault{`Default_refinement_visitor`}
///   \cgalParamNEnd
///   \cgalParamNBegin{split_rule}
///     \cgalParamDescription{where a non-flippable NLD edge is split (`Delaunay_mesh::parameters::split_rule()`)}
///     \cgalParamType{`Split_rule`}
///     \cgalParamDefault{`Split_rule::ADAPTIVE`}
///   \cgalParamNEnd
///   \cgalParamNBegin{processing_order}
///     \cgalParamDescription{the order of the work list (`Delaunay_mesh::parameters::processing_order()`)}
///     \cgalParamType{`Processing_order`}
///     \cgalParamDefault{`Processing_order::BEST_OF_PRIORITY_AND_STACK` with `Split_rule::ADAPTIVE`, else `Processing_order::STACK`}
///   \cgalParamNEnd
///   \cgalParamNBegin{vertex_origin_map}
///     \cgalParamDescription{receives the input edge and parameter of every inserted vertex
///                           (`Delaunay_mesh::parameters::vertex_origin_map()`)}
///     \cgalParamType{a class model of `WritablePropertyMap` with `vertex_descriptor` as key type and
///                    `Split_vertex_origin<vertex_descriptor>` as value type}
///     \cgalParamDefault{none}
///   \cgalParamNEnd
///   \cgalParamNBegin{maximum_number_of_splits}
///     \cgalParamDescription{a cap on the number of inserted vertices
///                           (`Delaunay_mesh::parameters::maximum_number_of_splits()`)}
///     \cgalParamType{`std::size_t`}
///     \cgalParamDefault{no cap}
///     \cgalParamExtra{when reached, `Split_limit_exceeded` is thrown, after the mesh has been given
///                     back as it came in (see below)}
///   \cgalParamNEnd
///   \cgalParamNBegin{round_split_points}
///     \cgalParamDescription{if `true`, every inserted point is stored as the double point nearest to its
///                           exact position on its input edge, and every decision is taken on what is
///                           stored (`Delaunay_mesh::parameters::round_split_points()`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`false`}
///     \cgalParamExtra{with an exact-constructions kernel, the output can then be written to a file of
///                     doubles and read back as a Delaunay mesh, each new vertex within half an ulp
///                     per coordinate of its input edge; see \ref Delaunay_mesh_rounding "Rounding"}
///   \cgalParamNEnd
///   \cgalParamNBegin{right_angle_points}
///     \cgalParamDescription{with rounded split points and `Split_rule::ADAPTIVE`: whether a split point
///                           of an interior NLD edge whose two apexes have the same foot on it may be
///                           moved off the edge, by at most \f$ (2^{16} + 4) \f$ ulps, to keep the
///                           four angles at it right or acute
///                           (`Delaunay_mesh::parameters::right_angle_points()`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true`}
///     \cgalParamExtra{with `false`, every split point is within the rounding of its construction from
///                     its input edge; symmetric tessellations then need more splits; see
///                     \ref Delaunay_mesh_rounding "Rounding"}
///   \cgalParamNEnd
///   \cgalParamNBegin{remove_redundant_splits}
///     \cgalParamDescription{whether, once the mesh is a Delaunay mesh, every inserted vertex that it
///                           does not need is removed again: one whose collapse into its neighbour along
///                           its input edge (then flips inside one planar region, if needed) keeps every
///                           edge locally Delaunay, by the exact tests of the simplification; the surface
///                           does not change (`Delaunay_mesh::parameters::remove_redundant_splits()`)}
///     \cgalParamType{`bool`}
///     \cgalParamDefault{`true` with `Split_rule::ADAPTIVE`, `false` with the other rules}
///     \cgalParamExtra{made only under the default visitor or a `visitor` that declares `on_removal()`,
///                     and not with `cosine_of_maximum_angle`; counted in
///                     `Refinement_statistics::removed_splits`; see
///                     \ref Delaunay_mesh_redundant_splits "Redundant splits"}
///   \cgalParamNEnd
///   \cgalParamNBegin{cosine_of_maximum_angle}
///     \cgalParamDescription{lets nearly planar parts be flipped as if they were flat: input faces whose
///                           normals make an angle of at most `acos(c)` with the normal of their region's
///                           first face and with their neighbour's across the joining edge form one
///                           planar region (`Delaunay_mesh::parameters::cosine_of_maximum_angle()`),
///                           decided by the traits' exact `Normals_within_angle_3` on the input points}
///     \cgalParamType{`double`, in (0, 1]; 0 or less: off}
///     \cgalParamDefault{off: only exactly coplanar faces form a planar region}
///     \cgalParamExtra{the output is then within `Refinement_statistics::largest_surface_deviation`
///                     of the input instead of on it, and `Refinement_statistics::largest_flip_deviation`
///                     is the largest distance one flip moved the surface; see
///                     \ref Delaunay_mesh_near_planar "Near-planar regions"}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \pre `tm` is a valid triangle mesh, manifold, with finite coordinates and no zero-area face:
///      checked first, see `validate_input_mesh()`
/// \post on return, `is_delaunay_mesh(tm, np)` holds (same vertex point map and traits), and
///       `Refinement_statistics::nld_after` is 0
///
/// \returns what was done (`Refinement_statistics`)
/// \throws Invalid_input before any modification if `validate_input_mesh()` rejects `tm`
/// \throws Split_limit_exceeded if the cap on splits is reached (before the split that would
///         exceed it)
/// \throws Work_limit_reached without such a cap, when the safety net stops a cascade of splits:
///         more than \f$ 2^{22} + 2^{11} E \f$ edges examined, E the number of input edges (see
///         \ref Delaunay_mesh_termination "Termination")
/// \throws std::invalid_argument before any modification if `cosine_of_maximum_angle` is above 1
///         or NaN
/// \throws Precision_limit_reached when the precision of doubles stops the refinement, with the
///         cause, the place and the sizes involved in `what()`. With points rounded to doubles (a
///         kernel that constructs in double, or `round_split_points(true)`): a rounded split point
///         collinear with an apex (a zero-area triangle), an NLD edge inside a planar region that
///         rounded points make unflippable, flips inside a planar region that do not end (more
///         than 16 E + 1024 in one round, E the number of edges), or a split next to a sharp
///         boundary corner that leaves an edge there NLD where the corner's neighbours need
///         distances equal within less than the rounding (a cap or needle triangle in general
///         position; exact points end there, see \ref Delaunay_mesh_termination "Termination").
///         With any kernel: no double parameter left strictly inside a sub-edge to split (the
///         splits cascade towards one point of an input edge, or the point needed is closer to
///         an end than 2^-53 of the edge). An exact-constructions kernel avoids the first four,
///         but on the inputs that cause the first three its splits need not end: bound them with
///         `maximum_number_of_splits()`.
/// \throws std::runtime_error when an NLD edge inside a planar region cannot be flipped because
///         the coplanar faces there overlap or touch (the surface is not embedded), or a stored
///         split point is farther from its input edge than the bound of its construction (a traits
///         class whose `Construct_point_on_segment_3` is not `a + t (b - a)`)
/// \throws any exception thrown by the visitor (a visitor may throw to cancel the run)
///
/// <b>Exception safety:</b> strong. Input problems are found before anything changes; for every
/// exception thrown later (the three above, or `std::bad_alloc`), the refinement first undoes its
/// splits and flips, last first, so that `tm` has the input's vertices, with their points bit for bit
/// and in their order, and the input's triangles. (Halfedge and face descriptors may be
/// different, a `Surface_mesh` holds the removed elements until `collect_garbage()`, and the
/// visitor has seen the undone operations: it is not called during the undo.) The undo journal
/// costs about 32 bytes per split or flip during the run. The removal of redundant splits comes after
/// the journal is given up: an exception there (`std::bad_alloc`, or one thrown by the visitor's
/// `on_removal()`) leaves a Delaunay mesh of the input surface with the removals made so far. On
/// success, a `Surface_mesh` that came in without removed elements comes out without them: the
/// elements of the runs undone within the call (the second order, the last resort) are collected
/// before the next run, the vertices keeping their indices; halfedge and face indices may then
/// differ from the input's. The vertices removed as redundant splits are collected too under the
/// default visitor (the input vertices keep their indices, inserted vertices after a removed one may
/// get new ones); under a visitor with `on_removal()` they stay as removed elements, so that the
/// descriptors it was given stay valid.
///
/// <b>Complexity:</b> with n the size of the input, S the number of splits and F the number of flips,
/// O(n) for the set-up (validation, candidate pools, planar regions) and for the final count, plus a
/// constant amount of work (a bounded number of exact predicates) per split and per flip:
/// O(n + S + F) for meshes of bounded vertex degree. S is output-sensitive and not bounded a priori
/// (measured values: \ref Delaunay_mesh_perf_refine "Performance of the refinement"); each flip
/// inside a planar region lowers the lifted surface, so the flips of a round end.
///
/// \sa `validate_input_mesh()`, `is_delaunay_mesh()`, `simplify_delaunay_mesh()`
/// \cgalExample{examples/refine_surface_mesh.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h}
template <class TriangleMesh, class NamedParameters = parameters::Default_named_parameters>
Refinement_statistics refine_to_delaunay_mesh(TriangleMesh& tm,
                                              const NamedParameters& np = parameters::default_values())
{
  using parameters::choose_parameter;
  using parameters::get_parameter;
  typedef internal::Refinement_parameters<TriangleMesh, NamedParameters> P;
  CGAL::Real_timer timer;
  timer.start();
  const P in(tm, np);

  internal::Refinement_options options;
  options.rule = choose_parameter(get_parameter(np, internal_np::split_rule), Split_rule::ADAPTIVE);
  const Processing_order order =
      choose_parameter(get_parameter(np, internal_np::processing_order),
                       options.rule == Split_rule::ADAPTIVE ? Processing_order::BEST_OF_PRIORITY_AND_STACK
                                                            : Processing_order::STACK);
  const bool compare_orders = order == Processing_order::BEST_OF_PRIORITY_AND_STACK;
  options.order = compare_orders ? Processing_order::PRIORITY : order; // what each run uses
  options.maximum_number_of_splits = in.maximum_number_of_splits;
  options.round_split_points = in.round_split_points;
  options.right_angle_points = choose_parameter(get_parameter(np, internal_np::right_angle_points), true);
  options.work_bound = options.maximum_number_of_splits == (std::numeric_limits<std::size_t>::max)(); // no cap
  options.cosine_of_maximum_angle =
      choose_parameter(get_parameter(np, internal_np::cosine_of_maximum_angle), 0.);
  if(!(options.cosine_of_maximum_angle <= 1.)) // NaN too
    throw std::invalid_argument("Delaunay_mesh: cosine_of_maximum_angle must be in (0, 1] (or <= 0: off)");
  // the removal keeps the surface only where the triangles around a split vertex lie in two planes
  options.remove_redundant_splits =
      choose_parameter(get_parameter(np, internal_np::remove_redundant_splits), options.rule == Split_rule::ADAPTIVE) &&
      internal::Accepts_removals<typename P::Visitor, typename boost::graph_traits<TriangleMesh>::vertex_descriptor>::value &&
      !(options.cosine_of_maximum_angle > 0.);
  internal::check_input_mesh(tm, in.vpm, in.traits); // once, for every run below; throws before any change

  typedef internal::Delaunay_refinement<TriangleMesh, typename P::Vertex_point_map, typename P::Traits,
                                        typename P::Visitor, typename P::Origin_map>
      Refinement;
  Refinement_statistics result;
  if(options.rule == Split_rule::ADAPTIVE)
    result = internal::adaptive_portfolio<Refinement>(tm, in.vpm, in.traits, in.visitor, in.origin_map, options,
                                                      compare_orders);
  else if(compare_orders && internal::Accepts_restarts<typename P::Visitor>::value)
    result = internal::best_of_two_orders<Refinement>(tm, in.vpm, in.traits, in.visitor, in.origin_map, options);
  else {
    Refinement refinement(tm, in.vpm, in.traits, in.visitor, in.origin_map, options);
    refinement.run();
    result = refinement.keep();
  }
  CGAL_expensive_postcondition(is_delaunay_mesh(tm, parameters::vertex_point_map(in.vpm).geom_traits(in.traits)));
  result.seconds = timer.time(); // the whole call: validation and every run
  return result;
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_REFINE_TO_DELAUNAY_MESH_H
