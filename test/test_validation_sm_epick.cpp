// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Bad inputs: validate_input_mesh() and refine_to_delaunay_mesh() throw Invalid_input with the
// right problem and element, and leave the mesh untouched. Surface_mesh with Epick.

#include "refine_checks.h"

#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/Polygon_mesh_processing/manifoldness.h>

#include <limits>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index V;

namespace {

Mesh tetrahedron()
{
  dmt::Soup s;
  s.add(0, 0, 0);
  s.add(1, 0, 0);
  s.add(0, 1, 0);
  s.add(0, 0, 1);
  s.tri(0, 2, 1);
  s.tri(0, 1, 3);
  s.tri(1, 2, 3);
  s.tri(2, 0, 3);
  return dmt::build_mesh<Mesh>(s);
}

} // namespace

TEST_CASE("empty mesh", "[validation][sm][epick]")
{
  Mesh tm;
  dmt::expect_invalid(tm, DM::Input_problem::EMPTY_MESH, DM::Invalid_input::no_element, "empty mesh");
  Mesh only_points;
  only_points.add_vertex(Point(0, 0, 0));
  only_points.add_vertex(Point(1, 0, 0));
  dmt::expect_invalid(only_points, DM::Input_problem::EMPTY_MESH, DM::Invalid_input::no_element,
                      "isolated vertices only");
}

TEST_CASE("a quad face", "[validation][sm][epick]")
{
  Mesh tm;
  const V a = tm.add_vertex(Point(0, 0, 0)), b = tm.add_vertex(Point(1, 0, 0)), c = tm.add_vertex(Point(1, 1, 0)),
          d = tm.add_vertex(Point(0, 1, 0)), e = tm.add_vertex(Point(0.5, -1, 0.25));
  REQUIRE(tm.add_face(b, a, e) != Mesh::null_face());
  REQUIRE(tm.add_face(a, b, c, d) != Mesh::null_face()); // face #1
  REQUIRE(CGAL::is_valid_polygon_mesh(tm));
  dmt::expect_invalid(tm, DM::Input_problem::NOT_TRIANGLE_MESH, 1, "quad");
}

TEST_CASE("a non-manifold vertex (two fans joined at a vertex)", "[validation][sm][epick]")
{
  Mesh tm;
  const V a = tm.add_vertex(Point(0, 0, 0)), b = tm.add_vertex(Point(1, 0, 0)), c = tm.add_vertex(Point(1, 1, 0));
  const V d = tm.add_vertex(Point(2, 2, 0)), e = tm.add_vertex(Point(1, 2, 0.5));
  REQUIRE(tm.add_face(a, b, c) != Mesh::null_face());
  REQUIRE(tm.add_face(c, d, e) != Mesh::null_face()); // shares only vertex c (#2)
  INFO("is_valid_polygon_mesh of the pinched mesh: " << CGAL::is_valid_polygon_mesh(tm));
  REQUIRE(CGAL::is_valid_polygon_mesh(tm));
  REQUIRE(CGAL::Polygon_mesh_processing::is_non_manifold_vertex(c, tm));
  dmt::expect_invalid(tm, DM::Input_problem::NON_MANIFOLD_VERTEX, 2, "two fans");


  // three fans at one vertex (a pinwheel of separated triangles)
  Mesh fans;
  const V o = fans.add_vertex(Point(0, 0, 0));
  std::vector<V> rim;
  for(int i = 0; i < 6; ++i)
    rim.push_back(fans.add_vertex(Point(std::cos(i * 1.0), std::sin(i * 1.0), 0.125 * i)));
  REQUIRE(fans.add_face(o, rim[0], rim[1]) != Mesh::null_face());
  REQUIRE(fans.add_face(o, rim[2], rim[3]) != Mesh::null_face());
  REQUIRE(fans.add_face(o, rim[4], rim[5]) != Mesh::null_face());
  REQUIRE(CGAL::is_valid_polygon_mesh(fans));
  dmt::expect_invalid(fans, DM::Input_problem::NON_MANIFOLD_VERTEX, 0, "three fans");
}

TEST_CASE("NaN and infinite coordinates", "[validation][sm][epick]")
{
  const double inf = std::numeric_limits<double>::infinity();
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    Mesh tm = tetrahedron();
    tm.point(V(2)) = Point(nan, 0, 0);
    dmt::expect_invalid(tm, DM::Input_problem::NON_FINITE_COORDINATE, 2, "NaN x");
  }
  {
    Mesh tm = tetrahedron();
    tm.point(V(3)) = Point(0, 0, inf);
    dmt::expect_invalid(tm, DM::Input_problem::NON_FINITE_COORDINATE, 3, "+inf z");
  }
  {
    Mesh tm = tetrahedron();
    tm.point(V(1)) = Point(1, -inf, 0);
    dmt::expect_invalid(tm, DM::Input_problem::NON_FINITE_COORDINATE, 1, "-inf y");
  }
}

TEST_CASE("a zero-area face names its points: collinear, or two of them equal", "[validation][sm][epick]")
{
  // What a user sees after refining through another vertex point map and then calling again
  // without it (issue 12, item 5): the message shows the points, so garbage is recognisable.
  auto message_of = [](const Mesh& tm) {
    try {
      DM::validate_input_mesh(tm);
    } catch(const DM::Invalid_input& e) {
      CHECK(e.problem() == DM::Input_problem::ZERO_AREA_FACE);
      return std::string(e.what());
    }
    FAIL_CHECK("no Invalid_input");
    return std::string();
  };
  Mesh collinear;
  collinear.add_face(collinear.add_vertex(Point(0, 0, 0)), collinear.add_vertex(Point(1, 3, 5)),
                     collinear.add_vertex(Point(3, 9, 15)));
  const std::string m1 = message_of(collinear);
  INFO(m1);
  CHECK(m1.find("(1 3 5)") != std::string::npos);
  CHECK(m1.find("are collinear") != std::string::npos);
  Mesh equal;
  equal.add_face(equal.add_vertex(Point(1.6e93, 2.5e117, 0)), equal.add_vertex(Point(1.6e93, 2.5e117, 0)),
                 equal.add_vertex(Point(1, 2, 3)));
  const std::string m2 = message_of(equal);
  INFO(m2);
  CHECK(m2.find("1.6000000000000001e+93") != std::string::npos);
  CHECK(m2.find("two of them are equal") != std::string::npos);
}

TEST_CASE("a zero-area face (three collinear points)", "[validation][sm][epick]")
{
  Mesh tm;
  const V a = tm.add_vertex(Point(0, 1, 0)), b = tm.add_vertex(Point(0, 0, 0)), c = tm.add_vertex(Point(2, 0, 0)),
          d = tm.add_vertex(Point(1, 0, 0));
  REQUIRE(tm.add_face(a, b, c) != Mesh::null_face());
  REQUIRE(tm.add_face(c, b, d) != Mesh::null_face()); // collinear: face #1
  dmt::expect_invalid(tm, DM::Input_problem::ZERO_AREA_FACE, 1, "collinear");

  // collinear but not axis-aligned, exactly representable: (0,0,0), (1,3,5), (3,9,15)
  Mesh tm2 = tetrahedron();
  // a separate sliver component
  const V p = tm2.add_vertex(Point(0, 0, 0)), q = tm2.add_vertex(Point(1, 3, 5)), r = tm2.add_vertex(Point(3, 9, 15));
  REQUIRE(tm2.add_face(p, q, r) != Mesh::null_face()); // face #4
  dmt::expect_invalid(tm2, DM::Input_problem::ZERO_AREA_FACE, 4, "collinear, oblique");
}

TEST_CASE("a doubled triangle (a closed two-face pillow) and a multiple edge", "[validation][sm][epick]")
{
  // Two faces on the same three vertices, glued along their three edges: a valid closed manifold,
  // but a split would join the new vertex twice to the same apex.
  Mesh pillow;
  const V a = pillow.add_vertex(Point(0, 0, 0)), b = pillow.add_vertex(Point(1, 0, 0)),
          c = pillow.add_vertex(Point(0, 1, 0));
  REQUIRE(pillow.add_face(a, b, c) != Mesh::null_face());
  REQUIRE(pillow.add_face(a, c, b) != Mesh::null_face());
  REQUIRE(CGAL::is_valid_polygon_mesh(pillow));
  dmt::expect_invalid(pillow, DM::Input_problem::DUPLICATE_FACE, 0, "pillow");

  // A tetrahedron whose faces (0,1,3) and (1,2,3) are joined into a quad, which is then split
  // again along 0-2: vertices 0 and 2 are joined by two edges.
  Mesh tm = tetrahedron();
  const auto h13 = halfedge(V(1), V(3), tm);
  REQUIRE(h13.second);
  CGAL::Euler::join_face(h13.first, tm);
  Mesh::Halfedge_index to0, to2;
  const Mesh::Face_index quad = face(halfedge(V(0), V(1), tm).first, tm);
  for(auto h : CGAL::halfedges_around_face(halfedge(quad, tm), tm)) {
    if(target(h, tm) == V(0))
      to0 = h;
    if(target(h, tm) == V(2))
      to2 = h;
  }
  REQUIRE(CGAL::halfedges_around_face(halfedge(quad, tm), tm).size() == 4);
  CGAL::Euler::split_face(to0, to2, tm);
  REQUIRE(CGAL::is_valid_polygon_mesh(tm));
  REQUIRE(CGAL::is_triangle_mesh(tm));
  dmt::expect_invalid(tm, DM::Input_problem::MULTIPLE_EDGE, 0, "multiple edge 0-2");
}

TEST_CASE("an invalid halfedge structure", "[validation][sm][epick]")
{
  Mesh tm = tetrahedron();
  // make vertex 0 point to a halfedge that does not end at it
  const auto h = halfedge(V(0), tm);
  tm.set_halfedge(V(0), next(h, tm));
  REQUIRE(target(halfedge(V(0), tm), tm) != V(0));
  REQUIRE(!CGAL::is_valid_polygon_mesh(tm));
  dmt::expect_invalid(tm, DM::Input_problem::INVALID_HALFEDGE_GRAPH, DM::Invalid_input::no_element,
                      "corrupted vertex halfedge");

  Mesh tm2 = tetrahedron();
  // break a face cycle
  const auto g = halfedge(*faces(tm2).begin(), tm2);
  tm2.set_next(g, g);
  REQUIRE(!CGAL::is_valid_polygon_mesh(tm2));
  dmt::expect_invalid(tm2, DM::Input_problem::INVALID_HALFEDGE_GRAPH, DM::Invalid_input::no_element,
                      "corrupted next");
}

TEST_CASE("problems are reported in the documented order", "[validation][sm][epick]")
{
  // a quad and a NaN: the quad (face check) comes first
  Mesh tm;
  const V a = tm.add_vertex(Point(0, 0, 0)), b = tm.add_vertex(Point(1, 0, 0)), c = tm.add_vertex(Point(1, 1, 0)),
          d = tm.add_vertex(Point(0, 1, 0));
  REQUIRE(tm.add_face(a, b, c, d) != Mesh::null_face());
  tm.point(c) = Point(std::numeric_limits<double>::quiet_NaN(), 1, 0);
  dmt::expect_invalid(tm, DM::Input_problem::NOT_TRIANGLE_MESH, 0, "quad before NaN");
  // a NaN and a zero-area face: the coordinate comes first
  Mesh tm2;
  const V p = tm2.add_vertex(Point(0, 0, 0)), q = tm2.add_vertex(Point(1, 0, 0)), r = tm2.add_vertex(Point(2, 0, 0)),
          s = tm2.add_vertex(Point(1, 1, 0));
  REQUIRE(tm2.add_face(p, q, r) != Mesh::null_face());
  REQUIRE(tm2.add_face(r, q, s) != Mesh::null_face());
  tm2.point(s) = Point(1, std::numeric_limits<double>::infinity(), 0);
  dmt::expect_invalid(tm2, DM::Input_problem::NON_FINITE_COORDINATE, 3, "inf before zero area");
}

TEST_CASE("valid inputs are accepted", "[validation][sm][epick]")
{
  for(const char* name : {"elephant.off", "fandisk.off", "camel.off", "armadillo.off", "ChineseDragon-10kv.off",
                          "elephant-with-holes.off", "mech-holes-shark.off"}) {
    INFO(name);
    const Mesh tm = dmt::load_mesh<Mesh>(name);
    CHECK_NOTHROW(DM::validate_input_mesh(tm));
  }
  const Mesh tm = tetrahedron();
  CHECK_NOTHROW(DM::validate_input_mesh(tm));
  CHECK_NOTHROW(DM::validate_input_mesh(tm, DMP::vertex_point_map(get(CGAL::vertex_point, tm))));
}

TEST_CASE("isolated vertices are allowed as documented", "[validation][sm][epick]")
{
  // CGAL 5.5's is_valid_polygon_mesh() rejects a vertex without halfedge, so the validation must
  // not rely on it alone for such vertices.
  Mesh tm = tetrahedron();
  tm.add_vertex(Point(5, 5, 5));
  CHECK_NOTHROW(DM::validate_input_mesh(tm));
  CHECK_NOTHROW(DM::validate_input_mesh(tm, DMP::vertex_point_map(get(CGAL::vertex_point, tm))));
}
