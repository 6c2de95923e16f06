// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Surface_mesh<Simple_cartesian<double>::Point_3>, the point type of many CGAL examples and
// converters (issue 12, item 4): its kernel rounds its predicates, but its coordinates are
// doubles, so Delaunay_mesh_traits_3 evaluates every predicate exactly on them (with Epick). The
// same checks as for Epick, by the independent exact checker: real meshes, hand-built cases, the
// simplification, and the same decisions as Epick on the same doubles.

#include "refine_checks.h"
#include "simplify_checks.h"

#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef CGAL::Simple_cartesian<double> K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::Surface_mesh<dmt::Epick::Point_3> Epick_mesh;
static const std::string TAG = "SM/Simple_cartesian<double>";

TEST_CASE("SM/Simple_cartesian<double> elephant", "[refine][real][sm][sc]") { dmt::real_mesh<Mesh>("elephant.off", TAG); }
TEST_CASE("SM/Simple_cartesian<double> mech-holes-shark", "[refine][real][boundary][sm][sc]")
{
  dmt::real_mesh<Mesh>("mech-holes-shark.off", TAG);
}
TEST_CASE("SM/Simple_cartesian<double> hand-built cases", "[refine][hand-built][sm][sc]") { dmt::hand_built_all<Mesh>(TAG); }

TEST_CASE("SM/Simple_cartesian<double> decides as Epick on the same doubles", "[refine][sm][sc]")
{
  for(const char* name : {"fandisk.off", "cow.off", "elephant-with-holes.off"}) {
    INFO(name);
    Mesh sc = dmt::load_mesh<Mesh>(name);
    Epick_mesh ep = dmt::load_mesh<Epick_mesh>(name);
    const DM::Refinement_statistics a = DM::refine_to_delaunay_mesh(sc);
    const DM::Refinement_statistics b = DM::refine_to_delaunay_mesh(ep);
    CHECK(a.splits == b.splits);
    CHECK(a.flips == b.flips);
    // same points, bit for bit, in the same order
    REQUIRE(sc.number_of_vertices() == ep.number_of_vertices());
    std::size_t different = 0;
    auto it = vertices(ep).begin();
    for(const auto v : vertices(sc)) {
      const auto& p = sc.point(v);
      const auto& q = ep.point(*it++);
      if(!(p.x() == q.x() && p.y() == q.y() && p.z() == q.z()))
        ++different;
    }
    CHECK(different == 0);
  }
}

TEST_CASE("SM/Simple_cartesian<double> simplification keeps a Delaunay mesh", "[simplify][sm][sc]")
{
  Mesh tm = dmt::refined_mesh<Mesh>("elephant.off");
  const std::size_t n = tm.number_of_vertices();
  dmt::simplify_and_check(tm, n / 5, TAG + " elephant to 20 %");
}

TEST_CASE("SM/Simple_cartesian<double> geom_traits(kernel) and the traits given explicitly", "[refine][sm][sc]")
{
  Mesh a = dmt::load_mesh<Mesh>("fandisk.off");
  Mesh b = a;
  const DM::Refinement_statistics sa = DM::refine_to_delaunay_mesh(a, DMP::geom_traits(K()));
  const DM::Refinement_statistics sb = DM::refine_to_delaunay_mesh(b, DMP::geom_traits(DM::Delaunay_mesh_traits_3<K>()));
  CHECK(sa.splits == sb.splits);
  CHECK(dmt::exact_delaunay_report(a).delaunay());
}
