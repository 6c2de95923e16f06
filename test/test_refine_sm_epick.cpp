// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// refine_to_delaunay_mesh() on Surface_mesh with Epick: every real mesh (the large ones too), both
// split rules and both orders, hand-built cases, isolated vertices, named parameters (custom vertex
// point map, visitor), the split cap.

#include "refine_checks.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index V;
static const std::string TAG = "SM/Epick";

TEST_CASE("SM/Epick real meshes", "[refine][real][large][boundary][sm][epick]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{},
                                    "elephant.off", "fandisk.off", "camel.off", "armadillo.off",
                                    "ChineseDragon-10kv.off", "elephant-with-holes.off", "mech-holes-shark.off");
  DYNAMIC_SECTION(file) { dmt::real_mesh<Mesh>(file, TAG); }
}

TEST_CASE("SM/Epick both split rules and both processing orders", "[refine][variants][sm][epick]")
{
  SECTION("elephant-with-holes") { dmt::refine_all_variants(dmt::load_mesh<Mesh>("elephant-with-holes.off"), TAG + " elephant-with-holes"); }
  SECTION("fandisk") { dmt::refine_all_variants(dmt::load_mesh<Mesh>("fandisk.off"), TAG + " fandisk"); }
  SECTION("toy model") { dmt::refine_all_variants(dmt::build_mesh<Mesh>(dmt::toy_model()), TAG + " toy"); }
  SECTION("butterfly, DYER: one split at the middle") {
    Mesh tm = dmt::build_mesh<Mesh>(dmt::butterfly());
    const auto st = dmt::refine_and_check(tm, TAG + " butterfly DYER", DMP::split_rule(DM::Split_rule::DYER));
    // |ab| = 2: the power of two nearest |ab|/2 is 1, i.e. the midpoint, which fixes everything
    CHECK(st.splits == 1);
  }
}

TEST_CASE("SM/Epick hand-built cases", "[refine][hand-built][sm][epick]") { dmt::hand_built_all<Mesh>(TAG); }
TEST_CASE("SM/Epick redundant split vertices removed (pig)", "[refine][real][redundant][sm][epick]") { dmt::redundant_splits_removed<Mesh>("pig.off", TAG); }
TEST_CASE("SM/Epick the filter of the redundant splits is necessary (pig)", "[refine][real][redundant][sm][epick]") { dmt::redundant_split_filter_is_necessary<Mesh>("pig.off", TAG); }
TEST_CASE("SM/Epick anisotropic torus, default rule", "[refine][anisotropic][sm][epick]") { dmt::anisotropic_torus<Mesh>(TAG); }
TEST_CASE("SM/Epick squashed rows on a cylinder: one split per NLD edge", "[refine][anisotropic][sm][epick]") { dmt::squashed_rows_cylinder<Mesh>(TAG); }
TEST_CASE("SM/Epick CAD mesh pinion, default rule", "[refine][real][cad][sm][epick]") { dmt::cad_mesh<Mesh>("pinion.off", TAG, 1000); }
TEST_CASE("SM/Epick the last resort under a visitor with on_restart", "[refine][real][cad][visitor][sm][epick]") { dmt::last_resort_restarts_the_visitor<Mesh>(TAG); }
TEST_CASE("SM/Epick rivals of the local rule on a small CAD mesh (dragknob)", "[refine][real][cad][sm][epick]") { dmt::rivals_on_a_small_cad_mesh<Mesh>(TAG); }
TEST_CASE("SM/Epick the stack run that wins is replayed, not made again (fandisk)", "[refine][real][order][sm][epick]") { dmt::stack_win_is_replayed_exactly<Mesh>("fandisk.off", TAG); }

TEST_CASE("SM/Epick isolated vertices are left untouched", "[refine][hand-built][sm][epick]")
{
  dmt::Soup s = dmt::butterfly();
  s.isolated.push_back({{5., 5., 5.}});
  s.isolated.push_back({{0., 0.1, 0.}}); // close to the edge that gets split
  Mesh tm = dmt::build_mesh<Mesh>(s);
  REQUIRE(dmt::count_isolated_vertices(tm) == 2);
  const auto st = dmt::refine_and_check(tm, TAG + " butterfly with isolated vertices");
  CHECK(st.input_vertices == s.points.size() + 2);
  CHECK(dmt::count_isolated_vertices(tm) == 2);
}

TEST_CASE("SM/Epick custom vertex point map gives the same result", "[refine][named-parameters][sm][epick]")
{
  const Mesh input = dmt::load_mesh<Mesh>("elephant-with-holes.off");
  Mesh a = input, b = input;
  const auto sa = DM::refine_to_delaunay_mesh(a);

  // b: the geometry lives in another property; the default point property is scrambled first, so
  // that using it by mistake shows
  auto mine = b.add_property_map<V, Point>("v:my_point").first;
  for(V v : vertices(b)) {
    mine[v] = b.point(v);
    b.point(v) = Point(0, 0, 0);
  }
  const auto sb = DM::refine_to_delaunay_mesh(b, DMP::vertex_point_map(mine));
  CHECK(sb.splits == sa.splits);
  CHECK(sb.flips == sa.flips);
  CHECK(sb.boundary_splits == sa.boundary_splits);
  CHECK(sb.nld_before.total() == sa.nld_before.total());
  REQUIRE(num_vertices(a) == num_vertices(b));
  REQUIRE(num_faces(a) == num_faces(b));
  std::size_t different = 0;
  for(V v : vertices(a))
    if(!dmt::identical_points(a.point(v), mine[v]))
      ++different;
  CHECK(different == 0);
  std::size_t different_faces = 0;
  auto fa = faces(a).begin();
  for(auto f : faces(b)) {
    std::vector<V> va, vb;
    for(V v : CGAL::vertices_around_face(halfedge(*fa, a), a))
      va.push_back(v);
    for(V v : CGAL::vertices_around_face(halfedge(f, b), b))
      vb.push_back(v);
    std::rotate(va.begin(), std::min_element(va.begin(), va.end()), va.end());
    std::rotate(vb.begin(), std::min_element(vb.begin(), vb.end()), vb.end());
    if(va != vb)
      ++different_faces;
    ++fa;
  }
  CHECK(different_faces == 0);
  // Delaunay with respect to the map, by the independent checker
  CHECK(dmt::exact_delaunay_report(b, mine).delaunay());
  CHECK(DM::is_delaunay_mesh(b, DMP::vertex_point_map(mine)));
  // the default point property of the input vertices was not touched
  std::size_t touched = 0;
  for(V v : vertices(input))
    if(!dmt::identical_points(b.point(v), Point(0, 0, 0)))
      ++touched;
  CHECK(touched == 0);
}

namespace {

/// Checks the mesh at each callback: a split vertex is at its origin's point, a flipped edge is
/// locally Delaunay and planar.
struct Checking_visitor : public DM::Default_refinement_visitor
{
  struct State
  {
    const Mesh* tm = nullptr;
    std::size_t flips = 0, splits = 0, progress = 0;
    std::size_t bad_split = 0, bad_flip = 0, non_planar_flip = 0;
  };
  State* st;
  explicit Checking_visitor(State* s) : st(s) {}

  void on_flip(Mesh::Halfedge_index h)
  {
    ++st->flips;
    const Mesh& tm = *st->tm;
    if(!DM::is_locally_delaunay(edge(h, tm), tm))
      ++st->bad_flip;
    // the refinement flips only inside planar regions of the input; with Epick the split points are
    // rounded, so planarity holds up to rounding: relative volume of the two triangles' tetrahedron
    if(is_border_edge(h, tm) || dmt::relative_volume(tm.point(source(h, tm)), tm.point(target(h, tm)),
                                                     tm.point(target(next(h, tm), tm)),
                                                     tm.point(target(next(opposite(h, tm), tm), tm))) > 1e-12)
      ++st->non_planar_flip;
  }
  void on_split(V v, const DM::Split_vertex_origin<V>& o)
  {
    ++st->splits;
    const Mesh& tm = *st->tm;
    const Point expected = DM::Delaunay_mesh_traits_3<K>().construct_point_on_segment_3_object()(
        tm.point(o.source), tm.point(o.target), o.t);
    if(!dmt::identical_points(tm.point(v), expected) || halfedge(v, tm) == Mesh::null_halfedge())
      ++st->bad_split;
  }
  void on_progress(std::size_t, std::size_t) { ++st->progress; }
};

} // namespace

TEST_CASE("SM/Epick visitor callbacks match the statistics and see a consistent mesh",
          "[refine][named-parameters][sm][epick]")
{
  for(const char* name : {"fandisk.off", "mech-holes-shark.off"}) {
    INFO(name);
    Mesh tm = dmt::load_mesh<Mesh>(name);
    Checking_visitor::State state;
    state.tm = &tm;
    const auto st = DM::refine_to_delaunay_mesh(tm, DMP::visitor(Checking_visitor(&state)));
    CHECK(state.flips == st.flips);
    CHECK(state.splits == st.splits);
    CHECK(state.bad_split == 0);
    CHECK(state.bad_flip == 0);
    CHECK(state.non_planar_flip == 0);
    CHECK(st.splits > 0);
    CHECK(DM::is_delaunay_mesh(tm));
  }
  // fandisk has flippable NLD edges: flips must be reported
  Mesh tm = dmt::load_mesh<Mesh>("fandisk.off");
  Checking_visitor::State state;
  state.tm = &tm;
  const auto st = DM::refine_to_delaunay_mesh(
      tm, DMP::split_rule(DM::Split_rule::DYER, DMP::processing_order(DM::Processing_order::QUEUE))
              .visitor(Checking_visitor(&state)));
  CHECK(st.flips > 0);
  CHECK(state.flips == st.flips);
  CHECK(state.splits == st.splits);
}

TEST_CASE("SM/Epick split cap", "[refine][split-limit][sm][epick]")
{
  dmt::check_split_limit(dmt::load_mesh<Mesh>("elephant.off"), TAG + " elephant");
  dmt::check_split_limit(dmt::build_mesh<Mesh>(dmt::obtuse_strip(5, 0.25, 0.125)), TAG + " strip");
}

TEST_CASE("SM/Epick power-of-two scaling changes nothing", "[refine][robustness][sm][epick]")
{
  for(const char* name : {"elephant-with-holes.off", "fandisk.off"}) {
    const Mesh input = dmt::load_mesh<Mesh>(name);
    Mesh ref = input;
    const auto s0 = dmt::refine_and_check(ref, TAG + " " + name + " x1");
    for(int e : {-60, 60}) {
      Mesh tm = input;
      const double f = std::ldexp(1., e);
      for(V v : vertices(tm))
        tm.point(v) = Point(tm.point(v).x() * f, tm.point(v).y() * f, tm.point(v).z() * f);
      const auto s1 = dmt::refine_and_check(tm, TAG + " " + name + " x 2^" + std::to_string(e));
      // every test of the method is scale invariant and scaling by 2^e is exact
      CHECK(s1.splits == s0.splits);
      CHECK(s1.flips == s0.flips);
      CHECK(s1.boundary_splits == s0.boundary_splits);
    }
  }
}

TEST_CASE("SM/Epick far from the origin (coordinates with few significant bits left)", "[refine][robustness][sm][epick]")
{
  Mesh tm = dmt::load_mesh<Mesh>("fandisk.off");
  for(V v : vertices(tm))
    tm.point(v) = Point(tm.point(v).x() + 1e4, tm.point(v).y() + 1e4, tm.point(v).z() + 1e4);
  dmt::refine_and_check(tm, TAG + " fandisk + 1e4");
}

TEST_CASE("SM/Epick tilted planar region with random diagonals next to a ridge", "[refine][hand-built][sm][epick]")
{
  // plane x + y + z = 0 with integer coordinates: exactly planar in a tilted plane; the split
  // points (rounded) are not, the flips must still be decided from the input's planarity
  for(unsigned seed : {1u, 2u, 3u}) {
    Mesh tm = dmt::build_mesh<Mesh>(dmt::tilted_grid_with_ridge(12, seed));
    const auto rep = dmt::exact_delaunay_report(tm);
    CHECK(rep.flippable_nld > 0);
    CHECK(rep.boundary_nld > 0);
    const auto st = dmt::refine_and_check(tm, TAG + " tilted grid " + std::to_string(seed));
    CHECK(st.flips >= rep.flippable_nld);
  }
}

TEST_CASE("SM/Epick a Surface_mesh with garbage (removed elements before the input)", "[refine][robustness][sm][epick]")
{
  const Mesh input = dmt::load_mesh<Mesh>("elephant-with-holes.off");
  Mesh tm;
  const V a = tm.add_vertex(Point(100, 0, 0)), b = tm.add_vertex(Point(101, 0, 0)), c = tm.add_vertex(Point(100, 1, 0));
  const auto f = tm.add_face(a, b, c);
  CGAL::copy_face_graph(input, tm);
  CGAL::Euler::remove_face(halfedge(f, tm), tm); // removes the triangle and its three vertices
  REQUIRE(tm.has_garbage());
  REQUIRE(dmt::topology(tm).vertices == dmt::topology(input).vertices);
  const auto st = dmt::refine_and_check(tm, TAG + " elephant-with-holes with garbage");
  CHECK(st.input_vertices == dmt::topology(input).vertices);
}

TEST_CASE("SM/Epick cube-ouvert.off from libcgal-demo with an isolated vertex", "[refine][real][sm][epick]")
{
  Mesh tm;
  REQUIRE(CGAL::IO::read_OFF(dmt::data_file("cube-ouvert.off"), tm));
  REQUIRE(dmt::count_isolated_vertices(tm) == 1);
  REQUIRE(dmt::is_valid_ignoring_isolated(tm));
  dmt::refine_and_check(tm, TAG + " cube-ouvert");
}

TEST_CASE("SM/Epick quality: one obtuse boundary triangle needs few splits", "[quality][sm][epick]")
{
  // The triangle (0,0,0), (2,0,0), (1,w,0): splitting the long edge at the apex's foot (1,0,0),
  // t = 0.5 exactly, leaves four right angles (locally Delaunay). The first driver took
  // w = 0.5 -> 1 split, 0.25 -> 16, 0.1 -> 86, 0.01 -> 9718, 0.001 -> 997018 (the nearest candidate
  // landed outside the admissible interval [0.5 - w^2/4, 0.5 + w^2/4] and a staircase followed);
  // the split rule now falls back to its exact target: 1 or 2 splits.
  for(double w : {0.5, 0.25, 0.1, 0.01, 0.001}) {
    dmt::Soup s;
    s.add(0, 0, 0);
    s.add(2, 0, 0);
    s.add(1, w, 0);
    s.tri(0, 1, 2);
    Mesh tm = dmt::build_mesh<Mesh>(s);
    const auto st = dmt::refine_and_check(tm, TAG + " obtuse triangle w = " + std::to_string(w));
    INFO("w = " << w);
    CHECK(st.splits <= 4);
  }
}

TEST_CASE("SM/Epick exceptions after the first change restore the input",
          "[refine][rollback]")
{
  dmt::check_cancel_restores(dmt::load_mesh<Mesh>("camel.off"), TAG + " camel");
  dmt::check_cancel_restores(dmt::load_mesh<Mesh>("mech-holes-shark.off"), TAG + " mech-holes-shark");
}
