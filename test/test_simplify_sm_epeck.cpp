// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify_delaunay_mesh() on Surface_mesh with Epeck: refined real meshes (closed and with holes)
// simplified to 50 % and 10 % of their vertices are Delaunay meshes by the independent exact
// checker, valid, with the input's Euler characteristic, boundary cycles and components, made of
// input points exactly (a collapse moves no point, so exact constructions stay exact); the target
// is reached on closed meshes.

#include "simplify_checks.h"
#include "simplify_to_checks.h"

#include <CGAL/Surface_mesh.h>

typedef dmt::Epeck K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

TEST_CASE("simplify SM/Epeck: real meshes at 50 % and 10 %", "[simplify][real][sm][epeck]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{}, "elephant.off", "elephant-with-holes.off", "fandisk.off");
  DYNAMIC_SECTION(file) { dmt::refine_and_simplify_fractions<Mesh>(file, {0.5, 0.1}, "SM/Epeck"); }
}

TEST_CASE("simplify SM/Epeck: a torus keeps its genus down to the smallest Delaunay mesh it allows",
          "[simplify][hand-built][sm][epeck]")
{
  Mesh tm = dmt::build_mesh<Mesh>(dmt::torus(24, 12, 3., 1.));
  CGAL::Delaunay_mesh::refine_to_delaunay_mesh(tm);
  tm.collect_garbage();
  const auto st = dmt::simplify_and_check(tm, 4, "SM/Epeck torus 24x12");
  CHECK(st.stop == CGAL::Delaunay_mesh::Simplification_stop::NO_REMOVABLE_VERTEX); // a torus needs >= 7 vertices
  CHECK(dmt::removable_half_edge_collapses(tm) == 0);
  CHECK(dmt::topology(tm).euler() == 0);
}

TEST_CASE("simplify SM/Epeck: optimal placement, with levels, replay, constraints and maximum_error",
          "[simplify][placement][sm][epeck]")
{
  dmt::check_optimal_placement<Mesh>("elephant-with-holes.off", "SM/Epeck");
}

TEST_CASE("simplify SM/Epeck: the boundary planes of the quadrics keep the boundary", "[simplify][quadrics][sm][epeck]")
{
  dmt::boundary_planes_keep_the_boundary<Mesh>("SM/Epeck");
}

TEST_CASE("simplify_to_delaunay_mesh() Surface_mesh/Epeck: collapse, refinement and Delaunay removals to N",
          "[simplify_to][surface_mesh][epeck]")
{
  dmt::check_simplify_to_delaunay_mesh<Mesh>("elephant-with-holes.off", "Surface_mesh/Epeck");
}
