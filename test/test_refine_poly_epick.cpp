// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// refine_to_delaunay_mesh() on Polyhedron_3 with Epick, with the default items and with
// Polyhedron_items_with_id_3 (ids not initialised by the test, as after reading a file).

#include "refine_checks.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/Polyhedron_items_with_id_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <limits>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef CGAL::Polyhedron_3<K> Poly;
typedef CGAL::Polyhedron_3<K, CGAL::Polyhedron_items_with_id_3> Poly_id;
static const std::string TAG = "Polyhedron/Epick";
static const std::string TAG_ID = "Polyhedron_with_id/Epick";

TEST_CASE("Polyhedron/Epick real meshes", "[refine][real][large][boundary][poly][epick]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{},
                                    "elephant.off", "camel.off", "armadillo.off", "elephant-with-holes.off");
  DYNAMIC_SECTION(file) { dmt::real_mesh<Poly>(file, TAG); }
}
TEST_CASE("Polyhedron/Epick hand-built cases", "[refine][hand-built][poly][epick]") { dmt::hand_built_all<Poly>(TAG); }
TEST_CASE("Polyhedron/Epick redundant split vertices removed (pig)", "[refine][real][redundant][poly][epick]") { dmt::redundant_splits_removed<Poly>("pig.off", TAG); }
TEST_CASE("Polyhedron/Epick anisotropic torus, default rule", "[refine][anisotropic][poly][epick]") { dmt::anisotropic_torus<Poly>(TAG); }
TEST_CASE("Polyhedron/Epick squashed torus: no more splits than the midpoint rule", "[refine][anisotropic][poly][epick]") { dmt::squashed_torus_against_the_midpoint_rule<Poly>(TAG); }
TEST_CASE("Polyhedron/Epick CAD mesh blade, default rule", "[refine][real][cad][poly][epick]") { dmt::cad_mesh<Poly>("blade.off", TAG, 400); }
TEST_CASE("Polyhedron/Epick variants on the toy model", "[refine][variants][poly][epick]")
{
  dmt::refine_all_variants(dmt::build_mesh<Poly>(dmt::toy_model()), TAG + " toy");
}

TEST_CASE("Polyhedron_with_id/Epick real meshes", "[refine][real][large][boundary][poly-id][epick]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{},
                                    "fandisk.off", "mech-holes-shark.off", "ChineseDragon-10kv.off");
  DYNAMIC_SECTION(file) { dmt::real_mesh<Poly_id>(file, TAG_ID); }
}
TEST_CASE("Polyhedron_with_id/Epick hand-built cases", "[refine][hand-built][poly-id][epick]")
{
  dmt::hand_built_all<Poly_id>(TAG_ID);
}

TEST_CASE("Polyhedron/Epick bad inputs", "[validation][poly][epick]")
{
  {
    Poly tm = dmt::build_mesh<Poly>(dmt::toy_model());
    auto it = vertices(tm).begin();
    std::advance(it, 3);
    put(get(CGAL::vertex_point, tm), *it, K::Point_3(1, std::numeric_limits<double>::quiet_NaN(), 0));
    dmt::expect_invalid(tm, DM::Input_problem::NON_FINITE_COORDINATE, 3, "Polyhedron NaN");
  }
  {
    dmt::Soup s;
    s.add(0, 1, 0);
    s.add(0, 0, 0);
    s.add(2, 0, 0);
    s.add(1, 0, 0);
    s.tri(0, 1, 2);
    s.tri(2, 1, 3);
    Poly tm = dmt::build_mesh<Poly>(s);
    dmt::expect_invalid(tm, DM::Input_problem::ZERO_AREA_FACE, 1, "Polyhedron collinear");
  }
  {
    Poly tm;
    dmt::expect_invalid(tm, DM::Input_problem::EMPTY_MESH, DM::Invalid_input::no_element, "Polyhedron empty");
  }
}

TEST_CASE("Polyhedron/Epick exceptions after the first change restore the input",
          "[refine][rollback]")
{
  dmt::check_cancel_restores(dmt::load_mesh<Poly>("camel.off"), TAG + " camel");
  dmt::check_cancel_restores(dmt::load_mesh<Poly>("mech-holes-shark.off"), TAG + " mech-holes-shark");
  dmt::check_split_limit(dmt::load_mesh<Poly>("elephant.off"), TAG + " elephant");
}
