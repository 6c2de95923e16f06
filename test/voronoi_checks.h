// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Checks of refine_to_delaunay_mesh_by_voronoi() (Algorithm 1, Theorem 2) and of
// voronoi_cells_outside_one_rings() (Theorem 1), shared by the test_voronoi_* translation units.

#ifndef DELAUNAY_MESH_TEST_VORONOI_CHECKS_H
#define DELAUNAY_MESH_TEST_VORONOI_CHECKS_H

#include "refine_checks.h"

#include <CGAL/Delaunay_mesh/geodesic_voronoi_condition.h>
#include <CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace dmt {

inline const char* construction_name(DM::Construction c)
{
  return c == DM::Construction::GEODESIC_VORONOI ? "Algorithm 1"
         : c == DM::Construction::NAIVE_SAMPLING ? "Theorem 2"
                                                 : "Algorithm 2";
}

/// The samples of a refined mesh as generators of a copy `input` of the mesh it came from (the
/// same vertices in the same order): the first `n` entries of the split log.
template <class Mesh>
std::vector<typename Mesh_types<Mesh>::Origin>
samples_on_copy(const Mesh& input, const Snapshot<Mesh>& s,
                const typename Recording_visitor<typename Mesh_types<Mesh>::VD>::Log& log, std::size_t n)
{
  typedef typename Mesh_types<Mesh>::Origin Origin;
  std::vector<typename Mesh_types<Mesh>::VD> copy_vertices(vertices(input).begin(), vertices(input).end());
  std::vector<Origin> out;
  for(std::size_t i = 0; i < n && i < log.split_log.size(); ++i) {
    Origin o = log.split_log[i].second;
    o.source = copy_vertices[s.index.at(o.source)];
    o.target = copy_vertices[s.index.at(o.target)];
    out.push_back(o);
  }
  return out;
}

/// Refines `tm` with `construction`, checks every post-condition of a refinement
/// (check_refinement: exactly Delaunay by the independent checker, input vertices bit for bit, new
/// vertices on input edges, exactly with Epeck, topology, boundary, statistics, visitor, origins),
/// and Theorem 1's condition on the construction's sample set.
template <class Mesh>
DM::Voronoi_refinement_statistics voronoi_and_check(Mesh& tm, const std::string& what0, DM::Construction construction)
{
  typedef Mesh_types<Mesh> MT;
  const std::string what = what0 + " " + construction_name(construction);
  const Mesh input = tm;
  const Snapshot<Mesh> s = take_snapshot(tm);
  auto omap = get(CGAL::dynamic_vertex_property_t<typename MT::Origin>(), tm);
  typename Recording_visitor<typename MT::VD>::Log log;
  Recording_visitor<typename MT::VD> visitor(&log);
  DM::Voronoi_refinement_statistics st;
  {
    INFO(what << ": refine_to_delaunay_mesh_by_voronoi threw");
    REQUIRE_NOTHROW(st = DM::refine_to_delaunay_mesh_by_voronoi(
                        tm, DMP::construction(construction, DMP::vertex_origin_map(omap)).visitor(visitor)));
  }
  std::cout << "  " << what << ": V " << s.topo.vertices << " -> " << topology(tm).vertices << ", samples "
            << st.samples << " (pool " << st.candidate_pool_size << "), repair splits " << st.repair_splits
            << ", flips " << st.flips << ", cells outside " << st.cells_outside << ", " << st.seconds << " s"
            << std::endl;
  check_refinement(tm, s, static_cast<const DM::Refinement_statistics&>(st), omap, log, what);
  INFO(what);
  CHECK(st.construction == construction);
  CHECK(st.samples + st.repair_splits == st.splits);
  if(construction == DM::Construction::NAIVE_SAMPLING) {
    CHECK(double(st.samples) <= st.candidate_pool_size);
    CHECK(double(st.samples) >= 0.5 * st.candidate_pool_size); // only parameters outside (0, 1) dropped
  }
  // Theorem 1 on the construction's samples, asked on a copy of the input.
  const auto samples = samples_on_copy(input, s, log, st.samples);
  const auto violations = DM::voronoi_cells_outside_one_rings(input, samples);
  CHECK(violations.size() == st.cells_outside);
  if(construction == DM::Construction::GEODESIC_VORONOI && s.topo.boundary_cycles == 0)
    CHECK(st.cells_outside == 0); // Algorithm 1 ends with Theorem 1's condition on closed meshes
  return st;
}

template <class Mesh>
void both_constructions(const Mesh& tm, const std::string& what, bool naive = true)
{
  double pool = 0.;
  {
    Mesh m = tm;
    pool = voronoi_and_check(m, what, DM::Construction::GEODESIC_VORONOI).candidate_pool_size;
  }
  if(naive && pool <= 100000.) { // Theorem 2's samples: only where they stay few enough for a test
    Mesh m = tm;
    voronoi_and_check(m, what, DM::Construction::NAIVE_SAMPLING);
  }
}

/// The input's vertices, points and triangles (as vertex-index triples), for "unchanged".
template <class Mesh>
std::pair<std::vector<typename Mesh_types<Mesh>::Point>, std::set<std::array<std::size_t, 3> > >
mesh_contents(const Mesh& tm)
{
  std::map<typename Mesh_types<Mesh>::VD, std::size_t> index;
  std::vector<typename Mesh_types<Mesh>::Point> points;
  const auto vpm = default_vpm(tm);
  for(auto v : vertices(tm)) {
    index[v] = points.size();
    points.push_back(get(vpm, v));
  }
  std::set<std::array<std::size_t, 3> > triangles;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    std::array<std::size_t, 3> t = {{index[source(h, tm)], index[target(h, tm)], index[target(next(h, tm), tm)]}};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triangles.insert(t);
  }
  return std::make_pair(points, triangles);
}

template <class Mesh>
bool same_contents(const Mesh& a, const Mesh& b)
{
  const auto x = mesh_contents(a), y = mesh_contents(b);
  if(x.first.size() != y.first.size() || x.second != y.second)
    return false;
  for(std::size_t i = 0; i < x.first.size(); ++i)
    if(!identical_points(x.first[i], y.first[i]))
      return false;
  return true;
}

struct Throwing_visitor : public DM::Default_refinement_visitor
{
  std::size_t* count;
  std::size_t limit;
  Throwing_visitor(std::size_t* c, std::size_t l) : count(c), limit(l) {}
  template <class V, class O>
  void on_split(V, const O&)
  {
    if(++*count >= limit)
      throw std::runtime_error("cancelled by the visitor");
  }
};

/// Bad input is refused before any change; exceptions after changes restore the input.
template <class Mesh>
void exception_safety(const Mesh& good, const std::string& what)
{
  INFO(what);
  for(const DM::Construction c : {DM::Construction::GEODESIC_VORONOI, DM::Construction::NAIVE_SAMPLING}) {
    INFO(construction_name(c));
    // A zero-area face (three collinear points) and a non-triangle mesh: Invalid_input, unchanged.
    {
      Soup soup;
      soup.points = {{{0., 0., 0.}}, {{1., 0., 0.}}, {{2., 0., 0.}}, {{1., 1., 0.}}};
      soup.faces = {{0, 1, 3}, {1, 2, 3}, {0, 2, 1}};
      Mesh m = build_mesh<Mesh>(soup);
      const Mesh before = m;
      CHECK_THROWS_AS(DM::refine_to_delaunay_mesh_by_voronoi(m, DMP::construction(c)), DM::Invalid_input);
      CHECK(same_contents(m, before));
    }
    {
      Mesh m;
      CHECK_THROWS_AS(DM::refine_to_delaunay_mesh_by_voronoi(m, DMP::construction(c)), DM::Invalid_input);
      CHECK(vertices(m).size() == 0);
    }
    // The split cap, half-way: Split_limit_exceeded, and the input is back.
    Mesh probe = good;
    const auto st = DM::refine_to_delaunay_mesh_by_voronoi(probe, DMP::construction(c));
    REQUIRE(st.splits >= 2);
    {
      Mesh m = good;
      CHECK_THROWS_AS(DM::refine_to_delaunay_mesh_by_voronoi(
                          m, DMP::construction(c, DMP::maximum_number_of_splits(st.splits - 1))),
                      DM::Split_limit_exceeded);
      CHECK(same_contents(m, good));
      CHECK(is_valid_ignoring_isolated(m));
    }
    // The visitor cancels in the middle of the insertion.
    {
      Mesh m = good;
      std::size_t n = 0;
      CHECK_THROWS_AS(DM::refine_to_delaunay_mesh_by_voronoi(
                          m, DMP::construction(c).visitor(Throwing_visitor(&n, st.splits / 2 + 1))),
                      std::runtime_error);
      CHECK(same_contents(m, good));
      CHECK(is_valid_ignoring_isolated(m));
      // and the mesh can be refined afterwards
      CHECK_NOTHROW(DM::refine_to_delaunay_mesh_by_voronoi(m, DMP::construction(c)));
      CHECK(exact_delaunay_report(m).nld() == 0);
    }
  }
}

/// Theorem 1's query on hand-made cases: an acute (well-centred) mesh needs no sample and has no
/// violation; the toy model's obtuse triangles leave their 1-rings.
template <class Mesh>
void theorem_1_query(const std::string& what)
{
  INFO(what);
  typedef typename Mesh_types<Mesh>::Origin Origin;
  // A regular octahedron: every angle is 60 degrees, so every cell stays inside its 1-ring.
  Soup oct;
  oct.points = {{{1., 0., 0.}}, {{-1., 0., 0.}}, {{0., 1., 0.}}, {{0., -1., 0.}}, {{0., 0., 1.}}, {{0., 0., -1.}}};
  oct.faces = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  Mesh m = build_mesh<Mesh>(oct);
  CHECK(DM::voronoi_cells_outside_one_rings(m, std::vector<Origin>()).empty());
  Mesh r = m;
  const auto st = DM::refine_to_delaunay_mesh_by_voronoi(r);
  CHECK(st.splits == 0);
  CHECK(st.cells_outside == 0);

  // A flat kite with a very obtuse apex: the cell of the apex crosses the opposite edge.
  Soup kite;
  kite.points = {{{0., 0., 0.}}, {{4., 0., 0.}}, {{2., 0.2, 0.}}, {{2., -3., 0.5}}};
  kite.faces = {{0, 1, 2}, {1, 0, 3}};
  Mesh k = build_mesh<Mesh>(kite);
  const auto v = DM::voronoi_cells_outside_one_rings(k, std::vector<Origin>());
  REQUIRE(!v.empty());
  bool apex_found = false;
  for(const auto& x : v)
    if(x.is_vertex && identical_points(get(default_vpm(k), x.vertex), get(default_vpm(k), *std::next(vertices(k).begin(), 2)))) {
      apex_found = true;
      CHECK(x.low < x.high);
    }
  CHECK(apex_found);
  // A sample at the foot of the apex on the long edge cuts that cell off the edge.
  Origin o;
  o.source = *vertices(k).begin();
  o.target = *std::next(vertices(k).begin());
  o.t = 0.5;
  std::vector<Origin> one(1, o);
  for(const auto& x : DM::voronoi_cells_outside_one_rings(k, one))
    CHECK(!(x.is_vertex && x.vertex == *std::next(vertices(k).begin(), 2) &&
            ((x.edge_source == o.source && x.edge_target == o.target) ||
             (x.edge_source == o.target && x.edge_target == o.source))));
  o.t = 1.5;
  CHECK_THROWS_AS(DM::voronoi_cells_outside_one_rings(k, std::vector<Origin>(1, o)), std::invalid_argument);
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_VORONOI_CHECKS_H
