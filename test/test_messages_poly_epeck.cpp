// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Precision_limit_reached messages (messages_checks.h) on Polyhedron_3 with Epeck: exact points
// do not round, but double parameters still limit how finely an edge can be cut.

#include "messages_checks.h"

#include <CGAL/Polyhedron_3.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

typedef CGAL::Polyhedron_3<dmt::Epeck> Mesh;

TEST_CASE("Polyhedron/Epeck zigzag double cone, 120 sectors: a cascade of splits, said as such",
          "[messages][poly][epeck]")
{
  const std::string m = dmt::precision_limit_message<Mesh>(dmt::zigzag_double_cone(120, 0.05), "double cone, 120 sectors");
  CHECK(m.find("no double parameter is left") != std::string::npos);
  CHECK(m.find("cascade") != std::string::npos);
}
