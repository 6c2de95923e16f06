// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// refine_to_delaunay_mesh_by_voronoi() (Algorithm 1, Theorem 2) and voronoi_cells_outside_one_rings()
// (Theorem 1) on Surface_mesh with Epick; and the exact local test of Theorem 1 against CGAL's
// Surface_mesh_shortest_path (the geodesic Voronoi diagram itself).

#include "voronoi_checks.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> SM;
static const std::string TAG = "Surface_mesh/Epick";

TEST_CASE("Surface_mesh/Epick elephant, both constructions", "[voronoi][real][sm][epick]")
{
  dmt::both_constructions(dmt::load_mesh<SM>("elephant.off"), TAG + " elephant");
}
TEST_CASE("Surface_mesh/Epick elephant-with-holes (boundary), Algorithm 1", "[voronoi][real][boundary][sm][epick]")
{
  dmt::both_constructions(dmt::load_mesh<SM>("elephant-with-holes.off"), TAG + " elephant-with-holes", false);
}
TEST_CASE("Surface_mesh/Epick generated meshes, both constructions", "[voronoi][generated][sm][epick]")
{
  dmt::both_constructions(dmt::build_mesh<SM>(dmt::toy_model()), TAG + " toy model");
  dmt::both_constructions(dmt::build_mesh<SM>(dmt::torus(24, 6, 3., 1.)), TAG + " torus");
  dmt::both_constructions(dmt::build_mesh<SM>(dmt::badly_triangulated_box(6, 0.3)), TAG + " badly triangulated box");
  dmt::both_constructions(dmt::build_mesh<SM>(dmt::obtuse_strip(12, 0.2, 0.3)), TAG + " obtuse strip (boundary)");
  dmt::both_constructions(dmt::build_mesh<SM>(dmt::tilted_grid_with_ridge(8, 3)), TAG + " tilted grid (boundary)");
}
TEST_CASE("Surface_mesh/Epick exception safety", "[voronoi][rollback][sm][epick]")
{
  dmt::exception_safety(dmt::build_mesh<SM>(dmt::torus(24, 6, 3., 1.)), TAG + " torus");
}
TEST_CASE("Surface_mesh/Epick Theorem 1 query", "[voronoi][query][sm][epick]") { dmt::theorem_1_query<SM>(TAG); }

// The local test decides on Euclidean distances inside the butterfly of each edge of dN1(s). On
// the true geodesic Voronoi diagram (CGAL's Surface_mesh_shortest_path with every generator as a
// source), a point of dN1(s) is never strictly nearer to s than to all other generators unless the
// local test reported s: checked at 9 points of every edge of every dN1(s).
TEST_CASE("Surface_mesh/Epick local test against Surface_mesh_shortest_path", "[voronoi][geodesic][sm][epick]")
{
  typedef CGAL::Surface_mesh_shortest_path_traits<K, SM> SP_traits;
  typedef CGAL::Surface_mesh_shortest_path<SP_traits> SP;
  typedef boost::graph_traits<SM>::vertex_descriptor VD;
  typedef DM::Split_vertex_origin<VD> Origin;
  for(const auto& soup : {dmt::toy_model(), dmt::torus(12, 5, 3., 1.), dmt::badly_triangulated_box(4, 0.3)}) {
    const SM input = dmt::build_mesh<SM>(soup);
    // Algorithm 1's samples on a copy
    SM tm = input;
    auto omap = tm.add_property_map<VD, Origin>("v:o", Origin()).first;
    const auto st = DM::refine_to_delaunay_mesh_by_voronoi(tm, DMP::vertex_origin_map(omap));
    std::vector<Origin> samples;
    for(VD v : tm.vertices())
      if(std::size_t(v) >= input.number_of_vertices() && samples.size() < st.samples)
        samples.push_back(omap[v]);
    for(const bool all : {false, true}) { // V alone, then V and S
      const std::vector<Origin> gens = all ? samples : std::vector<Origin>();
      const auto violations = DM::voronoi_cells_outside_one_rings(input, gens);
      std::set<std::size_t> reported; // generator numbers: vertex index, or V + sample index
      for(const auto& x : violations) {
        if(x.is_vertex) {
          reported.insert(std::size_t(x.vertex));
        } else {
          for(std::size_t i = 0; i < gens.size(); ++i)
            if(gens[i].source == x.sample.source && gens[i].target == x.sample.target && gens[i].t == x.sample.t)
              reported.insert(input.number_of_vertices() + i);
        }
      }
      SP sp(input);
      std::vector<K::Point_3> gen_points;
      for(VD v : input.vertices()) {
        sp.add_source_point(v);
        gen_points.push_back(input.point(v));
      }
      for(const Origin& o : gens) {
        const auto h = halfedge(o.source, o.target, input).first;
        const auto hf = is_border(h, input) ? opposite(h, input) : h;
        const double t = hf == h ? o.t : 1. - o.t;
        const K::Point_3 x = input.point(o.source) + o.t * (input.point(o.target) - input.point(o.source));
        auto loc = sp.face_location(hf, t);
        if(CGAL::squared_distance(sp.point(loc.first, loc.second), x) > 1e-20) // the other convention
          loc = sp.face_location(hf, 1. - t);
        REQUIRE(CGAL::squared_distance(sp.point(loc.first, loc.second), x) < 1e-20);
        sp.add_source_point(loc);
        gen_points.push_back(x);
      }
      sp.build_sequence_tree();
      std::size_t unreported = 0, probes = 0, inconsistent = 0;
      for(const auto f : faces(input)) {
        // every point of an edge of f is in dN1 of the generators of f not on that edge
        for(const auto h : CGAL::halfedges_around_face(halfedge(f, input), input)) {
          for(int i = 1; i <= 9; ++i) {
            const double t = i / 10.;
            const auto loc = sp.face_location(h, t);
            const auto r = sp.shortest_distance_to_source_points(loc.first, loc.second);
            if(r.first < 0.)
              continue; // not reached
            // which generator: the one at the source's point
            const K::Point_3 src = sp.point(r.second->first, r.second->second);
            std::size_t g = 0;
            for(std::size_t j = 1; j < gen_points.size(); ++j)
              if(CGAL::squared_distance(src, gen_points[j]) < CGAL::squared_distance(src, gen_points[g]))
                g = j;
            ++probes;
            const K::Point_3 q = sp.point(loc.first, loc.second); // a point of the edge of h
            // the nearest generator must lie in f off the edge of h for q to be in dN1 of it;
            // ties (another generator within 1e-9 relative) are skipped
            bool in_face_off_edge = false;
            if(g < input.number_of_vertices())
              in_face_off_edge = VD(g) == target(next(h, input), input);
            else {
              const Origin& o = gens[g - input.number_of_vertices()];
              const auto sh = halfedge(o.source, o.target, input).first;
              in_face_off_edge = (face(sh, input) == f || face(opposite(sh, input), input) == f) &&
                                 !(edge(sh, input) == edge(h, input));
            }
            if(!in_face_off_edge)
              continue;
            double second = std::numeric_limits<double>::max();
            for(std::size_t j = 0; j < gen_points.size(); ++j)
              if(j != g)
                second = (std::min)(second, std::sqrt(CGAL::squared_distance(q, gen_points[j])));
            const double euclidean = std::sqrt(CGAL::squared_distance(q, gen_points[g]));
            if(r.first < euclidean * (1. - 1e-9)) { // shorter than a straight line: not a distance
              ++inconsistent;
              continue;
            }
            if(!(r.first < second * (1. - 1e-9)))
              continue; // a tie, or a farther generator is nearer by Euclidean distance (a lower bound)
            if(!reported.count(g) && unreported++ == 0)
              std::cout << "unreported: generator " << g << " at " << r.first << " (second " << second
                        << ", euclidean " << std::sqrt(CGAL::squared_distance(q, gen_points[g])) << ") edge "
                        << source(h, input) << "-" << target(h, input) << " t " << t << std::endl;
          }
        }
      }
      std::cout << "  " << (all ? "V and S" : "V alone") << ": " << probes << " probes, " << violations.size()
                << " violations, " << inconsistent
                << " probes where Surface_mesh_shortest_path's distance is below the Euclidean one (skipped)" << std::endl;
      INFO((all ? "V and S" : "V alone") << ": " << probes << " probes, " << violations.size() << " violations");
      CHECK(unreported == 0);
      if(all)
        CHECK(violations.empty());
    }
  }
}
