// Refine a Surface_mesh into a Delaunay mesh with the same surface, and check the result.
//
//   refine_surface_mesh [IN.off [OUT.off]]

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace DM = CGAL::Delaunay_mesh;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/elephant.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }

  // Remember the input points: the refinement keeps every input vertex (same index, same point).
  std::vector<K::Point_3> input_points;
  for(Mesh::Vertex_index v : vertices(mesh))
    input_points.push_back(mesh.point(v));

  DM::Refinement_statistics stats;
  try {
    // Default parameters: the geometry-aware split rule of Liu et al. 2015, stack order.
    stats = DM::refine_to_delaunay_mesh(mesh);
  } catch(const DM::Invalid_input& e) { // thrown before any modification
    std::cerr << e.what() << "\n";
    return 1;
  }

  std::cout << path << "\n"
            << "  input:  " << stats.input_vertices << " vertices, " << stats.input_edges << " edges, "
            << stats.nld_before.total() << " NLD edges (" << stats.nld_before.flippable << " flippable, "
            << stats.nld_before.non_flippable << " non-flippable, " << stats.nld_before.boundary
            << " boundary)\n"
            << "  work:   " << stats.splits << " splits (" << stats.boundary_splits << " on the boundary), "
            << stats.flips << " flips, " << stats.candidate_misses << " candidate misses, " << stats.seconds
            << " s\n"
            << "  output: " << num_vertices(mesh) << " vertices, " << stats.nld_after << " NLD edges\n";

  // The result is a Delaunay mesh (decided exactly on the stored coordinates)...
  if(!DM::is_delaunay_mesh(mesh)) {
    std::cerr << "error: the result is not a Delaunay mesh\n";
    return 1;
  }
  // ... whose first vertices are the input's, bit for bit.
  for(std::size_t i = 0; i < input_points.size(); ++i)
    if(mesh.point(Mesh::Vertex_index(static_cast<Mesh::size_type>(i))) != input_points[i]) {
      std::cerr << "error: input vertex " << i << " moved\n";
      return 1;
    }
  std::cout << "  the result is a Delaunay mesh and keeps the " << input_points.size() << " input points\n";

  if(argc > 2 && !CGAL::IO::write_polygon_mesh(argv[2], mesh, CGAL::parameters::stream_precision(17))) {
    std::cerr << "cannot write " << argv[2] << "\n";
    return 1;
  }
  return 0;
}
