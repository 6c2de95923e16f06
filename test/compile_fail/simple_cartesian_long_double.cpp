// Must NOT compile: Delaunay_mesh_traits_3 rejects a kernel whose predicates round and whose
// coordinates do not convert exactly to double (test/CMakeLists.txt: the test
// `compile_fail_simple_cartesian_long_double` expects the message). Simple_cartesian<double> and
// <float> are accepted: their predicates are evaluated exactly on the doubles (see
// test_refine_sm_sc_double.cpp).
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

int main()
{
  typedef CGAL::Simple_cartesian<long double> K;
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::Delaunay_mesh::refine_to_delaunay_mesh(mesh);
  return 0;
}
