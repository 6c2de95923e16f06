// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Split points on Polyhedron_3 with Epick: constructed in double, within 5 * 2^-53 * |coordinate|
// of their input edges, or, with round_split_points(true), the nearest double points to them
// (issue 15, item 1).

#include "rounding_checks.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

typedef CGAL::Polyhedron_3<dmt::Epick> Poly;

TEST_CASE("Polyhedron/Epick split points constructed in double", "[rounding][poly][epick]")
{
  dmt::rounding_cases<Poly>(false, "Polyhedron/Epick");
}

TEST_CASE("Polyhedron/Epick split points rounded to nearest", "[rounding][poly][epick]")
{
  dmt::rounding_cases<Poly>(true, "Polyhedron/Epick");
}
