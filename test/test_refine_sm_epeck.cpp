// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// refine_to_delaunay_mesh() on Surface_mesh with Epeck: new vertices exactly on their input edges,
// area preserved exactly (per supporting plane), real meshes, hand-built cases, the split cap.

#include "refine_checks.h"

#include <CGAL/Surface_mesh.h>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epeck K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
static const std::string TAG = "SM/Epeck";

TEST_CASE("SM/Epeck real meshes", "[refine][real][large][boundary][sm][epeck]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{},
                                    "elephant.off", "fandisk.off", "ChineseDragon-10kv.off",
                                    "elephant-with-holes.off", "mech-holes-shark.off");
  DYNAMIC_SECTION(file) { dmt::real_mesh<Mesh>(file, TAG); }
}
TEST_CASE("SM/Epeck DYER and QUEUE", "[refine][variants][sm][epeck]")
{
  Mesh tm = dmt::load_mesh<Mesh>("elephant-with-holes.off");
  Mesh copy = tm;
  dmt::refine_and_check(tm, TAG + " elephant-with-holes DYER", DMP::split_rule(DM::Split_rule::DYER));
  dmt::refine_and_check(copy, TAG + " elephant-with-holes QUEUE", DMP::processing_order(DM::Processing_order::QUEUE));
}
TEST_CASE("SM/Epeck hand-built cases", "[refine][hand-built][sm][epeck]") { dmt::hand_built_all<Mesh>(TAG); }
TEST_CASE("SM/Epeck redundant split vertices removed (pig)", "[refine][real][redundant][sm][epeck]") { dmt::redundant_splits_removed<Mesh>("pig.off", TAG); }
TEST_CASE("SM/Epeck the filter of the redundant splits is necessary (pig)", "[refine][real][redundant][sm][epeck]") { dmt::redundant_split_filter_is_necessary<Mesh>("pig.off", TAG); }
TEST_CASE("SM/Epeck anisotropic torus, default rule", "[refine][anisotropic][sm][epeck]") { dmt::anisotropic_torus<Mesh>(TAG); }
TEST_CASE("SM/Epeck squashed torus: no more splits than the midpoint rule", "[refine][anisotropic][sm][epeck]") { dmt::squashed_torus_against_the_midpoint_rule<Mesh>(TAG); }
TEST_CASE("SM/Epeck CAD mesh blade, default rule", "[refine][real][cad][sm][epeck]") { dmt::cad_mesh<Mesh>("blade.off", TAG, 400); }
TEST_CASE("SM/Epeck the stack run that wins is replayed, not made again (fandisk)", "[refine][real][order][sm][epeck]") { dmt::stack_win_is_replayed_exactly<Mesh>("fandisk.off", TAG); }
TEST_CASE("SM/Epeck split cap", "[refine][split-limit][sm][epeck]")
{
  dmt::check_split_limit(dmt::build_mesh<Mesh>(dmt::obtuse_strip(5, 0.25, 0.125)), TAG + " strip");
  dmt::check_split_limit(dmt::load_mesh<Mesh>("elephant.off"), TAG + " elephant");
}
