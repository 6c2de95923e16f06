// Must compile: a kernel without filtered predicates but with an exact number type is accepted
// (the control of the compile-fail test simple_cartesian_double.cpp).
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>

int main()
{
  typedef CGAL::Simple_cartesian<CGAL::Exact_rational> K;
  CGAL::Surface_mesh<K::Point_3> mesh;
  CGAL::Delaunay_mesh::is_delaunay_mesh(mesh);
  return 0;
}
