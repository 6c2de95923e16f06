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
//  - slow-needle-epeck-split-cascade.off: a 4-vertex needle pair on which the paper's rule with
//    Epeck does not end (>= 50,000 splits) while Epick needs 71: the default rule ends on both
//    kernels; with the paper's rule the split cap stops it, input restored;
//  - the CGAL reader issues (crash-cgal-*, oom-cgal-*, ubsan-cgal-*) of the tool's reader, see
//    fuzz/README.md; the ones the tool does not handle yet are [!mayfail].
// Then the tool's reader and writer beyond the fuzz findings: ASCII OFF, OBJ and PLY read as
// CGAL's readers read valid files, bit for bit; element counts, trailing content and indices
// checked with messages naming the line; a Möbius strip reported as non-orientable; outputs
// written all or nothing (dm_tool::Output_files).

#include "refine_checks.h"

#include "allocation_cap.h" // this executable refuses allocations above 256 MB, as the fuzz target
#include "fuzz_pipeline.h"

#include <CGAL/Surface_mesh.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iterator>
#include <sstream>

#include <unistd.h>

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

TEST_CASE("fuzz: a needle pair on which the paper's rule runs away finishes with the default rule (both kernels)",
          "[fuzz][regression][termination]")
{
  typedef CGAL::Surface_mesh<dmt::Epeck::Point_3> EMesh;
  typedef CGAL::Surface_mesh<dmt::Epick::Point_3> IMesh;
  IMesh itm = read_off<dmt::Epick>("slow-needle-epeck-split-cascade.off");
  const auto ist = dmt::refine_and_check(itm, "SM/Epick needle pair");
  CHECK(ist.splits < 1000);
  // Epeck: the default rule ends (bounded off-pool splits per input edge); the cap is a safety net
  EMesh tm = read_off<dmt::Epeck>("slow-needle-epeck-split-cascade.off");
  const auto st = dmt::refine_and_check(tm, "SM/Epeck needle pair", DMP::maximum_number_of_splits(50000));
  CHECK(st.splits < 50000);
}

TEST_CASE("fuzz: the paper's rule on that needle pair with Epeck: finishes; a split cap it reaches restores the input",
          "[fuzz][regression][split-limit]")
{
  typedef CGAL::Surface_mesh<dmt::Epeck::Point_3> EMesh;
  EMesh tm = read_off<dmt::Epeck>("slow-needle-epeck-split-cascade.off");
  const dmt::Surface_state<EMesh> before(tm);
  const std::size_t cap = 3000;
  // Its splits cascaded until the cap before exact constructions could split at the exact foot of
  // an apex (issue 10); now they end.
  {
    EMesh refined = tm;
    const auto st =
        DM::refine_to_delaunay_mesh(refined, DMP::maximum_number_of_splits(cap, DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE)));
    CHECK(st.splits < cap);
    CHECK(dmt::exact_delaunay_report(refined).delaunay());
  }
  // Resource safety: a cap below what it needs throws, with the input given back.
  bool thrown = false;
  try {
    DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(0, DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE)));
  } catch(const DM::Split_limit_exceeded& e) {
    thrown = true;
    CHECK(e.limit() == 0);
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

// --- the tool's reader and writer beyond the fuzz findings (issue 15, item 3) -------------------

namespace {

// A directory of its own under the system's temporary directory, removed at the end.
struct Scratch_dir
{
  fs::path dir;
  Scratch_dir()
  {
    dir = fs::temp_directory_path() / ("dm_tool_io_" + std::to_string(::getpid()));
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Scratch_dir()
  {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
  std::string file(const std::string& name, const std::string& contents) const
  {
    const std::string path = (dir / name).string();
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }
  std::vector<std::string> names() const
  {
    std::vector<std::string> result;
    for(const auto& entry : fs::directory_iterator(dir))
      result.push_back(entry.path().filename().string());
    std::sort(result.begin(), result.end());
    return result;
  }
};

// The message of the Tool_error(EXIT_INPUT) that reading `path` throws ("" if it reads, "exit N"
// for another code, "not a Tool_error" for another exception).
std::string reader_error(const std::string& path)
{
  CGAL::Surface_mesh<dmt::Epick::Point_3> tm;
  try {
    dm_tool::read_triangle_mesh(path, tm);
  } catch(const dm_tool::Tool_error& e) {
    return e.code == dm_tool::EXIT_INPUT ? std::string(e.what()) : "exit " + std::to_string(e.code);
  } catch(const std::exception&) {
    return "not a Tool_error";
  }
  return std::string();
}

const char* const square_off = "0 0 0\n1 0 0\n0 1 0\n1 1 0\n"; // 4 vertices

} // namespace

TEST_CASE("reader: ASCII OFF, OBJ and PLY read as CGAL 5.5.1's readers read them, bit for bit", "[reader]")
{
  // every OFF, OBJ and PLY file of the seed corpus and of the demo meshes that CGAL reads and the
  // tool accepts; and the only demo mesh CGAL reads that the tool refuses is prim.off, whose
  // header declares 7 faces for 8 (the 8th, dropped by CGAL, would leave 3 vertices isolated).
  std::vector<std::string> files = files_in(fuzz_dir + "/corpus");
  if(fs::is_directory(DELAUNAY_MESH_TEST_DATA_DIR))
    for(const std::string& f : files_in(DELAUNAY_MESH_TEST_DATA_DIR))
      files.push_back(f);
  std::size_t compared = 0;
  for(const std::string& path : files) {
    const std::string ext = dm_tool::extension(path);
    if(ext != "off" && ext != "obj" && ext != "ply")
      continue;
    if(ext == "ply" && dm_fuzz::cgal_ply_header_crashes(read_bytes(path)))
      continue; // CGAL's reader would crash
    INFO(path);
    std::vector<dmt::Epick::Point_3> cgal_points, tool_points;
    std::vector<std::vector<std::size_t> > cgal_polygons, tool_polygons;
    bool cgal_ok = false;
    {
      std::ifstream in(path, std::ios::binary);
      if(ext == "off")
        cgal_ok = CGAL::IO::read_OFF(in, cgal_points, cgal_polygons);
      else if(ext == "obj")
        cgal_ok = CGAL::IO::read_OBJ(in, cgal_points, cgal_polygons);
      else
        cgal_ok = CGAL::IO::read_PLY(in, cgal_points, cgal_polygons);
    }
    std::string tool_error;
    try {
      dm_tool::internal::read_soup(path, tool_points, tool_polygons);
    } catch(const dm_tool::Tool_error& e) {
      tool_error = e.what();
      CHECK(e.code == dm_tool::EXIT_INPUT);
    }
    if(!cgal_ok || cgal_polygons.empty())
      continue;
    if(!tool_error.empty()) {
      INFO(tool_error);
      CHECK(fs::path(path).filename() == "prim.off");
      CHECK(tool_error.find("prim.off:24: 1 more face than the header's 7") != std::string::npos);
      continue;
    }
    ++compared;
    CHECK(tool_polygons == cgal_polygons);
    REQUIRE(tool_points.size() == cgal_points.size());
    std::size_t different = 0; // coordinates
    for(std::size_t i = 0; i < tool_points.size(); ++i)
      for(int c = 0; c < 3; ++c) {
        const double x = tool_points[i][c], y = cgal_points[i][c];
        different += std::memcmp(&x, &y, sizeof x) != 0;
      }
    CHECK(different == 0);
  }
  CHECK(compared > (fs::is_directory(DELAUNAY_MESH_TEST_DATA_DIR) ? 100u : 10u));
}

TEST_CASE("reader: element counts, trailing content and indices are input errors naming the line", "[reader]")
{
  const Scratch_dir d;
  const std::string s = square_off;
  // lines: 1 OFF, 2 counts, 3-6 vertices, 7.. faces
  CHECK(reader_error(d.file("ok.off", "OFF\n4 2 0\n" + s + "3 0 1 2\n3 1 3 2\n\n# end\n")) == "");
  CHECK(reader_error(d.file("a.off", "OFF\n4 1 0\n" + s + "3 0 1 2\n3 1 3 2\n")).find("a.off:8: 1 more face than the header's 1") !=
        std::string::npos);
  CHECK(reader_error(d.file("b.off", "OFF\n4 3 0\n" + s + "3 0 1 2\n3 1 3 2\n"))
            .find("b.off:8: the file ends after 2 faces: 1 face fewer than the header's 3") != std::string::npos);
  CHECK(reader_error(d.file("c.off", "OFF\n3 2 0\n" + s + "3 0 1 2\n3 1 3 2\n"))
            .find("c.off:6: 1 more vertex than the header's 3") != std::string::npos);
  CHECK(reader_error(d.file("d.off", "OFF\n5 2 0\n" + s + "3 0 1 2\n3 1 3 2\n"))
            .find("d.off:7: 1 vertex fewer than the header's 5") != std::string::npos);
  CHECK(reader_error(d.file("e.off", "OFF\n4 2 0\n" + s + "3 0 1 2\n3 1 3 2\n\nend\n"))
            .find("e.off:10: trailing content after the declared elements") != std::string::npos);
  CHECK(reader_error(d.file("f.off", "OFF\n4 2 0\n" + s + "3 0 1 2\n3 1 12 2\n"))
            .find("f.off:8: face #1 uses vertex index 12 but the file has 4 vertices") != std::string::npos);
  CHECK(reader_error(d.file("g.off", "OFF\n4 2 0\n" + s + "3 0 1 2\n3 1 3 2 9 9\n"))
            .find("g.off:8: face #1: 2 values after its 3 vertex indices") != std::string::npos);
  // OBJ: 1-based, negative indices relative to the vertices so far
  const std::string v = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n";
  CHECK(reader_error(d.file("ok.obj", v + "f -4 -3 -2\nf 2/1 4//1 3/1/1\n")) == "");
  CHECK(reader_error(d.file("a.obj", v + "f 1 2 3\nf 2 12 3\n")).find("a.obj:6: face #1 uses vertex index 12 but the file has 4 vertices") !=
        std::string::npos);
  CHECK(reader_error(d.file("b.obj", v + "f 0 1 2\n")).find("b.obj:5: face #0 uses vertex index 0") != std::string::npos);
  CHECK(reader_error(d.file("c.obj", v + "f -5 1 2\n")).find("c.obj:5: face #0 uses vertex index -5 but only 4 vertices precede it") !=
        std::string::npos);
  CHECK(reader_error(d.file("d.obj", v + "f 1 2 3\nfoo\n")).find("d.obj:6: unknown OBJ statement 'foo'") != std::string::npos);
  // ASCII PLY: nothing after the declared elements
  const std::string ply = "ply\nformat ascii 1.0\nelement vertex 4\nproperty double x\nproperty double y\nproperty double z\n"
                          "element face 1\nproperty list uchar int vertex_indices\nend_header\n" + s;
  CHECK(reader_error(d.file("ok.ply", ply + "3 0 1 2\n\n")) == "");
  CHECK(reader_error(d.file("a.ply", ply + "3 0 1 2\n3 1 3 2\n")).find("a.ply:15: trailing content after the declared elements") !=
        std::string::npos);
  CHECK(reader_error(d.file("b.ply", ply + "3 0 1 7\n")).find("b.ply:14: face #0 uses vertex index 7 but the file has 4 vertices") !=
        std::string::npos);
}

TEST_CASE("reader: a Möbius strip is a non-orientable surface, not a non-manifold one", "[reader]")
{
  // 5 quads of a strip, each cut into 2 triangles; the last quad joins the ends with a half twist
  const Scratch_dir d;
  std::ostringstream os;
  os << "OFF\n10 10 0\n" << std::setprecision(17);
  const double pi = std::acos(-1.);
  for(int i = 0; i < 5; ++i)
    for(int s = -1; s <= 1; s += 2) {
      const double a = 2 * pi * i / 5, w = 0.3 * s, r = 1 + w * std::cos(a / 2);
      os << r * std::cos(a) << " " << r * std::sin(a) << " " << w * std::sin(a / 2) << "\n";
    }
  for(int i = 0; i < 5; ++i) {
    const int a0 = 2 * i, b0 = a0 + 1, a1 = i < 4 ? a0 + 2 : 1, b1 = i < 4 ? a0 + 3 : 0;
    os << "3 " << a0 << " " << a1 << " " << b0 << "\n3 " << b0 << " " << a1 << " " << b1 << "\n";
  }
  const std::string message = reader_error(d.file("mobius.off", os.str()));
  INFO(message);
  CHECK(message.find("non-orientable surface (e.g. a Möbius strip)") != std::string::npos);
  CHECK(message.find("non-manifold") == std::string::npos);
  // the same strip without the twist is an annulus: it reads
  std::string annulus = os.str();
  const std::size_t last = annulus.rfind("3 8 1 9\n3 9 1 0\n");
  REQUIRE(last != std::string::npos);
  annulus.replace(last, std::string::npos, "3 8 0 9\n3 9 0 1\n");
  CHECK(reader_error(d.file("annulus.off", annulus)) == "");
}

TEST_CASE("tool output: all or nothing (Output_files)", "[reader][output]")
{
  const Scratch_dir d;
  const std::string a = d.file("a.txt", "old a\n"), b = (d.dir / "b.txt").string();
  auto content = [](const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  };
  auto text = [](const char* t) { return [t](std::ofstream& os) { return bool(os << t); }; };

  SECTION("commit replaces and creates, and leaves no temporary or backup file")
  {
    dm_tool::Output_files files;
    files.write(a, text("new a\n"));
    files.write(b, text("new b\n"));
    CHECK(content(a) == "old a\n"); // nothing in place before the commit
    CHECK(!fs::exists(b));
    files.commit();
    CHECK(content(a) == "new a\n");
    CHECK(content(b) == "new b\n");
    CHECK(d.names() == std::vector<std::string>{"a.txt", "b.txt"});
  }
  SECTION("no commit (an error after the writes): nothing created or changed")
  {
    {
      dm_tool::Output_files files;
      files.write(a, text("new a\n"));
      files.write(b, text("new b\n"));
    }
    CHECK(content(a) == "old a\n");
    CHECK(d.names() == std::vector<std::string>{"a.txt"});
  }
  SECTION("a file that cannot be written: exit code 4 naming it, the temporaries removed")
  {
    dm_tool::Output_files files;
    files.write(a, text("new a\n"));
    const std::string c = (d.dir / "missing" / "c.txt").string();
    int code = 0;
    std::string what;
    try {
      files.write(c, text("c\n"));
    } catch(const dm_tool::Tool_error& e) {
      code = e.code;
      what = e.what();
    }
    CHECK(code == dm_tool::EXIT_OUTPUT);
    CHECK(what.find(c) != std::string::npos);
    files.commit(); // nothing left to commit
    CHECK(content(a) == "old a\n");
    CHECK(d.names() == std::vector<std::string>{"a.txt"});
  }
  SECTION("a rename that fails at the commit: the files renamed before are put back")
  {
    dm_tool::Output_files files;
    files.write(a, text("new a\n"));
    files.write(b, text("new b\n"));
    const std::string c = (d.dir / "c.txt").string();
    files.write(c, text("new c\n"));
    fs::create_directory(c); // after the checks: a directory now has the name of the third file
    fs::create_directory(fs::path(c) / "keep"); // (non-empty: no rename can replace it)
    int code = 0;
    std::string what;
    try {
      files.commit();
    } catch(const dm_tool::Tool_error& e) {
      code = e.code;
      what = e.what();
    }
    CHECK(code == dm_tool::EXIT_OUTPUT);
    CHECK(what.find(c) != std::string::npos);
    CHECK(content(a) == "old a\n");
    CHECK(!fs::exists(b));
    CHECK(fs::is_directory(fs::path(c) / "keep"));
    CHECK(d.names() == std::vector<std::string>{"a.txt", "c.txt"});
  }
  SECTION("the checks before the work")
  {
    auto check = [](const std::string& path) {
      try {
        dm_tool::Output_files::check_writable(path);
      } catch(const dm_tool::Tool_error& e) {
        return e.code;
      }
      return 0;
    };
    CHECK(check(a) == 0);
    CHECK(check(b) == 0);
    CHECK(check((d.dir / "missing" / "c.txt").string()) == dm_tool::EXIT_OUTPUT);
    CHECK(check(d.dir.string()) == dm_tool::EXIT_OUTPUT); // a directory
    CHECK(check("/dev/null") == dm_tool::EXIT_OUTPUT);    // never replaced by a rename
    CHECK(check((fs::path(a) / "c.txt").string()) == dm_tool::EXIT_OUTPUT); // a.txt is not a directory
    CHECK(dm_tool::Output_files::same_file(a, (d.dir / "." / "a.txt").string()));
    CHECK(dm_tool::Output_files::same_file(b, (d.dir / "x" / ".." / "b.txt").string()));
    CHECK(!dm_tool::Output_files::same_file(a, b));
  }
}
