// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Precision_limit_reached messages (messages_checks.h) on Surface_mesh with Epick.

#include "messages_checks.h"

#include <CGAL/Surface_mesh.h>

typedef CGAL::Surface_mesh<dmt::Epick::Point_3> Mesh;

TEST_CASE("Surface_mesh/Epick a cap in general position: its sharp corner, the window and the rounding",
          "[messages][sm][epick]")
{
  // issue 10: the corners of a single cap triangle (angles about 4e-10 rad) need neighbours at
  // distances equal within r theta^2, far below the rounding of a split point: the first split
  // next to one stops it (before, the splits cascaded until a rounded point was collinear with
  // the apex)
  dmt::Soup cap;
  cap.add(0., 0., 0.);
  cap.add(1., 0., 0.);
  cap.add(0.5, 1e-10, 0.);
  cap.tri(0, 1, 2);
  for(unsigned seed : {5u, 6u, 7u}) {
    const std::string m = dmt::precision_limit_message<Mesh>(dmt::rotated_and_translated(cap, seed, {{0., 0., 0.}}), "cap");
    CHECK(m.find("boundary corner") != std::string::npos);
    CHECK(m.find("r theta^2") != std::string::npos);
    CHECK(m.find("An exact-constructions kernel (Epeck) keeps the exact split points") != std::string::npos);
  }
}

TEST_CASE("Surface_mesh/Epick zigzag double cones: a cascade of splits, said as such", "[messages][sm][epick]")
{
  // 120 sectors: the splits on one rim-to-apex edge come down to consecutive double parameters
  // (the edge lengths of the input span less than two orders of magnitude).
  const std::string m120 = dmt::precision_limit_message<Mesh>(dmt::zigzag_double_cone(120, 0.05), "double cone, 120 sectors");
  CHECK(m120.find("no double parameter is left") != std::string::npos);
  CHECK(m120.find("cascade") != std::string::npos);
  // 200 sectors: rounded split points next to an apex bend a planar region (one input face)
  // (from 400 sectors on, this order of the faces makes more than 200,000 splits first).
  const std::string m200 = dmt::precision_limit_message<Mesh>(dmt::zigzag_double_cone(200, 0.05), "double cone, 200 sectors");
  CHECK(m200.find("can be neither flipped") != std::string::npos);
  CHECK(m200.find("rounded split points") != std::string::npos);
}
