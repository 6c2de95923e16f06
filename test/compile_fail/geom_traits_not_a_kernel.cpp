// Must NOT compile: geom_traits given something that is neither a DelaunayMeshTraits_3 model nor a
// CGAL kernel (test/CMakeLists.txt: `compile_fail_geom_traits_not_a_kernel` expects the message).
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

int main()
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::Delaunay_mesh::refine_to_delaunay_mesh(mesh, CGAL::parameters::geom_traits(42));
  return 0;
}
