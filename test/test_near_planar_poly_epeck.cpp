// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Issue 10 on Poly/Epeck: caps and needles, near-planar inputs under random rotations with and
// without parameters::cosine_of_maximum_angle() (near_planar_checks.h).

#include "near_planar_checks.h"

#include <CGAL/Polyhedron_3.h>

typedef dmt::Epeck K;
typedef CGAL::Polyhedron_3<K> Mesh;
static const std::string TAG = "Poly/Epeck";

TEST_CASE("Poly/Epeck Normals_within_angle_3 is exact", "[near-planar][predicates]")
{
  dmt::near_planar_tests::normals_within_angle_is_exact<K>(TAG);
}
TEST_CASE("Poly/Epeck cap and needle", "[near-planar][degenerate]")
{
  dmt::near_planar_tests::cap_and_needle<Mesh>(TAG, false);
}
TEST_CASE("Poly/Epeck a cap below the rounding next to a triangle", "[near-planar][degenerate]")
{
  dmt::near_planar_tests::sub_ulp_cap_butterfly<Mesh>(TAG);
}
TEST_CASE("Poly/Epeck the rotated flat strip without the tolerance", "[near-planar][degenerate]")
{
  dmt::near_planar_tests::rotated_strip_without_tolerance<Mesh>(TAG);
}
TEST_CASE("Poly/Epeck planar inputs with the tolerance", "[near-planar][tolerance]")
{
  dmt::near_planar_tests::planar_inputs_with_tolerance<Mesh>(TAG);
}
TEST_CASE("Poly/Epeck curved input with the tolerance", "[near-planar][tolerance]")
{
  dmt::near_planar_tests::curved_inputs_with_tolerance<Mesh>(TAG);
}
TEST_CASE("Poly/Epeck bad cosine", "[near-planar][tolerance]") { dmt::near_planar_tests::bad_cosine<Mesh>(TAG); }
