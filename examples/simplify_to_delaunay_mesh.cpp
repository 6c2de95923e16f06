// A Delaunay mesh of N vertices that approximates a mesh, two ways: refine the mesh and simplify
// its Delaunay mesh with simplify_delaunay_mesh() (Algorithm 3 alone), or simplify_to_delaunay_mesh()
// (Garland-Heckbert collapse below N, refinement, Algorithm 3 to N), which takes any triangle mesh.
// Both results are checked with is_delaunay_mesh(); their distances to the input are compared
// (vertices of each surface to the other, through AABB trees).
//
//   simplify_to_delaunay_mesh [IN.off [N]]

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_to_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_face_graph_triangle_primitive<Mesh> > > Tree;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

// The largest distance of a vertex of `from` to the surface of `to`.
double farthest_vertex(const Mesh& from, const Mesh& to)
{
  Tree tree(faces(to).first, faces(to).second, to);
  tree.accelerate_distance_queries();
  double d2 = 0.;
  for(const Mesh::Vertex_index v : from.vertices())
    d2 = (std::max)(d2, tree.squared_distance(from.point(v)));
  return std::sqrt(d2);
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/camel.off";
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || !CGAL::is_triangle_mesh(input)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return EXIT_FAILURE;
  }
  const std::size_t n = argc > 2 ? std::size_t(std::atol(argv[2])) : input.number_of_vertices() / 10;

  try {
    // 1. Algorithm 3 alone: refine, then simplify the Delaunay mesh (optimal placement)
    Mesh dm = input;
    DM::refine_to_delaunay_mesh(dm);
    dm.collect_garbage();
    const DM::Simplification_statistics a =
        DM::simplify_delaunay_mesh(dm, DMP::target_number_of_vertices(n).placement(DM::Placement::OPTIMAL));
    dm.collect_garbage();

    // 2. simplify_to_delaunay_mesh(): straight from the input, which need not be Delaunay
    Mesh m = input;
    const DM::Simplification_statistics b = DM::simplify_to_delaunay_mesh(m, DMP::target_number_of_vertices(n));

    std::cout << path << ": " << input.number_of_vertices() << " vertices, target " << n << "\n";
    std::cout << "  refine + simplify_delaunay_mesh(): " << a.output_vertices << " vertices, Delaunay mesh: "
              << std::boolalpha << DM::is_delaunay_mesh(dm) << ", vertex distance to the input "
              << (std::max)(farthest_vertex(dm, input), farthest_vertex(input, dm)) << "\n";
    std::cout << "  simplify_to_delaunay_mesh(): " << b.output_vertices << " vertices ("
              << b.collapsed_vertices << " collapsed, " << b.refinement_splits << " added by the refinement, "
              << b.type_I_removals + b.type_II_removals << " removed again), Delaunay mesh: "
              << DM::is_delaunay_mesh(m) << ", vertex distance to the input "
              << (std::max)(farthest_vertex(m, input), farthest_vertex(input, m)) << "\n";
    if(!DM::is_delaunay_mesh(dm) || !DM::is_delaunay_mesh(m) || m.number_of_vertices() != b.output_vertices)
      return EXIT_FAILURE;
  } catch(const std::exception& e) {
    std::cerr << "failed: " << e.what() << "\n";
    return EXIT_FAILURE;
  }
  return EXIT_SUCCESS;
}
