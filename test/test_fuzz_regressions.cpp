// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The fuzz target's pipeline (fuzz/fuzz_pipeline.h) replayed on the seed corpus and on every
// input the fuzzer found (fuzz/regressions/), plus the specific contract of each regression:
//  - crash-huge-coordinates-nan-to-int.off: coordinates near 1e200 overflowed the squared lengths
//    of the split heuristics (NaN converted to int64: undefined behaviour); now scaled by a power
//    of two, the refinement succeeds and is exactly Delaunay;
//  - crash-mixed-magnitudes-parameter-exhausted.off: edge lengths from 1e-258 to 1e277; with Epeck
//    no double parameter is left inside a sub-edge, with Epick a rounded split point breaks a
//    flip: a clear std::runtime_error (it was a std::logic_error "does not lie on an input
//    edge") and the input restored;
//  - crash-pillow-flip-blocked-by-other-sheet.off: two coplanar sheets sharing their vertices
//    (a doubled triangle): a flip inside one sheet would duplicate an edge of the other: a clear
//    std::runtime_error (it was a std::logic_error) and the input restored;
//  - slow-needle-epeck-split-cascade.off: a 4-vertex needle pair on which Epeck's splits do not
//    end (>= 50,000 splits) while Epick needs 71: the split cap stops it, input restored;
//  - the CGAL reader issues (crash-cgal-*, oom-cgal-*, ubsan-cgal-*) of the tool's reader, see
//    fuzz/README.md; the ones the tool does not handle yet are [!mayfail].

#include "refine_checks.h"

#include "allocation_cap.h" // this executable refuses allocations above 256 MB, as the fuzz target
#include "fuzz_pipeline.h"

#include <CGAL/Surface_mesh.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

namespace {

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace fs = std::filesystem;

const std::string fuzz_dir = DELAUNAY_MESH_FUZZ_DIR;

std::string read_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  REQUIRE(in);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

std::vector<std::string> files_in(const std::string& dir)
{
  std::vector<std::string> files;
  for(const auto& entry : fs::directory_iterator(dir))
    if(entry.is_regular_file() && entry.path().filename().string()[0] != '.')
      files.push_back(entry.path().string());
  std::sort(files.begin(), files.end());
  return files;
}

void replay(const std::string& dir)
{
  const std::vector<std::string> files = files_in(dir);
  REQUIRE(!files.empty());
  for(const std::string& f : files) {
    INFO(f);
    dm_fuzz::Outcome outcome;
    try {
      dm_fuzz::run_one_input(read_bytes(f), outcome);
    } catch(const std::exception& e) {
      FAIL_CHECK(e.what());
    }
  }
}

template <class K>
CGAL::Surface_mesh<typename K::Point_3> read_off(const std::string& name)
{
  CGAL::Surface_mesh<typename K::Point_3> tm;
  dm_tool::read_triangle_mesh(fuzz_dir + "/regressions/" + name, tm);
  REQUIRE(!faces(tm).empty());
  return tm;
}

/// Refining `tm` throws a std::runtime_error containing `message` (not a logic_error), and the
/// mesh is restored.
template <class Mesh, class NP>
void expect_runtime_error_and_rollback(Mesh& tm, const std::string& message, const NP& np)
{
  const dmt::Surface_state<Mesh> before(tm);
  std::string what;
  bool logic = false;
  try {
    DM::refine_to_delaunay_mesh(tm, np);
  } catch(const std::logic_error& e) {
    logic = true;
    what = e.what();
  } catch(const std::runtime_error& e) {
    what = e.what();
  }
  INFO("exception: " << what);
  CHECK(!logic);
  CHECK(what.find(message) != std::string::npos);
  CHECK(dmt::Surface_state<Mesh>(tm) == before);
  CHECK(dmt::is_valid_ignoring_isolated(tm));
}

} // namespace

TEST_CASE("fuzz: the seed corpus passes the fuzz pipeline", "[fuzz][regression]")
{
  replay(fuzz_dir + "/corpus");
}

TEST_CASE("fuzz: every regression input passes the fuzz pipeline", "[fuzz][regression]")
{
  replay(fuzz_dir + "/regressions");
}

TEST_CASE("fuzz: coordinates near 1e200 (NaN to int64 in the candidate pools)", "[fuzz][regression]")
{
  typedef CGAL::Surface_mesh<dmt::Epick::Point_3> Mesh;
  Mesh tm = read_off<dmt::Epick>("crash-huge-coordinates-nan-to-int.off");
  // refine_and_check() measures area and lengths in double, which overflow here: check the rest
  const dmt::Snapshot<Mesh> s = dmt::take_snapshot(tm);
  DM::Refinement_statistics st;
  REQUIRE_NOTHROW(st = DM::refine_to_delaunay_mesh(tm));
  CHECK(st.nld_after == 0);
  CHECK(dmt::exact_delaunay_report(tm).delaunay());
  CHECK(DM::is_delaunay_mesh(tm));
  for(std::size_t i = 0; i < s.vertices.size(); ++i)
    CHECK(dmt::identical_points(tm.point(s.vertices[i]), s.points[i]));
  CHECK(dmt::topology(tm).euler() == s.topo.euler());
  CHECK(dmt::topology(tm).boundary_cycles == s.topo.boundary_cycles);
  CHECK(tm.number_of_vertices() == s.vertices.size() + st.splits);
}

TEST_CASE("fuzz: edge lengths over 500 orders of magnitude: a runtime_error, input restored",
          "[fuzz][regression]")
{
  {
    auto tm = read_off<dmt::Epeck>("crash-mixed-magnitudes-parameter-exhausted.off");
    expect_runtime_error_and_rollback(tm, "no double parameter is left", DMP::maximum_number_of_splits(2000));
  }
  {
    auto tm = read_off<dmt::Epick>("crash-mixed-magnitudes-parameter-exhausted.off");
    expect_runtime_error_and_rollback(tm, "Delaunay_mesh:", DMP::maximum_number_of_splits(2000));
  }
}

TEST_CASE("fuzz: a doubled triangle (a two-face pillow) is rejected before any change", "[fuzz][regression]")
{
  // Found as a flip blocked by the other sheet; a pillow is now refused by the input checks
  // (DUPLICATE_FACE), since a split of it would join its new vertex twice to the same apex.
  {
    auto tm = read_off<dmt::Epeck>("crash-pillow-flip-blocked-by-other-sheet.off");
    dmt::expect_invalid(tm, DM::Input_problem::DUPLICATE_FACE, 0, "SM/Epeck pillow");
  }
  {
    auto tm = read_off<dmt::Epick>("crash-pillow-flip-blocked-by-other-sheet.off");
    dmt::expect_invalid(tm, DM::Input_problem::DUPLICATE_FACE, 0, "SM/Epick pillow");
  }
}

TEST_CASE("fuzz: a needle pair that Epeck cannot finish hits the split cap, input restored (resource safety)",
          "[fuzz][regression][split-limit]")
{
  typedef CGAL::Surface_mesh<dmt::Epeck::Point_3> EMesh;
  typedef CGAL::Surface_mesh<dmt::Epick::Point_3> IMesh;
  // Epick: rounded split points end the cascade
  IMesh itm = read_off<dmt::Epick>("slow-needle-epeck-split-cascade.off");
  const auto st = dmt::refine_and_check(itm, "SM/Epick needle pair");
  CHECK(st.splits < 1000);
  // Epeck: the cap stops it; the input comes back exactly, and memory is bounded by the cap
  EMesh tm = read_off<dmt::Epeck>("slow-needle-epeck-split-cascade.off");
  const dmt::Surface_state<EMesh> before(tm);
  const std::size_t cap = 3000;
  bool thrown = false;
  try {
    DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(cap));
  } catch(const DM::Split_limit_exceeded& e) {
    thrown = true;
    CHECK(e.limit() == cap);
  }
  CHECK(thrown);
  CHECK(dmt::Surface_state<EMesh>(tm) == before);
  CHECK(tm.number_of_vertices() == 4);
  CHECK(tm.number_of_faces() == 2);
}

TEST_CASE("fuzz: CGAL reader issues are caught before they reach the tool's reader",
          "[fuzz][regression][reader]")
{
  // The fuzz harness screens the PLY headers that crash (property before element, integer vertex
  // coordinates) or never end (a huge element count) CGAL 5.5.1's PLY reader; the tool's reader
  // does not, yet: `delaunay_mesh check` segfaults on the first two.
  CHECK(dm_fuzz::cgal_ply_header_crashes(read_bytes(fuzz_dir + "/regressions/crash-cgal-ply-property-before-element.ply")));
  CHECK(dm_fuzz::cgal_ply_header_crashes(read_bytes(fuzz_dir + "/regressions/oom-cgal-ply-huge-vertex-count.ply")));
  CHECK(dm_fuzz::cgal_ply_header_crashes(read_bytes(fuzz_dir + "/regressions/crash-cgal-ply-integer-coordinates.ply")));
  for(const std::string& f : files_in(fuzz_dir + "/corpus"))
    CHECK_FALSE(dm_fuzz::cgal_ply_header_crashes(read_bytes(f)));
}

TEST_CASE("fuzz: the tool's reader turns CGAL reader failures into input errors (exit code 2)",
          "[fuzz][regression][reader]")
{
  // Known: a facet of -10 vertices makes CGAL's OFF reader throw std::length_error, and 3e9
  // vertices allocate 24 GB (std::bad_alloc here, under the 256 MB cap); tools/mesh_io.h lets
  // both through (exit code 3, "vector::_M_default_append"). Expected: Tool_error(EXIT_INPUT).
  for(const char* name : {"crash-cgal-off-negative-facet-size-length-error.off", "oom-cgal-off-huge-facet-size.off"}) {
    INFO(name);
    CGAL::Surface_mesh<dmt::Epick::Point_3> tm;
    int code = -1;
    try {
      dm_tool::read_triangle_mesh(fuzz_dir + "/regressions/" + name, tm);
      code = 0;
    } catch(const dm_tool::Tool_error& e) {
      code = e.code;
    } catch(const std::exception&) {
      code = -2; // not a Tool_error
    }
    CHECK(code == dm_tool::EXIT_INPUT);
  }
}
