// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// verify_outputs: checks meshes written by the command-line tool or a benchmark with the tests'
// independent exact checker (exact_checker.h, not the package's predicates). Not a CTest test: a
// tool for checking a benchmark's outputs, e.g.
//
//   for m in build/data/meshes/*.off; do build/bin/delaunay_mesh refine $m out/$(basename $m); done
//   DM_VERIFY_FILES="$(ls out/*.off)" build/bin/verify_outputs
//
// Every file must be a Delaunay mesh with no zero-area triangle, exactly on its stored doubles.

#include "exact_checker.h"
#include "mesh_invariants.h"

#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

TEST_CASE("every file of DM_VERIFY_FILES is a Delaunay mesh, by the independent exact checker")
{
  typedef CGAL::Surface_mesh<dmt::Epick::Point_3> Mesh;
  const char* list = std::getenv("DM_VERIFY_FILES");
  REQUIRE(list != nullptr);
  std::istringstream files(list);
  std::string path;
  std::size_t checked = 0, failed = 0;
  while(files >> path) {
    Mesh tm;
    REQUIRE(CGAL::IO::read_polygon_mesh(path, tm));
    const dmt::Exact_report r = dmt::exact_delaunay_report(tm);
    ++checked;
    if(!r.delaunay())
      ++failed;
    INFO(path << ": " << r.nld() << " NLD edges, " << r.degenerate_faces << " zero-area faces " << r.first_problem);
    CHECK(r.delaunay());
  }
  std::cout << "verify_outputs: " << checked << " files checked exactly, " << failed << " not Delaunay meshes\n";
}
