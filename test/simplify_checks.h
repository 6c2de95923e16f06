// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Post-conditions of simplify_delaunay_mesh(), templated on the mesh type (and through it on the
// kernel). Points are compared exactly (converted to Simple_cartesian<Exact_rational>), never by
// vertex descriptor: a collapse may keep either descriptor of the edge.
//
//  - the output is a Delaunay mesh by the independent exact checker of test_utils.h, valid, with
//    the input's Euler characteristic, boundary cycles and components;
//  - every output point is exactly an input point;
//  - the statistics agree with the mesh and with the removals reported to the visitor
//    (type I + type II = removed vertices, whatever the type-II implementation does);
//  - point sets and face sets (as sets of point triples) to compare two results;
//  - Placement::OPTIMAL (check_optimal_placement()): the same properties, except that an output
//    point may be one recorded in a moved Removal (exactly its doubles), with levels, replay,
//    constraints and maximum_error.

#ifndef DELAUNAY_MESH_TEST_SIMPLIFY_CHECKS_H
#define DELAUNAY_MESH_TEST_SIMPLIFY_CHECKS_H

#include "refine_checks.h"

#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Random.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <chrono>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace dmt {

// ------------------------------------------------------------------------------------------------
// Exact point and face sets.
// ------------------------------------------------------------------------------------------------

struct Less_exact_point
{
  bool operator()(const EPoint& a, const EPoint& b) const { return CGAL::compare_xyz(a, b) == CGAL::SMALLER; }
};
typedef std::set<EPoint, Less_exact_point> Exact_point_set;
typedef std::array<EPoint, 3> Exact_triangle;

struct Less_exact_triangle
{
  bool operator()(const Exact_triangle& a, const Exact_triangle& b) const
  {
    const Less_exact_point less;
    for(int i = 0; i < 3; ++i) {
      if(less(a[i], b[i]))
        return true;
      if(less(b[i], a[i]))
        return false;
    }
    return false;
  }
};
typedef std::set<Exact_triangle, Less_exact_triangle> Exact_face_set;

/// The exact points of the vertices of `tm` that have an incident halfedge.
template <class Mesh>
Exact_point_set exact_point_set(const Mesh& tm)
{
  const auto vpm = default_vpm(tm);
  Exact_point_set s;
  for(auto v : vertices(tm))
    if(halfedge(v, tm) != boost::graph_traits<Mesh>::null_halfedge())
      s.insert(to_exact(get(vpm, v)));
  return s;
}

/// Each face as its three exact points, rotated (orientation kept) to start at the smallest.
template <class Mesh>
Exact_face_set exact_face_set(const Mesh& tm)
{
  const auto vpm = default_vpm(tm);
  const Less_exact_point less;
  Exact_face_set s;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    Exact_triangle t{{to_exact(get(vpm, source(h, tm))), to_exact(get(vpm, target(h, tm))),
                      to_exact(get(vpm, target(next(h, tm), tm)))}};
    int m = 0;
    for(int i = 1; i < 3; ++i)
      if(less(t[i], t[m]))
        m = i;
    std::rotate(t.begin(), t.begin() + m, t.end());
    s.insert(t);
  }
  return s;
}

/// Whether two meshes have the same points and the same oriented faces (as point triples).
template <class MeshA, class MeshB>
bool same_geometry(const MeshA& a, const MeshB& b, std::string* why = nullptr)
{
  const Exact_point_set pa = exact_point_set(a), pb = exact_point_set(b);
  if(pa.size() != pb.size() || !std::equal(pa.begin(), pa.end(), pb.begin())) {
    if(why)
      *why = "point sets differ (" + std::to_string(pa.size()) + " vs " + std::to_string(pb.size()) + " points)";
    return false;
  }
  const Exact_face_set fa = exact_face_set(a), fb = exact_face_set(b);
  if(fa.size() != fb.size() || !std::equal(fa.begin(), fa.end(), fb.begin())) {
    if(why) {
      std::vector<Exact_triangle> only_a;
      std::set_difference(fa.begin(), fa.end(), fb.begin(), fb.end(), std::back_inserter(only_a),
                          Less_exact_triangle());
      *why = "face sets differ (" + std::to_string(fa.size()) + " vs " + std::to_string(fb.size()) + " faces, " +
             std::to_string(only_a.size()) + " only in the first)";
    }
    return false;
  }
  return true;
}

/// Surface_mesh: drop removed elements; other mesh types: nothing to do.
template <class Mesh>
auto collect_garbage_if_any(Mesh& tm, int) -> decltype(tm.collect_garbage(), void())
{
  tm.collect_garbage();
}
template <class Mesh>
void collect_garbage_if_any(Mesh&, long)
{}
template <class Mesh>
void collect_garbage_if_any(Mesh& tm)
{
  collect_garbage_if_any(tm, 0);
}

template <class Mesh>
std::size_t live_vertices(const Mesh& tm)
{
  const Topology t = topology(tm);
  return t.vertices - t.isolated;
}

// ------------------------------------------------------------------------------------------------
// A visitor that records every removal and copies the mesh at each level; its state is behind a
// shared pointer (visitors are copied).
// ------------------------------------------------------------------------------------------------

template <class Mesh>
struct Level_copier : public DM::Default_simplification_visitor
{
  struct State
  {
    DM::Simplification_sequence sequence;
    std::map<std::size_t, Mesh> levels;    // vertex count -> fresh copy of the mesh
    std::vector<std::size_t> level_calls;  // in the order of the calls
    std::vector<std::size_t> removals_at_level;
  };
  std::shared_ptr<State> state = std::make_shared<State>();

  void on_removal(const DM::Removal& r) { state->sequence.removals.push_back(r); }
  template <class TM>
  void on_level(std::size_t n, const TM& tm)
  {
    Mesh copy;
    CGAL::copy_face_graph(tm, copy);
    state->levels[n] = std::move(copy);
    state->level_calls.push_back(n);
    state->removals_at_level.push_back(state->sequence.removals.size());
  }
};

// ------------------------------------------------------------------------------------------------
// The post-conditions.
// ------------------------------------------------------------------------------------------------

/// What is kept of the input to check a simplification.
struct Simplification_input
{
  Topology topo;
  Exact_point_set points;
  std::size_t live = 0;
};

template <class Mesh>
Simplification_input take_simplification_input(const Mesh& tm)
{
  Simplification_input in;
  in.topo = topology(tm);
  in.points = exact_point_set(tm);
  in.live = in.topo.vertices - in.topo.isolated;
  return in;
}

/// Checks a mesh that must be a Delaunay mesh on the input's surface topology, made of input points
/// (or, with `moved`, of input points and points of `moved`).
/// Checks that `tm` is a valid triangle mesh, a Delaunay mesh by the independent exact checker and by
/// the library, with the Euler characteristic, boundary cycles and components of `topo`.
template <class Mesh>
void check_delaunay_mesh_of_topology(const Mesh& tm, const Topology& topo)
{
  const Topology after = topology(tm);
  CHECK(is_valid_ignoring_isolated(tm));
  CHECK(CGAL::is_triangle_mesh(tm));
  const Exact_report rep = exact_delaunay_report(tm);
  INFO("first problem: " << rep.first_problem);
  CHECK(rep.interior_nld == 0);
  CHECK(rep.boundary_nld == 0);
  CHECK(rep.degenerate_faces == 0);
  CHECK(DM::is_delaunay_mesh(tm));
  CHECK(after.euler() == topo.euler());
  CHECK(after.boundary_cycles == topo.boundary_cycles);
  CHECK(after.components == topo.components);
}

template <class Mesh>
void check_simplified_mesh(const Mesh& tm, const Simplification_input& in, const std::string& what,
                           const Exact_point_set* moved = nullptr)
{
  INFO(what);
  check_delaunay_mesh_of_topology(tm, in.topo);
  std::size_t foreign = 0;
  for(const EPoint& p : exact_point_set(tm))
    if(!in.points.count(p) && !(moved && moved->count(p)))
      ++foreign;
  CHECK(foreign == 0); // every output point is exactly an input point (or a recorded new one)
}

/// The exact points recorded by the moved removals of `seq`.
inline Exact_point_set moved_points(const DM::Simplification_sequence& seq)
{
  Exact_point_set s;
  for(const DM::Removal& r : seq.removals)
    if(r.moved)
      s.insert(EPoint(ET(r.point[0]), ET(r.point[1]), ET(r.point[2])));
  return s;
}

/// Checks the statistics and the recorded removals of one run against the mesh.
template <class Mesh>
void check_simplification(const Mesh& tm, const Simplification_input& in, const DM::Simplification_statistics& st,
                          const DM::Simplification_sequence& seq, std::size_t target, const std::string& what,
                          const Exact_point_set* moved = nullptr)
{
  const std::size_t out = live_vertices(tm);
  INFO(what << ", target " << target << ": V " << in.live << " -> " << out << ", type I " << st.type_I_removals
            << ", type II " << st.type_II_removals << ", stop " << int(st.stop));
  CHECK(st.input_vertices == in.live);
  CHECK(st.output_vertices == out);
  CHECK(st.type_I_removals + st.type_II_removals == in.live - out);
  if(st.stop == DM::Simplification_stop::TARGET_REACHED)
    CHECK(out == target);
  else
    CHECK(out > target);
  CHECK(out >= target);

  // the removals reported to the visitor
  CHECK(seq.removals.size() == in.live - out);
  std::size_t type1 = 0, type2 = 0, bad_type = 0, twice = 0, onto_removed = 0, self = 0, n_moved = 0;
  std::set<std::size_t> removed;
  for(const DM::Removal& r : seq.removals) {
    if(r.type == DM::Removal_type::TYPE_I) {
      ++type1;
      if(!r.flips.empty())
        ++bad_type;
    } else if(r.type == DM::Removal_type::TYPE_II) {
      ++type2;
    } else {
      ++bad_type;
    }
    if(r.moved) {
      ++n_moved;
      if(r.type != DM::Removal_type::TYPE_I)
        ++bad_type; // type II is a half-edge collapse with either placement
    }
    if(r.removed == r.kept)
      ++self;
    if(removed.count(r.kept))
      ++onto_removed;
    if(!removed.insert(r.removed).second)
      ++twice;
  }
  CHECK(type1 == st.type_I_removals);
  CHECK(type2 == st.type_II_removals);
  CHECK(n_moved == st.relocations);
  if(!moved)
    CHECK(n_moved == 0);
  CHECK(bad_type == 0);
  CHECK(self == 0);
  CHECK(twice == 0);
  CHECK(onto_removed == 0);
  if(!seq.removals.empty())
    CHECK(seq.removals.back().error == st.final_error);

  check_simplified_mesh(tm, in, what, moved);
}

/// The half-edge collapses of `tm` (no vertex constrained, no feature edge) that are type-I or
/// type-II removals, type II also with flips beyond the hole and from a triangulation cut by ears,
/// as the simplification tries them once stuck: none may be left when it stops with
/// Simplification_stop::NO_REMOVABLE_VERTEX.
template <class Mesh>
std::size_t removable_half_edge_collapses(const Mesh& tm)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  typedef typename CGAL::Kernel_traits<typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel Kernel;
  const DM::Delaunay_mesh_traits_3<Kernel> traits;
  const auto vpm = get(CGAL::vertex_point, tm);
  const auto no_fixed = [](vertex_descriptor) { return false; };
  const auto no_feature = [](edge_descriptor) { return false; };
  std::size_t n = 0;
  std::vector<std::array<vertex_descriptor, 2> > flips;
  for(const auto g : halfedges(tm)) {
    double d2 = 0.;
    if(DM::internal::is_type_I_collapse(g, tm, vpm, traits, no_fixed, no_feature) ||
       DM::internal::is_type_II_collapse(g, tm, vpm, traits, no_fixed, no_feature, flips, d2,
                                         DM::internal::stuck_max_absorbed_triangles, true))
      ++n;
  }
  return n;
}

/// A vertex no fan of whose hole is proper: v at the centre of a star of 5 tips (radius 3) and 5
/// inner corners (radius 1), turned by `rotation` (x, y, z Euler angles, in general position when
/// they are not 0), the star's sides on the boundary. No half-edge collapse of v is type I, nor
/// type II from the fan of the kept vertex; with a triangulation cut by ears every one is, and the
/// collapse and flips it records, applied to the mesh, give 8 triangles turned as before (along the
/// star's axis), every edge locally Delaunay (exact checker), the boundary and the area kept.
template <class Mesh>
void check_star_hole_removal(const std::array<double, 3>& rotation, const std::string& tag)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<Mesh>::halfedge_descriptor halfedge_descriptor;
  typedef typename CGAL::Kernel_traits<typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::const_type>::value_type>::Kernel Kernel;
  INFO(tag << ": star hole, rotation " << rotation[0] << " " << rotation[1] << " " << rotation[2]);
  const double pi = 3.14159265358979323846;
  const auto turn = [&rotation](std::array<double, 3> p) {
    for(int axis = 0; axis < 3; ++axis) {
      const double c = std::cos(rotation[axis]), s = std::sin(rotation[axis]);
      const int i = (axis + 1) % 3, j = (axis + 2) % 3;
      const double pi_ = c * p[i] - s * p[j], pj = s * p[i] + c * p[j];
      p[i] = pi_;
      p[j] = pj;
    }
    return p;
  };
  Soup soup;
  const std::array<double, 3> c = turn({{0., 0., 0.}});
  soup.add(c[0], c[1], c[2]);
  for(int j = 0; j < 10; ++j) {
    const double r = (j % 2 == 0) ? 3. : 1., a = pi * j / 5.;
    const std::array<double, 3> p = turn({{r * std::cos(a), r * std::sin(a), 0.}});
    soup.add(p[0], p[1], p[2]);
  }
  for(std::size_t j = 0; j < 10; ++j)
    soup.faces.push_back({0, 1 + j, 1 + (j + 1) % 10});
  Mesh tm = build_mesh<Mesh>(soup);
  const std::array<double, 3> axis = turn({{0., 0., 1.}});
  const auto vpm = get(CGAL::vertex_point, tm);
  vertex_descriptor v = boost::graph_traits<Mesh>::null_vertex();
  for(const vertex_descriptor x : vertices(tm))
    if(!CGAL::is_border(x, tm))
      v = x;
  REQUIRE(v != boost::graph_traits<Mesh>::null_vertex());
  const DM::Delaunay_mesh_traits_3<Kernel> traits;
  const auto no_fixed = [](vertex_descriptor) { return false; };
  const auto no_feature = [](edge_descriptor) { return false; };
  std::vector<std::array<vertex_descriptor, 2> > flips;
  halfedge_descriptor chosen = boost::graph_traits<Mesh>::null_halfedge();
  std::vector<std::array<vertex_descriptor, 2> > chosen_flips;
  for(const halfedge_descriptor g : CGAL::halfedges_around_source(v, tm)) {
    double d2 = 0.;
    CHECK(!DM::internal::is_type_I_collapse(g, tm, vpm, traits, no_fixed, no_feature));
    CHECK(!DM::internal::is_type_II_collapse(g, tm, vpm, traits, no_fixed, no_feature, flips, d2, 0, false));
    const bool ok = DM::internal::is_type_II_collapse(g, tm, vpm, traits, no_fixed, no_feature, flips, d2, 0, true);
    CHECK(ok);
    CHECK(d2 <= 1e-20); // a planar hole: the old centroids lie on the new triangles
    if(ok && chosen == boost::graph_traits<Mesh>::null_halfedge()) {
      chosen = g;
      chosen_flips = flips;
    }
  }
  REQUIRE(chosen != boost::graph_traits<Mesh>::null_halfedge());
  const double area_before = CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm));
  const vertex_descriptor w = target(chosen, tm);
  const auto pw = get(vpm, w);
  const vertex_descriptor kept = CGAL::Euler::collapse_edge(edge(chosen, tm), tm); // may be v's descriptor
  put(vpm, kept, pw);
  for(const auto& f : chosen_flips) {
    const vertex_descriptor a = (f[0] == w) ? kept : f[0], b = (f[1] == w) ? kept : f[1];
    const auto h = halfedge(a, b, tm);
    REQUIRE(h.second);
    CGAL::Euler::flip_edge(h.first, tm);
  }
  collect_garbage_if_any(tm);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  CHECK(faces(tm).size() == 8);
  CHECK(live_vertices(tm) == 10);
  CHECK(count_boundary_cycles(tm) == 1);
  const Exact_report rep = exact_delaunay_report(tm);
  CHECK(rep.interior_nld == 0);
  CHECK(rep.boundary_nld == 0);
  CHECK(rep.degenerate_faces == 0);
  for(const auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const auto n = CGAL::normal(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)));
    CHECK(CGAL::to_double(n.x()) * axis[0] + CGAL::to_double(n.y()) * axis[1] + CGAL::to_double(n.z()) * axis[2] > 0.);
  }
  CHECK(std::abs(CGAL::to_double(CGAL::Polygon_mesh_processing::area(tm)) - area_before) <
        1e-12 * area_before);
}

/// Simplifies `tm` (a Delaunay mesh) to `target` vertices with `base_np` plus a recording visitor,
/// checks everything, and returns the statistics (and the removals in `seq_out` if given).
template <class Mesh, class NP>
DM::Simplification_statistics simplify_and_check(Mesh& tm, std::size_t target, const std::string& what,
                                                 const NP& base_np, DM::Simplification_sequence* seq_out = nullptr)
{
  INFO(what << ", target " << target);
  REQUIRE(exact_delaunay_report(tm).delaunay());
  const Simplification_input in = take_simplification_input(tm);
  DM::Simplification_sequence seq;
  DM::Simplification_statistics st;
  const auto t0 = std::chrono::steady_clock::now();
  REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(
                      tm, DMP::target_number_of_vertices(target, base_np).visitor(DM::Simplification_recorder(seq))));
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  collect_garbage_if_any(tm);
  std::cout << "  " << what << ": V " << in.live << " -> " << st.output_vertices << " (target " << target
            << "), type I " << st.type_I_removals << ", type II " << st.type_II_removals << ", stop "
            << int(st.stop) << ", final error " << st.final_error << ", " << secs << " s" << std::endl;
  check_simplification(tm, in, st, seq, target, what);
  if(seq_out)
    *seq_out = seq;
  return st;
}

template <class Mesh>
DM::Simplification_statistics simplify_and_check(Mesh& tm, std::size_t target, const std::string& what)
{
  return simplify_and_check(tm, target, what, DMP::default_values());
}

/// Loads `name`, refines it to a Delaunay mesh (and drops removed elements).
template <class Mesh>
Mesh refined_mesh(const std::string& name)
{
  Mesh tm = load_mesh<Mesh>(name);
  DM::refine_to_delaunay_mesh(tm);
  collect_garbage_if_any(tm);
  return tm;
}

/// Refines `name`, then simplifies copies at each fraction of its vertex count; on closed meshes
/// the target must be reached.
template <class Mesh>
void refine_and_simplify_fractions(const std::string& name, const std::vector<double>& fractions,
                                   const std::string& tag)
{
  const Mesh refined = refined_mesh<Mesh>(name);
  const bool closed = count_boundary_cycles(refined) == 0;
  for(double fraction : fractions) {
    Mesh tm = refined;
    const std::size_t target = std::size_t(fraction * double(live_vertices(refined)));
    const auto st = simplify_and_check(tm, target, tag + " " + name + " at " + std::to_string(int(100 * fraction)) + " %");
    if(closed)
      CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
  }
}

/// Placement::OPTIMAL on the refined `name`, in one TU per kernel x mesh type:
///  1. to 10 % with levels at 50 % and 25 %: every level and the result are Delaunay (exact
///     checker), valid, of the input's topology, made of input points and recorded new points
///     (exactly their doubles), some vertices did move, the target is reached on a closed mesh,
///     and replay_simplification() on a copy of the refined mesh rebuilds every level and the
///     result with the same points and faces, exactly;
///  2. with every 13th vertex constrained and the edges between vertices of even position as
///     feature lines: the same, and every constrained vertex and every corner of the lines
///     (a vertex on 1 or more than 2 boundary or feature edges) keeps its exact point;
///  3. with maximum_error at a quarter of the error of the last removal of 1: stops on the bound.
template <class Mesh>
void check_optimal_placement(const std::string& name, const std::string& tag)
{
  const Mesh refined = refined_mesh<Mesh>(name);
  const std::size_t n = live_vertices(refined);
  const bool closed = count_boundary_cycles(refined) == 0;
  const Simplification_input in = take_simplification_input(refined);
  const auto optimal = DMP::placement(DM::Placement::OPTIMAL);
  const std::string what = tag + " " + name + ", optimal placement";
  double final_error = 0.;

  { // 1. levels and replay
    INFO(what << ": levels and replay");
    Mesh tm = refined;
    Level_copier<Mesh> copier;
    const std::size_t target = n / 10;
    const std::vector<std::size_t> levels{n / 2, n / 4, target};
    DM::Simplification_statistics st;
    REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(tm, DMP::levels(levels, optimal).visitor(copier)));
    collect_garbage_if_any(tm);
    const DM::Simplification_sequence& seq = copier.state->sequence;
    const Exact_point_set moved = moved_points(seq);
    std::cout << "  " << what << ": V " << n << " -> " << st.output_vertices << ", type I " << st.type_I_removals
              << " (" << st.relocations << " moved), type II " << st.type_II_removals << std::endl;
    check_simplification(tm, in, st, seq, target, what, &moved);
    CHECK(st.relocations > 0);
    CHECK(!moved.empty());
    if(closed)
      CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
    final_error = st.final_error;
    std::map<std::size_t, const Mesh*> expected;
    for(const auto& level : copier.state->levels)
      expected[level.first] = &level.second;
    if(st.stop == DM::Simplification_stop::TARGET_REACHED)
      CHECK(expected.size() == levels.size());
    for(const auto& level : expected) {
      INFO("level " << level.first);
      check_simplified_mesh(*level.second, in, what + " level", &moved);
      Mesh replayed = refined;
      DM::replay_simplification(replayed, seq, level.first);
      collect_garbage_if_any(replayed);
      std::string why;
      CHECK(same_geometry(replayed, *level.second, &why));
      INFO(why);
      CHECK(live_vertices(replayed) == level.first);
    }
  }

  { // 2. constraints
    INFO(what << ": constraints");
    Mesh tm = refined;
    const auto vpm = get(CGAL::vertex_point, tm);
    auto fixed = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
    auto position = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
    auto feature = get(CGAL::dynamic_edge_property_t<bool>(), tm);
    Exact_point_set kept;
    std::size_t k = 0;
    for(const auto v : vertices(tm)) {
      put(position, v, k);
      put(fixed, v, k % 13 == 0);
      if(k % 13 == 0)
        kept.insert(to_exact(get(vpm, v)));
      ++k;
    }
    std::size_t n_features = 0;
    for(const auto e : edges(tm)) {
      const bool f = get(position, source(halfedge(e, tm), tm)) % 2 == 0 &&
                     get(position, target(halfedge(e, tm), tm)) % 2 == 0;
      put(feature, e, f);
      n_features += f ? 1 : 0;
    }
    std::size_t corners = 0;
    for(const auto v : vertices(tm)) {
      std::size_t lines = 0;
      for(const auto h : CGAL::halfedges_around_target(v, tm))
        if(CGAL::is_border_edge(h, tm) || get(feature, edge(h, tm)))
          ++lines;
      if(lines != 0 && lines != 2) {
        kept.insert(to_exact(get(vpm, v)));
        ++corners;
      }
    }
    CHECK(n_features > 0);
    CHECK(corners > 0);
    DM::Simplification_sequence seq;
    DM::Simplification_statistics st;
    const std::size_t target = n / 10;
    REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(
                        tm, DMP::target_number_of_vertices(target, optimal)
                                .vertex_is_constrained_map(fixed)
                                .edge_is_constrained_map(feature)
                                .visitor(DM::Simplification_recorder(seq))));
    collect_garbage_if_any(tm);
    const Exact_point_set moved = moved_points(seq);
    check_simplification(tm, in, st, seq, target, what + " with constraints", &moved);
    CHECK(st.relocations > 0);
    const Exact_point_set left = exact_point_set(tm);
    std::size_t lost = 0;
    for(const EPoint& p : kept)
      if(!left.count(p))
        ++lost;
    CHECK(lost == 0); // constrained vertices and corners keep their exact points
  }

  { // 3. maximum_error
    INFO(what << ": maximum_error");
    REQUIRE(final_error > 0.);
    Mesh tm = refined;
    const double bound = 0.25 * final_error;
    DM::Simplification_statistics st;
    REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(tm, DMP::maximum_error(bound, optimal).target_number_of_vertices(n / 10)));
    collect_garbage_if_any(tm);
    CHECK(st.stop == DM::Simplification_stop::ERROR_BOUND);
    CHECK(st.final_error <= bound);
    CHECK(st.output_vertices > n / 10);
    CHECK(exact_delaunay_report(tm).delaunay());
  }
}

/// The largest distance from a boundary vertex of `before` to the boundary edges of `after`
/// (double arithmetic, every pair), relative to the diagonal of the bounding box of `before`.
template <class Mesh>
double boundary_deviation(const Mesh& before, const Mesh& after)
{
  typedef CGAL::Simple_cartesian<double> DK;
  const auto D = [](const auto& p) {
    return DK::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  std::vector<DK::Segment_3> segments;
  for(const auto h : halfedges(after))
    if(CGAL::is_border(h, after))
      segments.emplace_back(D(get(CGAL::vertex_point, after, source(h, after))),
                            D(get(CGAL::vertex_point, after, target(h, after))));
  double worst = 0.;
  for(const auto v : vertices(before)) {
    if(!CGAL::is_border(v, before))
      continue;
    const DK::Point_3 p = D(get(CGAL::vertex_point, before, v));
    double best = std::numeric_limits<double>::infinity();
    for(const DK::Segment_3& sg : segments)
      best = (std::min)(best, CGAL::squared_distance(p, sg));
    worst = (std::max)(worst, best);
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(before);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  return std::sqrt(worst) / diagonal;
}

/// The boundary planes of the quadrics (internal/quadrics.h, Quadric::of_boundary_edge()): the
/// refined `holes.off` (304 boundary edges on 8 holes and an outer border), simplified to half its
/// vertices, keeps its boundary within 0.1 % of its bounding-box diagonal, with either placement.
/// Measured with Surface_mesh<Epick>: 0.027 % (half-edge) and 0.020 % (optimal); without the
/// boundary planes 0.57 % and 0.44 % (a boundary vertex then costs only the planes of its faces,
/// and the borders of the holes were cut short); simplify_benchmark: Hausdorff 4.0 -> 1.16 per
/// mille at this target.
template <class Mesh>
void boundary_planes_keep_the_boundary(const std::string& tag)
{
  const Mesh refined = refined_mesh<Mesh>("holes.off");
  REQUIRE(count_boundary_cycles(refined) >= 2);
  for(const DM::Placement placement : {DM::Placement::HALF_EDGE, DM::Placement::OPTIMAL}) {
    const std::string what = tag + " holes.off, " + (placement == DM::Placement::HALF_EDGE ? "half-edge" : "optimal");
    Mesh tm = refined;
    const Simplification_input in = take_simplification_input(tm);
    DM::Simplification_sequence seq;
    DM::Simplification_statistics st;
    REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(in.live / 2, DMP::placement(placement))
                                                              .visitor(DM::Simplification_recorder(seq))));
    collect_garbage_if_any(tm);
    const Exact_point_set moved = moved_points(seq);
    check_simplification(tm, in, st, seq, in.live / 2, what, &moved);
    const double deviation = boundary_deviation(refined, tm);
    INFO(what << ": boundary deviation " << 100. * deviation << " % of the diagonal");
    std::cout << "  " << what << ": boundary deviation " << 100. * deviation << " % of the diagonal" << std::endl;
    CHECK(deviation < 1e-3);
  }
}

/// The reasons recorded by a failed is_type_I_collapse() (Type_I_failure) are sound: on the refined
/// `name`, every half-edge collapse and every collapse to the rounded midpoint of its edge is
/// tested with its reason recorded; type_I_collapse_fails_again() must confirm every recorded
/// failure on the unchanged mesh. Then the mesh is changed around them (every 7th interior edge
/// whose flip makes no edge twice is flipped, every 5th vertex moved by a few percent of an edge
/// length), and wherever type_I_collapse_fails_again() still claims a failure, the full test must
/// fail too. Some claims must survive the changes and some must be withdrawn, so both branches run.
template <class Mesh>
void check_type_I_failure_reasons(const std::string& name, const std::string& tag)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  typedef typename boost::graph_traits<Mesh>::edge_descriptor edge_descriptor;
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  typedef DM::internal::Type_I_failure<vertex_descriptor> Failure;
  INFO(tag << " " << name);
  Mesh tm = refined_mesh<Mesh>(name);
  const DM::Delaunay_mesh_traits_3<Kernel> traits;
  auto vpm = get(CGAL::vertex_point, tm);
  const auto no_fixed = [](vertex_descriptor) { return false; };
  const auto no_feature = [](edge_descriptor) { return false; };
  struct Recorded
  {
    vertex_descriptor v, w;
    bool moved;
    Point p;
    Failure why;
  };
  const auto midpoint = [&](vertex_descriptor v, vertex_descriptor w) {
    const auto a = get(vpm, v), b = get(vpm, w);
    return Point(0.5 * (CGAL::to_double(a.x()) + CGAL::to_double(b.x())), 0.5 * (CGAL::to_double(a.y()) + CGAL::to_double(b.y())),
                 0.5 * (CGAL::to_double(a.z()) + CGAL::to_double(b.z())));
  };
  std::vector<Recorded> failures;
  std::size_t spokes = 0, sides = 0;
  for(const auto g : halfedges(tm)) {
    for(const bool moved : {false, true}) {
      Recorded r{source(g, tm), target(g, tm), moved, midpoint(source(g, tm), target(g, tm)), Failure()};
      if(DM::internal::is_type_I_collapse(g, tm, vpm, traits, no_fixed, no_feature, moved ? &r.p : nullptr, &r.why))
        continue;
      if(r.why.kind == Failure::NONE)
        continue;
      REQUIRE(DM::internal::type_I_collapse_fails_again(g, tm, vpm, traits, r.why, moved ? &r.p : nullptr));
      (r.why.kind == Failure::SPOKE ? spokes : sides) += 1;
      failures.push_back(r);
    }
  }
  std::cout << "  " << tag << " " << name << ": " << failures.size() << " failed collapses with a reason (" << spokes
            << " spokes, " << sides << " sides)" << std::endl;
  REQUIRE(spokes > 0);
  REQUIRE(sides > 0);

  // change the mesh around them
  std::size_t k = 0;
  std::vector<edge_descriptor> to_flip;
  for(const auto e : edges(tm))
    if(++k % 7 == 0 && !is_border_edge(halfedge(e, tm), tm))
      to_flip.push_back(e);
  for(const auto e : to_flip) {
    const auto h = halfedge(e, tm);
    const auto c = target(next(h, tm), tm), d = target(next(opposite(h, tm), tm), tm);
    if(c != d && !halfedge(c, d, tm).second && degree(source(h, tm), tm) > 3 && degree(target(h, tm), tm) > 3)
      CGAL::Euler::flip_edge(h, tm);
  }
  CGAL::Random random(17);
  k = 0;
  for(const auto v : vertices(tm)) {
    if(++k % 5 != 0)
      continue;
    const auto p = get(vpm, v);
    const auto q = get(vpm, target(next(halfedge(v, tm), tm), tm));
    const double l = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, q)));
    put(vpm, v, Point(CGAL::to_double(p.x()) + random.get_double(-0.05, 0.05) * l,
                      CGAL::to_double(p.y()) + random.get_double(-0.05, 0.05) * l,
                      CGAL::to_double(p.z()) + random.get_double(-0.05, 0.05) * l));
  }
  REQUIRE(CGAL::is_valid_polygon_mesh(tm));

  std::size_t kept = 0, withdrawn = 0, contradicted = 0;
  for(const Recorded& r : failures) {
    const auto h = halfedge(r.v, r.w, tm);
    if(!h.second)
      continue; // the edge was flipped away
    if(DM::internal::type_I_collapse_fails_again(h.first, tm, vpm, traits, r.why, r.moved ? &r.p : nullptr)) {
      ++kept;
      if(DM::internal::is_type_I_collapse(h.first, tm, vpm, traits, no_fixed, no_feature, r.moved ? &r.p : nullptr))
        ++contradicted;
    } else {
      ++withdrawn;
    }
  }
  std::cout << "  after the changes: " << kept << " failures confirmed, " << withdrawn << " withdrawn, " << contradicted
            << " contradicted by the full test" << std::endl;
  CHECK(contradicted == 0);
  CHECK(kept > 0);
  CHECK(withdrawn > 0);
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_SIMPLIFY_CHECKS_H
