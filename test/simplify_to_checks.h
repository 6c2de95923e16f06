// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Post-conditions of simplify_to_delaunay_mesh() (Garland-Heckbert collapse below the target,
// refinement, Delaunay removals to the target), templated on the mesh type and through it on the
// kernel; needs Eigen. On a raw input mesh and on its Delaunay mesh:
//  - the output is a Delaunay mesh by the independent exact checker, valid, with the input's Euler
//    characteristic, boundary cycles and components, at exactly the target on a closed mesh;
//  - the statistics add up (input - collapsed + splits - removals = output) and match the mesh;
//  - every output vertex is near the input surface and every input vertex near the output one
//    (distances through AABB trees on doubles, relative to the bounding-box diagonal);
//  - at the input's vertex count, and on a tetrahedron, where only the last resort (no collapse)
//    applies and keeps the mesh as it is;
//  - a bad target or a bad input is refused before the mesh is touched.

#ifndef DELAUNAY_MESH_TEST_SIMPLIFY_TO_CHECKS_H
#define DELAUNAY_MESH_TEST_SIMPLIFY_TO_CHECKS_H

#include "simplify_checks.h"

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Delaunay_mesh/simplify_to_delaunay_mesh.h>
#include <CGAL/boost/graph/generators.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace dmt {

/// The larger of the farthest vertex of `a` from the surface of `b` and of `b` from `a`, over the
/// bounding-box diagonal of `b` (computed on double copies, independently of the library's estimate).
template <class MeshA, class MeshB>
double relative_vertex_distance(const MeshA& a, const MeshB& b)
{
  typedef CGAL::Surface_mesh<Epick::Point_3> Dmesh;
  typedef CGAL::AABB_face_graph_triangle_primitive<Dmesh> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Epick, Primitive> > Tree;
  Dmesh da, db;
  CGAL::copy_face_graph(a, da);
  CGAL::copy_face_graph(b, db);
  const auto farthest = [](const Dmesh& from, const Dmesh& to) {
    Tree tree(faces(to).first, faces(to).second, to);
    tree.accelerate_distance_queries();
    double d2 = 0.;
    for(const auto v : vertices(from))
      d2 = (std::max)(d2, tree.squared_distance(from.point(v)));
    return std::sqrt(d2);
  };
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(db);
  const double diagonal = std::sqrt(CGAL::square(box.xmax() - box.xmin()) + CGAL::square(box.ymax() - box.ymin()) +
                                    CGAL::square(box.zmax() - box.zmin()));
  return (std::max)(farthest(da, db), farthest(db, da)) / diagonal;
}

/// One call on a copy of `input` to `target` vertices, and its checks.
template <class Mesh>
DM::Simplification_statistics simplify_to_and_check(const Mesh& input, std::size_t target, double max_distance,
                                                    const std::string& what)
{
  INFO(what << ", target " << target);
  // the surface of the input: its isolated vertices are not part of it, nor of the result
  Mesh surface = input;
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> isolated;
  for(const auto v : vertices(surface))
    if(halfedge(v, surface) == boost::graph_traits<Mesh>::null_halfedge())
      isolated.push_back(v);
  for(const auto v : isolated)
    remove_vertex(v, surface);
  collect_garbage_if_any(surface);
  const Topology before = topology(surface);
  const std::size_t live_before = before.vertices;
  Mesh tm = input;
  DM::Simplification_statistics st;
  REQUIRE_NOTHROW(st = DM::simplify_to_delaunay_mesh(tm, DMP::target_number_of_vertices(target)));
  collect_garbage_if_any(tm);
  const double distance = relative_vertex_distance(tm, input);
  std::cout << "  " << what << ": V " << live_before << " -> " << st.output_vertices << " (target " << target
            << "), collapsed " << st.collapsed_vertices << ", refinement splits " << st.refinement_splits
            << ", type I " << st.type_I_removals << ", type II " << st.type_II_removals << ", stop " << int(st.stop)
            << ", vertex distance " << distance << " of the diagonal, " << st.seconds << " s" << std::endl;

  const std::size_t live_after = live_vertices(tm);
  CHECK(topology(tm).isolated == 0);
  check_delaunay_mesh_of_topology(tm, before);

  CHECK(st.input_vertices == live_before);
  CHECK(st.output_vertices == live_after);
  CHECK(st.input_vertices - st.collapsed_vertices + st.refinement_splits - st.type_I_removals - st.type_II_removals ==
        st.output_vertices);
  CHECK(live_after >= target);
  if(st.stop == DM::Simplification_stop::TARGET_REACHED)
    CHECK(live_after == target);
  if(before.boundary_cycles == 0)
    CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
  CHECK(distance <= max_distance);
  return st;
}

/// The checks above on `name` (raw, then refined) at 20 % and at the vertex count of the input; the
/// last resort on a tetrahedron (no trial can collapse it: the result is the input, exactly); the
/// refusals of bad targets and of a non-finite coordinate, with the mesh unchanged.
template <class Mesh>
void check_simplify_to_delaunay_mesh(const std::string& name, const std::string& tag)
{
  const Mesh raw = load_mesh<Mesh>(name);
  const std::size_t n = live_vertices(raw);
  REQUIRE(n > 200);
  const auto st = simplify_to_and_check(raw, n / 5, 0.05, tag + " " + name + " at 20 %");
  CHECK(st.collapsed_vertices > 0); // a collapse trial was kept (the last resort makes none)

  Mesh refined = raw;
  DM::refine_to_delaunay_mesh(refined);
  collect_garbage_if_any(refined);
  simplify_to_and_check(refined, n / 5, 0.05, tag + " refined " + name + " at 20 % of the input");

  // an isolated vertex (allowed by validate_input_mesh()) does not count among the N, and is dropped
  {
    Mesh with_isolated = raw;
    const auto v = add_vertex(with_isolated);
    typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type
        P;
    put(get(CGAL::vertex_point, with_isolated), v, P(0, 0, 0));
    simplify_to_and_check(with_isolated, n / 5, 0.05, tag + " " + name + " with an isolated vertex at 20 %");
  }

  // a small target, where the refined trials have several times N vertices and the trial at the
  // naive point (a collapse below 0.5 N whose refinement lands just above N) is made
  simplify_to_and_check(raw, (std::max)(std::size_t(20), n / 30), 0.1, tag + " " + name + " at 3 %");

  // the target at the input's count: the trials at 0.7 N and 0.5 N (or the last resort where their
  // refinements stay below N)
  simplify_to_and_check(raw, n, 0.05, tag + " " + name + " at 100 %");

  // a tetrahedron to its 4 vertices: every trial would collapse to 4 or fewer, none is made; the
  // last resort simplifies the tetrahedron itself (a Delaunay mesh), which keeps it as it is
  {
    Mesh tetra;
    typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type
        P;
    CGAL::make_tetrahedron(P(0, 0, 0), P(1, 0, 0), P(0, 1, 0), P(0, 0, 1), tetra);
    REQUIRE(DM::is_delaunay_mesh(tetra));
    Mesh tm = tetra;
    const auto last = simplify_to_and_check(tetra, 4, 1e-12, tag + " tetrahedron");
    DM::simplify_to_delaunay_mesh(tm, DMP::target_number_of_vertices(4));
    CHECK(last.collapsed_vertices == 0);
    CHECK(last.refinement_splits == 0);
    CHECK(same_geometry(tm, tetra));
    Mesh tetra_and_point = tetra; // the last resort drops an isolated vertex too
    put(get(CGAL::vertex_point, tetra_and_point), add_vertex(tetra_and_point), P(5, 5, 5));
    simplify_to_and_check(tetra_and_point, 4, 1e-12, tag + " tetrahedron and an isolated vertex");
  }

  // refused before any change
  for(const std::size_t bad : {std::size_t(3), live_vertices(refined) + 1}) {
    Mesh tm = refined;
    CHECK_THROWS_AS(DM::simplify_to_delaunay_mesh(tm, DMP::target_number_of_vertices(bad)), std::invalid_argument);
    CHECK(same_geometry(tm, refined));
  }
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type
      Point;
  if constexpr(std::is_same<typename CGAL::Kernel_traits<Point>::Kernel::FT, double>::value) {
    Mesh tm = refined;
    auto vpm = get(CGAL::vertex_point, tm);
    const auto v = *vertices(tm).begin();
    const auto p = get(vpm, v);
    put(vpm, v, Point(std::numeric_limits<double>::quiet_NaN(), p.y(), p.z()));
    Mesh copy = tm;
    CHECK_THROWS_AS(DM::simplify_to_delaunay_mesh(tm, DMP::target_number_of_vertices(n / 5)), DM::Invalid_input);
    CHECK(num_vertices(tm) == num_vertices(copy));
    CHECK(num_faces(tm) == num_faces(copy));
  }
}

/// The collapse copied at several counts: each copy has its count of vertices, and is the collapse of
/// the input to that count alone (the same points), so the trials share one collapse.
inline void check_collapse_snapshots(const std::string& name)
{
  typedef DM::internal::Collapse_mesh Cmesh;
  const Cmesh input = load_mesh<Cmesh>(name);
  const std::size_t n = live_vertices(input);
  const std::vector<std::size_t> counts = {n / 2, n / 3, n / 5, n / 9};
  const DM::internal::Collapse_snapshots s = DM::internal::garland_heckbert_collapse(input, counts);
  REQUIRE(s.meshes.size() == counts.size());
  const auto sorted_points = [](const Cmesh& m) {
    std::vector<Epick::Point_3> p;
    for(const auto v : vertices(m))
      p.push_back(m.point(v));
    std::sort(p.begin(), p.end());
    return p;
  };
  for(std::size_t i = 0; i < counts.size(); ++i) {
    INFO("count " << counts[i]);
    CHECK(CGAL::is_valid_polygon_mesh(s.meshes[i]));
    CHECK(DM::internal::number_of_vertices_with_faces(s.meshes[i]) == counts[i]);
    const DM::internal::Collapse_snapshots alone = DM::internal::garland_heckbert_collapse(input, {counts[i]});
    REQUIRE(alone.meshes.size() == 1);
    CHECK(sorted_points(alone.meshes[0]) == sorted_points(s.meshes[i]));
    CHECK(num_faces(alone.meshes[0]) == num_faces(s.meshes[i]));
  }
  // a count at or above the input's: no collapse, no copy
  CHECK(DM::internal::garland_heckbert_collapse(input, {n}).meshes.empty());
}

/// The distance that chooses among the trials, with a bound: without one (or with one at or above
/// the distance) it is the largest distance of a vertex or a face centroid of either surface to the
/// other, computed here by brute force over all triangles; with a smaller bound it stops at some
/// distance above the bound.
inline void check_bounded_surface_distance(const std::string& name)
{
  typedef DM::internal::Collapse_mesh Cmesh;
  const Cmesh input = load_mesh<Cmesh>(name);
  const std::size_t n = live_vertices(input);
  const DM::internal::Collapse_snapshots s = DM::internal::garland_heckbert_collapse(input, {n / 10});
  REQUIRE(s.meshes.size() == 1);
  const Cmesh& coarse = s.meshes[0];
  const auto points = [](const Cmesh& m) {
    std::vector<Epick::Point_3> p;
    for(const auto v : vertices(m))
      p.push_back(m.point(v));
    for(const auto f : faces(m)) {
      const auto h = halfedge(f, m);
      p.push_back(CGAL::centroid(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m))));
    }
    return p;
  };
  const auto farthest = [&](const Cmesh& from, const Cmesh& to) {
    std::vector<Epick::Triangle_3> tris;
    for(const auto f : faces(to)) {
      const auto h = halfedge(f, to);
      tris.emplace_back(to.point(source(h, to)), to.point(target(h, to)), to.point(target(next(h, to), to)));
    }
    double d2 = 0.;
    for(const Epick::Point_3& p : points(from)) {
      double best = std::numeric_limits<double>::infinity();
      for(const Epick::Triangle_3& t : tris)
        best = (std::min)(best, CGAL::to_double(CGAL::squared_distance(p, t)));
      d2 = (std::max)(d2, best);
    }
    return std::sqrt(d2);
  };
  const double expected = (std::max)(farthest(input, coarse), farthest(coarse, input));
  REQUIRE(expected > 0.);
  const DM::internal::Surface_distance to_input(input), to_coarse(coarse);
  const double unbounded = to_input.estimate_to(to_coarse);
  CHECK(unbounded == Approx(expected).epsilon(1e-9));
  CHECK(to_input.estimate_to(to_coarse, expected * 1.5) == Approx(expected).epsilon(1e-9));
  CHECK(to_input.estimate_to(to_coarse, unbounded) == unbounded);
  for(const double f : {0.99, 0.5, 0.01})
    CHECK(to_input.estimate_to(to_coarse, f * expected) > f * expected);
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_SIMPLIFY_TO_CHECKS_H
