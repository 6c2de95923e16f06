// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The queries of is_delaunay_mesh.h (is_locally_delaunay, classify_edge,
// count_non_locally_delaunay_edges, is_delaunay_mesh) against the independent exact checker,
// edge by edge, on real and hand-built meshes. Surface_mesh with Epick.

#include "test_utils.h"

#include <CGAL/Surface_mesh.h>

#include <iostream>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef dmt::Epick K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

namespace {

void report(const Mesh& tm, const std::string& name)
{
  const dmt::Exact_report rep = dmt::exact_delaunay_report(tm);
  std::cout << "  " << name << ": " << rep.edges << " edges, NLD flippable " << rep.flippable_nld
            << ", non-flippable " << rep.non_flippable_nld << ", boundary " << rep.boundary_nld << ", cocircular "
            << rep.cocircular << ", degenerate faces " << rep.degenerate_faces << std::endl;
}

} // namespace

TEST_CASE("queries agree with the independent checker on real meshes", "[queries][sm][epick]")
{
  for(const char* name : {"elephant.off", "fandisk.off", "camel.off", "armadillo.off", "ChineseDragon-10kv.off",
                          "elephant-with-holes.off", "mech-holes-shark.off", "cube.off"}) {
    INFO(name);
    const Mesh tm = dmt::load_mesh<Mesh>(name);
    report(tm, name);
    CHECK(dmt::cross_check_queries(tm, name) == 0);
  }
  // the real meshes are far from Delaunay (the point of the package)
  const Mesh elephant = dmt::load_mesh<Mesh>("elephant.off");
  CHECK(!DM::is_delaunay_mesh(elephant));
  CHECK(DM::count_non_locally_delaunay_edges(elephant).non_flippable > 0);
  const Mesh holes = dmt::load_mesh<Mesh>("elephant-with-holes.off");
  CHECK(DM::count_non_locally_delaunay_edges(holes).boundary > 0);
}

TEST_CASE("queries on hand-built meshes give the designed counts", "[queries][sm][epick]")
{
  {
    const Mesh tm = dmt::build_mesh<Mesh>(dmt::toy_model());
    CHECK(dmt::cross_check_queries(tm, "toy") == 0);
    const auto c = DM::count_non_locally_delaunay_edges(tm);
    CHECK(c.non_flippable == 2);
    CHECK(c.flippable == 0);
    CHECK(c.boundary == 0);
    CHECK(!DM::is_delaunay_mesh(tm));
  }
  {
    const Mesh tm = dmt::build_mesh<Mesh>(dmt::butterfly());
    CHECK(dmt::cross_check_queries(tm, "butterfly") == 0);
    CHECK(DM::count_non_locally_delaunay_edges(tm).non_flippable == 1);
    CHECK(DM::count_non_locally_delaunay_edges(tm).total() == 1);
  }
  {
    const Mesh tm = dmt::build_mesh<Mesh>(dmt::badly_triangulated_box(8, 0.5));
    CHECK(dmt::cross_check_queries(tm, "box") == 0);
    const auto c = DM::count_non_locally_delaunay_edges(tm);
    CHECK(c.flippable > 0);
    CHECK(c.non_flippable == 0);
    CHECK(c.boundary == 0);
    // the square end caps: cocircular diagonals are Delaunay
    CHECK(dmt::exact_delaunay_report(tm).cocircular >= 2);
  }
  for(double fold : {0.125, 0.}) {
    const Mesh tm = dmt::build_mesh<Mesh>(dmt::obtuse_strip(5, 0.25, fold));
    CHECK(dmt::cross_check_queries(tm, "strip") == 0);
    const auto c = DM::count_non_locally_delaunay_edges(tm);
    CHECK(c.boundary == 9);
    CHECK(c.total() == 9);
  }
  {
    const Mesh tm = dmt::build_mesh<Mesh>(dmt::torus(24, 6, 3., 1.));
    CHECK(dmt::cross_check_queries(tm, "torus") == 0);
  }
  {
    // a right angle facing a boundary edge is locally Delaunay; slightly more is not
    dmt::Soup s;
    s.add(0, 0, 0);
    s.add(2, 0, 0);
    s.add(1, 1, 0);
    s.tri(0, 1, 2);
    const Mesh right = dmt::build_mesh<Mesh>(s);
    CHECK(DM::is_delaunay_mesh(right));
    CHECK(dmt::exact_delaunay_report(right).right_angle == 1);
    s.points[2][1] = std::nextafter(1., 0.);
    const Mesh obtuse = dmt::build_mesh<Mesh>(s);
    CHECK(!DM::is_delaunay_mesh(obtuse));
    CHECK(DM::count_non_locally_delaunay_edges(obtuse).boundary == 1);
    CHECK(dmt::cross_check_queries(obtuse, "obtuse by one ulp") == 0);
  }
  {
    // a planar square with its diagonal: cocircular, Delaunay; pushing one corner in by an ulp
    // makes the diagonal flippable NLD
    dmt::Soup s;
    s.add(0, 0, 0);
    s.add(1, 0, 0);
    s.add(1, 1, 0);
    s.add(0, 1, 0);
    s.tri(0, 1, 2);
    s.tri(0, 2, 3);
    const Mesh sq = dmt::build_mesh<Mesh>(s);
    CHECK(DM::is_delaunay_mesh(sq));
    s.points[1][0] = std::nextafter(1., 0.);
    s.points[1][1] = std::nextafter(0., 1.);
    const Mesh pushed = dmt::build_mesh<Mesh>(s);
    CHECK(DM::count_non_locally_delaunay_edges(pushed).flippable == 1);
    CHECK(dmt::cross_check_queries(pushed, "pushed square") == 0);
    // the same with the corner lifted out of the plane: non-flippable
    s.points[1][2] = 1e-300;
    const Mesh lifted = dmt::build_mesh<Mesh>(s);
    CHECK(DM::count_non_locally_delaunay_edges(lifted).non_flippable == 1);
    CHECK(dmt::cross_check_queries(lifted, "lifted square") == 0);
  }
}

TEST_CASE("queries accept a custom vertex point map and traits", "[queries][sm][epick]")
{
  Mesh tm = dmt::load_mesh<Mesh>("elephant.off");
  auto copy = tm.add_property_map<Mesh::Vertex_index, K::Point_3>("v:copy").first;
  for(auto v : vertices(tm))
    copy[v] = tm.point(v);
  const auto expected = DM::count_non_locally_delaunay_edges(tm);
  const auto with_map = DM::count_non_locally_delaunay_edges(
      tm, DMP::vertex_point_map(copy).geom_traits(DM::Delaunay_mesh_traits_3<K>()));
  CHECK(with_map.flippable == expected.flippable);
  CHECK(with_map.non_flippable == expected.non_flippable);
  CHECK(with_map.boundary == expected.boundary);
  // moving the copied points changes the answer of the query with the map only
  for(auto v : vertices(tm))
    copy[v] = K::Point_3(copy[v].x() * 100., copy[v].y(), copy[v].z());
  const auto stretched = DM::count_non_locally_delaunay_edges(tm, DMP::vertex_point_map(copy));
  CHECK(stretched.total() != expected.total());
  CHECK(DM::count_non_locally_delaunay_edges(tm).total() == expected.total());
  std::size_t disagree = 0;
  for(auto e : edges(tm))
    if(DM::is_locally_delaunay(e, tm, DMP::vertex_point_map(copy)) !=
       (dmt::exact_edge_sign(e, tm, copy) != CGAL::NEGATIVE))
      ++disagree;
  CHECK(disagree == 0);
}
