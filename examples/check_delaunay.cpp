// The queries of the package: is a mesh a Delaunay mesh, which edges are not locally Delaunay
// (NLD) and of which class, and which inputs are rejected.
//
//   check_delaunay [IN.off]

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/validate_input_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
namespace DM = CGAL::Delaunay_mesh;

const char* name(DM::Edge_class c)
{
  switch(c) {
    case DM::Edge_class::LOCALLY_DELAUNAY: return "locally Delaunay";
    case DM::Edge_class::FLIPPABLE_NLD: return "flippable NLD";
    case DM::Edge_class::NON_FLIPPABLE_NLD: return "non-flippable NLD";
    case DM::Edge_class::BOUNDARY_NLD: return "boundary NLD";
  }
  return "?";
}

void report(const std::string& title, const Mesh& mesh)
{
  const DM::NLD_edge_counts c = DM::count_non_locally_delaunay_edges(mesh);
  std::cout << title << ": " << num_edges(mesh) << " edges, Delaunay mesh: " << std::boolalpha
            << DM::is_delaunay_mesh(mesh) << "; NLD edges: " << c.flippable << " flippable, "
            << c.non_flippable << " non-flippable, " << c.boundary << " boundary (total " << c.total() << ")\n";
}

int main(int argc, char** argv)
{
  // 1. A mesh from a file: validate it, then look at its edges.
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/elephant.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh)) {
    std::cerr << "cannot read " << path << "\n";
    return 1;
  }
  try {
    DM::validate_input_mesh(mesh); // what refine_to_delaunay_mesh() checks first
  } catch(const DM::Invalid_input& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  report(path, mesh);
  int shown = 0;
  for(Mesh::Edge_index e : edges(mesh)) {
    if(DM::is_locally_delaunay(e, mesh) || shown++ >= 5)
      continue;
    const Mesh::Halfedge_index h = halfedge(e, mesh);
    std::cout << "  edge " << source(h, mesh) << "-" << target(h, mesh) << ": " << name(DM::classify_edge(e, mesh))
              << "\n";
  }

  // 2. A flat quad split along its long diagonal: that diagonal faces two obtuse angles, and its
  //    triangles are coplanar, so it is a flippable NLD edge. Refinement flips it.
  Mesh quad;
  const Mesh::Vertex_index a = quad.add_vertex(Point(-2, 0, 0)), b = quad.add_vertex(Point(0, -1, 0)),
                           c = quad.add_vertex(Point(2, 0, 0)), d = quad.add_vertex(Point(0, 1, 0));
  quad.add_face(a, b, c);
  quad.add_face(a, c, d);
  report("flat quad", quad);
  const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(quad);
  report("flat quad after " + std::to_string(s.flips) + " flip(s) and " + std::to_string(s.splits) + " split(s)",
         quad);

  // 3. A single obtuse triangle: its long edge is a boundary NLD edge (opposite angle > pi/2);
  //    refinement splits it.
  Mesh obtuse;
  obtuse.add_face(obtuse.add_vertex(Point(0, 0, 0)), obtuse.add_vertex(Point(2, 0, 0)),
                  obtuse.add_vertex(Point(1, 0.25, 0)));
  report("obtuse triangle", obtuse);
  const DM::Refinement_statistics t = DM::refine_to_delaunay_mesh(obtuse);
  report("obtuse triangle after " + std::to_string(t.boundary_splits) + " boundary split(s)", obtuse);

  // 4. Rejected input: a zero-area face. validate_input_mesh() (and refine_to_delaunay_mesh(), before
  //    touching the mesh) throw Invalid_input, which names the problem and the element.
  Mesh flat;
  flat.add_face(flat.add_vertex(Point(0, 0, 0)), flat.add_vertex(Point(1, 1, 1)), flat.add_vertex(Point(2, 2, 2)));
  try {
    DM::validate_input_mesh(flat);
    std::cerr << "error: a zero-area face was accepted\n";
    return 1;
  } catch(const DM::Invalid_input& e) {
    std::cout << "zero-area triangle rejected: problem '" << DM::to_string(e.problem()) << "', element #"
              << e.element_index() << "\n  " << e.what() << "\n";
  }

  return DM::is_delaunay_mesh(quad) && DM::is_delaunay_mesh(obtuse) ? 0 : 1;
}
