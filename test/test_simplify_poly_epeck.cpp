// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify_delaunay_mesh() on Polyhedron_3 with Epeck: the fourth kernel x mesh-type combination.
// Refined elephant (closed) and elephant-with-holes simplified to 50 % and 10 %: Delaunay by the
// independent exact checker, valid, topology kept, made of input points exactly.

#include "simplify_checks.h"
#include "simplify_to_checks.h"

#include <CGAL/Polyhedron_3.h>

typedef dmt::Epeck K;
typedef CGAL::Polyhedron_3<K> Mesh;

TEST_CASE("simplify Polyhedron/Epeck: real meshes at 50 % and 10 %", "[simplify][real][poly][epeck]")
{
  // one run of the same checks per mesh (the meshes had a TEST_CASE each)
  const std::string file = GENERATE(as<std::string>{}, "elephant.off", "elephant-with-holes.off");
  DYNAMIC_SECTION(file) { dmt::refine_and_simplify_fractions<Mesh>(file, {0.5, 0.1}, "Polyhedron/Epeck"); }
}

TEST_CASE("simplify Polyhedron/Epeck: a vertex removed where no fan of its hole is proper",
          "[simplify][stuck][poly][epeck]")
{
  dmt::check_star_hole_removal<Mesh>({{0., 0., 0.}}, "Polyhedron/Epeck");
  dmt::check_star_hole_removal<Mesh>({{0.7, -1.3, 2.9}}, "Polyhedron/Epeck");
}

TEST_CASE("simplify Polyhedron/Epeck: the recorded reasons of failed type-I tests are sound",
          "[simplify][reasons][poly][epeck]")
{
  dmt::check_type_I_failure_reasons<Mesh>("elephant.off", "Polyhedron/Epeck");
}

TEST_CASE("simplify Polyhedron/Epeck: optimal placement, with levels, replay, constraints and maximum_error",
          "[simplify][placement][polyhedron][epeck]")
{
  dmt::check_optimal_placement<Mesh>("elephant-with-holes.off", "Polyhedron/Epeck");
}

TEST_CASE("simplify Polyhedron/Epeck: the boundary planes of the quadrics keep the boundary", "[simplify][quadrics][poly][epeck]")
{
  dmt::boundary_planes_keep_the_boundary<Mesh>("Polyhedron/Epeck");
}

TEST_CASE("simplify_to_delaunay_mesh() Polyhedron/Epeck: collapse, refinement and Delaunay removals to N",
          "[simplify_to][poly][epeck]")
{
  dmt::check_simplify_to_delaunay_mesh<Mesh>("elephant.off", "Polyhedron/Epeck");
}
