// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Split points on Surface_mesh with Epeck: exact on their input edges, or, with
// round_split_points(true), the nearest double points to them (issue 15, item 1).

#include "rounding_checks.h"

#include <CGAL/Surface_mesh.h>

typedef CGAL::Surface_mesh<dmt::Epeck::Point_3> Mesh;

TEST_CASE("Surface_mesh/Epeck split points exactly on their input edges", "[rounding][sm][epeck]")
{
  dmt::rounding_cases<Mesh>(false, "Surface_mesh/Epeck");
}

TEST_CASE("Surface_mesh/Epeck split points rounded to nearest", "[rounding][sm][epeck]")
{
  dmt::rounding_cases<Mesh>(true, "Surface_mesh/Epeck");
}
