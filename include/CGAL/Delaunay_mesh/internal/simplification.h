// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The driver of Liu, Xu, Fan, He 2015, Algorithm 3 (Delaunay mesh simplification), with type-I
// removals (Definition 5):
//
//   1  each vertex v gets (e_v, Q_v, eps_v): Q_v its Garland-Heckbert quadric, e_v the collapse
//      v -> v' of least error eps_v = v'^T (Q_v + Q_v') v' among those that keep the mesh Delaunay
//   2  a priority queue of the vertices keyed on eps_v
//   3  while |V| > N_v: take the top vertex, re-check its collapse (exactly), contract e_v,
//      Q_v' += Q_v, and update v' and its 1-ring
//
// A vertex is type I when some collapse alone keeps the mesh Delaunay (error v'^T (Q_v + Q_v') v');
// otherwise type II when a collapse followed by flips inside the hole does (Definition 6; error
// plus (lambda_v + lambda_v') d_H^2, eq. 3), lambda_v counting the faces merged into v.
// Every collapse is verified by exact predicates just before it is made, so each intermediate mesh
// is a Delaunay mesh, with no more folded edges than the input (removability.h).
//
// When the queue runs dry above the target, the caps on the candidates tested per vertex (moved
// targets, type-II edges) are lifted, type II may flip beyond the hole or start from ears, and
// every vertex is evaluated again; whenever it runs dry again, the vertices around the triangles
// changed since. Only when that finds nothing does it end with NO_REMOVABLE_VERTEX (loop()).
//
// Work is not repeated where nothing it depends on changed (the user manual, "Work that is not
// repeated"): the candidates of an edge whose two vertices kept their records (versions), the
// exact test that made a candidate fail (Type_I_failure), made again alone first, and the check of
// an exact entry before its removal, skipped when no triangle around its edge changed since.
//
// Placement::OPTIMAL widens the type-I candidates of each edge (v, v') to the quadric optimum of
// Q_v + Q_v' (when well conditioned), the midpoint of that optimum and v' (a second point, for
// where the optimum fails the Delaunay tests) and the best point of the segment, besides v'
// itself; they are tried in the order of their quadric error, each with the exact tests on the
// double coordinates that would be stored. Type II stays a half-edge collapse.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SIMPLIFICATION_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SIMPLIFICATION_H

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>
#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>
#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>
#include <CGAL/Delaunay_mesh/internal/quadrics.h>
#include <CGAL/Delaunay_mesh/internal/removability.h>
#include <CGAL/Delaunay_mesh/internal/validation.h>
#include <CGAL/Delaunay_mesh/internal/vertex_queue.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/simplification_visitor.h>

#include <CGAL/Real_timer.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>
#include <boost/property_map/function_property_map.hpp>

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

namespace internal {

template <class TriangleMesh, class VertexPointMap, class Traits, class VertexConstrainedMap, class EdgeConstrainedMap,
          class Visitor>
class Delaunay_simplification
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point;
  typedef std::array<double, 3> Xyz;
  typedef Type_I_failure<vertex_descriptor> Failure;

  // A type-I target of a collapse: the kept vertex stays (kind 0), or moves to `pos`: the best
  // point of the edge (kind 1), the quadric optimum (kind 2) or the midpoint of the optimum and
  // the kept vertex's point (kind 3).
  // (Compact: a vertex keeps one per target of each of its edges. Ids fit 32 bits, as in the
  // queue.)
  struct Candidate
  {
    double error;
    Xyz pos;
    halfedge_descriptor g;
    std::uint32_t w_id;       // the id of the kept vertex w = target(g), and its record's
    std::uint32_t w_version;  // version then (see Vertex_record::version)
    // why its last test failed (Type_I_failure, with ids for the vertices), kept with it by
    // type_I_candidates(): a test that failed on one side or spoke that is still there is first
    // made again alone (type_I_collapse_fails_again())
    std::array<std::uint32_t, 3> failure_ids;
    std::int32_t order;       // its place in type_I_candidates()' list: the last tie-break
    std::int8_t kind;
    std::int8_t failure;
    bool failure_center_is_v, failure_other_center_is_v;
    bool tested;              // by evaluate(), since the last bound()

    Candidate(double e, halfedge_descriptor h, int k, const Xyz& p, std::size_t o, std::size_t w, std::uint32_t wv)
      : error(e), pos(p), g(h), w_id(std::uint32_t(w)), w_version(wv), failure_ids{{0, 0, 0}}, order(std::int32_t(o)),
        kind(std::int8_t(k)), failure(std::int8_t(Failure::NONE)), failure_center_is_v(false),
        failure_other_center_is_v(false), tested(false)
    {}
  };
  /// Whether `b` is tested before `a`: least error first, on ties the half-edge collapse (kind 0),
  /// then the order of type_I_candidates(). A total order, so the sequence of tests does not
  /// depend on how the candidates are kept.
  static inline bool is_tested_after(const Candidate& a, const Candidate& b)
  {
    if(a.error != b.error)
      return b.error < a.error;
    if(a.kind != b.kind)
      return b.kind < a.kind;
    return b.order < a.order;
  }

  struct Vertex_record // the quadruple (e_v, Q_v, eps_v) of the paper, plus bookkeeping
  {
    Quadric Q;
    halfedge_descriptor e;     // e_v, from v to v'
    double eps = std::numeric_limits<double>::infinity();
    bool fixed = false;        // constrained by the user
    std::size_t input_index = 0; // the input vertex this descriptor stands for (see Removal)
    double lambda = 0.;        // lambda_v: faces merged into v
    Removal_type type = Removal_type::TYPE_I; // of the removal e_v
    bool moved = false;        // type I: the kept vertex moves to pos
    Xyz pos{{0., 0., 0.}};
    bool exact = false;        // eps is the error of e_v (true) or only a lower bound of it (false)
    std::size_t exact_at = 0;  // when exact: the number of removals made when e_v was tested (`removals_`)
    std::vector<std::array<vertex_descriptor, 2> > flips; // type II: diagonals to flip after the collapse
    // evaluate()'s progress through the sorted candidates (reset by restart())
    std::vector<Candidate> candidates; // of the last bound(), sorted by evaluate()
    std::size_t next = 0;          // candidates tested (Candidate::tested)
    std::size_t moved_tests = 0;   // moved candidates tested
    std::size_t half_edges_tried = 0; // half-edge candidates that failed type I (type II is for them)
    // of those, the ones whose type-II test is still to make (deferred, evaluate()), with their errors
    std::array<std::pair<halfedge_descriptor, double>, 2> ii_sources;
    std::uint8_t ii_sources_size = 0, ii_tested = 0; // in `ii_sources`, and of them tested
    // What the candidates of v derive from: Q_v, the point of v and whether v is fixed, Q_w and
    // the point of each neighbour w, and (where the mesh has lines) the lines around them; the
    // version changes with the first three (a collapse that keeps the vertex), and `candidates`
    // were made at `candidates_version`.
    std::uint32_t candidates_version = 0; // (the version itself is in `versions_`, by id)
    double ii_eps = std::numeric_limits<double>::infinity(); // the type-II collapse found: error,
    halfedge_descriptor ii_e;                                 // edge (flips in `flips`),
    std::size_t ii_at = 0;                                    // and when it was tested (`removals_`)
  };
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<std::size_t> >::type Id_map;

public:
  Delaunay_simplification(TriangleMesh& tm, VertexPointMap vpm, const Traits& traits, VertexConstrainedMap vcm,
                          EdgeConstrainedMap ecm, Visitor visitor, Placement placement = Placement::HALF_EDGE)
    : tm_(tm), vpm_(vpm), traits_(traits), vcm_(vcm), ecm_(ecm), visitor_(visitor),
      id_(get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm)), placement_(placement)
  {}

  /// Algorithm 3 (the steps at the top of this file). `levels`: vertex counts, in decreasing
  /// order, at which `visitor.on_level()` is called.
  Simplification_statistics run(std::size_t target_vertices, double maximum_error, std::vector<std::size_t> levels)
  {
    CGAL::Real_timer timer;
    timer.start();
    initialize(); // line 1: Q_v (and lambda_v) of every vertex
    collect();    // lines 1-2: a lower bound of eps_v of every vertex, in the queue
    levels_ = std::move(levels);
    report_levels();
    loop(target_vertices, maximum_error); // line 3
    stats_.output_vertices = live_;
    stats_.seconds = timer.time();
    return stats_;
  }

private:
  Vertex_record& record(vertex_descriptor v) { return records_[get(id_, v)]; }
  const Vertex_record& record(vertex_descriptor v) const { return records_[get(id_, v)]; }

  std::array<double, 3> xyz(vertex_descriptor v) const { return double_coordinates(get(vpm_, v)); }

  /// The records of the vertices: constraints, names, Garland-Heckbert quadrics Q_v and lambda_v.
  void initialize()
  {
    stats_ = Simplification_statistics();
    exhaustive_ = false;
    touched_.clear();
    stats_.input_vertices = number_of_vertices_with_faces(tm_);
    live_ = stats_.input_vertices;
    std::size_t n = 0;
    for(const vertex_descriptor v : vertices(tm_))
      put(id_, v, n++);
    records_.assign(n, Vertex_record());
    dead_.assign(n, false);
    changed_at_.assign(n, 0);
    versions_.assign(n, 0);
    removals_ = 0;
    by_id_.assign(n, vertex_descriptor());
    for(const vertex_descriptor v : vertices(tm_)) {
      record(v).fixed = get(vcm_, v);
      record(v).input_index = get(id_, v);
      by_id_[get(id_, v)] = v;
    }
    lines_ = false;
    for(const halfedge_descriptor h : halfedges(tm_))
      if(is_border(h, tm_) || get(ecm_, edge(h, tm_))) {
        lines_ = true;
        break;
      }
    for(const face_descriptor f : faces(tm_)) {
      const halfedge_descriptor h = halfedge(f, tm_);
      const vertex_descriptor a = source(h, tm_), b = target(h, tm_), c = target(next(h, tm_), tm_);
      const Quadric Q = Quadric::of_triangle(xyz(a), xyz(b), xyz(c));
      for(const vertex_descriptor v : {a, b, c}) {
        record(v).Q += Q;
        record(v).lambda += 1.;
      }
      // boundary edges: the plane through the edge perpendicular to the face, for both ends
      for(const halfedge_descriptor g : CGAL::halfedges_around_face(h, tm_)) {
        if(!is_border(opposite(g, tm_), tm_))
          continue;
        const vertex_descriptor p = source(g, tm_), q = target(g, tm_), r = target(next(g, tm_), tm_);
        const Quadric B = Quadric::of_boundary_edge(xyz(p), xyz(q), xyz(r), boundary_plane_weight);
        record(p).Q += B;
        record(q).Q += B;
      }
    }
  }

  /// Lazy evaluation: a vertex enters the queue with a lower bound of its error (the least
  /// quadric error of its candidates, without the removability test). At the top, its candidates
  /// are tested in the order of their error only as long as that error is at most the next key
  /// of the queue; then it is queued again with the error of its first untested candidate, a
  /// tighter lower bound (evaluate()). An exact entry at the top is a true minimum, so the
  /// removals come in the same order as with eager evaluation (up to ties), but a candidate is
  /// tested only when no other vertex can come before it.
  void collect()
  {
    queue_ = Vertex_queue(records_.size());
    for(const vertex_descriptor v : vertices(tm_)) {
      if(halfedge(v, tm_) == GT::null_halfedge())
        continue;
      bound(v);
      if(record(v).eps < std::numeric_limits<double>::infinity())
        push(v);
    }
  }

  /// Line 3: while more than `target_vertices` are left, the vertex of least error eps_v is
  /// removed if its collapse e_v, checked again exactly, still keeps the mesh Delaunay; a vertex
  /// whose entry is only a lower bound is evaluated further and queued again.
  void loop(std::size_t target_vertices, double maximum_error)
  {
    stats_.stop = Simplification_stop::TARGET_REACHED;
    while(live_ > target_vertices) {
      if(queue_.empty()) {
        // Stuck with the caps of evaluate() (a few moved targets, type II on two edges): test
        // every candidate of every vertex once more, without them, and go on from there with
        // none. A removal re-evaluates only the stars it changed, not the vertices next to them
        // whose tests look across a changed edge: so whenever the queue runs dry after removals,
        // those vertices are evaluated again. Only when that finds no removal is none removable.
        if(!exhaustive_) {
          exhaustive_ = true;
          touched_.clear();
          collect();
        } else {
          bound_around_touched();
        }
        if(!queue_.empty())
          continue;
        stats_.stop = Simplification_stop::NO_REMOVABLE_VERTEX;
        break;
      }
      const vertex_descriptor v = by_id_[queue_.top()];
      if(record(v).eps > maximum_error) {
        stats_.stop = Simplification_stop::ERROR_BOUND;
        break;
      }
      queue_.pop();
      const double limit = queue_.empty() ? std::numeric_limits<double>::infinity() : queue_.top_key();
      if(!record(v).exact) {
        evaluate(v, limit);
        requeue(v);
        continue;
      }
      if(!is_unchanged_since_evaluated(v) && !is_still_valid(v)) {
        bound(v); // its candidates again, from the start
        evaluate(v, limit);
        requeue(v);
        continue;
      }
      const vertex_descriptor w = target(record(v).e, tm_);
      std::vector<vertex_descriptor> old_ring;
      for(const vertex_descriptor u : CGAL::vertices_around_target(v, tm_))
        old_ring.push_back(u);
      const vertex_descriptor kept = collapse(v, w);
      update_ring(kept, w, old_ring);
    }
  }

  void push(vertex_descriptor v) { queue_.push(get(id_, v), record(v).eps); }

  /// Whether no removal since e_v was found changed a triangle that its test looks at: every
  /// triangle of the stars of v and w and every one across a side of them has a corner in
  /// {v, w} and their rings, and a removal marks (`changed_at_`) every corner of a triangle it
  /// removes or makes, and the vertex it moves. Then e_v is still valid (the same exact tests on
  /// the same points), and is_still_valid() need not run. Once stuck, a type-II test may look
  /// beyond the rings (flips beyond the hole): then only if no removal came at all.
  bool is_unchanged_since_evaluated(vertex_descriptor v) const
  {
    const Vertex_record& r = record(v);
    const std::size_t t = r.exact_at;
    if(t == removals_)
      return true;
    if(exhaustive_)
      return false;
    const vertex_descriptor w = target(r.e, tm_);
    if(changed_at_[get(id_, v)] > t || changed_at_[get(id_, w)] > t)
      return false;
    for(const vertex_descriptor c : {v, w})
      for(const vertex_descriptor u : CGAL::vertices_around_target(c, tm_))
        if(changed_at_[get(id_, u)] > t)
          return false;
    return true;
  }

  /// Back in the queue if it has a removal left.
  void requeue(vertex_descriptor v)
  {
    if(record(v).eps < std::numeric_limits<double>::infinity())
      push(v);
  }

  /// e_v was valid when it was computed; neighbours may have changed since: checks it again (for a
  /// type-II removal, with its flips computed again in the record).
  bool is_still_valid(vertex_descriptor v)
  {
    Vertex_record& r = record(v);
    double d2 = 0.;
    const Point new_point = r.moved ? Point(r.pos[0], r.pos[1], r.pos[2]) : Point();
    return (r.type == Removal_type::TYPE_I)
               ? is_type_I_collapse(r.e, tm_, vpm_, traits_, is_fixed(), is_feature(), r.moved ? &new_point : nullptr)
               : is_type_II_collapse(r.e, tm_, vpm_, traits_, is_fixed(), is_feature(), r.flips, d2,
                                     max_absorbed(), retriangulate());
  }

  /// Contracts e_v = (v, w): w (or the vertex standing for it) takes Q_v + Q_w, lambda_v + lambda_w
  /// and its new point; a type-II removal then flips its diagonals in the hole. Tells the visitor,
  /// and returns the kept vertex.
  vertex_descriptor collapse(vertex_descriptor v, vertex_descriptor w)
  {
    Vertex_record& r = record(v);
    const halfedge_descriptor g = r.e;
    const std::size_t id_v = get(id_, v), id_w = get(id_, w);
    const Point pw = r.moved ? Point(r.pos[0], r.pos[1], r.pos[2]) : Point(get(vpm_, w));
    const Quadric Q = r.Q + record(w).Q;
    const bool w_fixed = record(w).fixed;
    const double lambda = r.lambda + record(w).lambda;
    Removal removal;
    removal.removed = r.input_index;
    removal.kept = record(w).input_index;
    removal.type = r.type;
    removal.error = r.eps;
    removal.moved = r.moved;
    if(r.moved)
      removal.point = r.pos;
    const std::vector<std::array<vertex_descriptor, 2> > flips =
        (r.type == Removal_type::TYPE_II) ? r.flips : std::vector<std::array<vertex_descriptor, 2> >();
    stats_.final_error = r.eps;
    ++removals_; // (the number of this removal, for changed_at_)
    queue_.erase(get(id_, w));
    // Euler::collapse_edge keeps the target of halfedge(e), which may be v: then v takes w's
    // point and w's record, so the survivor is w in all but its descriptor.
    // The constrained overload keeps, of each pair of edges the collapse merges, the feature
    // one (the plain one may keep the other and lose the mark of a feature edge).
    const edge_descriptor collapsed = edge(g, tm_);
    const vertex_descriptor kept = CGAL::Euler::collapse_edge(
        collapsed, tm_, boost::make_function_property_map<edge_descriptor, bool>([&](edge_descriptor e) {
          return e != collapsed && bool(get(ecm_, e));
        }));
    put(vpm_, kept, pw);
    ++versions_[get(id_, kept)]; // new quadric, point and constraint: its candidates and its neighbours' change
    record(kept).Q = Q;
    record(kept).fixed = w_fixed;
    record(kept).input_index = removal.kept;
    record(kept).lambda = lambda;
    for(const auto& f : flips) { // type II: re-triangulate the hole (w may now be named `kept`)
      const vertex_descriptor a = (f[0] == w) ? kept : f[0], b = (f[1] == w) ? kept : f[1];
      const auto hb = halfedge(a, b, tm_);
      CGAL_assertion(hb.second);
      // the four corners of the flip's triangles (outside the ring with flips beyond the hole)
      for(const halfedge_descriptor x : {hb.first, next(hb.first, tm_), opposite(hb.first, tm_),
                                         next(opposite(hb.first, tm_), tm_)}) {
        changed_at_[get(id_, target(x, tm_))] = removals_;
        if(exhaustive_)
          touched_.push_back(get(id_, target(x, tm_)));
      }
      CGAL::Euler::flip_edge(hb.first, tm_);
      removal.flips.push_back({{record(a).input_index, record(b).input_index}});
    }
    dead_[(kept == v) ? id_w : id_v] = true;
    --live_;
    if(removal.moved)
      ++stats_.relocations;
    if(removal.type == Removal_type::TYPE_I)
      ++stats_.type_I_removals;
    else
      ++stats_.type_II_removals;
    visitor_.on_removal(removal);
    report_levels();
    return kept;
  }

  /// The kept vertex and its 1-ring, and the old ring of the removed vertex, get new bounds of
  /// their errors (their stars changed).
  void update_ring(vertex_descriptor kept, vertex_descriptor w, const std::vector<vertex_descriptor>& old_ring)
  {
    std::vector<vertex_descriptor> ring{kept};
    for(const vertex_descriptor u : CGAL::vertices_around_target(kept, tm_))
      ring.push_back(u);
    for(const vertex_descriptor u : old_ring)
      if(u != w && u != kept && std::find(ring.begin(), ring.end(), u) == ring.end())
        ring.push_back(u);
    for(const vertex_descriptor u : ring) {
      changed_at_[get(id_, u)] = removals_;
      bound(u);
      if(record(u).eps < std::numeric_limits<double>::infinity())
        push(u); // inserts, or changes the key
      else
        queue_.erase(get(id_, u));
      if(exhaustive_)
        touched_.push_back(get(id_, u));
    }
  }

  /// After the queue ran dry once stuck: the vertices whose tests look across a triangle changed
  /// since (the corners of the changed triangles, `touched_`, and their neighbours) get new bounds.
  void bound_around_touched()
  {
    std::vector<std::size_t> around; // ids
    for(const std::size_t id : touched_) {
      if(dead_[id])
        continue;
      around.push_back(id);
      for(const vertex_descriptor u : CGAL::vertices_around_target(by_id_[id], tm_))
        around.push_back(get(id_, u));
    }
    touched_.clear();
    std::sort(around.begin(), around.end());
    around.erase(std::unique(around.begin(), around.end()), around.end());
    for(const std::size_t id : around) {
      const vertex_descriptor u = by_id_[id];
      bound(u);
      if(record(u).eps < std::numeric_limits<double>::infinity())
        push(u);
    }
  }

  /// Calls `visitor.on_level()` at each level reached.
  void report_levels()
  {
    while(next_level_ < levels_.size() && levels_[next_level_] >= live_) {
      if(levels_[next_level_] == live_)
        visitor_.on_level(live_, static_cast<const TriangleMesh&>(tm_));
      ++next_level_;
    }
  }

  auto is_fixed() const
  {
    return [this](vertex_descriptor v) { return record(v).fixed; };
  }
  auto is_feature() const
  {
    return [this](edge_descriptor e) { return bool(get(ecm_, e)); };
  }

  /// A lower bound of eps_v: the least quadric error of its candidates (type_I_candidates(), kept
  /// in the record for evaluate(); a type-II removal's error is that of its collapse plus a
  /// non-negative term).
  void bound(vertex_descriptor v)
  {
    Vertex_record& r = record(v);
    r.exact = false;
    restart(r);
    r.eps = std::numeric_limits<double>::infinity();
    if(r.fixed) {
      r.candidates.clear();
      return;
    }
    type_I_candidates(v, r.candidates);
    for(const Candidate& c : r.candidates)
      r.eps = (std::min)(r.eps, c.error);
  }

  /// The type-I candidates of v (every target of every edge of v along which v may be removed),
  /// unsorted.
  ///
  /// `out` holds the candidates of v's last call; on a mesh without lines, those of an edge
  /// (v, w) are taken again, unchanged (with the reasons of their last failures), where neither
  /// v's nor w's record changed since (a removal changes the quadric and the point of one vertex,
  /// and the edges of its ring: the other edges of a ring vertex keep their candidates).
  void type_I_candidates(vertex_descriptor v, std::vector<Candidate>& out)
  {
    Vertex_record& r = record(v);
    std::vector<Candidate>& before = scratch_candidates_;
    before.swap(out);
    out.clear();
    const std::uint32_t v_version = versions_[get(id_, v)];
    const bool reuse = !lines_ && r.candidates_version == v_version;
    r.candidates_version = v_version;
    std::size_t cursor = 0; // in `before`
    const auto on_line = [this](halfedge_descriptor h) {
      return lines_ && (is_border_edge(h, tm_) || bool(get(ecm_, edge(h, tm_))));
    };
    bool v_on_line = false; // then v is removed only along its line (collapse_is_allowed())
    if(lines_)
      for(const halfedge_descriptor h : CGAL::halfedges_around_target(v, tm_))
        if(on_line(h)) {
          v_on_line = true;
          break;
        }
    const Xyz pv = xyz(v);
    for(const halfedge_descriptor g : CGAL::halfedges_around_source(v, tm_)) {
      if(v_on_line && !on_line(g))
        continue; // never allowed: not a candidate
      const vertex_descriptor w = target(g, tm_);
      const std::uint32_t w_id = std::uint32_t(get(id_, w));
      const std::uint32_t w_version = versions_[w_id];
      if(reuse) {
        // the edge's candidates, if kept, are consecutive in `before`, mostly where the last
        // edge's ended (the ring is walked in the same cyclic order)
        const std::size_t n = before.size(), first = out.size();
        for(std::size_t k = 0; k < n; ++k) {
          const std::size_t i = (cursor + k) % n;
          if(before[i].w_id != w_id || before[i].w_version != w_version)
            continue;
          std::size_t j = i;
          while(j < n && before[j].w_id == w_id) {
            out.push_back(before[j]);
            out.back().g = g; // on the edge's current half-edge
            out.back().order = int(out.size() - 1);
            out.back().tested = false;
            ++j;
          }
          cursor = j % n;
          break;
        }
        if(out.size() > first) // (the half-edge candidate is always there)
          continue;
      }
      const Quadric Q = r.Q + record(w).Q;
      const Xyz pw = xyz(w);
      out.push_back(Candidate(Q.error(pw), g, 0, pw, out.size(), w_id, w_version));
      if(placement_ != Placement::OPTIMAL)
        continue;
      // may_move(g): w not fixed and on no line the edge does not follow; anywhere if the edge is on
      // no line (then v is on none either, see above), else along the edge
      const bool anywhere = !on_line(g);
      // (on no line, collapse_is_allowed() only asks whether w is fixed)
      if(lines_ ? !collapse_is_allowed(opposite(g, tm_), tm_, is_fixed(), is_feature()) : record(w).fixed)
        continue;
      Xyz x;
      if(anywhere && Q.optimum(x) && x != pw && x != pv) {
        out.push_back(Candidate(Q.error(x), g, 2, x, out.size(), w_id, w_version));
        // a second point where the optimum fails the Delaunay tests: halfway back to w
        const Xyz m{{0.5 * (x[0] + pw[0]), 0.5 * (x[1] + pw[1]), 0.5 * (x[2] + pw[2])}};
        if(m != pw && m != pv && m != x)
          out.push_back(Candidate(Q.error(m), g, 3, m, out.size(), w_id, w_version));
      }
      const double t = Q.segment_optimum(pw, pv);
      if(t > 0. && t < 1.) {
        const Xyz s{{pw[0] + t * (pv[0] - pw[0]), pw[1] + t * (pv[1] - pw[1]), pw[2] + t * (pv[2] - pw[2])}};
        if(s != pw && s != pv)
          out.push_back(Candidate(Q.error(s), g, 1, s, out.size(), w_id, w_version));
      }
    }
  }

  /// e_v and eps_v: the type-I collapse of v of least quadric error; if there is none, the first
  /// type-II collapse among the two half-edge collapses of least quadric error (Algorithm 3, lines
  /// 2-11); or none. With rank_type_II(), a type-II collapse is taken also when its error with the
  /// flips' term is below that of the best type-I collapse.
  ///
  /// Resumable: the candidates are tested in the order of their quadric error, and only while
  /// that error is at most `limit` (the least key of the other vertices in the queue). If the
  /// test stops there, v keeps its place in the list (record `next`) and is queued again with the
  /// error of its first untested candidate (or the type-II one found, if lower): a lower bound of
  /// eps_v, since every candidate before it failed. The mesh around v has not changed when it is
  /// resumed (any change calls bound(), which starts the list again).
  void evaluate(vertex_descriptor v, double limit)
  {
    Vertex_record& r = record(v);
    r.exact = false;
    r.type = Removal_type::TYPE_I;
    r.moved = false;
    if(r.fixed) {
      r.exact = true;
      r.eps = std::numeric_limits<double>::infinity();
      return;
    }
    // `next` candidates were tested; the next one to test is the first of the others in the order
    // of is_tested_after() (a selection: most evaluations select two candidates, the first failing
    // and the second above `limit`, so a full sort would mostly be wasted; the list keeps the order
    // type_I_candidates() made it in). A scan finds the first two; the second is taken without one.
    std::vector<Candidate>& candidates = r.candidates;
    const std::size_t none = candidates.size();
    std::size_t second = none; // the next one, if the last scan found it
    const auto select_next = [&candidates, none, &second]() -> Candidate& {
      if(second != none) {
        const std::size_t c = second;
        second = none;
        return candidates[c];
      }
      std::size_t best = none;
      for(std::size_t i = 0; i < candidates.size(); ++i) {
        if(candidates[i].tested)
          continue;
        if(best == none || is_tested_after(candidates[best], candidates[i])) {
          second = best;
          best = i;
        } else if(second == none || is_tested_after(candidates[second], candidates[i])) {
          second = i;
        }
      }
      return candidates[best];
    };
    const auto is_valid = [this](Candidate& c) {
      const Point p(c.pos[0], c.pos[1], c.pos[2]); // the coordinates that would be stored
      const Point* new_point = (c.kind == 0) ? nullptr : &p;
      if(fails_again(c, new_point))
        return false;
      Failure why;
      const bool ok = is_type_I_collapse(c.g, tm_, vpm_, traits_, is_fixed(), is_feature(), new_point, &why);
      c.failure = std::int8_t(why.kind);
      if(why.kind != Failure::NONE) {
        c.failure_ids = {{std::uint32_t(get(id_, why.a)), std::uint32_t(get(id_, why.b)),
                          why.kind == Failure::SPOKE ? std::uint32_t(get(id_, why.c)) : 0u}};
        c.failure_center_is_v = why.center_is_v;
        c.failure_other_center_is_v = why.other_center_is_v;
      }
      return ok;
    };
    // Type II on the half-edge collapses of least quadric error that fail type I (the paper
    // takes the least one; the second one too removes more vertices at little cost): the first
    // one that works is kept, and taken if no type-I collapse exists (or, with rank_type_II(),
    // if no type-I collapse of lower error exists). Its test is deferred until its result
    // matters (most vertices with such a collapse are removed by type I, or change, before):
    // `ii_sources` holds those half-edge collapses not tested yet, in the order they failed type
    // I, from `ii_tested` on; the error of the first one is a lower bound of the type-II error
    // (the error of its collapse plus a non-negative term).
    const auto type_II_bound = [&r]() {
      if(r.ii_eps < std::numeric_limits<double>::infinity() || r.ii_tested == r.ii_sources_size)
        return r.ii_eps;
      return r.ii_sources[r.ii_tested].second;
    };
    for(; r.next < candidates.size(); ++r.next) {
      Candidate& c = select_next();
      if(rank_type_II()) {
        if(type_II_bound() <= c.error)
          test_type_II(r);
        if(r.ii_eps <= c.error)
          break; // the type-II collapse found beats every type-I one left
      }
      // With HALF_EDGE the type-II one is a fallback: while its bound keeps v at the top, the
      // type-I candidates are tested on, beyond `limit` (the first that works gives eps_v exactly,
      // and the type-II test is not needed); it is made once they all failed.
      const double key = (std::min)(c.error, type_II_bound());
      if(key > limit) { // (never on the first pass of a vertex at the top: then key <= limit)
        r.eps = key;
        return;
      }
      c.tested = true;
      if(c.kind != 0 && ++r.moved_tests > max_moved_tests())
        continue;
      if(is_valid(c)) {
        r.exact = true;
        r.exact_at = removals_;
        r.eps = c.error;
        r.e = c.g;
        r.moved = (c.kind != 0);
        r.pos = c.pos;
        r.flips.clear();
        return;
      }
      if(c.kind == 0 && r.half_edges_tried < type_II_candidates()) {
        ++r.half_edges_tried;
        if(r.ii_eps == std::numeric_limits<double>::infinity()) {
          if(r.ii_sources_size == r.ii_sources.size())
            test_type_II(r); // (once stuck: no cap on them)
          if(r.ii_eps == std::numeric_limits<double>::infinity())
            r.ii_sources[r.ii_sources_size++] = std::make_pair(c.g, c.error);
        }
      }
    }
    test_type_II(r);
    r.exact = true;
    r.exact_at = r.ii_at; // when the type-II test was made (meaningless if none was found)
    r.eps = r.ii_eps;
    if(r.ii_eps < std::numeric_limits<double>::infinity()) {
      r.e = r.ii_e;
      r.type = Removal_type::TYPE_II;
    }
  }

  /// The deferred type-II tests of `r` (evaluate()), in order, until one works.
  void test_type_II(Vertex_record& r)
  {
    while(r.ii_eps == std::numeric_limits<double>::infinity() && r.ii_tested < r.ii_sources_size) {
      const auto& source = r.ii_sources[r.ii_tested++];
      double d2 = 0.;
      if(is_type_II_collapse(source.first, tm_, vpm_, traits_, is_fixed(), is_feature(), r.flips, d2, max_absorbed(),
                             retriangulate())) {
        r.ii_eps = source.second + (r.lambda + record(target(source.first, tm_)).lambda) * d2;
        r.ii_e = source.first;
        r.ii_at = removals_; // (evaluate() may finish later, after removals elsewhere)
      }
    }
    if(r.ii_tested == r.ii_sources_size)
      r.ii_tested = r.ii_sources_size = 0; // all tested: room for more (once stuck, every one)
  }

  /// Whether the last failure recorded with `c` (by `is_valid` in evaluate()) shows that its
  /// test fails again (type_I_collapse_fails_again()).
  bool fails_again(const Candidate& c, const Point* new_point) const
  {
    if(c.failure == Failure::NONE)
      return false;
    for(int i = 0; i < 3; ++i)
      if((i != 2 || c.failure == Failure::SPOKE) && dead_[c.failure_ids[i]])
        return false;
    Failure why;
    why.kind = static_cast<typename Failure::Kind>(c.failure);
    why.a = by_id_[c.failure_ids[0]];
    why.b = by_id_[c.failure_ids[1]];
    why.c = (c.failure == Failure::SPOKE) ? by_id_[c.failure_ids[2]] : vertex_descriptor();
    why.center_is_v = c.failure_center_is_v;
    why.other_center_is_v = c.failure_other_center_is_v;
    return type_I_collapse_fails_again(c.g, tm_, vpm_, traits_, why, new_point);
  }

  /// Forgets how far the candidates of `r` were tested.
  static void restart(Vertex_record& r)
  {
    r.next = 0;
    r.moved_tests = 0;
    r.half_edges_tried = 0;
    r.ii_sources_size = 0;
    r.ii_tested = 0;
    r.ii_eps = std::numeric_limits<double>::infinity();
    r.flips.clear();
  }

  TriangleMesh& tm_;
  VertexPointMap vpm_;
  Traits traits_;
  VertexConstrainedMap vcm_;
  EdgeConstrainedMap ecm_;
  Visitor visitor_;
  Id_map id_;
  Placement placement_;
  std::vector<Vertex_record> records_;
  std::vector<vertex_descriptor> by_id_; // the vertex of each id
  Vertex_queue queue_{std::size_t(0)};   // the vertices by eps_v (or a lower bound of it)
  std::size_t live_ = 0;                 // |V|
  std::size_t removals_ = 0;             // made so far
  std::vector<std::uint32_t> versions_;  // by id: the version of the vertex's record (see
                                         // Vertex_record::candidates_version), apart for locality
  std::vector<std::size_t> changed_at_;  // by id: the number of the last removal that changed a
                                         // triangle around the vertex, or moved it (0: none)
  std::vector<std::size_t> levels_;      // for visitor.on_level(), in decreasing order
  std::size_t next_level_ = 0;           // the first level not reached yet
  Simplification_statistics stats_;
  // Placement::OPTIMAL: moved targets tested per evaluation, the least errors first (the others
  // rarely pass where these fail, and each test is twice the work of a half-edge one)
  // (none once the simplification got stuck with them: `exhaustive_`)
  std::size_t max_moved_tests() const { return exhaustive_ ? std::numeric_limits<std::size_t>::max() : 4; }
  // Type II on the two half-edge collapses of least quadric error. With Placement::HALF_EDGE only
  // where no type-I collapse exists (the paper's rule); with Placement::OPTIMAL it competes with
  // type I on the error with the flips' term (measured against the paper's rule and against
  // trying every neighbour: the user manual, section "Measurements behind the design choices").
  // Once stuck, on every half-edge collapse (`exhaustive_`).
  std::size_t type_II_candidates() const { return exhaustive_ ? std::numeric_limits<std::size_t>::max() : 2; }
  bool exhaustive_ = false; // the caps above are lifted (loop())
  // Whether the mesh has a boundary or feature edge (initialize()); collapses and the flips of
  // type II (never of a feature edge) make none, so where there is none, no vertex is on a line.
  bool lines_ = true;
  std::vector<Candidate> scratch_candidates_; // type_I_candidates()' previous list of a vertex
  std::vector<std::size_t> touched_; // once stuck: ids of corners of changed triangles (loop())
  std::vector<bool> dead_;           // by id: removed
  // Type II with flips beyond the hole (is_type_II_collapse()), at most this many triangles
  // outside it joining the region: only once stuck (`exhaustive_`), the paper's type II before.
  int max_absorbed() const { return exhaustive_ ? stuck_max_absorbed_triangles : 0; }
  // Type II where no fan of the hole is proper, from a triangulation of it cut by ears
  // (is_type_II_collapse()): only once stuck.
  bool retriangulate() const { return exhaustive_; }
  /// The weight of the boundary planes in Q_v (Quadric::of_boundary_edge()): that of the
  /// discontinuity planes of CGAL's Garland-Heckbert policies (their default multiplier), whose
  /// face planes have unit normals as ours do.
  static constexpr double boundary_plane_weight = 100.;
  bool rank_type_II() const { return placement_ == Placement::OPTIMAL; }
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SIMPLIFICATION_H
