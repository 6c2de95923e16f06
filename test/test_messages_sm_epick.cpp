// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the refinement says when the precision of doubles stops it (issue 15, item 4): the real
// cause, with numbers, as a Precision_limit_reached, the input restored; never advice that does
// not work ("use an exact kernel" where Epeck runs without end), never "coplanar sheets" where
// there are none, never "edge lengths span too many orders of magnitude" where they span two.
// Surface_mesh with Epick.

#include "rounding_checks.h"

#include <CGAL/Surface_mesh.h>

namespace {

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef CGAL::Surface_mesh<dmt::Epick::Point_3> Mesh;

/// The zigzag double cone of the adversarial tests (a rim of n vertices alternating between radius
/// 1 and 0.99, apexes at +-h), on which the splits cascade towards the apexes.
dmt::Soup zigzag_double_cone(int n, double h)
{
  const double pi = 3.14159265358979323846;
  auto r20 = [](double x) { return std::round(x * 1048576.) / 1048576.; };
  std::vector<std::array<double, 2> > rim;
  for(int i = 0; i < n; ++i) {
    const double r = (i % 2) ? 0.99 : 1.;
    rim.push_back({{r20(r * std::cos(2 * pi * i / n)), r20(r * std::sin(2 * pi * i / n))}});
  }
  return dmt::bipyramid(rim, {{0., 0., h}}, {{0., 0., -h}});
}

/// Refines `soup` and returns the message of the Precision_limit_reached it must throw; checks that
/// the mesh came back as it was and that the message gives none of the old wrong reasons.
std::string precision_limit_message(const dmt::Soup& soup, const std::string& what)
{
  INFO(what);
  Mesh tm = dmt::build_mesh<Mesh>(soup);
  const dmt::Surface_state<Mesh> before(tm);
  std::string message;
  try {
    DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(200000));
    FAIL_CHECK("no exception");
  } catch(const DM::Precision_limit_reached& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(dmt::Surface_state<Mesh>(tm) == before);
  CHECK(message.find("use an exact kernel") == std::string::npos);
  CHECK(message.find("coplanar sheets") == std::string::npos);
  CHECK(message.find("orders of magnitude") == std::string::npos);
  CHECK(message.find("near (") != std::string::npos); // where
  CHECK(message.find("ulps of its coordinates") != std::string::npos); // the sizes, against the rounding
  return message;
}

} // namespace

TEST_CASE("Surface_mesh/Epick a cap in general position: the rounded split point and the apex's height",
          "[messages][sm][epick]")
{
  dmt::Soup cap;
  cap.add(0., 0., 0.);
  cap.add(1., 0., 0.);
  cap.add(0.5, 1e-10, 0.);
  cap.tri(0, 1, 2);
  for(unsigned seed : {5u, 6u, 7u}) {
    const std::string m = precision_limit_message(dmt::rotated_and_translated(cap, seed, {{0., 0., 0.}}), "cap");
    CHECK(m.find("collinear with the apex") != std::string::npos);
    CHECK(m.find("height over that edge") != std::string::npos);
  }
}

TEST_CASE("Surface_mesh/Epick zigzag double cones: a cascade of splits, said as such", "[messages][sm][epick]")
{
  // 120 sectors: the splits on one rim-to-apex edge come down to consecutive double parameters
  // (the edge lengths of the input span less than two orders of magnitude).
  const std::string m120 = precision_limit_message(zigzag_double_cone(120, 0.05), "double cone, 120 sectors");
  CHECK(m120.find("no double parameter is left") != std::string::npos);
  CHECK(m120.find("cascade") != std::string::npos);
  // 200 sectors: rounded split points next to an apex bend a planar region (one input face)
  // (from 400 sectors on, this order of the faces makes more than 200,000 splits first).
  const std::string m200 = precision_limit_message(zigzag_double_cone(200, 0.05), "double cone, 200 sectors");
  CHECK(m200.find("can be neither flipped") != std::string::npos);
  CHECK(m200.find("rounded split points") != std::string::npos);
}
