// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// A downstream program, built by CTest against the *installed* package (test/downstream/): the
// interface as a CGAL user writes it. Chains of named parameters in any order of package and CGAL
// members, the nested form, geom_traits(kernel), levels({...}), and a
// Surface_mesh<Simple_cartesian<double>::Point_3> refined and simplified with the same guarantees.
// Exits non-zero on any failed check.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/generators.h>

#include <cstdlib>
#include <iostream>
#include <string>
#include <vector>

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

static int failures = 0;
static void check(bool ok, const std::string& what)
{
  std::cout << (ok ? "ok: " : "FAILED: ") << what << "\n";
  if(!ok)
    ++failures;
}

template <class Mesh>
bool read_mesh(const char* path, Mesh& mesh)
{
  return CGAL::IO::read_polygon_mesh(path, mesh) && CGAL::is_triangle_mesh(mesh);
}

// The input's points and the refinement's output, compared exactly (the input vertices keep their
// points bit for bit, and the result is a Delaunay mesh decided by the exact predicates).
template <class Mesh>
void check_refined(const Mesh& input, const Mesh& output, const std::string& what)
{
  bool kept = true;
  auto vi = vertices(input).begin();
  auto vo = vertices(output).begin();
  for(; vi != vertices(input).end(); ++vi, ++vo)
    kept = kept && input.point(*vi) == output.point(*vo);
  check(kept, what + ": input vertices kept");
  check(DM::is_delaunay_mesh(output), what + ": a Delaunay mesh");
  check(CGAL::is_valid_polygon_mesh(output), what + ": valid");
}

int main(int argc, char** argv)
{
  if(argc < 2) {
    std::cerr << "usage: interface MESH.off\n";
    return 2;
  }
  typedef CGAL::Epick K;
  typedef CGAL::Surface_mesh<K::Point_3> Mesh;
  Mesh input;
  if(!read_mesh(argv[1], input))
    return 2;

  // 1. Chains starting from the package's namespace, package and CGAL members in any order.
  {
    Mesh m = input;
    const auto vpm = get(CGAL::vertex_point, m);
    const DM::Refinement_statistics a = DM::refine_to_delaunay_mesh(
        m, DMP::split_rule(DM::Split_rule::DYER).processing_order(DM::Processing_order::QUEUE));
    check_refined(input, m, "split_rule(r).processing_order(o)");
    Mesh m2 = input;
    DM::refine_to_delaunay_mesh(m2, DMP::vertex_point_map(get(CGAL::vertex_point, m2)).maximum_number_of_splits(1000000));
    check_refined(input, m2, "vertex_point_map(vpm).maximum_number_of_splits(n)");
    Mesh m3 = input;
    DM::refine_to_delaunay_mesh(m3, DMP::split_rule(DM::Split_rule::DYER)
                                        .vertex_point_map(get(CGAL::vertex_point, m3))
                                        .maximum_number_of_splits(1000000)
                                        .visitor(DM::Default_refinement_visitor())
                                        .processing_order(DM::Processing_order::QUEUE));
    check_refined(input, m3, "split_rule(r).vertex_point_map(vpm).maximum_number_of_splits(n).visitor(v)...");
    check(num_vertices(m3) == num_vertices(m), "the same rule and order give the same mesh, whatever the chain");
    (void)vpm;
    (void)a;
    // the nested form keeps working
    Mesh m4 = input;
    DM::refine_to_delaunay_mesh(m4, DMP::split_rule(DM::Split_rule::DYER,
                                                    CGAL::parameters::vertex_point_map(get(CGAL::vertex_point, m4))));
    check_refined(input, m4, "split_rule(r, CGAL::parameters::vertex_point_map(vpm))");
  }

  // 2. geom_traits with a kernel, as PMP users write it; and with the package's traits.
  {
    Mesh m = input;
    DM::refine_to_delaunay_mesh(m, CGAL::parameters::geom_traits(K()));
    check_refined(input, m, "CGAL::parameters::geom_traits(Epick())");
    Mesh m2 = input;
    DM::refine_to_delaunay_mesh(m2, DMP::geom_traits(K()).split_rule(DM::Split_rule::GEOMETRY_AWARE));
    check_refined(input, m2, "DMP::geom_traits(Epick()).split_rule(r)");
    check(DM::is_delaunay_mesh(m2, DMP::geom_traits(DM::Delaunay_mesh_traits_3<K>())), "geom_traits(Delaunay_mesh_traits_3<K>)");
  }

  // 3. Simplification with levels({...}), a braced list and a vector.
  {
    Mesh m = input;
    DM::refine_to_delaunay_mesh(m);
    std::vector<std::size_t> seen;
    struct Visitor : DM::Default_simplification_visitor
    {
      std::vector<std::size_t>* seen;
      void on_level(std::size_t n, const Mesh&) { seen->push_back(n); }
    } visitor;
    visitor.seen = &seen;
    const std::size_t n = m.number_of_vertices();
    const DM::Simplification_statistics s = DM::simplify_delaunay_mesh(
        m, DMP::levels({n / 2, n / 4}).target_number_of_vertices(n / 8).visitor(visitor));
    check(s.output_vertices == n / 8 && DM::is_delaunay_mesh(m), "levels({n1, n2}).target_number_of_vertices(n).visitor(v)");
    check(seen.size() == 2, "on_level called for both levels");
    Mesh m2 = input;
    DM::refine_to_delaunay_mesh(m2);
    const std::vector<std::size_t> counts{n / 3};
    DM::simplify_delaunay_mesh(m2, DMP::target_number_of_vertices(n / 3).levels(counts));
    check(DM::is_delaunay_mesh(m2), "target_number_of_vertices(n).levels(vector)");
  }

  // 4. Simple_cartesian<double> points: exact predicates on those doubles.
  {
    typedef CGAL::Simple_cartesian<double> SC;
    typedef CGAL::Surface_mesh<SC::Point_3> SC_mesh;
    SC_mesh sc;
    if(!read_mesh(argv[1], sc))
      return 2;
    const SC_mesh sc_input = sc;
    const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(sc);
    check_refined(sc_input, sc, "Surface_mesh<Simple_cartesian<double>::Point_3> refined");
    // the same decisions as Epick on the same doubles: the same number of splits
    Mesh m = input;
    const DM::Refinement_statistics e = DM::refine_to_delaunay_mesh(m);
    check(s.splits == e.splits && s.flips == e.flips, "Simple_cartesian<double> decides as Epick");
    const std::size_t n = sc.number_of_vertices();
    DM::simplify_delaunay_mesh(sc, DMP::target_number_of_vertices(n / 4));
    check(sc.number_of_vertices() == n / 4 && DM::is_delaunay_mesh(sc), "Simple_cartesian<double> simplified");
  }

  // 5. simplify_to_delaunay_mesh() (needs Eigen, found by the downstream project): a raw mesh,
  // chained with geom_traits(kernel), and Simple_cartesian<double> points.
  {
    Mesh m = input;
    const std::size_t n = m.number_of_vertices() / 10;
    const DM::Simplification_statistics s = DM::simplify_to_delaunay_mesh(
        m, DMP::target_number_of_vertices(n).placement(DM::Placement::HALF_EDGE).geom_traits(K()));
    check(s.output_vertices == n && m.number_of_vertices() == n && DM::is_delaunay_mesh(m),
          "simplify_to_delaunay_mesh(raw mesh, target_number_of_vertices(n).placement(p).geom_traits(k))");
    typedef CGAL::Surface_mesh<CGAL::Simple_cartesian<double>::Point_3> SC_mesh;
    SC_mesh sc;
    if(!read_mesh(argv[1], sc))
      return 2;
    DM::simplify_to_delaunay_mesh(sc, DMP::target_number_of_vertices(n));
    check(sc.number_of_vertices() == n && DM::is_delaunay_mesh(sc), "simplify_to_delaunay_mesh(Simple_cartesian<double>)");
  }

  std::cout << failures << " failed\n";
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}
