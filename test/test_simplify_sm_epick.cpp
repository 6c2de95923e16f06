// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify_delaunay_mesh() on Surface_mesh with Epick (type-I removals): the output is a Delaunay
// mesh by the independent exact checker, a valid manifold with the input's Euler characteristic,
// boundary cycles and components, every output vertex is an input vertex with its exact point,
// constrained vertices stay, the target is reached exactly when it can be, bad inputs are refused
// before anything changes.

#include "simplify_checks.h"
#include "simplify_to_checks.h"
#include "test_utils.h"

#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <map>
#include <set>
#include <stdexcept>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index V;

namespace {

std::set<std::array<double, 3> > point_set(const Mesh& tm)
{
  std::set<std::array<double, 3> > s;
  for(V v : vertices(tm))
    s.insert({{tm.point(v).x(), tm.point(v).y(), tm.point(v).z()}});
  return s;
}

// Refines `name` to a Delaunay mesh, simplifies it to `fraction` of its vertices and checks.
DM::Simplification_statistics simplify_and_check(Mesh& tm, std::size_t target, const std::string& what)
{
  INFO(what << ", target " << target);
  REQUIRE(DM::is_delaunay_mesh(tm));
  const dmt::Topology before = dmt::topology(tm);
  const auto input_points = point_set(tm);
  const auto st = DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(target));
  tm.collect_garbage();
  const dmt::Topology after = dmt::topology(tm);
  INFO("type I " << st.type_I_removals << ", stop " << int(st.stop) << ", V " << after.vertices);
  CHECK(st.input_vertices == before.vertices);
  CHECK(st.output_vertices == after.vertices);
  CHECK(st.type_I_removals + st.type_II_removals == before.vertices - after.vertices);
  if(st.stop == DM::Simplification_stop::TARGET_REACHED)
    CHECK(after.vertices == target);
  else
    CHECK(after.vertices > target);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  const dmt::Exact_report rep = dmt::exact_delaunay_report(tm);
  CHECK(rep.interior_nld == 0);
  CHECK(rep.boundary_nld == 0);
  CHECK(rep.degenerate_faces == 0);
  CHECK(DM::is_delaunay_mesh(tm));
  CHECK(after.euler() == before.euler());
  CHECK(after.boundary_cycles == before.boundary_cycles);
  CHECK(after.components == before.components);
  for(const auto& p : point_set(tm))
    CHECK(input_points.count(p) == 1); // every output vertex is an input vertex, bit for bit
  return st;
}

} // namespace

TEST_CASE("simplify SM/Epick: refined real meshes at 50 % and 10 %", "[simplify][real][sm][epick]")
{
  for(const char* name : {"elephant.off", "fandisk.off", "camel.off", "elephant-with-holes.off", "mech-holes-shark.off"}) {
    for(double fraction : {0.5, 0.1}) {
      Mesh tm = dmt::load_mesh<Mesh>(name);
      DM::refine_to_delaunay_mesh(tm);
      tm.collect_garbage();
      const std::size_t target = std::size_t(fraction * double(num_vertices(tm)));
      const auto st = simplify_and_check(tm, target, name);
      if(std::string(name) == "elephant.off" || std::string(name) == "fandisk.off" || std::string(name) == "camel.off")
        CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED); // closed meshes: measured reachable
      // type II, the fallback of the half-edge placement, is tested once every type-I candidate of a
      // vertex failed (deferred, evaluate()): on these two it removes thousands (measured 1,900 to
      // 7,600), so none would mean the deferred test is never made
      if(std::string(name) == "camel.off" || std::string(name) == "fandisk.off")
        CHECK(st.type_II_removals > st.type_I_removals / 10);
    }
  }
}

TEST_CASE("simplify SM/Epick: a torus keeps its genus", "[simplify][hand-built][sm][epick]")
{
  Mesh tm = dmt::build_mesh<Mesh>(dmt::torus(24, 12, 3., 1.));
  DM::refine_to_delaunay_mesh(tm);
  tm.collect_garbage();
  const auto st = simplify_and_check(tm, 60, "torus");
  CHECK(dmt::topology(tm).euler() == 0);
  (void)st;
}

TEST_CASE("simplify SM/Epick: it stops short of the target only where no vertex is removable",
          "[simplify][stuck][sm][epick]")
{
  // man at 350 vertices: with the caps on the candidates tried per vertex (4 moved targets, type
  // II on 2 edges), the optimal placement stopped at 370 vertices, and the half-edge one at 493,
  // with removals left. Once stuck, every candidate of every vertex is tried (type II with flips
  // beyond the hole too).
  const Mesh refined = dmt::refined_mesh<Mesh>("man.off");
  {
    Mesh tm = refined;
    const auto st = DM::simplify_delaunay_mesh(
        tm, DMP::target_number_of_vertices(350).placement(DM::Placement::OPTIMAL));
    tm.collect_garbage();
    CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
    CHECK(tm.number_of_vertices() == 350);
    CHECK(CGAL::is_valid_polygon_mesh(tm));
    const dmt::Exact_report rep = dmt::exact_delaunay_report(tm);
    CHECK(rep.interior_nld == 0);
    CHECK(rep.degenerate_faces == 0);
    CHECK(dmt::topology(tm).euler() == dmt::topology(refined).euler());
  }
  {
    Mesh tm = refined;
    DM::Simplification_sequence seq;
    const auto st = dmt::simplify_and_check(tm, 350, "man, half-edge placement", DMP::default_values(), &seq);
    if(st.stop == DM::Simplification_stop::NO_REMOVABLE_VERTEX)
      CHECK(dmt::removable_half_edge_collapses(tm) == 0);
    else
      CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
    // the removals of the last passes (type II beyond the hole among them) replay exactly
    Mesh replayed = refined;
    DM::replay_simplification(replayed, seq, st.output_vertices);
    replayed.collect_garbage();
    std::string why;
    CHECK(dmt::same_geometry(replayed, tm, &why));
    INFO(why);
  }
}

TEST_CASE("simplify SM/Epick: a vertex removed where no fan of its hole is proper", "[simplify][stuck][sm][epick]")
{
  dmt::check_star_hole_removal<Mesh>({{0., 0., 0.}}, "SM/Epick");
  dmt::check_star_hole_removal<Mesh>({{0.7, -1.3, 2.9}}, "SM/Epick");
}

TEST_CASE("simplify SM/Epick: the recorded reasons of failed type-I tests are sound", "[simplify][reasons][sm][epick]")
{
  dmt::check_type_I_failure_reasons<Mesh>("cow.off", "SM/Epick");
}

TEST_CASE("simplify SM/Epick: constrained vertices and edges are kept", "[simplify][constraints][sm][epick]")
{
  Mesh tm = dmt::load_mesh<Mesh>("elephant.off");
  DM::refine_to_delaunay_mesh(tm);
  tm.collect_garbage();
  auto fixed = tm.add_property_map<V, bool>("v:fixed", false).first;
  std::set<std::array<double, 3> > fixed_points;
  std::size_t k = 0;
  for(V v : vertices(tm))
    if(k++ % 17 == 0) {
      fixed[v] = true;
      fixed_points.insert({{tm.point(v).x(), tm.point(v).y(), tm.point(v).z()}});
    }
  // A feature line: the edges of one face loop... use the edges between two fixed-free vertices of a
  // long edge path (here: every edge whose both ends have an even index) as constrained.
  auto feature = tm.add_property_map<Mesh::Edge_index, bool>("e:feature", false).first;
  std::size_t n_features = 0;
  for(auto e : edges(tm))
    if(source(halfedge(e, tm), tm).idx() % 2 == 0 && target(halfedge(e, tm), tm).idx() % 2 == 0) {
      feature[e] = true;
      ++n_features;
    }
  const auto st = DM::simplify_delaunay_mesh(
      tm, DMP::target_number_of_vertices(std::size_t(200), CGAL::parameters::vertex_is_constrained_map(fixed)
                                                               .edge_is_constrained_map(feature)));
  tm.collect_garbage();
  CHECK(DM::is_delaunay_mesh(tm));
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  const auto left = point_set(tm);
  for(const auto& p : fixed_points)
    CHECK(left.count(p) == 1);
  CHECK(st.output_vertices >= fixed_points.size());
  CHECK(n_features > 0);
}

TEST_CASE("simplify SM/Epick: maximum_error stops early", "[simplify][sm][epick]")
{
  Mesh tm = dmt::load_mesh<Mesh>("elephant.off");
  DM::refine_to_delaunay_mesh(tm);
  tm.collect_garbage();
  Mesh copy = tm;
  const auto full = DM::simplify_delaunay_mesh(copy, DMP::target_number_of_vertices(std::size_t(100)));
  REQUIRE(full.final_error > 0.);
  const double bound = 0.25 * full.final_error;
  const auto st = DM::simplify_delaunay_mesh(tm, DMP::maximum_error(bound, DMP::target_number_of_vertices(std::size_t(100))));
  CHECK(st.stop == DM::Simplification_stop::ERROR_BOUND);
  CHECK(st.final_error <= bound);
  CHECK(st.output_vertices > 100);
  CHECK(DM::is_delaunay_mesh(tm));
}

TEST_CASE("simplify SM/Epick: bad inputs are refused and the mesh is unchanged", "[simplify][bad-input][sm][epick]")
{
  Mesh tm = dmt::load_mesh<Mesh>("elephant.off"); // not a Delaunay mesh (16 NLD edges)
  const Mesh before = tm;
  try {
    DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(std::size_t(100)));
    FAIL("a non-Delaunay mesh was accepted");
  } catch(const DM::Invalid_input& e) {
    CHECK(e.problem() == DM::Input_problem::NOT_A_DELAUNAY_MESH);
  }
  CHECK(num_vertices(tm) == num_vertices(before));
  CHECK(num_faces(tm) == num_faces(before));

  DM::refine_to_delaunay_mesh(tm);
  tm.collect_garbage();
  const std::size_t n = num_vertices(tm);
  CHECK_THROWS_AS(DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(std::size_t(3))), std::invalid_argument);
  CHECK_THROWS_AS(DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(n + 1)), std::invalid_argument);
  CHECK(num_vertices(tm) == n);
  Mesh empty;
  CHECK_THROWS_AS(DM::simplify_delaunay_mesh(empty), DM::Invalid_input);
}

TEST_CASE("simplify SM/Epick: optimal placement, with levels, replay, constraints and maximum_error",
          "[simplify][placement][sm][epick]")
{
  dmt::check_optimal_placement<Mesh>("elephant-with-holes.off", "SM/Epick");
}

TEST_CASE("simplify SM/Epick: the boundary planes of the quadrics keep the boundary", "[simplify][quadrics][sm][epick]")
{
  dmt::boundary_planes_keep_the_boundary<Mesh>("SM/Epick");
}

TEST_CASE("simplify_to_delaunay_mesh() Surface_mesh/Epick: collapse, refinement and Delaunay removals to N",
          "[simplify_to][surface_mesh][epick]")
{
  dmt::check_simplify_to_delaunay_mesh<Mesh>("elephant.off", "Surface_mesh/Epick");
}

TEST_CASE("simplify_to_delaunay_mesh(): one Garland-Heckbert collapse copied at the counts of the trials",
          "[simplify_to][surface_mesh][epick]")
{
  dmt::check_collapse_snapshots("elephant.off");
}

TEST_CASE("simplify_to_delaunay_mesh(): the distance that chooses among the trials, with and without a bound",
          "[simplify_to][surface_mesh][epick]")
{
  dmt::check_bounded_surface_distance("elephant.off");
}

TEST_CASE("simplify_to_delaunay_mesh() Surface_mesh/Epick: a CAD mesh whose collapsed trials cascade (blade)",
          "[simplify_to][surface_mesh][epick]")
{
  // Each collapse of blade (8,231 vertices) to 823 or fewer is made of needles whose refinement
  // needs more than 100,000 splits: the trials are dropped at their cap of splits, and the result
  // comes from the last resort (blade refined, then simplified), in seconds instead of never.
  const Mesh raw = dmt::load_mesh<Mesh>("blade.off");
  dmt::simplify_to_and_check(raw, 823, 0.05, "Surface_mesh/Epick blade.off at 10 %");
}
