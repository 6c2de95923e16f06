// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// refine_to_delaunay_mesh() on Polyhedron_3 with Epeck: exactness of the new vertices and of the
// area on a list-based mesh type.

#include "refine_checks.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epeck K;
typedef CGAL::Polyhedron_3<K> Poly;
static const std::string TAG = "Polyhedron/Epeck";

TEST_CASE("Polyhedron/Epeck real meshes", "[refine][real][boundary][poly][epeck]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{},
                                    "elephant.off", "camel.off", "elephant-with-holes.off", "mech-holes-shark.off");
  DYNAMIC_SECTION(file) { dmt::real_mesh<Poly>(file, TAG); }
}
TEST_CASE("Polyhedron/Epeck hand-built cases", "[refine][hand-built][poly][epeck]") { dmt::hand_built_all<Poly>(TAG); }
TEST_CASE("Polyhedron/Epeck redundant split vertices removed (pig)", "[refine][real][redundant][poly][epeck]") { dmt::redundant_splits_removed<Poly>("pig.off", TAG); }
TEST_CASE("Polyhedron/Epeck anisotropic torus, default rule", "[refine][anisotropic][poly][epeck]") { dmt::anisotropic_torus<Poly>(TAG); }
TEST_CASE("Polyhedron/Epeck squashed rows on a cylinder: one split per NLD edge", "[refine][anisotropic][poly][epeck]") { dmt::squashed_rows_cylinder<Poly>(TAG); }
TEST_CASE("Polyhedron/Epeck CAD mesh pinion, default rule", "[refine][real][cad][poly][epeck]") { dmt::cad_mesh<Poly>("pinion.off", TAG, 1000); }
TEST_CASE("Polyhedron/Epeck the last resort under a visitor with on_restart", "[refine][real][cad][visitor][poly][epeck]") { dmt::last_resort_restarts_the_visitor<Poly>(TAG); }
TEST_CASE("Polyhedron/Epeck rivals of the local rule on a small CAD mesh (dragknob)", "[refine][real][cad][poly][epeck]") { dmt::rivals_on_a_small_cad_mesh<Poly>(TAG); }
TEST_CASE("Polyhedron/Epeck DYER + QUEUE on the toy model and a torus", "[refine][variants][poly][epeck]")
{
  for(const auto& soup : {dmt::toy_model(), dmt::torus(24, 6, 3., 1.)}) {
    Poly tm = dmt::build_mesh<Poly>(soup);
    dmt::refine_and_check(tm, TAG + " DYER QUEUE",
                          DMP::split_rule(DM::Split_rule::DYER, DMP::processing_order(DM::Processing_order::QUEUE)));
  }
}

TEST_CASE("Polyhedron/Epeck exceptions after the first change restore the input",
          "[refine][rollback]")
{
  dmt::check_cancel_restores(dmt::load_mesh<Poly>("camel.off"), TAG + " camel");
  dmt::check_cancel_restores(dmt::load_mesh<Poly>("mech-holes-shark.off"), TAG + " mech-holes-shark");
  dmt::check_split_limit(dmt::load_mesh<Poly>("elephant.off"), TAG + " elephant");
}
