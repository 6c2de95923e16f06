// Simplify a Delaunay mesh to a target size under an error bound, keeping some vertices and the
// sharp feature lines; then the same with the optimal placement, which may move kept vertices to
// points of lower error (constrained vertices keep theirs).
//
//   simplify_with_constraints [IN.off [MAX_ERROR]]

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <cstdlib>
#include <iostream>
#include <set>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index Vertex;
typedef Mesh::Edge_index Edge;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/fandisk.off";
  const double max_error = argc > 2 ? std::atof(argv[2]) : 2e-5; // quadric error, in squared length units
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  DM::refine_to_delaunay_mesh(mesh);

  // Feature edges: those whose faces meet at more than 60 degrees. A vertex inside a feature line
  // is removed only along it; a corner of feature lines is kept.
  auto is_feature = mesh.add_property_map<Edge, bool>("e:feature", false).first;
  CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, 60., is_feature);
  // Constrained vertices are kept: here every 50th vertex. The simplification may move a point to
  // another descriptor (a collapse keeps either end's), so remember the points, not descriptors.
  auto is_kept = mesh.add_property_map<Vertex, bool>("v:kept", false).first;
  std::set<K::Point_3> kept_points;
  for(const Vertex v : vertices(mesh))
    if(std::size_t(v) % 50 == 0) {
      is_kept[v] = true;
      kept_points.insert(mesh.point(v));
    }

  const std::size_t V = num_vertices(mesh);
  Mesh optimal = mesh; // with its property maps, for the second run
  const DM::Simplification_statistics s = DM::simplify_delaunay_mesh(
      mesh, DMP::target_number_of_vertices(V / 10, DMP::maximum_error(max_error))
                .vertex_is_constrained_map(is_kept)
                .edge_is_constrained_map(is_feature));
  const char* why = s.stop == DM::Simplification_stop::TARGET_REACHED ? "target reached"
                    : s.stop == DM::Simplification_stop::ERROR_BOUND  ? "error bound reached"
                                                                      : "no removable vertex left";
  std::cout << path << ": " << s.input_vertices << " -> " << s.output_vertices << " vertices (target " << V / 10
            << ", error bound " << max_error << "): " << why << ", last error " << s.final_error << "\n";

  std::size_t kept = 0;
  for(const Vertex v : vertices(mesh))
    kept += kept_points.count(mesh.point(v));
  const bool ok = kept == kept_points.size() && DM::is_delaunay_mesh(mesh) && s.final_error <= max_error;
  std::cout << "  " << kept << " of the " << kept_points.size() << " constrained vertices are left; "
            << (DM::is_delaunay_mesh(mesh) ? "a Delaunay mesh" : "NOT a Delaunay mesh") << "\n";

  // The same constraints, with placement(Placement::OPTIMAL): a type-I collapse may move the
  // vertex it keeps to the optimum of the quadric, or to the best point of the edge, when that
  // keeps the mesh Delaunay (tested exactly on the coordinates stored).
  const DM::Simplification_statistics o = DM::simplify_delaunay_mesh(
      optimal, DMP::placement(DM::Placement::OPTIMAL)
                   .target_number_of_vertices(V / 10)
                   .maximum_error(max_error)
                   .vertex_is_constrained_map(optimal.property_map<Vertex, bool>("v:kept").first)
                   .edge_is_constrained_map(optimal.property_map<Edge, bool>("e:feature").first));
  std::size_t kept_optimal = 0;
  for(const Vertex v : vertices(optimal))
    kept_optimal += kept_points.count(optimal.point(v));
  const bool ok_optimal = kept_optimal == kept_points.size() && DM::is_delaunay_mesh(optimal) &&
                          o.final_error <= max_error;
  std::cout << "optimal placement: " << o.input_vertices << " -> " << o.output_vertices << " vertices, "
            << o.relocations << " moved, last error " << o.final_error << "; " << kept_optimal << " of the "
            << kept_points.size() << " constrained vertices are left; "
            << (DM::is_delaunay_mesh(optimal) ? "a Delaunay mesh" : "NOT a Delaunay mesh") << "\n";
  return ok && ok_optimal ? 0 : 1;
}
