// Must NOT compile: Delaunay_mesh_traits_3 rejects a kernel whose predicates round
// (test/CMakeLists.txt: the test `compile_fail_simple_cartesian_double` expects the message).
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

int main()
{
  typedef CGAL::Simple_cartesian<double> K;
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::Delaunay_mesh::refine_to_delaunay_mesh(mesh);
  return 0;
}
