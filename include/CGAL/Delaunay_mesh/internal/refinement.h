// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The driver of Liu, Xu, Fan, He 2015, Algorithm 2 (geometry-aware NLD edge refinement), extended
// to meshes with boundary.
//
//   1  C_e for every input edge e (eq. 1-2, implicit: candidate_samples.h)      initialize()
//   2  flip every flippable NLD edge; push every other NLD edge on the work list S collect_nld_edges(),
//                                                                                flip_region()
//   3  while S is not empty:                                                     loop()
//   4    pop ẽ; skip it if it became locally Delaunay; flip it if it became flippable
//   5    find the input edge e ⊇ ẽ and the split parameter (split rule: I_s and C_e)
//                                                                                split(): input_edge_of(),
//                                                                                split_parameter()
//   6    split ẽ; flip the flippable NLD edges of the planar region around the new vertex (Lawson);
//        push the non-flippable NLD edges met on the way                       insert_vertex(): split_edge(),
//                                                                                push_new_nld_edges(),
//                                                                                flip_region()
//
// run() calls refine(), which is these steps, once per attempt (see run()).
//
// Every decision (Delaunay or not, flippable or not) is taken by exact predicates on the stored
// coordinates or on the input's planar regions, so the loop ends exactly when the output passes
// an exact check.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_H
#define CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_H

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/butterfly.h>
#include <CGAL/Delaunay_mesh/internal/candidate_samples.h>
#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>
#include <CGAL/Delaunay_mesh/internal/kernel_requirements.h>
#include <CGAL/Delaunay_mesh/internal/lawson_flips.h>
#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>
#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>
#include <CGAL/Delaunay_mesh/internal/planar_regions.h>
#include <CGAL/Delaunay_mesh/internal/rounding.h>
#include <CGAL/Delaunay_mesh/internal/split_rules.h>
#include <CGAL/Delaunay_mesh/internal/split_vertex.h>
#include <CGAL/Delaunay_mesh/internal/split_vertex_removal.h>
#include <CGAL/Delaunay_mesh/internal/undo_journal.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/Real_timer.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

struct Refinement_options
{
  Split_rule rule = Split_rule::ADAPTIVE;
  Processing_order order = Processing_order::PRIORITY;
  std::size_t maximum_number_of_splits = (std::numeric_limits<std::size_t>::max)();
  bool round_split_points = false; // store the nearest double point to each exact split point
  bool right_angle_points = true;  // parameters::right_angle_points(): right_angle_point() allowed
  double protect_angle = 0.;       // Adaptive_split_rule::protect_angle
  bool keep_journal = false;       // after success, keep the undo journal for undo()
  double cosine_of_maximum_angle = 0.; // > 0: near-planar regions (planar_regions.h), issue 10
  bool work_bound = true;              // the safety net (Work_limit_reached), off with a split cap
  /// > 0: stop (roll back, throw `Cascade_detected`) past this many splits per NLD edge of the
  /// input to split (non-flippable and boundary), at least one
  double cascade_splits_per_nld_edge = 0.;
  /// keep(): remove the split vertices the Delaunay mesh does not need (split_vertex_removal.h)
  bool remove_redundant_splits = false;
};

/// Thrown by `Delaunay_refinement::run()` (after its roll-back) when the splits pass
/// `Refinement_options::cascade_splits_per_nld_edge`; caught by the last resort of the adaptive rule.
struct Cascade_detected
{};

template <class TriangleMesh, class VertexPointMap, class Traits, class Visitor, class OriginMap>
class Delaunay_refinement
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename Traits::Point_3 Point_3;
  /// Whether the kernel constructs split points exactly (Epeck) rather than in double (Epick).
  static constexpr bool exact_constructions =
      CGAL::Algebraic_structure_traits<typename CGAL::Kernel_traits<Point_3>::Kernel::FT>::Is_exact::value;

  /// A vertex inserted on input edge `input_edge` at parameter `t`; -1 for input vertices.
  typedef Split_vertex_data Vertex_data;
  /// The input edge an edge lies on (-1 for edges created by flips or spokes), and whether it
  /// is in the work list S.
  struct Edge_data
  {
    std::int32_t input_edge = -1;
    bool queued = false;
  };
  struct Input_edge
  {
    vertex_descriptor source, target;
    Candidate_samples::Edge_pool pool;
    double length = 0.;      // in the units of xyz()
    int off_pool_splits = 0; // splits on this edge at points not in the pool
  };

  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Vertex_data> >::type Vertex_data_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<Edge_data> >::type Edge_data_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::int32_t> >::type Face_int_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<double> >::type Vertex_double_map;

public:
  Delaunay_refinement(TriangleMesh& tm, VertexPointMap vpm, const Traits& traits, Visitor visitor,
                      OriginMap origin_map, const Refinement_options& options)
    : tm_(tm), vpm_(vpm), traits_(traits), visitor_(visitor), origin_map_(origin_map), options_(options),
      vertex_data_(get(CGAL::dynamic_vertex_property_t<Vertex_data>(), tm)),
      edge_data_(get(CGAL::dynamic_edge_property_t<Edge_data>(), tm)),
      region_(get(CGAL::dynamic_face_property_t<std::int32_t>(), tm)),
      corner_angle_(get(CGAL::dynamic_vertex_property_t<double>(), tm))
  {}

  /// One change of a run, for replay(): the split of the edge from `a` to `b` (the half-edge
  /// with a face that was split) at parameter `t` of input edge `e_in`, at the stored point `p`,
  /// or the flip of the edge from `a` to `b`. Vertices, not half-edges, name the edge: a vertex
  /// keeps its index through an undo and a replay (a split appends one), while the undo may give
  /// an edge's half-edges back in the other direction.
  struct Operation
  {
    bool split = false;
    vertex_descriptor a, b;
    std::int32_t e_in = -1;
    double t = 0.;
    Point_3 p;
    bool right_angle = false;
  };

  /// The input edges with their candidate pools, computed by the first run of a call and lent to
  /// the next ones (share_input_edges()): every run starts on the same input mesh.
  typedef std::vector<Input_edge> Input_edges;

  /// The input edges are taken from `*cache` if a run before filled it (else computed), and put
  /// back there when this object goes. For runs on the same input mesh only (the drivers in
  /// refine_to_delaunay_mesh.h, after an undo).
  void share_input_edges(Input_edges* cache) { input_cache_ = cache; }

  ~Delaunay_refinement()
  {
    if(input_cache_ != nullptr && input_cache_->empty())
      input_cache_->swap(input_edges_);
  }
  Delaunay_refinement(const Delaunay_refinement&) = delete;
  Delaunay_refinement& operator=(const Delaunay_refinement&) = delete;

  /// Whether a run of this class can be made again by replay(): the descriptors must be indices
  /// that an undo and the collection of its removed elements give back (a `Surface_mesh` without
  /// removed elements of the caller's), and the regions exactly planar (a near-planar run may
  /// restart with other regions).
  bool can_record() const { return Has_stable_indices<TriangleMesh>::value && !has_garbage(tm_) && !near_planar(); }

  /// The next run writes its changes, in order, to `*log` (see can_record()).
  void record_operations(std::vector<Operation>* log) { log_ = log; }

  /// The run that wrote `log` and returned `recorded`, made again on the mesh as it came in to
  /// that run, without its decisions: the same splits at the same points and the same flips in
  /// the same order, told to the visitor in that order (`on_progress()` once, at the end); the
  /// statistics are those of the run. For the stack run that won the comparison of the two
  /// orders, which the undo journal had undone: about the cost of the mesh operations alone.
  Refinement_statistics replay(const std::vector<Operation>& log, const Refinement_statistics& recorded)
  {
    CGAL_precondition(can_record());
    CGAL::Real_timer timer;
    timer.start();
    initialize();
    reserve_for_splits(tm_, recorded.splits);
    try {
      std::size_t flips_here = 0;
      for(const Operation& op : log) {
        const auto hb = halfedge(op.a, op.b, tm_);
        CGAL_assertion(hb.second);
        if(!op.split) {
          flip(hb.first, edge(hb.first, tm_), flips_here);
          continue;
        }
        flips_here = 0;
        const vertex_descriptor s = split_edge(hb.first, op.e_in, op.t, op.p);
        if(op.right_angle)
          mark_right_angle(s);
      }
      measure_split_point_deviations(false);
    } catch(...) {
      roll_back();
      throw;
    }
    CGAL_assertion(stats_.splits == recorded.splits && stats_.flips == recorded.flips &&
                   stats_.boundary_splits == recorded.boundary_splits &&
                   stats_.right_angle_splits == recorded.right_angle_splits);
    stats_ = recorded; // with what only the run's decisions counted (NLD edges, candidate misses)
    return finish(timer);
  }

  /// Algorithm 2 (the steps at the top of this file). With near-planar regions, a region whose
  /// flips get stuck (an NLD edge on no input edge that cannot be flipped, or flips that do not
  /// end: possible only on faces that are not exactly coplanar) is given back (undo journal) and
  /// its faces are treated exactly in a new attempt; after `maximum_near_planar_attempts`
  /// attempts, the whole mesh is.
  Refinement_statistics run()
  {
    CGAL::Real_timer timer;
    timer.start();
    for(int attempt = 1;; ++attempt) { // the input was checked (check_input_mesh()) by the caller
      try {
        return refine(timer);
      } catch(const Near_planar_region_stuck& stuck) { // the mesh is given back already
        exclude_region(stuck.region, attempt);
      }
    }
  }

  /// After a successful run() with `keep_journal`: gives the mesh back as it came in.
  void undo() { roll_back(); }

  /// After a successful run() whose result the call returns: with `remove_redundant_splits`, the
  /// split vertices that the Delaunay mesh does not need are removed again (split_vertex_removal.h;
  /// no undo() after that), the visitor is told of each, and a `Surface_mesh` under the default
  /// visitor loses the removed elements. Then the output is measured: its NLD edges, counted
  /// exactly, and the deviations of its split points. Returns the statistics of the output.
  Refinement_statistics keep()
  {
    if(options_.remove_redundant_splits && stats_.splits > 0)
      remove_redundant_splits();
    stats_.nld_after = number_of_nld_edges(tm_, vpm_, traits_);
    measure_split_point_deviations(true);
    return stats_;
  }

private:
  struct Near_planar_region_stuck
  {
    std::int32_t region;
  };
  static constexpr int maximum_near_planar_attempts = 8;

  /// The removal of the redundant splits, for keep().
  void remove_redundant_splits()
  {
    journal_.release();
    const auto is_split = [this](vertex_descriptor v) { return !is_input_vertex(v); };
    const auto on_input_edge = [this](edge_descriptor e) { return get(edge_data_, e).input_edge >= 0; };
    const std::size_t removed = remove_redundant_split_vertices(
        tm_, vpm_, traits_, is_split, on_input_edge, [this](vertex_descriptor v, bool on_boundary) {
          if(on_boundary)
            --stats_.boundary_splits;
          if(get(vertex_data_, v).right_angle)
            --stats_.right_angle_splits;
          notify_removal(visitor_, v);
        },
        [this](halfedge_descriptor h) { // a flip of a type-II removal, inside a planar region
          Edge_data d = get(edge_data_, edge(h, tm_));
          d.input_edge = -1;
          put(edge_data_, edge(h, tm_), d);
          ++stats_.flips;
          visitor_.on_flip(h);
        });
    if(removed == 0)
      return;
    stats_.splits -= removed;
    stats_.removed_splits = removed;
    if constexpr(std::is_same<Visitor, Default_refinement_visitor>::value)
      collect_removed_elements(tm_, is_split); // the input vertices keep their indices; nobody holds
                                               // a descriptor of a split vertex
  }

  /// One attempt of Algorithm 2 on the mesh as it came in.
  Refinement_statistics refine(const CGAL::Real_timer& timer)
  {
    initialize();        // line 1: C_e; and the planar regions, within which flips keep the surface
    collect_nld_edges(); // line 2: the flippable NLD edges to flip, the others in S
    reserve_for_splits(tm_, expected_splits());
    try {
      flip_region();     // line 2: Lawson's flips
      loop();            // lines 3-6
      measure_split_point_deviations(false); // the check, inside the undo: a bound too far throws
    } catch(...) {
      roll_back(); // the split cap, the rounding limits of inexact kernels, or the visitor's own
      throw;
    }
    return finish(timer);
  }

  /// After a stuck attempt: its near-planar region is made of exact regions from now on (all of
  /// them after `maximum_near_planar_attempts`), and the attempt's state is forgotten.
  void exclude_region(std::int32_t region, int attempt)
  {
    if(attempt >= maximum_near_planar_attempts)
      options_.cosine_of_maximum_angle = 0.;
    for(const std::array<double, 9>& key : merged_region_keys_[std::size_t(region)])
      excluded_region_keys_.insert(key);
    stats_ = Refinement_statistics();
    work_.clear();
    flips_.clear();
    input_edges_.clear();
    region_reference_.clear();
    pool_exhausted_splits_ = 0;
    ++near_planar_retries_;
    notify_restart(visitor_); // what it was told of is undone
  }

  /// Line 2: every NLD edge of the input goes to the flip list if it is flippable, to S otherwise
  /// (examine()); they are counted by class on the way (region-based flippability equals exact
  /// coplanarity on the input), and the cascade bound is set from them.
  void collect_nld_edges()
  {
    for(const edge_descriptor e : edges(tm_)) {
      const std::size_t flippable = flips_.size(), queued = work_.size();
      examine(e);
      if(flips_.size() > flippable)
        ++stats_.nld_before.flippable;
      else if(work_.size() > queued)
        ++(is_border_edge(halfedge(e, tm_), tm_) ? stats_.nld_before.boundary : stats_.nld_before.non_flippable);
    }
    if(options_.cascade_splits_per_nld_edge > 0.)
      cascade_limit_ = (std::max)(std::size_t(1), std::size_t(options_.cascade_splits_per_nld_edge *
                                                              double(stats_.nld_before.non_flippable +
                                                                     stats_.nld_before.boundary)));
  }

  /// The room a run reserves: `reserved_splits_per_nld_edge` splits per NLD edge of the input to
  /// split (most meshes need 1.5 to 5), within the cap of the run.
  static constexpr std::size_t reserved_splits_per_nld_edge = 6;
  std::size_t expected_splits() const
  {
    const std::size_t nld = stats_.nld_before.non_flippable + stats_.nld_before.boundary;
    return (std::min)(options_.maximum_number_of_splits, reserved_splits_per_nld_edge * nld + 16);
  }

  /// Lines 3-6: while S is not empty, pop an edge; skip it if it became locally Delaunay, flip it
  /// if it became flippable, split it otherwise.
  void loop()
  {
    std::size_t iterations = 0;
    while(!work_.empty()) {
      const edge_descriptor e = pop_work();
      const halfedge_descriptor h = face_halfedge(e, tm_);
      if(delaunay_sign(h, tm_, vpm_, traits_) != CGAL::NEGATIVE)
        continue;
      if(!is_border_edge(h, tm_) && is_flippable(h)) {
        flips_.push_back(e);
        flip_region();
        continue;
      }
      split(h);
      if((++iterations & 255) == 0)
        visitor_.on_progress(stats_.splits, work_.size());
    }
  }

  /// The next edge of S in the order `options_.order`, taken out of S.
  edge_descriptor pop_work()
  {
    edge_descriptor e;
    if(options_.order == Processing_order::PRIORITY) {
      std::pop_heap(priority_work_.begin(), priority_work_.end(), lower_priority);
      e = priority_work_.back().second;
      priority_work_.pop_back();
      work_.pop_back(); // work_ only counts the edges then
    } else if(options_.order == Processing_order::STACK) {
      e = work_.back();
      work_.pop_back();
    } else {
      e = work_.front();
      work_.pop_front();
    }
    set_queued(e, false);
    return e;
  }

  /// The end of a successful attempt: the journal is forgotten (unless kept for undo()), and the
  /// statistics are completed.
  Refinement_statistics finish(const CGAL::Real_timer& timer)
  {
    if(!options_.keep_journal)
      journal_.release();
    visitor_.on_progress(stats_.splits, 0);
    for(std::size_t r = 0; r < region_moved_.size(); ++r)
      if(region_moved_[r])
        stats_.largest_surface_deviation = (std::max)(stats_.largest_surface_deviation, region_thickness_[r]);
    stats_.seconds = timer.time();
    return stats_;
  }

  /// The distance of every new vertex's stored point from the exact point of its input edge it
  /// stands for (internal/rounding.h), checked against the bound of the way it was made; with
  /// `output`, the largest one, absolute and relative to the shortest edge at the vertex, goes to
  /// the statistics (of the output only: the check needs no neighbour, the relative measure does).
  void measure_split_point_deviations(bool output)
  {
    if(exact_constructions && !options_.round_split_points)
      return; // stored exactly: deviation 0
    if(output)
      stats_.largest_split_point_deviation = stats_.largest_relative_split_point_deviation = 0.;
    for(const vertex_descriptor v : vertices(tm_)) {
      const Vertex_data& vd = get(vertex_data_, v);
      if(vd.input_edge < 0)
        continue;
      const Input_edge& ie = input_edges_[vd.input_edge];
      const std::array<double, 3> p = unscaled_xyz(v);
      Split_point_deviation d(p, unscaled_xyz(ie.source), unscaled_xyz(ie.target), vd.t,
                              options_.round_split_points);
      if(vd.right_angle) // moved off the edge on purpose (right_angle_point())
        d.bound = right_angle_point_bound(input_edge_ulp(unscaled_xyz(ie.source), unscaled_xyz(ie.target)));
      if(!(d.distance <= d.bound))
        throw std::runtime_error("Delaunay_mesh: a stored split point is farther from its input edge than the "
                                 "rounding of its construction allows (a traits class whose point construction "
                                 "is not a + t (b - a)?)");
      if(!output)
        continue;
      // the shortest edge at v, from squared lengths in the scaled coordinates of xyz() (no
      // overflow), with one square root
      const std::array<double, 3> ps = xyz(v);
      double shortest2 = (std::numeric_limits<double>::max)();
      for(const halfedge_descriptor g : CGAL::halfedges_around_target(v, tm_))
        shortest2 = (std::min)(shortest2, squared_distance_3d(ps, xyz(source(g, tm_))));
      const double shortest = std::sqrt(shortest2) / scale_;
      stats_.largest_split_point_deviation = (std::max)(stats_.largest_split_point_deviation, d.distance);
      stats_.largest_relative_split_point_deviation =
          (std::max)(stats_.largest_relative_split_point_deviation, d.distance / shortest);
    }
  }

  // --- the undo journal (undo_journal.h) -----------------------------------------------------

  void roll_back() { journal_.roll_back(tm_); }

  // --- set-up ---------------------------------------------------------------------------------

  /// The point of `v` in double precision, times `scale_`, for the heuristics (lengths, angles,
  /// unfolding) that only propose split parameters. `scale_` is 1 unless the coordinates are huge
  /// or tiny (beyond 2^+-128), then a power of two: scaling by it is exact and every such
  /// computation is homogeneous, so the parameters are those of the unscaled mesh, but no square
  /// of a length overflows or underflows to 0.
  std::array<double, 3> xyz(vertex_descriptor v) const
  {
    std::array<double, 3> c = unscaled_xyz(v);
    for(double& x : c)
      x *= scale_;
    return c;
  }

  std::array<double, 3> unscaled_xyz(vertex_descriptor v) const { return double_coordinates(get(vpm_, v)); }

  /// The point stored for the split of input edge `ie` at `t`: `a + t (b - a)` as the traits
  /// construct it, or, with `round_split_points`, the nearest double point to its exact value.
  Point_3 split_point(const Input_edge& ie, double t) const
  {
    const Point_3 a = get(vpm_, ie.source), b = get(vpm_, ie.target);
    if(!options_.round_split_points)
      return traits_.construct_point_on_segment_3_object()(a, b, t);
    if constexpr(exact_constructions) {
      if constexpr(Is_lazy_exact_kernel<typename CGAL::Kernel_traits<Point_3>::Kernel>::value) {
        if(holds_doubles(a) && holds_doubles(b)) { // the same nearest doubles, without the lazy kernel
          const std::array<double, 3> x = nearest_double_point_on_segment(unscaled_xyz(ie.source), unscaled_xyz(ie.target), t);
          return Point_3(x[0], x[1], x[2]);
        }
      }
      const Point_3 x = traits_.construct_point_on_segment_3_object()(a, b, t);
      return Point_3(nearest_double(x.x()), nearest_double(x.y()), nearest_double(x.z()));
    } else {
      const std::array<double, 3> x = nearest_double_point_on_segment(unscaled_xyz(ie.source), unscaled_xyz(ie.target), t);
      return Point_3(x[0], x[1], x[2]);
    }
  }

  /// Line 1 and the set-up around it: the scale of the double coordinates, the input edges and
  /// their C_e, the sharp boundary corners, the planar regions.
  void initialize()
  {
    stats_.input_vertices = std::size_t(vertices(tm_).size()); // not num_vertices(): it counts removed elements of a Surface_mesh
    stats_.input_edges = std::size_t(edges(tm_).size());
    examined_ = 0;
    work_limit_ = options_.work_bound ? (std::size_t(1) << 22) + (std::size_t(1) << 11) * stats_.input_edges
                                      : (std::numeric_limits<std::size_t>::max)();
    choose_scale();
    collect_input_edges();
    find_sharp_corners();
    compute_regions();
  }

  /// `scale_` (see xyz()).
  void choose_scale()
  {
    double largest = 0.;
    for(const vertex_descriptor v : vertices(tm_))
      if(halfedge(v, tm_) != GT::null_halfedge())
        for(int c = 0; c < 3; ++c)
          largest = (std::max)(largest, std::abs(CGAL::to_double(get(vpm_, v)[c])));
    int exponent = 0;
    std::frexp(largest, &exponent);
    if(exponent > 128 || exponent < -128) // else 1: products of up to 4 coordinates are safe
      scale_ = std::ldexp(1., -exponent); // largest * scale_ in [0.5, 1)
  }

  /// The input edges, each with its length and its candidates C_e (candidate_samples.h); every
  /// edge of the mesh lies on the input edge of the same index.
  void collect_input_edges()
  {
    if(input_cache_ != nullptr && input_edges_.empty() && !input_cache_->empty()) {
      input_edges_.swap(*input_cache_); // from the run before, on the same mesh
      CGAL_assertion(input_edges_.size() == std::size_t(edges(tm_).size()));
      std::int32_t i = 0;
      for(const edge_descriptor e : edges(tm_)) {
        Input_edge& ie = input_edges_[std::size_t(i)];
        CGAL_assertion((ie.source == source(halfedge(e, tm_), tm_) && ie.target == target(halfedge(e, tm_), tm_)) ||
                       (ie.source == target(halfedge(e, tm_), tm_) && ie.target == source(halfedge(e, tm_), tm_)));
        ie.off_pool_splits = 0;
        Edge_data d;
        d.input_edge = i++;
        put(edge_data_, e, d);
      }
      return;
    }
    const Edge_candidates candidates = candidate_samples_of_edges(tm_, [this](vertex_descriptor v) { return xyz(v); });
    input_edges_.reserve(candidates.lengths.size());
    for(const edge_descriptor e : edges(tm_)) {
      const halfedge_descriptor h = halfedge(e, tm_);
      Input_edge ie;
      ie.source = source(h, tm_);
      ie.target = target(h, tm_);
      ie.pool = candidates.pools[input_edges_.size()];
      ie.length = candidates.lengths[input_edges_.size()];
      Edge_data d;
      d.input_edge = std::int32_t(input_edges_.size());
      put(edge_data_, e, d);
      input_edges_.push_back(ie);
    }
  }

  /// The sharp boundary corners, where rounded split points may not be able to end (see
  /// check_corners_after_split()).
  void find_sharp_corners()
  {
    has_corners_ = false;
    if(!stores_rounded_points())
      return;
    for(const vertex_descriptor v : vertices(tm_)) {
      put(corner_angle_, v, 0.);
      if(halfedge(v, tm_) == GT::null_halfedge() || !CGAL::is_border(v, tm_))
        continue;
      double angle = 0.;
      for(const halfedge_descriptor g : CGAL::halfedges_around_target(v, tm_))
        if(!is_border(g, tm_))
          angle += angle_at(v, source(g, tm_), target(next(g, tm_), tm_));
      if(angle < 0.5 * 3.14159265358979323846) {
        put(corner_angle_, v, angle);
        has_corners_ = true;
      }
    }
  }

  /// The planar regions of the input (planar_regions.h), grown into near-planar ones with
  /// `cosine_of_maximum_angle`, and the reference triangle of each: one of its input faces, which
  /// gives its plane and orientation (input points are exact).
  void compute_regions()
  {
    std::size_t n_regions = compute_planar_regions(tm_, vpm_, traits_, region_);
    if(near_planar())
      n_regions = grow_regions(n_regions);
    region_moved_.assign(n_regions, false);
    region_reference_.assign(n_regions, std::array<vertex_descriptor, 3>());
    std::vector<bool> seen(n_regions, false);
    for(const face_descriptor f : faces(tm_)) {
      const std::int32_t r = get(region_, f);
      if(seen[r])
        continue;
      seen[r] = true;
      const halfedge_descriptor h = halfedge(f, tm_);
      region_reference_[r] = {{source(h, tm_), target(h, tm_), target(next(h, tm_), tm_)}};
    }
  }

  // --- classification and work lists -----------------------------------------------------------

  bool is_flippable(halfedge_descriptor h) const
  {
    const std::int32_t region = get(region_, face(h, tm_));
    if(region != get(region_, face(opposite(h, tm_), tm_)))
      return false;
    const std::array<vertex_descriptor, 3>& ref = region_reference_[region];
    if(!is_flip_valid_in_plane(h, tm_, vpm_, traits_, get(vpm_, ref[0]), get(vpm_, ref[1]), get(vpm_, ref[2])))
      return false;
    if(!near_planar() || !region_merged_[std::size_t(region)])
      return true;
    // Not exactly planar: flip only if the new diagonal is locally Delaunay (no flip back).
    const Point_3& p = get(vpm_, source(h, tm_));
    const Point_3& q = get(vpm_, target(h, tm_));
    const Point_3& r = get(vpm_, target(next(h, tm_), tm_));
    const Point_3& t = get(vpm_, target(next(opposite(h, tm_), tm_), tm_));
    return traits_.coplanar_3_object()(p, q, r, t) ||
           traits_.cotangent_sum_sign_3_object()(r, t, q, p) != CGAL::NEGATIVE;
  }

  // --- near-planar regions (parameters::cosine_of_maximum_angle) -------------------------------

  bool near_planar() const { return options_.cosine_of_maximum_angle > 0.; }

  /// An order-independent name of an input face: its three points, sorted.
  std::array<double, 9> face_key(face_descriptor f) const
  {
    std::array<std::array<double, 3>, 3> c;
    int i = 0;
    for(const vertex_descriptor v : CGAL::vertices_around_face(halfedge(f, tm_), tm_))
      c[std::size_t(i++)] = unscaled_xyz(v);
    std::sort(c.begin(), c.end());
    return {{c[0][0], c[0][1], c[0][2], c[1][0], c[1][1], c[1][2], c[2][0], c[2][1], c[2][2]}};
  }

  /// Grows the exact planar regions into near-planar ones (planar_regions.h), except those of the
  /// regions excluded by earlier attempts; records, for each region, whether it has more than one
  /// exact region, the names of its exact regions, and its thickness along its seed's normal.
  std::size_t grow_regions(std::size_t n_exact)
  {
    std::vector<std::array<double, 9> > key(n_exact);
    std::vector<bool> has_key(n_exact, false);
    for(const face_descriptor f : faces(tm_)) {
      const std::size_t r = std::size_t(get(region_, f));
      const std::array<double, 9> k = face_key(f);
      if(!has_key[r] || k < key[r]) {
        key[r] = k;
        has_key[r] = true;
      }
    }
    std::vector<std::int32_t> exact_of_face; // the exact region of each face, in faces() order
    for(const face_descriptor f : faces(tm_))
      exact_of_face.push_back(get(region_, f));
    const std::size_t n = grow_near_planar_regions(
        tm_, vpm_, traits_, options_.cosine_of_maximum_angle, n_exact,
        [&](std::size_t r) { return excluded_region_keys_.count(key[r]) != 0; }, region_);
    merged_region_keys_.assign(n, std::vector<std::array<double, 9> >());
    region_merged_.assign(n, false);
    std::vector<std::int32_t> first_exact(n, -1);
    std::size_t i = 0;
    for(const face_descriptor f : faces(tm_)) {
      const std::size_t m = std::size_t(get(region_, f));
      const std::int32_t e = exact_of_face[i++];
      if(first_exact[m] < 0) {
        first_exact[m] = e;
        merged_region_keys_[m].push_back(key[std::size_t(e)]);
      } else if(first_exact[m] != e && !region_merged_[m]) {
        region_merged_[m] = true;
      }
    }
    // every exact region of a merged region, by name (for the exclusion after a stuck attempt)
    std::vector<bool> listed(n_exact, false);
    i = 0;
    for(const face_descriptor f : faces(tm_)) {
      const std::size_t m = std::size_t(get(region_, f));
      const std::size_t e = std::size_t(exact_of_face[i++]);
      if(!listed[e] && e != std::size_t(first_exact[m]))
        merged_region_keys_[m].push_back(key[e]);
      listed[e] = true;
    }
    // thickness along the seed's unit normal, in double (reported, never decided on)
    region_thickness_.assign(n, 0.);
    std::vector<std::array<double, 4> > frame(n); // unit normal, and the seed's offset
    std::vector<std::array<double, 2> > extent(n, {{0., 0.}});
    std::vector<bool> seen(n, false);
    double largest = 0.;
    for(const face_descriptor f : faces(tm_)) {
      const std::size_t m = std::size_t(get(region_, f));
      const halfedge_descriptor h = halfedge(f, tm_);
      if(!seen[m]) {
        seen[m] = true;
        const auto a = unscaled_xyz(source(h, tm_)), b = unscaled_xyz(target(h, tm_)),
                   c = unscaled_xyz(target(next(h, tm_), tm_));
        const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];
        const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];
        double nx = uy * vz - uz * vy, ny = uz * vx - ux * vz, nz = ux * vy - uy * vx;
        const double l = std::sqrt(nx * nx + ny * ny + nz * nz);
        nx /= l;
        ny /= l;
        nz /= l;
        frame[m] = {{nx, ny, nz, nx * a[0] + ny * a[1] + nz * a[2]}};
      }
      if(!region_merged_[m])
        continue;
      for(const vertex_descriptor v : CGAL::vertices_around_face(h, tm_)) {
        const auto x = unscaled_xyz(v);
        largest = (std::max)({largest, std::abs(x[0]), std::abs(x[1]), std::abs(x[2])});
        const double d = frame[m][0] * x[0] + frame[m][1] * x[1] + frame[m][2] * x[2] - frame[m][3];
        extent[m][0] = (std::min)(extent[m][0], d);
        extent[m][1] = (std::max)(extent[m][1], d);
      }
    }
    region_normal_.assign(n, std::array<double, 3>());
    for(std::size_t m = 0; m < n; ++m) {
      region_normal_[m] = {{frame[m][0], frame[m][1], frame[m][2]}};
      // a margin for the rounding of the dot products above (a few ulps of the coordinates)
      if(region_merged_[m])
        region_thickness_[m] = (extent[m][1] - extent[m][0]) + 16. * largest * std::ldexp(1., -52);
    }
    return n;
  }

  /// The gap, along the region's normal, between the diagonal pq of `h` and the diagonal rs that
  /// replaces it, where they cross (in double: a reported number).
  double flip_deviation(halfedge_descriptor h, std::size_t region) const
  {
    const std::array<double, 3> P = unscaled_xyz(source(h, tm_)), Q = unscaled_xyz(target(h, tm_)),
                                R = unscaled_xyz(target(next(h, tm_), tm_)),
                                S = unscaled_xyz(target(next(opposite(h, tm_), tm_), tm_));
    const std::array<double, 3>& N = region_normal_[region];
    // a basis (U, V) of the plane orthogonal to N
    std::array<double, 3> U = std::abs(N[0]) < 0.6 ? std::array<double, 3>{{0., -N[2], N[1]}}
                                                   : std::array<double, 3>{{-N[1], N[0], 0.}};
    const double lu = std::sqrt(U[0] * U[0] + U[1] * U[1] + U[2] * U[2]);
    for(double& x : U)
      x /= lu;
    const std::array<double, 3> V = {{N[1] * U[2] - N[2] * U[1], N[2] * U[0] - N[0] * U[2], N[0] * U[1] - N[1] * U[0]}};
    auto uv = [&](const std::array<double, 3>& X) {
      return std::array<double, 2>{{X[0] * U[0] + X[1] * U[1] + X[2] * U[2], X[0] * V[0] + X[1] * V[1] + X[2] * V[2]}};
    };
    const auto p = uv(P), q = uv(Q), r = uv(R), t = uv(S);
    // p + a (q - p) = r + b (t - r)
    const double e0 = q[0] - p[0], e1 = q[1] - p[1], f0 = t[0] - r[0], f1 = t[1] - r[1];
    const double det = e0 * (-f1) - e1 * (-f0);
    if(det == 0.)
      return 0.;
    const double g0 = r[0] - p[0], g1 = r[1] - p[1];
    const double a = std::clamp((g0 * (-f1) - g1 * (-f0)) / det, 0., 1.);
    const double b = std::clamp((e0 * g1 - e1 * g0) / det, 0., 1.);
    double gap = 0.; // the component along N of the difference of the two crossing points
    for(int i = 0; i < 3; ++i)
      gap += (P[i] + a * (Q[i] - P[i]) - (R[i] + b * (S[i] - R[i]))) * N[i];
    return std::abs(gap);
  }

  void set_queued(edge_descriptor e, bool queued)
  {
    Edge_data d = get(edge_data_, e);
    d.queued = queued;
    put(edge_data_, e, d);
  }

  /// Sends an NLD edge to the flip list if it is flippable, to the work list S otherwise.
  void examine(edge_descriptor e)
  {
    if(++examined_ > work_limit_)
      throw_work_limit();
    const halfedge_descriptor h = face_halfedge(e, tm_);
    if(delaunay_sign(h, tm_, vpm_, traits_) != CGAL::NEGATIVE)
      return;
    if(!is_border_edge(h, tm_) && is_flippable(h)) {
      flips_.push_back(e);
      return;
    }
    if(!get(edge_data_, e).queued) {
      set_queued(e, true);
      work_.push_back(e);
      if(options_.order == Processing_order::PRIORITY) {
        priority_work_.emplace_back(split_priority(h), e);
        std::push_heap(priority_work_.begin(), priority_work_.end(), lower_priority);
      }
    }
  }

  /// The heap order on the keys alone (edge descriptors need not be ordered).
  static bool lower_priority(const std::pair<double, edge_descriptor>& x, const std::pair<double, edge_descriptor>& y)
  {
    return x.first < y.first;
  }

  /// The key of `Processing_order::PRIORITY`: -(cot alpha + cot beta) |e|^4 of the NLD edge of `h`
  /// (one cotangent on the boundary), in double precision: it only orders the work list. How many
  /// splits it saves against the stack and against |e| or the violation alone: the user manual,
  /// section "Processing order".
  double split_priority(halfedge_descriptor h) const
  {
    const std::array<double, 3> a = xyz(source(h, tm_)), b = xyz(target(h, tm_));
    double cot_sum = 0.;
    for(const halfedge_descriptor side : {h, opposite(h, tm_)}) {
      if(is_border(side, tm_))
        continue;
      const std::array<double, 3> c = xyz(target(next(side, tm_), tm_));
      const double ux = a[0] - c[0], uy = a[1] - c[1], uz = a[2] - c[2];
      const double vx = b[0] - c[0], vy = b[1] - c[1], vz = b[2] - c[2];
      const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
      const double cross = std::sqrt(cx * cx + cy * cy + cz * cz);
      if(!(cross > 0.))
        return std::numeric_limits<double>::infinity(); // a flat angle: as NLD as it gets
      cot_sum += (ux * vx + uy * vy + uz * vz) / cross;
    }
    const double l2 = squared_distance_3d(a, b);
    return -cot_sum * l2 * l2;
  }

  /// Lawson's flips inside the planar regions, from the edges in `flips_` (lawson_flips.h); an
  /// NLD edge that cannot be flipped goes to S (examine()).
  void flip_region()
  {
    std::size_t flips_here = 0;
    flip_until_locally_delaunay(
        flips_, tm_, vpm_, traits_, [this](halfedge_descriptor h) { return is_flippable(h); },
        [this](edge_descriptor e) { examine(e); },
        [this, &flips_here](halfedge_descriptor h, edge_descriptor e) { flip(h, e, flips_here); },
        [this](edge_descriptor a) { examine(a); });
  }

  /// Flips the edge `e` of `h` (in the undo journal), with its bookkeeping: the surface deviation of
  /// a near-planar region, the new diagonal on no input edge, the statistics, the visitor, and the
  /// cap of `flips_here` flips in one round.
  void flip(halfedge_descriptor h, edge_descriptor e, std::size_t& flips_here)
  {
    if(near_planar()) {
      const std::size_t region = std::size_t(get(region_, face(h, tm_)));
      if(region_merged_[region] &&
         !traits_.coplanar_3_object()(get(vpm_, source(h, tm_)), get(vpm_, target(h, tm_)),
                                      get(vpm_, target(next(h, tm_), tm_)),
                                      get(vpm_, target(next(opposite(h, tm_), tm_), tm_)))) {
        region_moved_[region] = true;
        stats_.largest_flip_deviation = (std::max)(stats_.largest_flip_deviation, flip_deviation(h, region));
      }
    }
    if(log_ != nullptr) {
      Operation op;
      op.a = source(h, tm_);
      op.b = target(h, tm_);
      log_->push_back(op);
    }
    CGAL::Euler::flip_edge(h, tm_);
    journal_.flipped(e);
    Edge_data d = get(edge_data_, e);
    d.input_edge = -1; // the new diagonal crosses a planar region: on no input edge
    put(edge_data_, e, d);
    ++stats_.flips;
    visitor_.on_flip(h);
    // In a planar region each flip lowers the lifted surface, so the flips end; this cap only
    // guards against a cycle made by rounding of split points (inexact kernels).
    if(++flips_here > 16 * num_edges(tm_) + 1024) {
      if(near_planar() && region_merged_[std::size_t(get(region_, face(h, tm_)))])
        throw Near_planar_region_stuck{get(region_, face(h, tm_))};
      if(!stores_rounded_points())
        CGAL_error_msg("flips inside a planar region with exact points do not end");
      throw Precision_limit_reached("Delaunay_mesh: the rounding of split points to doubles reached its limit " +
                                    near(source(h, tm_), target(h, tm_)) +
                                    ": the edge flips inside a planar region do not end (more than " +
                                    std::to_string(16 * num_edges(tm_) + 1024) +
                                    " in one round), which only happens when rounded split points, off the "
                                    "region's plane, make its quadrilaterals inconsistent" + rounding_note());
    }
  }

  // --- splitting ---------------------------------------------------------------------------------

  double parameter_on(vertex_descriptor v, std::int32_t input_edge) const
  {
    const Input_edge& ie = input_edges_[input_edge];
    if(v == ie.source) return 0.;
    if(v == ie.target) return 1.;
    return get(vertex_data_, v).t;
  }

  bool is_input_vertex(vertex_descriptor v) const { return get(vertex_data_, v).input_edge < 0; }

  /// The butterfly of the edge of `h`, unfolded (butterfly.h), with the ring distances of the
  /// wings whose apex is a split vertex on an input edge from the wing's end.
  Butterfly unfold(halfedge_descriptor h) const
  {
    return unfold_butterfly(
        h, tm_, [this](vertex_descriptor v) { return xyz(v); },
        [this](vertex_descriptor apex, vertex_descriptor end) {
          const std::int32_t e = get(vertex_data_, apex).input_edge;
          return e >= 0 && (input_edges_[std::size_t(e)].source == end || input_edges_[std::size_t(e)].target == end);
        });
  }

  /// An edge that a flip can never remove: on the border, or between two planar regions.
  bool is_region_boundary(halfedge_descriptor g) const
  {
    return is_border_edge(g, tm_) || get(region_, face(g, tm_)) != get(region_, face(opposite(g, tm_), tm_));
  }

  // --- what limits the refinement, said with numbers ------------------------------------------

  /// "near (x, y, z)": where something happens, for the messages.
  std::string near(vertex_descriptor a, vertex_descriptor b) const
  {
    const std::array<double, 3> p = unscaled_xyz(a), q = unscaled_xyz(b);
    std::ostringstream os;
    os.precision(17);
    os << "near (" << 0.5 * (p[0] + q[0]) << ", " << 0.5 * (p[1] + q[1]) << ", " << 0.5 * (p[2] + q[2]) << ")";
    return os.str();
  }

  /// "3.2e-15 (14 ulps of its coordinates)": a length measured against the rounding of the
  /// coordinates at `a` and `b`.
  std::string length_in_ulps(double length, vertex_descriptor a, vertex_descriptor b) const
  {
    const std::array<double, 3> p = unscaled_xyz(a), q = unscaled_xyz(b);
    double m = 0.;
    for(int i = 0; i < 3; ++i)
      m = (std::max)({m, std::abs(p[i]), std::abs(q[i])});
    const double ulp = std::nextafter(m, std::numeric_limits<double>::infinity()) - m;
    std::ostringstream os;
    os.precision(2);
    os << length << " (" << length / ulp << " ulps of its coordinates)";
    return os.str();
  }

  /// The angle at `v` between the directions to `p` and `q`, in double (atan2 of the cross and dot
  /// products: accurate for tiny angles too).
  double angle_at(vertex_descriptor v, vertex_descriptor p, vertex_descriptor q) const
  {
    const std::array<double, 3> o = xyz(v), a = xyz(p), b = xyz(q);
    const double ux = a[0] - o[0], uy = a[1] - o[1], uz = a[2] - o[2];
    const double vx = b[0] - o[0], vy = b[1] - o[1], vz = b[2] - o[2];
    return std::atan2(std::hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx),
                      ux * vx + uy * vy + uz * vz);
  }

  double length(vertex_descriptor a, vertex_descriptor b) const
  {
    const std::array<double, 3> p = unscaled_xyz(a), q = unscaled_xyz(b);
    return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  }

  bool stores_rounded_points() const { return !exact_constructions || options_.round_split_points; }

  std::string rounding_note() const
  {
    return exact_constructions ? " (round_split_points(true) rounds every split point to doubles)"
                               : " (the kernel constructs split points in double)";
  }

  /// The rules' one entry point: the split profile of the sub-edge of `h` on input edge `e_in`
  /// handed to the rule `options_.rule`.
  Split_decision choose_split(halfedge_descriptor h, std::int32_t e_in)
  {
    const Input_edge& ie = input_edges_[e_in];
    const vertex_descriptor a = source(h, tm_), b = target(h, tm_);
    const Butterfly w = unfold(h);
    const std::function<bool(double)> degenerate = [this, h, e_in](double t) {
      return split_makes_degenerate_triangle(h, e_in, t);
    };
    Split_profile profile{w, parameter_on(a, e_in), parameter_on(b, e_in), is_input_vertex(a),
                          is_input_vertex(b), ie.length, ie.pool, ie.off_pool_splits};
    const std::function<int(double, int)> look_ahead = [this, h, e_in](double t, int limit) {
      return exact_look_ahead(h, e_in, t, limit);
    };
    profile.exact_look_ahead = &look_ahead;
    if(stores_rounded_points())
      profile.makes_degenerate_triangle = &degenerate;
    switch(options_.rule) {
      case Split_rule::GEOMETRY_AWARE: return Geometry_aware_split_rule()(profile);
      case Split_rule::DYER: return Dyer_split_rule()(profile);
      case Split_rule::MIDPOINT: return Midpoint_split_rule()(profile);
      case Split_rule::ADAPTIVE:
      default: {
        Adaptive_split_rule rule;
        rule.protect_angle = options_.protect_angle;
        return rule(profile);
      }
    }
  }

  /// Whether the point `split_point()` would store for parameter `t` of input edge `e_in` is
  /// collinear with an end of the edge of `h` and an apex (a zero-area triangle; possible only with
  /// rounded points), by the traits' exact predicate.
  bool split_makes_degenerate_triangle(halfedge_descriptor h, std::int32_t e_in, double t) const
  {
    const Point_3 p = split_point(input_edges_[e_in], t);
    const auto collinear = traits_.collinear_3_object();
    const Point_3& pa = get(vpm_, source(h, tm_));
    const Point_3& pb = get(vpm_, target(h, tm_));
    for(const halfedge_descriptor side : {h, opposite(h, tm_)})
      if(!is_border(side, tm_)) {
        const Point_3& apex = get(vpm_, target(next(side, tm_), tm_));
        if(collinear(pa, p, apex) || collinear(p, pb, apex))
          return true;
      }
    return false;
  }

  /// The exact look-ahead of a split of the edge of `h` at parameter `t` of input edge `e_in`: how
  /// many of the two halves and the four wings would be NLD, by the traits' exact predicates on the
  /// point that `split_point()` would store, the count stopped at `limit`; 100 if that point would
  /// make a degenerate triangle (possible only with rounded points).
  int exact_look_ahead(halfedge_descriptor h, std::int32_t e_in, double t, int limit) const
  {
    return nld_after_split_at(h, split_point(input_edges_[e_in], t), limit);
  }

  /// The termination guard of the bounded rules (all but GEOMETRY_AWARE, kept as the paper's rule
  /// is, and DYER, which has its own proof): once `maximum_off_pool_splits` splits of input edge e
  /// have used points outside its pool C_e, every further split of e takes the candidate of C_e
  /// inside the sub-edge nearest to the rule's choice. A candidate strictly inside a sub-edge has
  /// never been used, so e then takes at most n_e + 1 more splits at pool points.
  static constexpr int maximum_off_pool_splits = 8;

  bool is_bounded_rule() const
  {
    return options_.rule != Split_rule::GEOMETRY_AWARE && options_.rule != Split_rule::DYER;
  }

  /// Lines 5-6 for the NLD edge of `h`: the input edge e it lies on, the split parameter (the
  /// rule, the termination guard, with exact constructions the exact foot of an apex), the split.
  void split(halfedge_descriptor h)
  {
    const std::int32_t e_in = input_edge_of(h);
    const Split_decision decision = split_parameter(h, e_in);
    if(!decision.in_interval)
      ++stats_.candidate_misses;
    if constexpr(exact_constructions) {
      Point_3 foot;
      double t_foot = 0.;
      if(!options_.round_split_points && exact_foot(h, e_in, decision.t, foot, t_foot)) {
        insert_vertex(h, e_in, t_foot, &foot);
        return;
      }
    }
    if(options_.rule == Split_rule::ADAPTIVE && options_.right_angle_points &&
       (!exact_constructions || options_.round_split_points)) {
      Point_3 q;
      double t_q = 0.;
      if(right_angle_point(h, e_in, decision.t, q, t_q)) {
        insert_vertex(h, e_in, t_q, &q, true);
        return;
      }
    }
    insert_vertex(h, e_in, decision.t);
  }

  /// Right angles that rounding breaks (rounded split points, the adaptive rule). Where the feet
  /// of the two apexes of an interior NLD edge coincide (within `right_angle_feet_ulps` ulps of the
  /// coordinates: a symmetric tessellation, such as rows of squashed triangles on a cylinder or a
  /// torus), the split at that foot makes the four angles at the new vertex right, and a split of
  /// each such edge there gives a Delaunay mesh (each wing then has two right angles opposite). The
  /// nearest double point to the foot makes two of them slightly obtuse half of the time, and the
  /// splits cascade. So the point is moved off the edge, away from both apexes (which the bend of
  /// the two triangles allows), by 1, 2, 4, ... ulps up to 2^`right_angle_doublings`, until the
  /// exact predicates on the stored point find all four angles at it non-obtuse and both halves
  /// locally Delaunay, but never by more than `right_angle_relative_move` of the shorter half or
  /// of the apexes' distances to the edge; it is taken if it leaves at most as many of the six edges NLD as the rule's
  /// point (see the user manual, section "Rounding", for the bound of the move and the
  /// measurements). The double computations only propose the point; every test is exact.
  static constexpr double right_angle_feet_ulps = 64.;
  static constexpr int right_angle_doublings = 16;
  static constexpr double right_angle_relative_move = 1. / (1 << 30); // of the shorter half and the heights

  /// The bound on the distance of such a point from the exact point of its input edge at its
  /// parameter, for the ulp `ulp` of the largest coordinate of the edge's end points.
  static double right_angle_point_bound(double ulp)
  {
    return (std::ldexp(1., right_angle_doublings) + 4.) * ulp;
  }

  /// The ulp of the largest absolute coordinate of the points `a` and `b` (an input edge's ends).
  static double input_edge_ulp(const std::array<double, 3>& a, const std::array<double, 3>& b)
  {
    double mag = 0.;
    for(int i = 0; i < 3; ++i)
      mag = (std::max)({mag, std::abs(a[i]), std::abs(b[i])});
    return std::nextafter(mag, std::numeric_limits<double>::infinity()) - mag;
  }

  /// The point described above for the NLD edge of `h` on input edge `e_in`, in `q`, with its
  /// parameter `t_q` (the feet's); false if the feet are apart, outside the sub-edge, the two
  /// triangles flat, or no move up to the bound passes the tests.
  bool right_angle_point(halfedge_descriptor h, std::int32_t e_in, double t_rule, Point_3& q, double& t_q) const
  {
    const halfedge_descriptor sides[2] = {h, opposite(h, tm_)};
    if(is_border(sides[0], tm_) || is_border(sides[1], tm_))
      return false;
    const Input_edge& ie = input_edges_[e_in];
    const std::array<double, 3> a = unscaled_xyz(ie.source), b = unscaled_xyz(ie.target);
    const std::array<double, 3> d{{b[0] - a[0], b[1] - a[1], b[2] - a[2]}};
    const double d2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
    const vertex_descriptor c[2] = {target(next(sides[0], tm_), tm_), target(next(sides[1], tm_), tm_)};
    std::array<double, 3> apex[2];
    double t_foot[2];
    for(int i = 0; i < 2; ++i) {
      apex[i] = unscaled_xyz(c[i]);
      t_foot[i] = ((apex[i][0] - a[0]) * d[0] + (apex[i][1] - a[1]) * d[1] + (apex[i][2] - a[2]) * d[2]) / d2;
    }
    const double ulp = input_edge_ulp(a, b);
    const double t_a = parameter_on(source(h, tm_), e_in), t_b = parameter_on(target(h, tm_), e_in);
    if(!(std::abs(t_foot[0] - t_foot[1]) * std::sqrt(d2) <= right_angle_feet_ulps * ulp))
      return false;
    const double t = 0.5 * (t_foot[0] + t_foot[1]);
    if(!(t > (std::min)(t_a, t_b) && t < (std::max)(t_a, t_b)))
      return false;
    // the largest move: a tiny part of the shorter half and of the apexes' distances to the edge
    // (far from the origin, or next to a needle, an ulp can be a large part of them: nothing moves)
    double largest_move = right_angle_relative_move * (std::min)(std::abs(t - t_a), std::abs(t_b - t)) * std::sqrt(d2);
    const std::array<double, 3> m = nearest_double_point_on_segment(a, b, t);
    // w: away from both apexes, across the edge (minus the sum of their unit directions from m,
    // without their parts along the edge)
    std::array<double, 3> w{{0., 0., 0.}};
    for(int k = 0; k < 2; ++k) {
      std::array<double, 3> u{{apex[k][0] - m[0], apex[k][1] - m[1], apex[k][2] - m[2]}};
      const double along = (u[0] * d[0] + u[1] * d[1] + u[2] * d[2]) / d2;
      for(int i = 0; i < 3; ++i)
        u[i] -= along * d[i];
      const double norm = std::hypot(u[0], u[1], u[2]);
      if(!(norm > 0.))
        return false;
      largest_move = (std::min)(largest_move, right_angle_relative_move * norm);
      for(int i = 0; i < 3; ++i)
        w[i] -= u[i] / norm;
    }
    const double w_norm = std::hypot(w[0], w[1], w[2]);
    if(!(w_norm > 1e-3))
      return false; // (nearly) flat: no direction leaves both angles acute
    const auto cot = traits_.cotangent_sign_3_object();
    const auto cot_sum = traits_.cotangent_sum_sign_3_object();
    const auto collinear = traits_.collinear_3_object();
    const Point_3& pa = get(vpm_, source(h, tm_));
    const Point_3& pb = get(vpm_, target(h, tm_));
    const Point_3& pc = get(vpm_, c[0]);
    const Point_3& pd = get(vpm_, c[1]);
    const int rule_count = nld_after_split_at(h, split_point(ie, t_rule));
    for(int j = 0; j <= right_angle_doublings; ++j) {
      if(std::ldexp(ulp, j) > largest_move)
        break;
      const double step = std::ldexp(ulp, j) / w_norm;
      const Point_3 p(m[0] + step * w[0], m[1] + step * w[1], m[2] + step * w[2]);
      bool ok = true;
      for(const Point_3* x : {&pc, &pd})
        ok = ok && !collinear(pa, p, *x) && !collinear(p, pb, *x) && cot(pa, *x, p) != CGAL::NEGATIVE &&
             cot(pb, *x, p) != CGAL::NEGATIVE;
      ok = ok && cot_sum(pa, p, pc, pd) != CGAL::NEGATIVE && cot_sum(p, pb, pc, pd) != CGAL::NEGATIVE;
      if(ok && nld_after_split_at(h, p, rule_count + 1) <= rule_count) {
        q = p;
        t_q = t;
        return true;
      }
    }
    return false;
  }

  /// The input edge that the NLD edge of `h` lies on; throws if there is none (an NLD edge made by
  /// a flip or a spoke, inside a planar region, that cannot be flipped).
  std::int32_t input_edge_of(halfedge_descriptor h) const
  {
    const std::int32_t e_in = get(edge_data_, edge(h, tm_)).input_edge;
    if(e_in < 0) {
      if(near_planar() && region_merged_[std::size_t(get(region_, face(h, tm_)))])
        throw Near_planar_region_stuck{get(region_, face(h, tm_))};
      throw_unsplittable_edge_in_planar_region(h);
    }
    return e_in;
  }

  /// The split parameter of the rule (choose_split()), replaced, for the bounded rules past the
  /// guard, by the nearest candidate of C_e inside the sub-edge, or by Dyer's rule when none is left.
  Split_decision split_parameter(halfedge_descriptor h, std::int32_t e_in)
  {
    Split_decision decision = choose_split(h, e_in);
    Input_edge& ie = input_edges_[e_in];
    if(!is_bounded_rule() || decision.on_pool)
      return decision;
    if(ie.off_pool_splits >= maximum_off_pool_splits) {
      const double t_a = parameter_on(source(h, tm_), e_in), t_b = parameter_on(target(h, tm_), e_in);
      bool inside = false;
      double t = decision.t;
      if(ie.pool.nearest((std::min)(t_a, t_b), (std::max)(t_a, t_b), (std::min)(t_a, t_b), (std::max)(t_a, t_b),
                         decision.t, t, inside)) {
        decision.t = t;
        decision.on_pool = true;
      } else {
        // No candidate left: the sub-edge lies within rho_v of an end of e or between two
        // neighbouring candidates. Dyer's rule: a power-of-two distance from an input vertex.
        ++pool_exhausted_splits_;
        const Butterfly w = unfold(h);
        const Split_profile profile{w, t_a, t_b, is_input_vertex(source(h, tm_)), is_input_vertex(target(h, tm_)),
                                    ie.length, ie.pool, ie.off_pool_splits};
        decision = Dyer_split_rule()(profile);
      }
    }
    if(!decision.on_pool)
      ++ie.off_pool_splits;
    return decision;
  }

  /// How many of the two halves and the four wings of a split of the edge of `h` at the point `p`
  /// would be NLD, by the traits' exact predicates; 100 if `p` would make a zero-area triangle.
  /// The count stops at `limit` (the caller wants to know only whether it is below). The wings of
  /// side `last_side` (0: the triangle of `h`, 1: the other one) are examined last: with an exact
  /// foot of that side's apex their angles at `p` are right, so their predicates cannot be
  /// decided on the interval approximations, and the exact evaluation they need is skipped when
  /// another edge reaches the limit first. The order does not change a count that stays below
  /// the limit.
  int nld_after_split_at(halfedge_descriptor h, const Point_3& p, int limit = 6, int last_side = 1) const
  {
    const auto cot_sum = traits_.cotangent_sum_sign_3_object();
    const auto cot = traits_.cotangent_sign_3_object();
    const auto collinear = traits_.collinear_3_object();
    const Point_3& pa = get(vpm_, source(h, tm_));
    const Point_3& pb = get(vpm_, target(h, tm_));
    const halfedge_descriptor sides[2] = {h, opposite(h, tm_)};
    const Point_3* apex[2] = {nullptr, nullptr};
    for(int i = 0; i < 2; ++i)
      if(!is_border(sides[i], tm_)) {
        apex[i] = &get(vpm_, target(next(sides[i], tm_), tm_));
        if(collinear(pa, p, *apex[i]) || collinear(p, pb, *apex[i]))
          return 100;
      }
    int n = 0;
    for(int half = 0; half < 2 && n < limit; ++half) { // the halves (a, p) and (p, b)
      const Point_3& u = half == 0 ? pa : p;
      const Point_3& v = half == 0 ? p : pb;
      const CGAL::Sign sg = (apex[0] && apex[1]) ? cot_sum(u, v, *apex[0], *apex[1])
                                                 : cot(u, v, apex[0] ? *apex[0] : *apex[1]);
      if(sg == CGAL::NEGATIVE)
        ++n;
    }
    for(const int i : {1 - last_side, last_side}) { // the wings, seen from p and from across
      if(!apex[i])
        continue;
      for(const halfedge_descriptor g : {next(sides[i], tm_), prev(sides[i], tm_)}) {
        if(n >= limit)
          return n;
        if(wing_is_nld_after_split_at(g, p))
          ++n;
      }
    }
    return n;
  }

  /// Whether the wing of halfedge `g` (an edge of a triangle at the edge to split, other than that
  /// edge) would be NLD once the split point `p` replaces that triangle's apex across `g`, by the
  /// traits' exact predicates.
  bool wing_is_nld_after_split_at(halfedge_descriptor g, const Point_3& p) const
  {
    const Point_3& u = get(vpm_, source(g, tm_));
    const Point_3& v = get(vpm_, target(g, tm_));
    const halfedge_descriptor go = opposite(g, tm_);
    const CGAL::Sign sg = is_border(go, tm_) ? traits_.cotangent_sign_3_object()(u, v, p)
                                             : traits_.cotangent_sum_sign_3_object()(u, v, p, get(vpm_, target(next(go, tm_), tm_)));
    return sg == CGAL::NEGATIVE;
  }

  /// Which wings `wing_nld_after_split_at()` looks at.
  enum class Wings { ANY, BOUNDARY, INTERIOR };

  /// The wings of side `i` (0: the triangle of `h`, 1: the other one) of a split of the edge of
  /// `h` at `p`: whether one of them of kind `which` (any, a boundary edge, an interior edge) would
  /// be NLD, by the traits' exact predicates. A boundary wing (a, c) is LD exactly when `p` lies on
  /// b's side of the foot of c (its angle at `p` is then at most pi/2), (c, b) when `p` lies on a's
  /// side of it.
  bool wing_nld_after_split_at(halfedge_descriptor h, const Point_3& p, int i, Wings which) const
  {
    const halfedge_descriptor side = i == 0 ? h : opposite(h, tm_);
    if(is_border(side, tm_))
      return false;
    for(const halfedge_descriptor g : {next(side, tm_), prev(side, tm_)}) {
      const bool boundary = is_border(opposite(g, tm_), tm_);
      if((which == Wings::ANY || boundary == (which == Wings::BOUNDARY)) && wing_is_nld_after_split_at(g, p))
        return true;
    }
    return false;
  }

  /// Exact constructions only: when the split point of the rule leaves NLD edges (exact
  /// look-ahead), the foot of an apex that is an input vertex on the input edge, constructed
  /// exactly (its parameter is a number of the kernel, not a double), if it lies strictly inside
  /// the sub-edge and leaves none of the six edges of the split NLD, or, where the rule's point
  /// leaves a boundary wing of the apex's triangle NLD, none of that triangle's wings, no interior
  /// wing of the other triangle and fewer of the six edges than the rule's point. The foot makes
  /// the angles at the new vertex in the apex's triangle right: on a cap (an apex close to the
  /// edge) it is the one point that makes both wings Delaunay, and a double parameter cannot
  /// express it. `t` is then a double approximation of the foot's parameter (for the rules and
  /// Split_vertex_origin).
  bool exact_foot(halfedge_descriptor h, std::int32_t e_in, double t_rule, Point_3& foot, double& t) const
  {
    typedef typename CGAL::Kernel_traits<Point_3>::Kernel K;
    typedef typename K::FT FT;
    const Point_3 rule_point = split_point(input_edges_[e_in], t_rule);
    if(nld_after_split_at(h, rule_point, 1) == 0)
      return false; // the rule's point leaves nothing NLD
    int rule_nld = -1; // the full count for the rule's point, made once if a side needs it
    const auto rule_point_nld = [&] {
      if(rule_nld < 0)
        rule_nld = nld_after_split_at(h, rule_point);
      return rule_nld;
    };
    const Input_edge& ie = input_edges_[e_in];
    const Point_3& A = get(vpm_, ie.source);
    const typename K::Vector_3 AB = get(vpm_, ie.target) - A;
    const FT ab2 = AB.squared_length();
    const double t_a = parameter_on(source(h, tm_), e_in), t_b = parameter_on(target(h, tm_), e_in);
    const Point_3& pa = get(vpm_, source(h, tm_));
    const Point_3& pb = get(vpm_, target(h, tm_));
    for(int i = 0; i < 2; ++i) {
      const halfedge_descriptor side = i == 0 ? h : opposite(h, tm_);
      if(is_border(side, tm_))
        continue;
      const vertex_descriptor c = target(next(side, tm_), tm_);
      if(!is_input_vertex(c)) // a foot of a foot would chain exact constructions
        continue;
      const FT tf = ((get(vpm_, c) - A) * AB) / ab2;
      const double td = CGAL::to_double(tf);
      if(!(td > (std::min)(t_a, t_b) && td < (std::max)(t_a, t_b)))
        continue;
      const Point_3 x = A + tf * AB;
      if(!CGAL::collinear_are_strictly_ordered_along_line(pa, x, pb))
        continue;
      // A foot that leaves nothing NLD; or, where the rule's point leaves a boundary wing of this
      // side NLD, one that leaves no wing of this side NLD, no interior wing of the other side NLD
      // and fewer of the six edges NLD than the rule's point. A boundary wing is LD only on one
      // side of the foot, so with two of them (a cap on the boundary) the foot is the one point of
      // the edge that leaves that side Delaunay, and no double parameter gives it. An interior
      // wing left NLD across would hand the split on to the neighbouring input edge: a foot near
      // an end of a long sub-edge makes an angle near pi there, and along a strip of thin
      // triangles each such split makes the next one (why not any better foot: the user manual,
      // section "Measurements behind the design choices").
      if(nld_after_split_at(h, x, 1, i) == 0 ||
         (wing_nld_after_split_at(h, rule_point, i, Wings::BOUNDARY) &&
          !wing_nld_after_split_at(h, x, i, Wings::ANY) && !wing_nld_after_split_at(h, x, 1 - i, Wings::INTERIOR) &&
          nld_after_split_at(h, x, 6, i) < rule_point_nld())) {
        foot = x;
        t = td;
        return true;
      }
    }
    return false;
  }

  /// The safety net: says what was done, the largest valence and the shortest edge reached, and
  /// how many input edges join nearly, not exactly, coplanar faces.
  [[noreturn]] void throw_work_limit() const
  {
    std::size_t valence = 0;
    vertex_descriptor at = *vertices(tm_).begin();
    for(const vertex_descriptor v : vertices(tm_))
      if(halfedge(v, tm_) != GT::null_halfedge() && std::size_t(degree(v, tm_)) > valence) {
        valence = std::size_t(degree(v, tm_));
        at = v;
      }
    double shortest = (std::numeric_limits<double>::max)();
    vertex_descriptor sa = at, sb = at;
    for(const edge_descriptor e : edges(tm_)) {
      const vertex_descriptor a = source(halfedge(e, tm_), tm_), b = target(halfedge(e, tm_), tm_);
      if(length(a, b) < shortest) {
        shortest = length(a, b);
        sa = a;
        sb = b;
      }
    }
    std::size_t nearly_flat = 0; // input edges, dihedral angle within 0.01 degree of flat, not exactly
    const auto within = traits_.normals_within_angle_3_object(std::cos(0.01 * 3.14159265358979323846 / 180.));
    for(const Input_edge& ie : input_edges_) {
      const auto found = halfedge(ie.source, ie.target, tm_);
      if(!found.second || is_border_edge(found.first, tm_))
        continue; // split since, or on the boundary
      const halfedge_descriptor h = found.first;
      const Point_3 &p = get(vpm_, source(h, tm_)), &q = get(vpm_, target(h, tm_)),
                    &r = get(vpm_, target(next(h, tm_), tm_)), &t = get(vpm_, target(next(opposite(h, tm_), tm_), tm_));
      if(!is_input_vertex(target(next(h, tm_), tm_)) || !is_input_vertex(target(next(opposite(h, tm_), tm_), tm_)))
        continue;
      if(within(p, q, r, q, p, t) && !traits_.coplanar_3_object()(p, q, r, t))
        ++nearly_flat;
    }
    std::ostringstream os;
    os << "Delaunay_mesh: the refinement reached its safety net (" << work_limit_
       << " edges examined: 2^22 + 2^11 per input edge) after " << stats_.splits << " splits and " << stats_.flips
       << " flips, without an end in sight: the splits cascade. The largest valence is " << valence << " "
       << near(at, at) << ", the shortest edge " << length_in_ulps(shortest, sa, sb) << " " << near(sa, sb) << ".";
    if(stores_rounded_points())
      os << " The split points are rounded to doubles" << rounding_note()
         << ": near caps and needles the points that would end the cascade may not be representable.";
    if(nearly_flat > 0)
      os << " " << nearly_flat << " input edges join faces within 0.01 degree of coplanar but not exactly coplanar "
         << "(cosine_of_maximum_angle lets such edges be flipped).";
    os << " A cap set with maximum_number_of_splits replaces this bound.";
    throw Work_limit_reached(os.str(), work_limit_);
  }

  /// An NLD edge made by a flip or a spoke lies inside a planar region, where it is flippable
  /// unless its flip would duplicate an edge or its quadrilateral is not strictly convex; it lies
  /// on no input edge, so it cannot be split either. Says why it got there.
  [[noreturn]] void throw_unsplittable_edge_in_planar_region(halfedge_descriptor h) const
  {
    const vertex_descriptor p = source(h, tm_), q = target(h, tm_);
    const bool border = is_border_edge(h, tm_);
    const vertex_descriptor r = target(next(h, tm_), tm_);
    const vertex_descriptor s = border ? r : target(next(opposite(h, tm_), tm_), tm_);
    const bool duplicate = !border && (r == s || halfedge(r, s, tm_).second);
    // The shortest edge of the quadrilateral: how far the splits around it have gone.
    double shortest = length(p, q);
    vertex_descriptor sa = p, sb = q;
    for(const auto& pair : {std::make_pair(p, r), std::make_pair(r, q), std::make_pair(q, s), std::make_pair(s, p)})
      if(pair.first != pair.second && length(pair.first, pair.second) < shortest) {
        shortest = length(pair.first, pair.second);
        sa = pair.first;
        sb = pair.second;
      }
    const std::string why = duplicate ? "its flip would duplicate the edge that already joins its two opposite vertices"
                                      : "its quadrilateral is not strictly convex";
    if(stores_rounded_points())
      throw Precision_limit_reached(
          "Delaunay_mesh: the rounding of split points to doubles reached its limit " + near(p, q) +
          ": an NLD edge inside a planar region can be neither flipped (" + why +
          ": rounded split points are off the input edges by up to a few ulps, and there this bends the region) nor "
          "split (it lies on no input edge). The splits there have come down to edges of " +
          length_in_ulps(shortest, sa, sb) + rounding_note() +
          ". An exact-constructions kernel has no such limit, but its splits need not end on such inputs either: "
          "bound them with maximum_number_of_splits");
    if(duplicate) // exact points: the region really meets itself at r and s
      throw std::runtime_error("Delaunay_mesh: an NLD edge inside a planar region " + near(p, q) +
                               " cannot be flipped: its flip would duplicate the edge that already joins its two "
                               "opposite vertices, so the coplanar faces there overlap or touch each other (the "
                               "surface is not embedded)");
    CGAL_error_msg("a non-flippable NLD edge with exact points does not lie on an input edge");
  }

  /// The message when no double parameter is left strictly inside the sub-edge (a, b) of input
  /// edge `e_in`: the rule asks for points ever closer to one point of the edge.
  [[noreturn]] void throw_no_parameter_left(vertex_descriptor a, vertex_descriptor b, std::int32_t e_in) const
  {
    const Input_edge& ie = input_edges_[e_in];
    std::size_t on_edge = 0;
    for(const vertex_descriptor v : vertices(tm_))
      if(get(vertex_data_, v).input_edge == e_in)
        ++on_edge;
    std::ostringstream os;
    os << "Delaunay_mesh: no double parameter is left strictly inside a sub-edge to split " << near(a, b)
       << ": the sub-edge spans the parameters [" << std::setprecision(17) << parameter_on(a, e_in) << ", "
       << parameter_on(b, e_in) << "] (consecutive doubles) of an input edge of length " << std::setprecision(3)
       << length(ie.source, ie.target) << ", and is " << length_in_ulps(length(a, b), a, b) << " long, after " << on_edge
       << " splits on that input edge. ";
    if(on_edge >= 8)
      os << "The splits cascade towards one point of this edge (each asks for a point closer to it than the "
            "last), which a double parameter cannot follow further";
    else
      os << "The split point needed is closer to an end of the edge than a double parameter can express: the "
            "lengths of the edges around it differ from this edge's by more than 2^-53";
    throw Precision_limit_reached(os.str());
  }

  /// Line 6: splits the edge of `h` (with a face) at parameter `t` of its input edge `e_in` (at
  /// `*exact_point` if given), then restores the local Delaunay property by flips inside the
  /// planar regions and queues what flips cannot fix.
  void insert_vertex(halfedge_descriptor h, std::int32_t e_in, double t, const Point_3* exact_point = nullptr,
                     bool right_angle = false)
  {
    check_split_limits(h, e_in, t);
    const Input_edge& ie = input_edges_[e_in];
    const Point_3 p = exact_point ? *exact_point : split_point(ie, t);
    check_split_point(h, p);
    if(log_ != nullptr) {
      Operation op;
      op.split = true;
      op.a = source(h, tm_);
      op.b = target(h, tm_);
      op.e_in = e_in;
      op.t = t;
      op.p = p;
      op.right_angle = right_angle;
      log_->push_back(op);
    }
    const vertex_descriptor s = split_edge(h, e_in, t, p);
    if(right_angle)
      mark_right_angle(s);
    push_new_nld_edges(s);
    flip_region();
    if(has_corners_)
      check_corners_after_split(s, ie, t);
  }

  /// The split vertex `s` was moved off its edge to keep right angles (right_angle_point()).
  void mark_right_angle(vertex_descriptor s)
  {
    Vertex_data vd = get(vertex_data_, s);
    vd.right_angle = true;
    put(vertex_data_, s, vd);
    ++stats_.right_angle_splits;
  }

  /// Throws when the split cap or the cascade bound is reached, or when `t` is not strictly inside
  /// the sub-edge of `h` on input edge `e_in` (no double parameter left there).
  void check_split_limits(halfedge_descriptor h, std::int32_t e_in, double t) const
  {
    if(stats_.splits >= options_.maximum_number_of_splits)
      throw Split_limit_exceeded(options_.maximum_number_of_splits);
    if(stats_.splits >= cascade_limit_)
      throw Cascade_detected();
    const double t_a = parameter_on(source(h, tm_), e_in), t_b = parameter_on(target(h, tm_), e_in);
    if(!(t > (std::min)(t_a, t_b) && t < (std::max)(t_a, t_b)))
      throw_no_parameter_left(source(h, tm_), target(h, tm_), e_in);
  }

  /// With an inexact kernel a sub-edge can become too short for its rounded split point `p` to give
  /// two proper triangles; stops with a clear error rather than create a zero-area face.
  void check_split_point(halfedge_descriptor h, const Point_3& p) const
  {
    const auto collinear = traits_.collinear_3_object();
    const Point_3& pa = get(vpm_, source(h, tm_));
    const Point_3& pb = get(vpm_, target(h, tm_));
    for(const halfedge_descriptor side : {h, opposite(h, tm_)}) {
      if(is_border(side, tm_))
        continue;
      const Point_3& apex = get(vpm_, target(next(side, tm_), tm_));
      if(collinear(pa, p, apex) || collinear(p, pb, apex)) {
        // Only a rounded point can be collinear with an apex off the edge's line.
        const vertex_descriptor va = source(h, tm_), vb = target(h, tm_), vc = target(next(side, tm_), tm_);
        const std::array<double, 3> A = unscaled_xyz(va), B = unscaled_xyz(vb), C = unscaled_xyz(vc);
        const double ux = B[0] - A[0], uy = B[1] - A[1], uz = B[2] - A[2];
        const double vx = C[0] - A[0], vy = C[1] - A[1], vz = C[2] - A[2];
        const double height = std::hypot(uy * vz - uz * vy, uz * vx - ux * vz, ux * vy - uy * vx) / length(va, vb);
        throw Precision_limit_reached(
            "Delaunay_mesh: the rounding of split points to doubles reached its limit " + near(va, vb) +
            ": the split point of an edge of length " + length_in_ulps(length(va, vb), va, vb) +
            ", rounded to doubles, is collinear with the apex of a triangle whose height over that edge is " +
            length_in_ulps(height, va, vb) + rounding_note() +
            ": it would make a zero-area triangle. An exact-constructions kernel stores the exact point instead, and "
            "can split at the exact foot of an apex, which no double parameter expresses (a single cap triangle takes "
            "one split then)");
      }
    }
  }

  /// The split itself, at `p` (parameter `t` of input edge `e_in`), in the undo journal, with the
  /// bookkeeping of the new faces, edges and vertex; tells the visitor. Returns the new vertex.
  vertex_descriptor split_edge(halfedge_descriptor h, std::int32_t e_in, double t, const Point_3& p)
  {
    const Input_edge& ie = input_edges_[e_in];
    const bool on_boundary = is_border_edge(h, tm_);
    const vertex_descriptor s = journal_.split_edge(
        h, p, tm_, vpm_,
        [this](face_descriptor f_new, face_descriptor f_old) { put(region_, f_new, get(region_, f_old)); },
        [this](edge_descriptor e_new, const edge_descriptor* e_old) {
          Edge_data d;
          d.input_edge = e_old ? get(edge_data_, *e_old).input_edge : -1;
          put(edge_data_, e_new, d);
        });
    const Split_vertex_origin<vertex_descriptor> origin =
        record_split_vertex(s, e_in, ie.source, ie.target, t, vertex_data_, origin_map_);
    ++stats_.splits;
    if(on_boundary)
      ++stats_.boundary_splits;
    visitor_.on_split(s, origin);
    return s;
  }

  /// Every edge of the triangles around the new vertex `s` has new opposite angles: each NLD one
  /// goes to the flip list or to S (examine()).
  void push_new_nld_edges(vertex_descriptor s)
  {
    for(const halfedge_descriptor g : CGAL::halfedges_around_target(s, tm_)) {
      examine(edge(g, tm_));
      if(!is_border(g, tm_))
        examine(edge(prev(g, tm_), tm_));
    }
  }

  /// Rounded split points only. Let v be a boundary vertex whose angle theta (the sum of its input
  /// faces' angles) is below pi/2, and T_1..T_k the triangles around v in a Delaunay mesh, from one
  /// boundary edge of v to the other. The two boundary edges of v need opposite angles <= pi/2, each
  /// edge from v inside needs its two opposite angles to sum to <= pi; the far angles of the T_i sum
  /// to k pi - theta, so each of these k + 1 inequalities holds within theta of equality: the angles
  /// at v's neighbours are within theta of pi/2, and their distances from v agree within about
  /// w = r theta^2, r the distance of a neighbour (each angle moves by d / (r theta) when a
  /// neighbour moves by d along its edge). A split point is stored off its exact place by up to the
  /// rounding bound of its construction; when w is below that bound, the neighbours of v meet the
  /// window only by coincidence (odds about w / bound for each rounded point tried), and every
  /// change of the triangles around v puts a new rounded point next to it. So once a split has put
  /// the rounded point `s` next to such a corner, on one of its boundary edges (where it stays for
  /// good), and an edge at the corner is still NLD (after the flips), this stops with Precision_limit_reached instead of letting the splits cascade (what
  /// a single rotated cap triangle did before: the user manual, section "Termination"). With exact points (an
  /// exact-constructions kernel) the exact foot of an apex meets the window: a cap takes one split.
  void check_corners_after_split(vertex_descriptor s, const Input_edge& ie, double t) const
  {
    for(const halfedge_descriptor g : CGAL::halfedges_around_target(s, tm_)) {
      // only along a boundary edge of the corner: s then stays next to v for good (a boundary
      // edge is never flipped), so every Delaunay mesh from here on has a rounded neighbour of v
      // within |vs|
      if(!is_border_edge(g, tm_))
        continue;
      const vertex_descriptor v = source(g, tm_);
      const double theta = get(corner_angle_, v);
      if(!(theta > 0.))
        continue;
      const double r = length(v, s);
      const double window = r * theta * theta;
      const Split_point_deviation rounding(unscaled_xyz(s), unscaled_xyz(ie.source), unscaled_xyz(ie.target), t,
                                           options_.round_split_points);
      if(!(window < rounding.bound))
        continue;
      for(const halfedge_descriptor h : CGAL::halfedges_around_target(v, tm_))
        if(delaunay_sign(face_halfedge(edge(h, tm_), tm_), tm_, vpm_, traits_) == CGAL::NEGATIVE)
          throw_sharp_corner(v, s, theta, window, rounding.bound);
    }
  }

  [[noreturn]] void throw_sharp_corner(vertex_descriptor v, vertex_descriptor s, double theta, double window,
                                       double bound) const
  {
    std::ostringstream os;
    os.precision(2);
    os << "Delaunay_mesh: the rounding of split points to doubles cannot make a Delaunay mesh at the boundary corner "
       << near(v, v) << ", whose angle is " << theta
       << " rad: in a Delaunay mesh the edges at such a corner need opposite angles within that angle of 90 degrees, "
          "so the distances of its neighbours from it must agree within about r theta^2 = "
       << length_in_ulps(window, v, s) << " (r = " << length(v, s)
       << " for the vertex just inserted next to it), less than the rounding of a split point there, up to "
       << length_in_ulps(bound, v, s) << rounding_note()
       << ". That split left an edge at the corner NLD, and every further try would need a rounded point to land in "
          "that window by coincidence, so the refinement stops instead of cascading. ";
    if(exact_constructions)
      os << "Without round_split_points, the kernel keeps the exact split points and can split at the exact foot of "
            "an apex, which ends there (one split for a single cap triangle); those points are not doubles, so they "
            "cannot be written to a file of doubles as they are";
    else
      os << "An exact-constructions kernel (Epeck) keeps the exact split points and can split at the exact foot of "
            "an apex, which ends there (one split for a single cap triangle)";
    throw Precision_limit_reached(os.str());
  }

  TriangleMesh& tm_;
  VertexPointMap vpm_;
  Traits traits_;
  Visitor visitor_;
  OriginMap origin_map_;
  Refinement_options options_;
  Vertex_data_map vertex_data_;
  Edge_data_map edge_data_;
  Face_int_map region_;
  /// With rounded split points, at an input vertex on the boundary whose angle (the sum of its
  /// input faces' angles) is below pi/2: that angle; 0 elsewhere (check_corners_after_split()).
  Vertex_double_map corner_angle_;

  double scale_ = 1.; // a power of two, see xyz()
  bool has_corners_ = false; // a boundary corner below pi/2 and rounded split points (check_corners_after_split())
  std::size_t cascade_limit_ = (std::numeric_limits<std::size_t>::max)(); // see Cascade_detected
  std::size_t pool_exhausted_splits_ = 0; // splits past the guard with no candidate left in the sub-edge
  Undo_journal<TriangleMesh> journal_;
  std::vector<Input_edge> input_edges_;
  std::vector<std::array<vertex_descriptor, 3> > region_reference_; // an input face of each region
  // near-planar regions: more than one exact region in it, a flip moved the surface in it, its
  // thickness and unit normal, the names of its exact regions; the exact regions excluded
  std::vector<bool> region_merged_, region_moved_;
  std::vector<double> region_thickness_;
  std::vector<std::array<double, 3> > region_normal_;
  std::vector<std::vector<std::array<double, 9> > > merged_region_keys_;
  std::set<std::array<double, 9> > excluded_region_keys_;
  int near_planar_retries_ = 0;
  std::size_t examined_ = 0, work_limit_ = 0; // edges examined, and the safety net
  std::deque<edge_descriptor> work_; // S
  std::vector<std::pair<double, edge_descriptor> > priority_work_; // S as a heap, for Processing_order::PRIORITY
  std::vector<Operation>* log_ = nullptr; // record_operations()
  Input_edges* input_cache_ = nullptr;    // share_input_edges()
  std::vector<edge_descriptor> flips_;
  Refinement_statistics stats_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_REFINEMENT_H
