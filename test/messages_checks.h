// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the refinement says when the precision of doubles stops it (issue 15, item 4): the real
// cause, with numbers, as a Precision_limit_reached, the input restored; never advice that does
// not work ("use an exact kernel" where Epeck runs without end), never "coplanar sheets" where
// there are none, never "edge lengths span too many orders of magnitude" where they span two.

#ifndef DELAUNAY_MESH_TEST_MESSAGES_CHECKS_H
#define DELAUNAY_MESH_TEST_MESSAGES_CHECKS_H

#include "rounding_checks.h"

#include <cmath>
#include <string>

namespace dmt {

/// The zigzag double cone of the adversarial tests (a rim of n vertices alternating between radius
/// 1 and 0.99, apexes at +-h), on which the splits cascade towards the apexes.
inline Soup zigzag_double_cone(int n, double h)
{
  const double pi = 3.14159265358979323846;
  auto r20 = [](double x) { return std::round(x * 1048576.) / 1048576.; };
  std::vector<std::array<double, 2> > rim;
  for(int i = 0; i < n; ++i) {
    const double r = (i % 2) ? 0.99 : 1.;
    rim.push_back({{r20(r * std::cos(2 * pi * i / n)), r20(r * std::sin(2 * pi * i / n))}});
  }
  return bipyramid(rim, {{0., 0., h}}, {{0., 0., -h}});
}

/// Refines `soup` and returns the message of the Precision_limit_reached it must throw; checks that
/// the mesh came back as it was and that the message gives none of the old wrong reasons.
template <class Mesh>
std::string precision_limit_message(const Soup& soup, const std::string& what)
{
  INFO(what);
  Mesh tm = build_mesh<Mesh>(soup);
  const Surface_state<Mesh> before(tm);
  std::string message;
  try {
    // the paper's rule: its splits cascade here until no double parameter is left (the default
    // rule bounds its off-pool splits and finishes on these cones)
    DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(200000, DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE)));
    FAIL_CHECK("no exception");
  } catch(const DM::Precision_limit_reached& e) {
    message = e.what();
  }
  INFO(message);
  CHECK(Surface_state<Mesh>(tm) == before);
  CHECK(message.find("use an exact kernel") == std::string::npos);
  CHECK(message.find("coplanar sheets") == std::string::npos);
  CHECK(message.find("orders of magnitude") == std::string::npos);
  CHECK(message.find("near (") != std::string::npos); // where
  CHECK(message.find("ulps of its coordinates") != std::string::npos); // the sizes, against the rounding
  return message;
}

} // namespace dmt

#endif // DELAUNAY_MESH_TEST_MESSAGES_CHECKS_H
