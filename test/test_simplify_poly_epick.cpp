// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify_delaunay_mesh() on Polyhedron_3 with Epick:
//  - refined real meshes at 50 % and 10 %: Delaunay (independent exact checker), valid, same Euler
//    characteristic, boundary cycles and components, input points only, target reached if closed;
//  - constrained vertices (Polyhedron_items_with_id_3, a property map over the ids) are kept;
//  - a feature polyline (edge_is_constrained_map over a std::unordered_map): its endpoints stay, its
//    vertices are removed only along it, and what is left of it is a path through a subsequence of
//    its vertices, from one endpoint to the other;
//  - bad inputs are refused before anything changes.

#include "simplify_checks.h"
#include "simplify_to_checks.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <boost/property_map/property_map.hpp>

#include <unordered_map>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef CGAL::Polyhedron_3<K> Poly;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Poly_id;

namespace {

/// A readable vertex property map over the ids of Polyhedron_items_with_id_3.
struct Constrained_by_id
{
  typedef boost::readable_property_map_tag category;
  typedef bool value_type;
  typedef bool reference;
  typedef boost::graph_traits<Poly_id>::vertex_descriptor key_type;
  const std::vector<char>* flags;
  friend bool get(const Constrained_by_id& m, key_type v) { return (*m.flags)[v->id()] != 0; }
};

typedef boost::graph_traits<Poly>::edge_descriptor Poly_edge;

/// Records the removals and, at every vertex count (levels), counts the feature edges left: a
/// removal that is not along the line must keep them all, one along the line removes exactly one.
struct Feature_watch : public DM::Default_simplification_visitor
{
  struct State
  {
    const std::unordered_map<Poly_edge, bool>* feature = nullptr;
    const std::map<std::size_t, std::size_t>* name_to_position = nullptr; // line vertices
    DM::Simplification_sequence sequence;
    std::size_t features = 0; // feature edges at the last level
    std::size_t lost = 0;     // removals after which the count is not the expected one
    std::string first_loss;
  };
  std::shared_ptr<State> state = std::make_shared<State>();

  void on_removal(const DM::Removal& r) { state->sequence.removals.push_back(r); }
  void on_level(std::size_t n, const Poly& tm)
  {
    State& s = *state;
    std::size_t count = 0;
    for(Poly_edge e : edges(tm))
      if(s.feature->at(e))
        ++count;
    if(!s.sequence.removals.empty()) {
      const DM::Removal& r = s.sequence.removals.back();
      const bool on_line = s.name_to_position->count(r.removed) != 0;
      const std::size_t expected = s.features - (on_line ? 1 : 0);
      if(count != expected && s.lost++ == 0)
        s.first_loss = "removal #" + std::to_string(s.sequence.removals.size()) + " (vertex " +
                       std::to_string(r.removed) + (on_line ? ", on the line" : ", off the line") + " onto " +
                       std::to_string(r.kept) + (s.name_to_position->count(r.kept) ? ", on the line" : ", off the line") +
                       ", type " + std::to_string(int(r.type)) + ", " + std::to_string(r.flips.size()) + " flips, " +
                       std::to_string(n) + " vertices left): " + std::to_string(s.features) + " feature edges before, " +
                       std::to_string(count) + " after, " + std::to_string(expected) + " expected";
    }
    s.features = count;
  }
};

} // namespace

TEST_CASE("simplify Poly/Epick: real meshes at 50 % and 10 %", "[simplify][real][poly][epick]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{}, "camel.off", "mech-holes-shark.off");
  DYNAMIC_SECTION(file) { dmt::refine_and_simplify_fractions<Poly>(file, {0.5, 0.1}, "Poly/Epick"); }
}

TEST_CASE("simplify Poly/Epick: a torus stops only where no vertex is removable", "[simplify][stuck][poly][epick]")
{
  Poly tm = dmt::build_mesh<Poly>(dmt::torus(24, 12, 3., 1.));
  DM::refine_to_delaunay_mesh(tm);
  const auto st = dmt::simplify_and_check(tm, 4, "Poly/Epick torus 24x12");
  CHECK(st.stop == DM::Simplification_stop::NO_REMOVABLE_VERTEX); // a torus needs >= 7 vertices
  CHECK(dmt::removable_half_edge_collapses(tm) == 0);
  CHECK(dmt::topology(tm).euler() == 0);
}

TEST_CASE("simplify Poly_with_id/Epick: constrained vertices are kept", "[simplify][constraints][poly][epick]")
{
  Poly_id tm = dmt::refined_mesh<Poly_id>("elephant.off");
  CGAL::set_halfedgeds_items_id(tm); // ids = positions in vertices(tm), the names of the removals
  std::vector<char> flags(num_vertices(tm), 0);
  dmt::Exact_point_set fixed_points;
  for(auto v : vertices(tm))
    if(v->id() % 11 == 3) {
      flags[v->id()] = 1;
      fixed_points.insert(dmt::to_exact(v->point()));
    }
  REQUIRE(fixed_points.size() > 100);
  DM::Simplification_sequence seq;
  const std::size_t target = 200; // below what the constraints allow
  const auto st = dmt::simplify_and_check(tm, target, "Poly_with_id/Epick elephant, every 11th vertex constrained",
                                          CGAL::parameters::vertex_is_constrained_map(Constrained_by_id{&flags}), &seq);
  const auto left = dmt::exact_point_set(tm);
  std::size_t lost = 0;
  for(const auto& p : fixed_points)
    if(!left.count(p))
      ++lost;
  CHECK(lost == 0);
  std::size_t removed_constrained = 0;
  for(const auto& r : seq.removals)
    if(flags.at(r.removed))
      ++removed_constrained;
  CHECK(removed_constrained == 0);
  CHECK(st.output_vertices >= fixed_points.size());
  CHECK(st.stop == DM::Simplification_stop::NO_REMOVABLE_VERTEX);
  CHECK(st.type_I_removals + st.type_II_removals > 0);
}

TEST_CASE("simplify Poly/Epick: a feature polyline is simplified only along itself", "[simplify][constraints][poly][epick]")
{
  typedef boost::graph_traits<Poly>::vertex_descriptor VD;
  typedef boost::graph_traits<Poly>::edge_descriptor ED;
  Poly tm = dmt::refined_mesh<Poly>("elephant.off");

  // A simple open polyline of mesh edges, greedily along +x from the vertex of least x; with chords
  // (two consecutive line edges may bound a triangle), or without (no edge between two line vertices
  // but the line's own).
  bool chord_free = false;
  SECTION("line without chords") { chord_free = true; }
  SECTION("line with chords") { chord_free = false; }
  INFO((chord_free ? "line without chords" : "line with chords"));
  std::vector<VD> line;
  std::set<VD> on_line;
  {
    VD cur = *vertices(tm).begin();
    for(VD v : vertices(tm))
      if(v->point().x() < cur->point().x())
        cur = v;
    line.push_back(cur);
    on_line.insert(cur);
    while(line.size() < 61) {
      VD best = boost::graph_traits<Poly>::null_vertex();
      for(VD u : CGAL::vertices_around_target(cur, tm)) {
        if(on_line.count(u))
          continue;
        bool chord = false;
        for(VD x : CGAL::vertices_around_target(u, tm))
          chord = chord || (x != cur && on_line.count(x));
        if(chord_free && chord)
          continue;
        if((best == boost::graph_traits<Poly>::null_vertex() || u->point().x() > best->point().x()))
          best = u;
      }
      if(best == boost::graph_traits<Poly>::null_vertex())
        break;
      line.push_back(best);
      on_line.insert(best);
      cur = best;
    }
  }
  REQUIRE(line.size() >= 20);
  REQUIRE(dmt::count_boundary_cycles(tm) == 0); // no vertex of the line is on the boundary

  // the feature map: every edge inserted beforehand (no rehash on stale descriptors later)
  std::unordered_map<ED, bool> feature_of;
  for(ED e : edges(tm))
    feature_of[e] = false;
  for(std::size_t i = 0; i + 1 < line.size(); ++i)
    feature_of[edge(halfedge(line[i], line[i + 1], tm).first, tm)] = true;
  boost::associative_property_map<std::unordered_map<ED, bool> > feature(feature_of);

  // positions along the line by point, and names (positions in vertices(tm)) of the line's vertices
  std::map<dmt::EPoint, std::size_t, dmt::Less_exact_point> position;
  for(std::size_t i = 0; i < line.size(); ++i)
    position[dmt::to_exact(line[i]->point())] = i;
  std::map<std::size_t, std::size_t> name_to_position;
  {
    std::size_t k = 0;
    for(VD v : vertices(tm)) {
      if(on_line.count(v))
        name_to_position[k] = position.at(dmt::to_exact(v->point()));
      ++k;
    }
  }

  const std::size_t target_vertices = num_vertices(tm) / 10;
  const std::string what = "Poly/Epick elephant with a feature polyline of " + std::to_string(line.size()) +
                           " vertices" + (chord_free ? " without chords" : " with chords");
  std::vector<std::size_t> every_count;
  for(std::size_t n = num_vertices(tm); n >= target_vertices; --n)
    every_count.push_back(n);
  Feature_watch watch;
  watch.state->feature = &feature_of;
  watch.state->name_to_position = &name_to_position;
  const dmt::Simplification_input in = dmt::take_simplification_input(tm);
  DM::Simplification_statistics st;
  REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(
                      tm, DMP::levels(every_count, CGAL::parameters::edge_is_constrained_map(feature)).visitor(watch)));
  const DM::Simplification_sequence& seq = watch.state->sequence;
  std::cout << "  " << what << ": V " << in.live << " -> " << st.output_vertices << ", type I " << st.type_I_removals
            << ", type II " << st.type_II_removals << ", stop " << int(st.stop) << std::endl;
  dmt::check_simplification(tm, in, st, seq, target_vertices, what);
  {
    INFO("first removal that changed the feature edges unexpectedly: " << watch.state->first_loss);
    CHECK(watch.state->lost == 0);
  }

  // removals of line vertices: never an endpoint, only onto a line vertex
  std::size_t endpoint_removed = 0, off_line = 0, removed_on_line = 0;
  for(const auto& r : seq.removals) {
    const auto it = name_to_position.find(r.removed);
    if(it == name_to_position.end())
      continue;
    ++removed_on_line;
    if(it->second == 0 || it->second + 1 == line.size())
      ++endpoint_removed;
    if(!name_to_position.count(r.kept))
      ++off_line;
  }
  CHECK(endpoint_removed == 0);
  CHECK(off_line == 0);
  CHECK(removed_on_line > 0);

  // what is left of the line: the feature edges of the output
  std::map<std::size_t, std::vector<std::size_t> > adjacent; // by position along the line
  std::size_t foreign_feature_vertex = 0;
  for(ED e : edges(tm)) {
    if(!get(feature, e))
      continue;
    const auto a = position.find(dmt::to_exact(source(e, tm)->point()));
    const auto b = position.find(dmt::to_exact(target(e, tm)->point()));
    if(a == position.end() || b == position.end()) {
      ++foreign_feature_vertex;
      continue;
    }
    adjacent[a->second].push_back(b->second);
    adjacent[b->second].push_back(a->second);
  }
  INFO("feature vertices left: " << adjacent.size() << " of " << line.size());
  CHECK(foreign_feature_vertex == 0); // every vertex of a feature edge is a vertex of the line
  const auto left = dmt::exact_point_set(tm);
  CHECK(left.count(dmt::to_exact(line.front()->point())) == 1);
  CHECK(left.count(dmt::to_exact(line.back()->point())) == 1);
  // a single path from the first endpoint to the last, through increasing positions
  std::size_t cur = 0, prev = std::size_t(-1), steps = 0;
  bool path_ok = adjacent.count(0) && adjacent[0].size() == 1;
  while(path_ok && cur + 1 != line.size()) {
    const auto& nb = adjacent[cur];
    std::size_t next = std::size_t(-1);
    for(std::size_t u : nb)
      if(u != prev)
        next = u;
    if(nb.size() != (cur == 0 ? 1u : 2u) || next == std::size_t(-1) || next <= cur) {
      path_ok = false;
      break;
    }
    prev = cur;
    cur = next;
    ++steps;
  }
  INFO("path broken at position " << cur << " after " << steps << " steps");
  CHECK(path_ok);
  CHECK((path_ok && adjacent[cur].size() == 1));
  CHECK(steps + 1 == adjacent.size()); // the path covers every feature vertex
  // every line vertex removed is not in the output, every other one is
  CHECK(adjacent.size() + removed_on_line == line.size());
}

TEST_CASE("simplify Poly/Epick: bad inputs are refused and the mesh is unchanged", "[simplify][bad-input][poly][epick]")
{
  Poly tm = dmt::load_mesh<Poly>("elephant.off");
  REQUIRE(!dmt::exact_delaunay_report(tm).delaunay());
  {
    const dmt::Raw_state<Poly> before(tm);
    bool thrown = false;
    try {
      DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(std::size_t(100)));
    } catch(const DM::Invalid_input& e) {
      thrown = true;
      CHECK(e.problem() == DM::Input_problem::NOT_A_DELAUNAY_MESH);
    }
    CHECK(thrown);
    CHECK(dmt::Raw_state<Poly>(tm) == before);
  }
  DM::refine_to_delaunay_mesh(tm);
  const std::size_t n = num_vertices(tm);
  const dmt::Raw_state<Poly> before(tm);
  CHECK_THROWS_AS(DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(std::size_t(3))), std::invalid_argument);
  CHECK(dmt::Raw_state<Poly>(tm) == before);
  CHECK_THROWS_AS(DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(n + 1)), std::invalid_argument);
  CHECK(dmt::Raw_state<Poly>(tm) == before);
  // the target equal to the vertex count: nothing to do
  DM::Simplification_statistics st;
  REQUIRE_NOTHROW(st = DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(n)));
  CHECK(st.stop == DM::Simplification_stop::TARGET_REACHED);
  CHECK(st.type_I_removals + st.type_II_removals == 0);
  CHECK(dmt::Raw_state<Poly>(tm) == before);
}

TEST_CASE("simplify Poly/Epick: optimal placement, with levels, replay, constraints and maximum_error",
          "[simplify][placement][poly][epick]")
{
  dmt::check_optimal_placement<Poly>("elephant.off", "Poly/Epick");
}

TEST_CASE("simplify Poly/Epick: the boundary planes of the quadrics keep the boundary", "[simplify][quadrics][poly][epick]")
{
  dmt::boundary_planes_keep_the_boundary<Poly>("Poly/Epick");
}

TEST_CASE("simplify_to_delaunay_mesh() Polyhedron/Epick: collapse, refinement and Delaunay removals to N",
          "[simplify_to][poly][epick]")
{
  dmt::check_simplify_to_delaunay_mesh<Poly>("elephant-with-holes.off", "Polyhedron/Epick");
}
