// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Shared checks around refine_to_delaunay_mesh(), templated on the mesh type: a snapshot of the
// input, a recording visitor, the post-conditions of a refinement, bad-input checks and the split
// cap. Every check uses Catch2 assertions (NDEBUG-proof).

#ifndef DELAUNAY_MESH_TEST_REFINE_CHECKS_H
#define DELAUNAY_MESH_TEST_REFINE_CHECKS_H

#include "test_utils.h"

#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/internal/split_vertex_removal.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>
#include <stdexcept>
#include <type_traits>
#include <chrono>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace dmt {

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

template <class Mesh>
struct Mesh_types
{
  typedef boost::graph_traits<Mesh> GT;
  typedef typename GT::vertex_descriptor VD;
  typedef typename GT::halfedge_descriptor HD;
  typedef typename boost::property_map<Mesh, CGAL::vertex_point_t>::type VPM;
  typedef typename boost::property_traits<VPM>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel K;
  typedef DM::Delaunay_mesh_traits_3<K> Traits;
  typedef DM::Split_vertex_origin<VD> Origin;
};

/// Counts the callbacks and records every split; its state lives behind a pointer (visitors are
/// copied). It has no `on_restart()`: the refinement shows it exactly one run (with the adaptive
/// rule, the local rule without its last resort).
template <class VD>
struct One_run_recording_visitor : public DM::Default_refinement_visitor
{
  struct Log
  {
    std::size_t flips = 0, splits = 0, progress = 0;
    std::size_t last_progress_splits = 0;
    bool progress_monotone = true;
    std::vector<std::pair<VD, DM::Split_vertex_origin<VD> > > split_log;
    std::size_t restarts = 0; // on_restart() calls (Recording_visitor)
    std::size_t removals = 0; // on_removal() calls (Recording_visitor)
    std::size_t unknown_removals = 0; // of vertices on_split() did not report
  };
  Log* log = nullptr;
  explicit One_run_recording_visitor(Log* l) : log(l) {}

  template <class H>
  void on_flip(H) { ++log->flips; }
  template <class V>
  void on_split(V v, const DM::Split_vertex_origin<V>& origin)
  {
    ++log->splits;
    log->split_log.emplace_back(v, origin);
  }
  void on_progress(std::size_t splits, std::size_t /*pending*/)
  {
    ++log->progress;
    if(splits < log->last_progress_splits)
      log->progress_monotone = false;
    log->last_progress_splits = splits;
  }
};

/// The same with `on_restart()`: the refinement may undo a run and start another under it (the last
/// resort of the adaptive rule, near-planar regions given back); the log then starts again, so it
/// holds the run whose result is returned.
template <class VD>
struct Recording_visitor : public One_run_recording_visitor<VD>
{
  typedef typename One_run_recording_visitor<VD>::Log Log;
  explicit Recording_visitor(Log* l) : One_run_recording_visitor<VD>(l) {}
  void on_restart()
  {
    const std::size_t restarts = this->log->restarts + 1;
    *this->log = Log();
    this->log->restarts = restarts;
  }
  /// A split vertex reported by on_split() goes again (Refinement_statistics::removed_splits).
  template <class V>
  void on_removal(V v)
  {
    ++this->log->removals;
    auto& sl = this->log->split_log;
    const auto it = std::find_if(sl.begin(), sl.end(), [v](const auto& entry) { return entry.first == v; });
    if(it != sl.end())
      sl.erase(it);
    else
      ++this->log->unknown_removals;
  }
};

/// What the input looked like.
template <class Mesh>
struct Snapshot
{
  typedef typename Mesh_types<Mesh>::VD VD;
  typedef typename Mesh_types<Mesh>::Point Point;
  std::vector<VD> vertices;
  std::vector<Point> points;
  std::vector<bool> isolated;
  std::map<VD, std::size_t> index;
  std::set<std::pair<std::size_t, std::size_t> > edges, border_edges;
  Topology topo;
  double area = 0., blength = 0.;
  bool exact = false;
  Plane_areas planes;
  DM::NLD_edge_counts counts;
  Exact_report report;

  std::pair<std::size_t, std::size_t> key(VD a, VD b) const
  {
    std::size_t i = index.at(a), j = index.at(b);
    return i < j ? std::make_pair(i, j) : std::make_pair(j, i);
  }
};

template <class Mesh>
Snapshot<Mesh> take_snapshot(const Mesh& tm)
{
  typedef typename Mesh_types<Mesh>::Point Point;
  Snapshot<Mesh> s;
  const auto vpm = default_vpm(tm);
  for(auto v : vertices(tm)) {
    s.index[v] = s.vertices.size();
    s.vertices.push_back(v);
    s.points.push_back(get(vpm, v));
    s.isolated.push_back(halfedge(v, tm) == boost::graph_traits<Mesh>::null_halfedge());
  }
  for(auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    s.edges.insert(s.key(source(h, tm), target(h, tm)));
    if(is_border_edge(h, tm))
      s.border_edges.insert(s.key(source(h, tm), target(h, tm)));
  }
  s.topo = topology(tm);
  s.area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));
  s.blength = boundary_length(tm);
  s.exact = is_exact_construction_point<Point>();
  if(s.exact)
    s.planes = exact_plane_areas(tm);
  s.counts = DM::count_non_locally_delaunay_edges(tm);
  s.report = exact_delaunay_report(tm);
  return s;
}

inline bool close_rel(double a, double b, double tol)
{
  return std::abs(a - b) <= tol * (std::max)(std::abs(a), std::abs(b));
}

/// Checks the surface against the snapshot: valid triangle mesh, input vertices kept bit for bit,
/// topology, area (exact per plane on exact kernels), boundary length. Used after a complete
/// refinement and after an interrupted one (split cap). `tolerance`: the relative agreement
/// required of the area and boundary length, measured in double.
template <class Mesh>
void check_surface_kept(const Mesh& tm, const Snapshot<Mesh>& s, const std::string& what, double tolerance = 1e-9)
{
  INFO(what);
  REQUIRE(is_valid_ignoring_isolated(tm));
  REQUIRE(CGAL::is_triangle_mesh(tm));
  const auto vpm = default_vpm(tm);

  // input vertices: all present, same descriptors, identical coordinates, isolated ones untouched
  std::size_t found = 0;
  for(auto v : vertices(tm))
    if(s.index.count(v))
      ++found;
  REQUIRE(found == s.vertices.size());
  std::size_t moved = 0, touched_isolated = 0;
  std::string first_moved;
  for(std::size_t i = 0; i < s.vertices.size(); ++i) {
    if(!identical_points(get(vpm, s.vertices[i]), s.points[i]) && moved++ == 0)
      first_moved = point_string(s.points[i]) + " -> " + point_string(get(vpm, s.vertices[i]));
    const bool iso = halfedge(s.vertices[i], tm) == boost::graph_traits<Mesh>::null_halfedge();
    if(iso != s.isolated[i])
      ++touched_isolated;
  }
  INFO("first moved input vertex: " << first_moved);
  CHECK(moved == 0);
  CHECK(touched_isolated == 0);

  const Topology t = topology(tm);
  CHECK(t.euler() == s.topo.euler());
  CHECK(t.boundary_cycles == s.topo.boundary_cycles);
  CHECK(t.components == s.topo.components);
  CHECK(t.isolated == s.topo.isolated);

  const double area = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));
  INFO("area before " << s.area << " after " << area);
  CHECK(close_rel(area, s.area, tolerance));
  const double bl = boundary_length(tm);
  INFO("boundary length before " << s.blength << " after " << bl);
  CHECK(close_rel(bl, s.blength, tolerance));
  if(s.exact) {
    const Plane_areas planes = exact_plane_areas(tm);
    INFO("planes before " << s.planes.size() << " after " << planes.size());
    CHECK(planes.size() == s.planes.size());
    CHECK(planes == s.planes); // exact: same oriented area on every supporting plane
  }
}

/// The post-conditions of a successful refinement.
template <class Mesh, class OriginMap>
void check_refinement(const Mesh& tm, const Snapshot<Mesh>& s, const DM::Refinement_statistics& st,
                      const OriginMap& omap, const typename Recording_visitor<typename Mesh_types<Mesh>::VD>::Log& log,
                      const std::string& what)
{
  typedef Mesh_types<Mesh> MT;
  typedef typename MT::VD VD;
  typedef typename MT::Origin Origin;
  INFO(what << ": splits " << st.splits << " (boundary " << st.boundary_splits << "), flips " << st.flips
            << ", nld_before " << st.nld_before.total() << ", nld_after " << st.nld_after);
  check_surface_kept(tm, s, what);
  const auto vpm = default_vpm(tm);

  // exactly Delaunay, by the independent checker, and by the package's own query
  const Exact_report rep = exact_delaunay_report(tm, vpm);
  INFO("after: interior NLD " << rep.interior_nld << ", boundary NLD " << rep.boundary_nld << ", degenerate faces "
                              << rep.degenerate_faces << "; " << rep.first_problem);
  CHECK(rep.nld() == 0);
  CHECK(rep.degenerate_faces == 0);
  CHECK(DM::is_delaunay_mesh(tm));
  CHECK(DM::count_non_locally_delaunay_edges(tm).total() == 0);

  // statistics
  CHECK(st.input_vertices == s.topo.vertices);
  CHECK(st.input_edges == s.topo.edges);
  CHECK(st.nld_before.flippable == s.counts.flippable);
  CHECK(st.nld_before.non_flippable == s.counts.non_flippable);
  CHECK(st.nld_before.boundary == s.counts.boundary);
  CHECK(st.nld_before.flippable == s.report.flippable_nld);
  CHECK(st.nld_before.non_flippable == s.report.non_flippable_nld);
  CHECK(st.nld_before.boundary == s.report.boundary_nld);
  CHECK(st.nld_after == 0);
  CHECK(st.boundary_splits <= st.splits);
  CHECK(st.candidate_misses <= st.splits + st.removed_splits);
  CHECK(st.seconds >= 0.);
  const Topology after = topology(tm);
  const std::size_t nv = after.vertices;
  REQUIRE(nv >= s.topo.vertices);
  CHECK(nv - s.topo.vertices == st.splits);
  const std::size_t interior_splits = st.splits - st.boundary_splits;
  CHECK(after.faces == s.topo.faces + 2 * interior_splits + st.boundary_splits);
  CHECK(after.edges == s.topo.edges + 3 * interior_splits + 2 * st.boundary_splits);
  if(s.report.nld() == 0) {
    CHECK(st.splits == 0);
    CHECK(st.flips == 0);
  }

  // visitor
  CHECK(log.flips == st.flips);
  CHECK(log.splits == st.splits + st.removed_splits); // every split made, the removed ones too
  CHECK(log.removals == st.removed_splits);           // a visitor without on_removal(): none removed
  CHECK(log.unknown_removals == 0);
  CHECK(log.split_log.size() == st.splits);
  CHECK(log.progress_monotone);

  // new vertices and their origins
  const typename MT::Traits traits;
  const auto construct = traits.construct_point_on_segment_3_object();
  std::map<VD, Origin> logged;
  for(const auto& entry : log.split_log)
    logged[entry.first] = entry.second;
  CHECK(logged.size() == log.split_log.size()); // every vertex reported once

  std::size_t new_vertices = 0, bad_origin = 0, not_input_edge = 0, bad_t = 0, not_on_segment = 0,
              not_exact = 0, boundary_mismatch = 0, new_on_boundary = 0, log_mismatch = 0, moved_points = 0;
  std::string first_bad;
  for(VD v : vertices(tm)) {
    if(s.index.count(v))
      continue;
    ++new_vertices;
    const Origin o = get(omap, v);
    const bool on_border = bool(CGAL::is_border(v, tm));
    if(on_border)
      ++new_on_boundary;
    const auto lit = logged.find(v);
    if(lit == logged.end() || lit->second.source != o.source || lit->second.target != o.target ||
       lit->second.t != o.t)
      ++log_mismatch;
    if(!s.index.count(o.source) || !s.index.count(o.target) || o.source == o.target) {
      if(bad_origin++ == 0)
        first_bad = "vertex at " + point_string(get(vpm, v)) + " has no valid origin";
      continue;
    }
    if(!(o.t > 0. && o.t < 1.))
      ++bad_t;
    if(!s.edges.count(s.key(o.source, o.target)))
      ++not_input_edge;
    if(on_border != (s.border_edges.count(s.key(o.source, o.target)) != 0))
      ++boundary_mismatch;
    const auto& a = s.points[s.index.at(o.source)];
    const auto& b = s.points[s.index.at(o.target)];
    const auto& p = get(vpm, v);
    // with exact constructions a vertex may be the exact foot of an input vertex on its edge (issue
    // 10): its parameter is then exact, o.t the double nearest to it
    bool exact_foot = false;
    if constexpr(is_exact_construction_point<typename MT::Point>()) {
      const auto ea = to_exact(a), eb = to_exact(b), ep = to_exact(p);
      exact_foot = CGAL::collinear(ea, ep, eb) &&
                   std::abs(CGAL::to_double(((ep - ea) * (eb - ea)) / (eb - ea).squared_length()) - o.t) <=
                       4 * std::numeric_limits<double>::epsilon() * std::abs(o.t);
    }
    // with rounded points a vertex may be moved off its edge to keep right angles (issue 9): by
    // at most (2^16 + 4) ulps of the edge's largest coordinate from a + t (b - a), counted in
    // Refinement_statistics::right_angle_splits
    double moved_by = 0., move_bound = 0.;
    bool moved = false;
    if constexpr(!is_exact_construction_point<typename MT::Point>()) {
      if(!identical_points(p, construct(a, b, o.t))) {
        double mag = 0.;
        for(int c = 0; c < 3; ++c) {
          mag = (std::max)({mag, std::abs(double(a[c])), std::abs(double(b[c]))});
          const double x = double(a[c]) + o.t * (double(b[c]) - double(a[c]));
          moved_by = (std::max)(moved_by, std::abs(double(p[c]) - x));
        }
        move_bound = (std::ldexp(1., 16) + 8.) * (std::nextafter(mag, 1e300) - mag);
        moved = moved_by <= move_bound;
        if(moved)
          ++moved_points;
      }
    }
    if(!identical_points(p, construct(a, b, o.t)) && !exact_foot && !moved && not_exact++ == 0)
      first_bad = "vertex at " + point_string(p) + " differs from its origin's point " +
                  point_string(construct(a, b, o.t)) + " by " + std::to_string(moved_by);
    if constexpr(is_exact_construction_point<typename MT::Point>()) {
      if(!CGAL::collinear(a, p, b) || !CGAL::collinear_are_strictly_ordered_along_line(a, p, b))
        ++not_on_segment;
    } else {
      for(int c = 0; c < 3; ++c)
        if(p[c] < (std::min)(a[c], b[c]) - move_bound || p[c] > (std::max)(a[c], b[c]) + move_bound)
          ++not_on_segment;
    }
  }
  INFO("first bad new vertex: " << first_bad);
  CHECK(new_vertices == st.splits);
  CHECK(bad_origin == 0);
  CHECK(bad_t == 0);
  CHECK(not_input_edge == 0);
  CHECK(not_exact == 0);
  CHECK(moved_points == st.right_angle_splits);
  CHECK(not_on_segment == 0);
  CHECK(boundary_mismatch == 0);
  CHECK(new_on_boundary == st.boundary_splits);
  CHECK(log_mismatch == 0);

  // the boundary is made of pieces of input boundary edges
  std::size_t bad_border = 0;
  auto carrier = [&](VD v) -> std::pair<std::size_t, std::size_t> {
    if(s.index.count(v))
      return std::make_pair(s.index.at(v), s.index.at(v));
    const Origin o = get(omap, v);
    if(!s.index.count(o.source) || !s.index.count(o.target))
      return std::make_pair(std::size_t(-1), std::size_t(-1));
    return s.key(o.source, o.target);
  };
  for(auto h : halfedges(tm)) {
    if(!is_border(h, tm))
      continue;
    const auto cu = carrier(source(h, tm)), cw = carrier(target(h, tm));
    const bool ui = cu.first == cu.second, wi = cw.first == cw.second;
    bool ok;
    if(ui && wi)
      ok = s.border_edges.count(std::make_pair((std::min)(cu.first, cw.first), (std::max)(cu.first, cw.first))) != 0;
    else if(ui)
      ok = s.border_edges.count(cw) && (cw.first == cu.first || cw.second == cu.first);
    else if(wi)
      ok = s.border_edges.count(cu) && (cu.first == cw.first || cu.second == cw.first);
    else
      ok = s.border_edges.count(cu) && cu == cw;
    if(!ok)
      ++bad_border;
  }
  CHECK(bad_border == 0);
}

/// Snapshot, refine with `base_np` plus a vertex origin map and a recording visitor, check
/// everything. Returns the statistics.
template <class Mesh, class NP>
DM::Refinement_statistics refine_and_check(Mesh& tm, const std::string& what, const NP& base_np)
{
  typedef Mesh_types<Mesh> MT;
  const Snapshot<Mesh> s = take_snapshot(tm);
  auto omap = get(CGAL::dynamic_vertex_property_t<typename MT::Origin>(), tm);
  typename Recording_visitor<typename MT::VD>::Log log;
  Recording_visitor<typename MT::VD> visitor(&log);
  const auto t0 = std::chrono::steady_clock::now();
  DM::Refinement_statistics st;
  {
    INFO(what << ": refine_to_delaunay_mesh threw");
    REQUIRE_NOTHROW(st = DM::refine_to_delaunay_mesh(tm, DMP::vertex_origin_map(omap, base_np).visitor(visitor)));
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << "  " << what << ": V " << s.topo.vertices << " -> " << vertices(tm).size() << ", NLD before "
            << st.nld_before.flippable << "/" << st.nld_before.non_flippable << "/" << st.nld_before.boundary
            << " (flippable/non-flippable/boundary), splits " << st.splits << " (boundary " << st.boundary_splits
            << ", candidate misses " << st.candidate_misses << "), flips " << st.flips << ", " << secs << " s"
            << std::endl;
  check_refinement(tm, s, st, omap, log, what);
  return st;
}

template <class Mesh>
DM::Refinement_statistics refine_and_check(Mesh& tm, const std::string& what)
{
  return refine_and_check(tm, what, DMP::default_values());
}

/// Runs every combination of split rule and processing order on copies of `tm`. The default order
/// is BEST_OF_PRIORITY_AND_STACK for the adaptive rule and STACK for the others (same run, same
/// splits); BEST_OF_PRIORITY_AND_STACK (the tests' visitor accepts restarts, so both runs are made)
/// never needs more splits than PRIORITY, nor, with the rules that have no last resort, than STACK.
template <class Mesh>
void refine_all_variants(const Mesh& tm, const std::string& what)
{
  const std::pair<DM::Split_rule, const char*> rules[4] = {{DM::Split_rule::ADAPTIVE, " ADAPTIVE"},
                                                           {DM::Split_rule::GEOMETRY_AWARE, " GEOMETRY_AWARE"},
                                                           {DM::Split_rule::DYER, " DYER"},
                                                           {DM::Split_rule::MIDPOINT, " MIDPOINT"}};
  const std::pair<DM::Processing_order, const char*> orders[4] = {
      {DM::Processing_order::STACK, " STACK"},
      {DM::Processing_order::QUEUE, " QUEUE"},
      {DM::Processing_order::PRIORITY, " PRIORITY"},
      {DM::Processing_order::BEST_OF_PRIORITY_AND_STACK, " BEST_OF_PRIORITY_AND_STACK"}};
  for(const auto& rule : rules) {
    std::size_t splits[4] = {0, 0, 0, 0};
    for(int k = 0; k < 4; ++k) {
      const auto& order = orders[k];
      Mesh copy = tm;
      const std::string name = what + rule.second + order.second;
      const auto st = refine_and_check(copy, name, DMP::split_rule(rule.first, DMP::processing_order(order.first)));
      splits[k] = st.splits + st.removed_splits; // the orders compare the splits made
      if(order.first == (rule.first == DM::Split_rule::ADAPTIVE ? DM::Processing_order::BEST_OF_PRIORITY_AND_STACK
                                                                : DM::Processing_order::STACK)) {
        Mesh again = tm;
        const auto by_default = refine_and_check(again, name + " (default order)", DMP::split_rule(rule.first));
        CHECK(by_default.splits == st.splits);
        CHECK(by_default.flips == st.flips);
      }
    }
    INFO(what << rule.second << ": splits with STACK " << splits[0] << ", PRIORITY " << splits[2]
              << ", BEST_OF_PRIORITY_AND_STACK " << splits[3]);
    CHECK(splits[3] <= splits[2]);
    if(rule.first != DM::Split_rule::ADAPTIVE)
      CHECK(splits[3] == (std::min)(splits[0], splits[2]));
  }
}

/// Where the stack run wins the comparison of the two orders (fandisk: 604 splits made against
/// 620 with the priority order, `Epick`), the default's result on a `Surface_mesh` is that run
/// replayed from its recorded changes, not made again: it must be the result of the stack order
/// alone, vertex for vertex (the same points, bit for bit, in the same order) and face for face,
/// with the same statistics, and the visitor (with on_restart()) is told of the replayed splits.
template <class Mesh>
void stack_win_is_replayed_exactly(const std::string& file, const std::string& tag)
{
  const Mesh input = load_mesh<Mesh>(file);
  Mesh by_default = input, stack = input, priority = input;
  const auto sd = refine_and_check(by_default, tag + " " + file + " (default order)");
  const auto ss = DM::refine_to_delaunay_mesh(stack, DMP::processing_order(DM::Processing_order::STACK));
  const auto sp = DM::refine_to_delaunay_mesh(priority, DMP::processing_order(DM::Processing_order::PRIORITY));
  INFO(tag << " " << file << ": splits made, stack " << ss.splits + ss.removed_splits << ", priority "
           << sp.splits + sp.removed_splits);
  REQUIRE(ss.splits + ss.removed_splits < sp.splits + sp.removed_splits); // the stack wins here
  CHECK(sd.splits == ss.splits);
  CHECK(sd.removed_splits == ss.removed_splits);
  CHECK(sd.flips == ss.flips);
  CHECK(sd.boundary_splits == ss.boundary_splits);
  CHECK(sd.candidate_misses == ss.candidate_misses);
  CHECK(sd.nld_after == 0);
  REQUIRE(vertices(by_default).size() == vertices(stack).size());
  std::size_t same_points = 0;
  auto vs = vertices(stack).begin();
  for(const auto v : vertices(by_default)) {
    if(get(CGAL::vertex_point, by_default, v) == get(CGAL::vertex_point, stack, *vs) && std::size_t(v) == std::size_t(*vs))
      ++same_points;
    ++vs;
  }
  CHECK(same_points == vertices(stack).size());
  const auto face_set = [](const Mesh& tm) {
    std::set<std::array<std::size_t, 3> > out;
    for(const auto f : faces(tm)) {
      const auto h = halfedge(f, tm);
      std::array<std::size_t, 3> t{{std::size_t(source(h, tm)), std::size_t(target(h, tm)),
                                    std::size_t(target(next(h, tm), tm))}};
      std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end()); // the orientation kept
      out.insert(t);
    }
    return out;
  };
  CHECK(face_set(by_default) == face_set(stack));
}

/// An anisotropic torus (400 x 8 vertices, radii 3 and 1: triangles of aspect ratio about 12 on the
/// outer equator, 25 on the inner one): the default rule finishes on both kernels, without a rounding
/// failure, Delaunay, input vertices kept. Measured with the tests' visitor, which accepts restarts
/// (so the last resort runs): 8,002 splits = 2.5 V on either kernel, a DM of 3.5 V (the local rule
/// alone, with a visitor that sees one run: about 10 V splits); the bound is a regression bound.
template <class Mesh>
void anisotropic_torus(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(torus(400, 8, 3., 1.));
  const std::size_t V = topology(tm).vertices;
  const auto st = refine_and_check(tm, tag + " anisotropic torus 400x8");
  INFO(tag << " anisotropic torus: " << st.splits << " splits on " << V << " vertices");
  CHECK(st.splits <= 3 * V);
  CHECK(topology(tm).euler() == 0);
}

/// The squashed torus of the anisotropy benchmark at tau = 16 with 5,000 vertices: the default
/// rule needs no more splits than the midpoint rule alone. With exact points the first run of the
/// adaptive rule cascades there (the feet of the two apexes of a chord differ by the rounding of
/// the input, so no point of the chord leaves all four angles at it right); measured with
/// Surface_mesh<Epeck>: Dyer's rule 150,150 splits, the protected adaptive rule 138,335, the
/// unstopped one 75,667, the midpoint rule 40,956, which the last resort tries since (before, the
/// default gave 75,667). With rounded points (Epick) the right-angle points give one split per
/// chord.
template <class Mesh>
void squashed_torus_against_the_midpoint_rule(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(squashed_torus(16., 5000.));
  Mesh copy = tm;
  const std::size_t V = topology(tm).vertices;
  const auto st = refine_and_check(tm, tag + " squashed torus, tau 16");
  const auto mid = refine_and_check(copy, tag + " squashed torus, tau 16, midpoint rule",
                                    DMP::split_rule(DM::Split_rule::MIDPOINT));
  INFO(tag << " squashed torus, tau 16, " << V << " vertices: " << st.splits << " splits, the midpoint rule "
           << mid.splits);
  CHECK(V >= 4500);
  CHECK(st.splits <= mid.splits);
  CHECK(topology(tm).euler() == 0);
}

/// Rows of squashed triangles on a cylinder (tau = 16, 12 x 201 vertices, apex angles of 165
/// degrees; hand_built_meshes.h): every chord of a circle is NLD and non-flippable, and one split
/// per chord, where both apexes see it at right angles, makes a Delaunay mesh. The default rule
/// gets there on both kernels: with exact points by Dyer's exact midpoints (the last resort, which
/// runs because the stack run needs more than 2 splits per NLD edge), with rounded points by moving
/// the split points off their chords by a few ulps (Refinement_statistics::right_angle_splits;
/// refine_and_check() bounds each move). Measured: as many splits as NLD edges on both kernels;
/// before, 5.6 (Epick) and 5.8 (Epeck) times as many on the benchmark's version of 25,000 vertices.
/// With rounded points, right_angle_points(false) turns the moves off.
template <class Mesh>
void squashed_rows_cylinder(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(squashed_cylinder(12, 200, 16.));
  const auto st = refine_and_check(tm, tag + " squashed cylinder 12x201, tau 16");
  const std::size_t to_split = st.nld_before.non_flippable + st.nld_before.boundary;
  INFO(tag << " squashed cylinder: " << st.splits << " splits for " << to_split << " NLD edges to split, "
           << st.right_angle_splits << " moved off their chords");
  CHECK(to_split >= 2000);
  CHECK(st.splits <= to_split + to_split / 20);
  if constexpr(!is_exact_construction_point<typename Mesh_types<Mesh>::Point>()) {
    CHECK(st.right_angle_splits > 0);
    // parameters::right_angle_points(false): no point leaves its edge (refine_and_check() finds
    // every new vertex identical to the construction of its origin), and the splits cascade as
    // before the moves existed
    Mesh on_edges = build_mesh<Mesh>(squashed_cylinder(12, 200, 16.));
    const auto st_off = refine_and_check(on_edges, tag + " squashed cylinder, right_angle_points(false)",
                                         DMP::right_angle_points(false));
    INFO(tag << " squashed cylinder, right_angle_points(false): " << st_off.splits << " splits");
    CHECK(st_off.right_angle_splits == 0);
    CHECK(st_off.splits > 2 * to_split);
  } else
    CHECK(st.right_angle_splits == 0);
}

/// A CAD mesh (long thin fans): the default rule finishes, Delaunay, input vertices kept, with at
/// most `max_splits` splits (a regression bound, measured with Epick plus a margin). The visitor of
/// refine_and_check() accepts restarts: it gets the default visitor's result, last resort included
/// (same splits and flips); a visitor without on_restart() gets one run, never fewer splits.
template <class Mesh>
void cad_mesh(const std::string& file, const std::string& tag, std::size_t max_splits)
{
  const Mesh input = load_mesh<Mesh>(file);
  Mesh tm = input;
  const auto st = refine_and_check(tm, tag + " " + file);
  INFO(tag << " " << file << ": " << st.splits << " splits");
  CHECK(st.splits <= max_splits);

  Mesh by_default = input;
  const auto st_default = DM::refine_to_delaunay_mesh(by_default);
  CHECK(st_default.splits == st.splits);
  CHECK(st_default.flips == st.flips);

  Mesh one_run = input;
  typename One_run_recording_visitor<typename Mesh_types<Mesh>::VD>::Log log;
  One_run_recording_visitor<typename Mesh_types<Mesh>::VD> visitor(&log);
  const auto st_one = DM::refine_to_delaunay_mesh(one_run, DMP::visitor(visitor));
  INFO("one run: " << st_one.splits << " splits");
  CHECK(log.restarts == 0);
  CHECK(log.splits == st_one.splits);
  CHECK(st_one.splits >= st.splits);
  CHECK(DM::is_delaunay_mesh(one_run));
}

/// dragknob (161 vertices, 45 NLD edges to split): the local rule's run finishes, but with 262
/// splits, more than 5 per NLD edge (`rival_splits_per_nld_edge`), so the paper's rule and the
/// midpoint rule are tried too (the rivals, capped at the best so far); the paper's rule needs 240
/// on Surface_mesh<Epick>. The default call needs no more splits than any simple rule run alone,
/// and fewer than its local rule alone (a visitor that sees one run).
template <class Mesh>
void rivals_on_a_small_cad_mesh(const std::string& tag)
{
  const Mesh input = load_mesh<Mesh>("dragknob.off");
  Mesh tm = input;
  const auto st = refine_and_check(tm, tag + " dragknob");
  const std::size_t to_split = st.nld_before.non_flippable + st.nld_before.boundary;
  const std::pair<DM::Split_rule, const char*> rules[3] = {{DM::Split_rule::GEOMETRY_AWARE, "GEOMETRY_AWARE"},
                                                           {DM::Split_rule::DYER, "DYER"},
                                                           {DM::Split_rule::MIDPOINT, "MIDPOINT"}};
  for(const auto& rule : rules) {
    Mesh alone = input;
    const auto st_rule = refine_and_check(alone, tag + " dragknob " + rule.second, DMP::split_rule(rule.first));
    INFO(tag << " dragknob: default " << st.splits << " splits, " << rule.second << " " << st_rule.splits);
    CHECK(st.splits <= st_rule.splits);
  }
  Mesh one_run = input;
  typename One_run_recording_visitor<typename Mesh_types<Mesh>::VD>::Log log;
  One_run_recording_visitor<typename Mesh_types<Mesh>::VD> visitor(&log);
  const auto st_one = DM::refine_to_delaunay_mesh(one_run, DMP::visitor(visitor));
  INFO(tag << " dragknob: default " << st.splits << " splits for " << to_split << " NLD edges to split, local rule alone "
           << st_one.splits);
  CHECK(double(st_one.splits) > DM::internal::rival_splits_per_nld_edge * double(to_split)); // the rivals' condition
  CHECK(st.splits < st_one.splits);
  CHECK(DM::is_delaunay_mesh(one_run));
}

/// On pinion the last resort fires (the local rule's splits cascade): a visitor with on_restart() is
/// told, and what it saw after the last restart is the returned run.
template <class Mesh>
void last_resort_restarts_the_visitor(const std::string& tag)
{
  Mesh tm = load_mesh<Mesh>("pinion.off");
  typename Recording_visitor<typename Mesh_types<Mesh>::VD>::Log log;
  Recording_visitor<typename Mesh_types<Mesh>::VD> visitor(&log);
  const auto st = DM::refine_to_delaunay_mesh(tm, DMP::visitor(visitor));
  INFO(tag << " pinion: " << st.splits << " splits, " << log.restarts << " restarts");
  CHECK(log.restarts >= 1);
  CHECK(log.splits == st.splits);
  CHECK(log.flips == st.flips);
  CHECK(st.splits <= 1000); // Dyer's rule: 469; the local rule alone: 5,752
  CHECK(DM::is_delaunay_mesh(tm));
}

// ------------------------------------------------------------------------------------------------
// Bad inputs
// ------------------------------------------------------------------------------------------------

/// Everything of a mesh that must survive a rejected call.
template <class Mesh>
struct Raw_state
{
  typedef boost::graph_traits<Mesh> GT;
  std::size_t nv = 0, nh = 0, nf = 0;
  std::vector<typename Mesh_types<Mesh>::Point> points;
  std::vector<typename GT::halfedge_descriptor> vertex_halfedge, next_halfedge, face_halfedge;
  std::vector<typename GT::vertex_descriptor> target_vertex;

  explicit Raw_state(const Mesh& tm)
  {
    const auto vpm = default_vpm(tm);
    nv = num_vertices(tm);
    nh = num_halfedges(tm);
    nf = num_faces(tm);
    for(auto v : vertices(tm)) {
      points.push_back(get(vpm, v));
      vertex_halfedge.push_back(halfedge(v, tm));
    }
    for(auto h : halfedges(tm)) {
      next_halfedge.push_back(next(h, tm));
      target_vertex.push_back(target(h, tm));
    }
    for(auto f : faces(tm))
      face_halfedge.push_back(halfedge(f, tm));
  }
  bool operator==(const Raw_state& o) const
  {
    if(nv != o.nv || nh != o.nh || nf != o.nf || points.size() != o.points.size())
      return false;
    for(std::size_t i = 0; i < points.size(); ++i)
      if(!identical_points(points[i], o.points[i]))
        return false;
    return vertex_halfedge == o.vertex_halfedge && next_halfedge == o.next_halfedge &&
           face_halfedge == o.face_halfedge && target_vertex == o.target_vertex;
  }
};

/// The mesh as a surface, independent of its storage: the live vertices in order with their points,
/// and the faces as index triples (rotated to start at their least index, so orientation counts),
/// sorted. A mesh restored after an exception equals its input in this sense; a Surface_mesh may
/// still hold removed elements, which Raw_state would see.
template <class Mesh>
struct Surface_state
{
  std::vector<typename Mesh_types<Mesh>::Point> points;
  std::vector<std::array<std::size_t, 3> > triangles;

  explicit Surface_state(const Mesh& tm)
  {
    typedef typename Mesh_types<Mesh>::VD VD;
    const auto vpm = default_vpm(tm);
    std::map<VD, std::size_t> index;
    for(auto v : vertices(tm)) {
      index[v] = points.size();
      points.push_back(get(vpm, v));
    }
    for(auto f : faces(tm)) {
      std::vector<std::size_t> c;
      for(auto h : CGAL::halfedges_around_face(halfedge(f, tm), tm))
        c.push_back(index.at(target(h, tm)));
      REQUIRE(c.size() == 3);
      const std::size_t m = std::size_t(std::min_element(c.begin(), c.end()) - c.begin());
      triangles.push_back({{c[m], c[(m + 1) % 3], c[(m + 2) % 3]}});
    }
    std::sort(triangles.begin(), triangles.end());
  }
  bool operator==(const Surface_state& o) const
  {
    if(points.size() != o.points.size() || triangles != o.triangles)
      return false;
    for(std::size_t i = 0; i < points.size(); ++i)
      if(!identical_points(points[i], o.points[i]))
        return false;
    return true;
  }
};

/// Both validate_input_mesh() and refine_to_delaunay_mesh() must throw Invalid_input with the
/// given problem (and element index unless `index` is `dont_care`) and leave the mesh untouched.
constexpr std::size_t dont_care = std::size_t(-2);

template <class Mesh>
void expect_invalid(Mesh& tm, DM::Input_problem problem, std::size_t index, const std::string& what)
{
  INFO(what << ": expected problem " << DM::to_string(problem) << ", element " << index);
  const Raw_state<Mesh> before(tm);
  bool thrown = false;
  try {
    DM::validate_input_mesh(tm);
  } catch(const DM::Invalid_input& e) {
    thrown = true;
    INFO("validate_input_mesh: " << e.what());
    CHECK(e.problem() == problem);
    if(index != dont_care)
      CHECK(e.element_index() == index);
  } catch(const std::exception& e) {
    FAIL_CHECK("validate_input_mesh threw another exception: " << e.what());
    thrown = true;
  }
  CHECK(thrown);
  CHECK(Raw_state<Mesh>(tm) == before);

  thrown = false;
  try {
    DM::refine_to_delaunay_mesh(tm);
  } catch(const DM::Invalid_input& e) {
    thrown = true;
    INFO("refine_to_delaunay_mesh: " << e.what());
    CHECK(e.problem() == problem);
    if(index != dont_care)
      CHECK(e.element_index() == index);
  } catch(const std::exception& e) {
    FAIL_CHECK("refine_to_delaunay_mesh threw another exception: " << e.what());
    thrown = true;
  }
  CHECK(thrown);
  CHECK(Raw_state<Mesh>(tm) == before);
}

/// The split cap: a full run needs n splits; with a cap of n it succeeds identically, with a cap
/// of n-1 (and of 1) it throws Split_limit_exceeded and gives the mesh back as it came in (the
/// refinement undoes its splits and flips): same vertices, points and triangles.
template <class Mesh>
void check_split_limit(const Mesh& input, const std::string& what)
{
  INFO(what);
  Mesh full = input;
  const DM::Refinement_statistics st = DM::refine_to_delaunay_mesh(full);
  REQUIRE(st.splits >= 2);
  const std::size_t n = st.splits;

  for(std::size_t cap : {std::size_t(1), n - 1}) {
    Mesh tm = input;
    const Snapshot<Mesh> s = take_snapshot(tm);
    const Surface_state<Mesh> before(tm);
    bool thrown = false;
    try {
      DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(cap));
    } catch(const DM::Split_limit_exceeded& e) {
      thrown = true;
      CHECK(e.limit() == cap);
    }
    INFO("cap " << cap << " of " << n << " needed splits");
    CHECK(thrown);
    CHECK(Surface_state<Mesh>(tm) == before);
    CHECK(topology(tm).vertices == s.topo.vertices);
    check_surface_kept(tm, s, what + " after Split_limit_exceeded");
  }

  Mesh tm = input;
  DM::Refinement_statistics st2;
  INFO("cap equal to the number of splits needed (" << n << ")");
  REQUIRE_NOTHROW(st2 = DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(n)));
  CHECK(st2.splits == n);
  CHECK(st2.flips == st.flips);
  CHECK(vertices(tm).size() == vertices(full).size()); // live vertices (a Surface_mesh keeps the removed ones of undone runs)
  CHECK(DM::is_delaunay_mesh(tm));
}

/// A visitor that cancels the run by throwing from its k-th split: the refinement must undo every
/// split and flip made so far before the exception reaches the caller.
struct Cancel_after
{
  std::size_t k;
  std::shared_ptr<std::size_t> splits = std::make_shared<std::size_t>(0);
  template <class H> void on_flip(H) {}
  template <class V, class O> void on_split(V, const O&)
  {
    if(++*splits == k)
      throw std::runtime_error("cancelled by the visitor");
  }
  void on_progress(std::size_t, std::size_t) {}
};

template <class Mesh>
void check_cancel_restores(const Mesh& input, const std::string& what)
{
  INFO(what);
  Mesh full = input;
  const DM::Refinement_statistics st = DM::refine_to_delaunay_mesh(full);
  REQUIRE(st.splits >= 4);
  for(std::size_t k : {std::size_t(1), st.splits / 2, st.splits}) {
    INFO("cancelled at split " << k << " of " << st.splits);
    Mesh tm = input;
    const Surface_state<Mesh> before(tm);
    Cancel_after visitor{k};
    CHECK_THROWS_WITH(DM::refine_to_delaunay_mesh(tm, DMP::visitor(visitor)), "cancelled by the visitor");
    CHECK(Surface_state<Mesh>(tm) == before);
    CHECK(CGAL::is_valid_polygon_mesh(tm));
    // and the restored mesh refines exactly as the input does
    const DM::Refinement_statistics again = DM::refine_to_delaunay_mesh(tm);
    CHECK(again.splits == st.splits);
    CHECK(DM::is_delaunay_mesh(tm));
  }
}

// ------------------------------------------------------------------------------------------------
// Hand-built cases, the same for every mesh type.
// ------------------------------------------------------------------------------------------------

template <class Mesh>
void hand_built_toy_model(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(toy_model());
  const Exact_report rep = exact_delaunay_report(tm);
  // as designed: two non-flippable NLD edges sharing a vertex, nothing else
  CHECK(rep.non_flippable_nld == 2);
  CHECK(rep.flippable_nld == 0);
  CHECK(rep.boundary_nld == 0);
  CHECK(DM::count_non_locally_delaunay_edges(tm).non_flippable == 2);
  const auto st = refine_and_check(tm, tag + " toy model (Figure 8)");
  CHECK(st.splits >= 1);
  CHECK(st.boundary_splits == 0);

  for(auto order : {DM::Processing_order::STACK, DM::Processing_order::QUEUE, DM::Processing_order::PRIORITY}) {
    Mesh copy = build_mesh<Mesh>(toy_model());
    refine_and_check(copy, tag + " toy model, order " + std::to_string(int(order)), DMP::processing_order(order));
  }
}

template <class Mesh>
void hand_built_butterfly(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(butterfly());
  const Exact_report rep = exact_delaunay_report(tm);
  CHECK(rep.non_flippable_nld == 1);
  CHECK(rep.nld() == 1);
  const auto st = refine_and_check(tm, tag + " butterfly", DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE));
  CHECK(st.splits == 1); // any point of about the middle third of the edge fixes everything
  CHECK(st.boundary_splits == 0);
}

template <class Mesh>
void hand_built_box(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(badly_triangulated_box(8, 0.5));
  const Exact_report rep = exact_delaunay_report(tm);
  CHECK(rep.flippable_nld > 0);
  CHECK(rep.non_flippable_nld == 0);
  CHECK(rep.boundary_nld == 0);
  const auto st = refine_and_check(tm, tag + " badly triangulated box");
  CHECK(st.splits == 0);
  CHECK(st.flips > 0);
  CHECK(st.flips >= rep.flippable_nld);
}

template <class Mesh>
void hand_built_strips(const std::string& tag)
{
  for(double fold : {0.125, 0.}) {
    Mesh tm = build_mesh<Mesh>(obtuse_strip(5, 0.25, fold));
    const Exact_report rep = exact_delaunay_report(tm);
    CHECK(rep.boundary_nld == 9);
    CHECK(rep.interior_nld == 0);
    const auto st = refine_and_check(tm, tag + " obtuse strip, fold " + std::to_string(fold));
    CHECK(st.boundary_splits > 0);
    CHECK(st.boundary_splits >= 9); // every boundary NLD edge must be cut at least once
  }
}

template <class Mesh>
void hand_built_components(const std::string& tag)
{
  Soup soup = toy_model();
  soup.append(butterfly(), 10., 0., 0.);
  soup.append(badly_triangulated_box(8, 0.5), 0., 10., 0.);
  soup.append(obtuse_strip(5, 0.25, 0.125), 0., 0., 10.);
  Mesh tm = build_mesh<Mesh>(soup);
  CHECK(count_components(tm) == 4);
  CHECK(count_boundary_cycles(tm) == 2);
  const auto st = refine_and_check(tm, tag + " four components");
  CHECK(st.splits > 0);
  CHECK(st.flips > 0);
  CHECK(st.boundary_splits > 0);
}

template <class Mesh>
void hand_built_torus(const std::string& tag)
{
  Mesh tm = build_mesh<Mesh>(torus(24, 6, 3., 1.));
  CHECK(topology(tm).euler() == 0);
  const Exact_report rep = exact_delaunay_report(tm);
  CHECK(rep.non_flippable_nld > 0);
  refine_and_check(tm, tag + " torus 24x6");
  CHECK(topology(tm).euler() == 0);

  Mesh thin = build_mesh<Mesh>(torus(40, 4, 3., 1.));
  refine_and_check(thin, tag + " torus 40x4");
}

/// The removal of redundant split vertices (split_vertex_removal.h) on hand-built Delaunay meshes
/// with one split vertex s at the middle of an input edge ab: s goes exactly when the mesh without
/// it is still Delaunay, and the surface stays (area, exact planes with exact kernels).
template <class Mesh>
void hand_built_redundant_split(const std::string& tag)
{
  typedef Mesh_types<Mesh> MT;
  typedef typename MT::VD VD;
  struct Case
  {
    const char* name;
    Soup soup;
    std::size_t split;   // the index of s
    bool removable;
  };
  std::vector<Case> cases;
  { // one triangle (a, b, c) with its boundary edge ab split: the angle at c is right, then obtuse
    for(const double h : {1., 0.9}) {
      Soup so;
      const std::size_t a = so.add(0, 0, 0), b = so.add(2, 0, 0), c = so.add(1, h, 0), sv = so.add(1, 0, 0);
      so.tri(a, sv, c);
      so.tri(sv, b, c);
      cases.push_back({h == 1. ? "boundary, right angle at c" : "boundary, obtuse at c", so, sv, h == 1.});
    }
  }
  { // two triangles (a, b, c), (b, a, d) in two planes, ab split: acute, then obtuse at c and d
    for(const double h : {1., 0.5}) {
      Soup so;
      const std::size_t a = so.add(0, 0, 0), b = so.add(2, 0, 0), c = so.add(1, h, 0.3 * h),
                        d = so.add(1, -h, 0.3 * h), sv = so.add(1, 0, 0);
      so.tri(a, sv, c);
      so.tri(sv, b, c);
      so.tri(sv, a, d);
      so.tri(b, sv, d);
      cases.push_back({h == 1. ? "interior, acute" : "interior, obtuse", so, sv, h == 1.});
    }
  }
  for(const Case& k : cases) {
    INFO(tag << " " << k.name);
    Mesh tm = build_mesh<Mesh>(k.soup);
    const auto vpm = default_vpm(tm);
    REQUIRE(exact_delaunay_report(tm, vpm).nld() == 0);
    std::vector<VD> vs(vertices(tm).begin(), vertices(tm).end());
    const VD sv = vs[k.split];
    const Snapshot<Mesh> before = take_snapshot(tm);
    const auto is_split = [sv](VD v) { return v == sv; };
    // the sub-edges of ab are the edges from s to a and b: on ab; the spokes to c and d are not
    const auto sub_edge = [&](typename boost::graph_traits<Mesh>::edge_descriptor e) {
      const VD x = source(halfedge(e, tm), tm), y = target(halfedge(e, tm), tm);
      if(x != sv && y != sv)
        return true; // an input edge
      const VD other = (x == sv) ? y : x;
      return other == vs[0] || other == vs[1];
    };
    std::size_t told = 0;
    const std::size_t removed = DM::internal::remove_redundant_split_vertices(
        tm, vpm, typename MT::Traits(), is_split, sub_edge, [&](VD v, bool) {
          CHECK(v == sv);
          ++told;
        },
        [](typename MT::HD) { FAIL("no flip is needed"); });
    CHECK(removed == (k.removable ? 1u : 0u));
    CHECK(told == removed);
    CHECK(exact_delaunay_report(tm, vpm).nld() == 0);
    const Topology t = topology(tm);
    CHECK(t.vertices == before.topo.vertices - removed);
    CHECK(t.faces == before.topo.faces - removed * (k.soup.faces.size() / 2));
    CHECK(t.euler() == before.topo.euler());
    CHECK(close_rel(CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm)), before.area, 1e-12));
    if(before.exact)
      CHECK(exact_plane_areas(tm) == before.planes);
    for(std::size_t i = 0; i < vs.size(); ++i) // the others keep their descriptors and points
      if(vs[i] != sv)
        CHECK(identical_points(get(vpm, vs[i]), before.points[i]));
  }
}

/// `parameters::remove_redundant_splits()` on a real mesh (issue 9): the default removes inserted
/// vertices again (the same runs as without the removal, minus those vertices); under the default
/// visitor a Surface_mesh comes out without removed elements and the origin map follows the
/// renumbered vertices (its output equals, point for point, the one under a visitor with
/// on_removal(), which refine_and_check() checks in full); the output is exactly Delaunay, on the
/// input surface.
template <class Mesh>
void redundant_splits_removed(const std::string& file, const std::string& tag)
{
  typedef Mesh_types<Mesh> MT;
  const std::string what = tag + " " + file + " redundant splits";
  INFO(what);
  const Mesh input = load_mesh<Mesh>(file);

  Mesh kept = input;
  const DM::Refinement_statistics sk = DM::refine_to_delaunay_mesh(kept, DMP::remove_redundant_splits(false));
  CHECK(sk.removed_splits == 0);
  CHECK(DM::is_delaunay_mesh(kept));

  Mesh by_default = input;
  const Snapshot<Mesh> snap = take_snapshot(by_default);
  auto omap = get(CGAL::dynamic_vertex_property_t<typename MT::Origin>(), by_default);
  const DM::Refinement_statistics sd = DM::refine_to_delaunay_mesh(by_default, DMP::vertex_origin_map(omap));
  INFO("splits " << sd.splits << ", removed " << sd.removed_splits << "; without the removal " << sk.splits);
  CHECK(sd.removed_splits > 0);
  CHECK(sd.splits + sd.removed_splits == sk.splits);
  CHECK(topology(by_default).vertices == snap.topo.vertices + sd.splits);
  CHECK(topology(kept).vertices == topology(by_default).vertices + sd.removed_splits);
  if constexpr(std::is_same<Mesh, CGAL::Surface_mesh<typename MT::Point> >::value) {
    CHECK(!by_default.has_garbage());
    CHECK(std::size_t(num_vertices(by_default)) == snap.topo.vertices + sd.splits);
  }
  check_surface_kept(by_default, snap, what);
  CHECK(exact_delaunay_report(by_default, default_vpm(by_default)).nld() == 0);

  // the same vertices, with the same points and origins, whatever their descriptors (each new
  // vertex as its point, the points of its input edge's ends and its parameter)
  typedef std::array<double, 10> Key;
  const auto keys = [](const Mesh& tm, const auto& origins) {
    std::vector<Key> k;
    const auto vpm = default_vpm(tm);
    const auto xyz = [&](typename MT::VD v, Key& key, std::size_t at) {
      // through the exact value: the double of a lazy number depends on what was evaluated before
      const auto p = to_exact(get(vpm, v));
      key[at] = CGAL::to_double(p.x());
      key[at + 1] = CGAL::to_double(p.y());
      key[at + 2] = CGAL::to_double(p.z());
    };
    for(const auto v : vertices(tm)) {
      const typename MT::Origin o = get(origins, v);
      if(o.source == boost::graph_traits<Mesh>::null_vertex())
        continue; // an input vertex
      Key key;
      xyz(v, key, 0);
      xyz(o.source, key, 3);
      xyz(o.target, key, 6);
      key[9] = o.t;
      k.push_back(key);
    }
    std::sort(k.begin(), k.end());
    return k;
  };
  // under a visitor with on_removal(): every check of refine_and_check(), and the same output
  Mesh watched = input;
  const Snapshot<Mesh> snap_watched = take_snapshot(watched);
  auto wmap = get(CGAL::dynamic_vertex_property_t<typename MT::Origin>(), watched);
  typename Recording_visitor<typename MT::VD>::Log log;
  const DM::Refinement_statistics sw = DM::refine_to_delaunay_mesh(
      watched, DMP::vertex_origin_map(wmap).visitor(Recording_visitor<typename MT::VD>(&log)));
  check_refinement(watched, snap_watched, sw, wmap, log, what + ", visitor with on_removal()");
  CHECK(sw.removed_splits == sd.removed_splits);
  CHECK(sw.splits == sd.splits);
  const std::vector<Key> k_default = keys(by_default, omap), k_watched = keys(watched, wmap);
  REQUIRE(k_default.size() == k_watched.size());
  std::size_t differ = 0;
  std::string first;
  for(std::size_t i = 0; i < k_default.size(); ++i)
    if(k_default[i] != k_watched[i] && differ++ == 0)
      for(const Key& key : {k_default[i], k_watched[i]})
        for(const double x : key)
          first += (std::ostringstream() << std::setprecision(17) << x).str() + (&x == &key.back() ? "\n" : " ");
  INFO("first difference (default visitor, then a visitor with on_removal()):\n" << first);
  CHECK(differ == 0);
}

/// The filter of the removal of redundant split vertices, `merged_sub_edge_may_be_delaunay()`,
/// is a necessary condition: on a real mesh refined with every split kept, no split vertex it
/// rejects is removable by a type-I collapse or a type-II removal along its input edge, either
/// way. It must also reject most of them (its purpose) and let the removable ones through.
template <class Mesh>
void redundant_split_filter_is_necessary(const std::string& file, const std::string& tag)
{
  typedef Mesh_types<Mesh> MT;
  typedef typename MT::VD VD;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor ED;
  INFO(tag << " " << file << " filter of the redundant splits");
  Mesh tm = load_mesh<Mesh>(file);
  std::set<std::pair<VD, VD> > input_edges;
  for(const ED e : edges(tm)) {
    const VD a = source(halfedge(e, tm), tm), b = target(halfedge(e, tm), tm);
    input_edges.insert(std::minmax(a, b));
  }
  auto omap = get(CGAL::dynamic_vertex_property_t<typename MT::Origin>(), tm);
  const DM::Refinement_statistics st =
      DM::refine_to_delaunay_mesh(tm, DMP::remove_redundant_splits(false).vertex_origin_map(omap));
  REQUIRE(st.splits > 100);
  const auto null = boost::graph_traits<Mesh>::null_vertex();
  const auto is_split = [&](VD v) { return get(omap, v).source != null; };
  const auto is_input_vertex = [&](VD v) { return !is_split(v); };
  const auto ends = [&](VD v) { return std::minmax(get(omap, v).source, get(omap, v).target); };
  const auto on_input_edge = [&](ED e) { // both ends on one input edge, along it
    const VD x = source(halfedge(e, tm), tm), y = target(halfedge(e, tm), tm);
    if(!is_split(x) && !is_split(y))
      return input_edges.count(std::minmax(x, y)) > 0;
    if(is_split(x) && is_split(y))
      return ends(x) == ends(y);
    const VD s = is_split(x) ? x : y, o = is_split(x) ? y : x;
    return o == get(omap, s).source || o == get(omap, s).target;
  };
  const typename MT::Traits traits;
  const auto vpm = default_vpm(tm);
  std::size_t rejected = 0, passed = 0, removable = 0;
  std::vector<std::array<VD, 2> > flips;
  for(const VD s : vertices(tm)) {
    if(!is_split(s))
      continue;
    std::vector<typename MT::HD> lines;
    for(const auto g : CGAL::halfedges_around_source(s, tm))
      if(on_input_edge(edge(g, tm)))
        lines.push_back(g);
    REQUIRE(lines.size() == 2);
    const bool may = DM::internal::merged_sub_edge_may_be_delaunay(s, target(lines[0], tm), target(lines[1], tm),
                                                                   tm, vpm, traits);
    bool can = false;
    double d2 = 0.;
    for(const auto g : lines)
      can = can || DM::internal::is_type_I_collapse(g, tm, vpm, traits, is_input_vertex, on_input_edge) ||
            DM::internal::is_type_II_collapse(g, tm, vpm, traits, is_input_vertex, on_input_edge, flips, d2, 0,
                                              false, true);
    ++(may ? passed : rejected);
    removable += can ? 1 : 0;
    if(can)
      CHECK(may);
  }
  INFO("split vertices " << st.splits << ": rejected " << rejected << ", passed " << passed << ", removable "
                         << removable);
  CHECK(removable > 0);
  CHECK(rejected > passed);
}

template <class Mesh>
void hand_built_all(const std::string& tag)
{
  SECTION("one redundant split vertex, or none") { hand_built_redundant_split<Mesh>(tag); }
  SECTION("toy model") { hand_built_toy_model<Mesh>(tag); }
  SECTION("butterfly") { hand_built_butterfly<Mesh>(tag); }
  SECTION("badly triangulated box") { hand_built_box<Mesh>(tag); }
  SECTION("obtuse strips") { hand_built_strips<Mesh>(tag); }
  SECTION("components") { hand_built_components<Mesh>(tag); }
  SECTION("torus") { hand_built_torus<Mesh>(tag); }
  SECTION("already Delaunay: nothing to do") {
    // a regular octahedron: every angle is 60 degrees
    Mesh tm = build_mesh<Mesh>(bipyramid({{{1., 0.}}, {{0., 1.}}, {{-1., 0.}}, {{0., -1.}}}, {{0., 0., 1.}},
                                         {{0., 0., -1.}}));
    REQUIRE(exact_delaunay_report(tm).nld() == 0);
    const auto st = refine_and_check(tm, tag + " octahedron");
    CHECK(st.splits == 0);
    CHECK(st.flips == 0);
  }
}

template <class Mesh>
void real_mesh(const std::string& file, const std::string& tag)
{
  Mesh tm = load_mesh<Mesh>(file);
  refine_and_check(tm, tag + " " + file);
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_REFINE_CHECKS_H
