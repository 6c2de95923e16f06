// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// refine_to_delaunay_mesh_by_voronoi() (Algorithm 1, Theorem 2) on Polyhedron_3 with Epeck: the new
// vertices exactly on their input edges, exact areas per plane, exception safety.

#include "voronoi_checks.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

namespace DM = CGAL::Delaunay_mesh;
typedef dmt::Epeck K;
typedef CGAL::Polyhedron_3<K> Poly;
static const std::string TAG = "Polyhedron/Epeck";

TEST_CASE("Polyhedron/Epeck elephant, Algorithm 1", "[voronoi][real][poly][epeck]")
{
  dmt::both_constructions(dmt::load_mesh<Poly>("elephant.off"), TAG + " elephant", false);
}
TEST_CASE("Polyhedron/Epeck elephant-with-holes (boundary), Algorithm 1", "[voronoi][real][boundary][poly][epeck]")
{
  dmt::both_constructions(dmt::load_mesh<Poly>("elephant-with-holes.off"), TAG + " elephant-with-holes", false);
}
TEST_CASE("Polyhedron/Epeck generated meshes, both constructions", "[voronoi][generated][poly][epeck]")
{
  dmt::both_constructions(dmt::build_mesh<Poly>(dmt::toy_model()), TAG + " toy model");
  dmt::both_constructions(dmt::build_mesh<Poly>(dmt::torus(24, 6, 3., 1.)), TAG + " torus");
  dmt::both_constructions(dmt::build_mesh<Poly>(dmt::badly_triangulated_box(6, 0.3)), TAG + " badly triangulated box");
  dmt::both_constructions(dmt::build_mesh<Poly>(dmt::obtuse_strip(12, 0.2, 0.3)), TAG + " obtuse strip (boundary)");
  dmt::both_constructions(dmt::build_mesh<Poly>(dmt::tilted_grid_with_ridge(8, 3)), TAG + " tilted grid (boundary)");
}
TEST_CASE("Polyhedron/Epeck exception safety", "[voronoi][rollback][poly][epeck]")
{
  dmt::exception_safety(dmt::build_mesh<Poly>(dmt::torus(24, 6, 3., 1.)), TAG + " torus");
}
TEST_CASE("Polyhedron/Epeck Theorem 1 query", "[voronoi][query][poly][epeck]") { dmt::theorem_1_query<Poly>(TAG); }
