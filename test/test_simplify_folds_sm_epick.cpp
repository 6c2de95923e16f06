// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// simplify_delaunay_mesh() on thin parts, Surface_mesh with Epick (issue 15, item 2): an extruded
// 60-tooth gear, a 0.001-thick plate with 169 holes and a cylinder of height 0.01, as built and
// under a random rotation, refined and then simplified as far as possible: no folded edge
// (dihedral angle below 30 degrees, counted exactly by simplify_fold_checks.h) in any output, and
// every post-condition of simplify_checks.h. On real meshes, with folded edges of their own
// (mech-holes-shark) or without (fandisk), the number of folded edges does not grow.

#include "simplify_fold_checks.h"

#include <CGAL/Surface_mesh.h>

typedef dmt::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

TEST_CASE("simplify folds SM/Epick: extruded gear", "[simplify][folds][sm][epick]")
{
  CGAL::Random rng(15);
  const dmt::Soup g = dmt::gear();
  for(const std::size_t target : {std::size_t(400), std::size_t(4)}) {
    dmt::simplify_thin_part<Mesh>(g, target, "gear, target " + std::to_string(target));
    dmt::simplify_thin_part<Mesh>(dmt::randomly_rotated(g, rng), target,
                                  "rotated gear, target " + std::to_string(target));
  }
}

TEST_CASE("simplify folds SM/Epick: plate 0.001 thick with 169 holes", "[simplify][folds][sm][epick]")
{
  CGAL::Random rng(152);
  const dmt::Soup p = dmt::holed_plate();
  dmt::simplify_thin_part<Mesh>(p, 4, "holed plate");
  dmt::simplify_thin_part<Mesh>(dmt::randomly_rotated(p, rng), 4, "rotated holed plate");
}

TEST_CASE("simplify folds SM/Epick: cylinder of height 0.01", "[simplify][folds][sm][epick]")
{
  CGAL::Random rng(1520);
  const dmt::Soup c = dmt::flat_cylinder();
  for(const std::size_t target : {std::size_t(100), std::size_t(4)}) {
    dmt::simplify_thin_part<Mesh>(c, target, "cylinder, target " + std::to_string(target));
    dmt::simplify_thin_part<Mesh>(dmt::randomly_rotated(c, rng), target,
                                  "rotated cylinder, target " + std::to_string(target));
  }
}

TEST_CASE("simplify folds SM/Epick: folded edges never grow in number", "[simplify][folds][sm][epick]")
{
  // mech-holes-shark has folded edges of its own (sharp creases below 30 degrees): they may stay,
  // but no removal adds one; fandisk has none (its creases are of 90 degrees or more).
  for(const char* name : {"mech-holes-shark.off", "fandisk.off"}) {
    Mesh tm = dmt::refined_mesh<Mesh>(name);
    const dmt::Dihedral_census before = dmt::dihedral_census(tm);
    dmt::simplify_and_check(tm, 300, name);
    const dmt::Dihedral_census after = dmt::dihedral_census(tm);
    std::cout << name << ": input " << before << "; output " << after << std::endl;
    if(std::string(name) == "mech-holes-shark.off")
      CHECK(before.folded() > 0);
    CHECK(after.folded() <= before.folded());
  }
}
