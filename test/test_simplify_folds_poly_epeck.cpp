// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify_delaunay_mesh() on thin parts, Polyhedron_3 with Epeck (issue 15, item 2): the gear,
// the holed plate and the flat cylinder of simplify_fold_checks.h, as built and under a random
// rotation, simplified as far as possible: no folded edge in any output, and every post-condition
// of simplify_checks.h.

#include "simplify_fold_checks.h"

#include <CGAL/Polyhedron_3.h>

typedef dmt::Epeck K;
typedef CGAL::Polyhedron_3<K> Mesh;

TEST_CASE("simplify folds Polyhedron/Epeck: extruded gear", "[simplify][folds][poly][epeck]")
{
  CGAL::Random rng(25);
  const dmt::Soup g = dmt::gear();
  dmt::simplify_thin_part<Mesh>(g, 4, "gear");
  dmt::simplify_thin_part<Mesh>(dmt::randomly_rotated(g, rng), 4, "rotated gear");
}

TEST_CASE("simplify folds Polyhedron/Epeck: plate 0.001 thick with 169 holes", "[simplify][folds][poly][epeck]")
{
  CGAL::Random rng(252);
  const dmt::Soup p = dmt::holed_plate();
  dmt::simplify_thin_part<Mesh>(p, 4, "holed plate");
  dmt::simplify_thin_part<Mesh>(dmt::randomly_rotated(p, rng), 4, "rotated holed plate");
}

TEST_CASE("simplify folds Polyhedron/Epeck: cylinder of height 0.01", "[simplify][folds][poly][epeck]")
{
  CGAL::Random rng(2520);
  const dmt::Soup c = dmt::flat_cylinder();
  dmt::simplify_thin_part<Mesh>(c, 4, "cylinder");
  dmt::simplify_thin_part<Mesh>(dmt::randomly_rotated(c, rng), 4, "rotated cylinder");
}
