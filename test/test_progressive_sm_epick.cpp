// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Progressive Delaunay meshes on Surface_mesh with Epick:
//  - one pass with levels {50 %, 10 %, 500}: each level, copied by on_level() into a fresh mesh, is
//    a Delaunay mesh with exactly that many vertices, and equals (same points, same faces as point
//    triples) a separate run to that target (the algorithm is deterministic, the target only stops it);
//  - replay_simplification() of the recorded sequence rebuilds a level exactly, and refuses a
//    sequence that does not fit the mesh;
//  - maximum_error stops with ERROR_BOUND, every removal within the bound, after a prefix of the
//    unbounded run;
//  - hand-built meshes keep their topology: a torus its genus, open strips their boundary cycle,
//    a soup its components.

#include "simplify_checks.h"

#include <CGAL/Surface_mesh.h>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

/// Index of the first removal where `a` and `b` differ (removed/kept/type/flips), up to the shorter.
std::size_t first_difference(const DM::Simplification_sequence& a, const DM::Simplification_sequence& b)
{
  const std::size_t n = (std::min)(a.removals.size(), b.removals.size());
  for(std::size_t i = 0; i < n; ++i) {
    const DM::Removal &x = a.removals[i], &y = b.removals[i];
    if(x.removed != y.removed || x.kept != y.kept || x.type != y.type || x.flips != y.flips)
      return i;
  }
  return n;
}

} // namespace

TEST_CASE("progressive SM/Epick: levels, separate runs, replay, error bound", "[simplify][progressive][sm][epick]")
{
  const Mesh refined = dmt::refined_mesh<Mesh>("fandisk.off");
  const std::size_t V = dmt::live_vertices(refined);
  std::vector<std::size_t> levels{V / 2, V / 10, 500};
  std::sort(levels.begin(), levels.end(), std::greater<std::size_t>());
  REQUIRE(levels.back() >= 4);
  const dmt::Simplification_input in = dmt::take_simplification_input(refined);

  // one pass, copying every level
  Mesh tm = refined;
  dmt::Level_copier<Mesh> copier;
  DM::Simplification_statistics st;
  REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(tm, DMP::levels(levels).visitor(copier)));
  tm.collect_garbage();
  const auto& state = *copier.state;
  std::cout << "  levels pass on fandisk: V " << V << " -> " << st.output_vertices << ", type I " << st.type_I_removals
            << ", type II " << st.type_II_removals << ", " << st.seconds << " s" << std::endl;
  CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
  dmt::check_simplification(tm, in, st, state.sequence, levels.back(), "levels pass");
  CHECK(state.level_calls == levels);
  REQUIRE(state.levels.size() == levels.size());
  for(std::size_t i = 0; i < levels.size(); ++i) {
    const std::size_t n = levels[i];
    INFO("level " << n);
    REQUIRE(state.levels.count(n) == 1);
    const Mesh& level = state.levels.at(n);
    CHECK(dmt::live_vertices(level) == n);
    CHECK(num_vertices(level) == n); // a fresh copy has no removed elements
    CHECK(state.removals_at_level[i] == V - n);
    dmt::check_simplified_mesh(level, in, "level " + std::to_string(n));
  }
  {
    std::string why;
    INFO(why);
    CHECK(dmt::same_geometry(tm, state.levels.at(levels.back()), &why));
  }

  // separate runs to each level
  DM::Simplification_sequence seq_10;
  double final_error_10 = 0.;
  for(const std::size_t n : levels) {
    Mesh sep = refined;
    DM::Simplification_sequence seq;
    const auto sst = dmt::simplify_and_check(sep, n, "separate run to " + std::to_string(n), DMP::default_values(), &seq);
    const std::size_t d = first_difference(seq, state.sequence);
    std::string why;
    const bool same = dmt::same_geometry(sep, state.levels.at(n), &why);
    INFO("separate run to " << n << " vs the level: " << why << "; removal sequences agree on the first " << d
                            << " of " << seq.removals.size());
    CHECK(d == seq.removals.size());
    CHECK(same);
    if(n == V / 10) {
      seq_10 = seq;
      final_error_10 = sst.final_error;
    }
  }

  // replay
  const std::size_t n10 = V / 10;
  {
    Mesh r = refined;
    std::size_t replayed = 0;
    REQUIRE_NOTHROW(replayed = DM::replay_simplification(r, state.sequence, n10));
    r.collect_garbage();
    CHECK(replayed == V - n10);
    CHECK(dmt::live_vertices(r) == n10);
    std::string why;
    const bool same = dmt::same_geometry(r, state.levels.at(n10), &why);
    INFO("replay to " << n10 << " vs the level: " << why);
    CHECK(same);
    dmt::check_simplified_mesh(r, in, "replay to 10 %");
  }
  for(const std::size_t n : levels) {
    Mesh r = refined;
    CHECK(DM::replay_simplification(r, state.sequence, n) == V - n);
    r.collect_garbage();
    std::string why;
    const bool same = dmt::same_geometry(r, state.levels.at(n), &why);
    INFO("replay to " << n << " vs the level: " << why);
    CHECK(same);
  }
  {
    Mesh r = refined;
    CHECK(DM::replay_simplification(r, state.sequence, V) == 0); // already there
    CHECK(dmt::same_geometry(r, refined));
  }
  {
    // a sequence that does not fit: on another mesh, or altered; the altered first removal is
    // refused before anything changes
    Mesh other = dmt::build_mesh<Mesh>(dmt::torus(24, 12, 3., 1.));
    DM::refine_to_delaunay_mesh(other);
    other.collect_garbage();
    REQUIRE(dmt::live_vertices(other) < V);
    CHECK_THROWS_AS(DM::replay_simplification(other, state.sequence, 4), std::invalid_argument);

    DM::Simplification_sequence bad = state.sequence;
    bad.removals.front().kept = bad.removals.front().removed;
    Mesh r = refined;
    const dmt::Raw_state<Mesh> before(r);
    CHECK_THROWS_AS(DM::replay_simplification(r, bad, n10), std::invalid_argument);
    CHECK(dmt::Raw_state<Mesh>(r) == before);
    bad = state.sequence;
    bad.removals.front().removed = 1000000000;
    CHECK_THROWS_AS(DM::replay_simplification(r, bad, n10), std::invalid_argument);
    CHECK(dmt::Raw_state<Mesh>(r) == before);
  }

  // maximum_error: a prefix of the unbounded run to 10 %
  {
    REQUIRE(final_error_10 > 0.);
    const double bound = 0.5 * final_error_10;
    Mesh m = refined;
    DM::Simplification_sequence seq;
    const auto est = dmt::simplify_and_check(m, n10, "error bound " + std::to_string(bound), DMP::maximum_error(bound), &seq);
    CHECK(est.stop == DM::Simplification_stop::ERROR_BOUND);
    CHECK(est.final_error <= bound);
    CHECK(est.output_vertices > n10);
    std::size_t above = 0;
    for(const auto& r : seq.removals)
      if(r.error > bound)
        ++above;
    CHECK(above == 0);
    CHECK(first_difference(seq, seq_10) == seq.removals.size());
    CHECK(seq.removals.size() < seq_10.removals.size());
  }
}

TEST_CASE("progressive SM/Epick: a torus keeps its genus", "[simplify][hand-built][sm][epick]")
{
  for(int m : {12, 4}) {
    Mesh tm = dmt::build_mesh<Mesh>(dmt::torus(40, m, 3., 1.));
    DM::refine_to_delaunay_mesh(tm);
    tm.collect_garbage();
    const std::size_t V = dmt::live_vertices(tm);
    // levels on the way down to the smallest Delaunay mesh the torus allows
    const dmt::Simplification_input in = dmt::take_simplification_input(tm);
    dmt::Level_copier<Mesh> copier;
    const std::vector<std::size_t> levels{V / 2, 20};
    const auto st = DM::simplify_delaunay_mesh(tm, DMP::levels(levels, DMP::target_number_of_vertices(std::size_t(4))).visitor(copier));
    tm.collect_garbage();
    const std::string what = "torus 40x" + std::to_string(m);
    std::cout << "  " << what << ": V " << V << " -> " << st.output_vertices << ", type I " << st.type_I_removals
              << ", type II " << st.type_II_removals << ", stop " << int(st.stop) << std::endl;
    dmt::check_simplification(tm, in, st, copier.state->sequence, 4, what);
    CHECK(st.stop == DM::Simplification_stop::NO_REMOVABLE_VERTEX); // a torus needs at least 7 vertices
    CHECK(dmt::topology(tm).euler() == 0);
    CHECK(dmt::topology(tm).boundary_cycles == 0);
    CHECK(copier.state->levels.count(V / 2) == 1);
    if(st.output_vertices <= 20)
      CHECK(copier.state->levels.count(20) == 1);
    for(const auto& l : copier.state->levels) {
      CHECK(dmt::live_vertices(l.second) == l.first);
      CHECK(dmt::topology(l.second).euler() == 0);
      CHECK(dmt::exact_delaunay_report(l.second).delaunay());
    }
  }
}

TEST_CASE("progressive SM/Epick: open strips and components keep their boundary and components",
          "[simplify][hand-built][sm][epick]")
{
  for(double fold : {0.125, 0.}) {
    Mesh tm = dmt::build_mesh<Mesh>(dmt::obtuse_strip(12, 0.25, fold));
    DM::refine_to_delaunay_mesh(tm);
    tm.collect_garbage();
    dmt::simplify_and_check(tm, 4, "obtuse strip, fold " + std::to_string(fold));
    CHECK(dmt::count_boundary_cycles(tm) == 1);
  }
  {
    Mesh tm = dmt::build_mesh<Mesh>(dmt::tilted_grid_with_ridge(8, 7u));
    DM::refine_to_delaunay_mesh(tm);
    tm.collect_garbage();
    dmt::simplify_and_check(tm, 4, "tilted grid with a ridge");
    CHECK(dmt::count_boundary_cycles(tm) == 1);
  }
  {
    dmt::Soup soup = dmt::toy_model();
    soup.append(dmt::butterfly(), 10., 0., 0.);
    soup.append(dmt::badly_triangulated_box(8, 0.5), 0., 10., 0.);
    soup.append(dmt::obtuse_strip(5, 0.25, 0.125), 0., 0., 10.);
    Mesh tm = dmt::build_mesh<Mesh>(soup);
    DM::refine_to_delaunay_mesh(tm);
    tm.collect_garbage();
    dmt::simplify_and_check(tm, 4, "four components");
    CHECK(dmt::count_components(tm) == 4);
    CHECK(dmt::count_boundary_cycles(tm) == 2);
  }
}
