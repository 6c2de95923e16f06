// Refine a Polyhedron_3 with exact constructions, and find out where the new vertices come from.
//
//   refine_polyhedron_epeck [IN.off]
//
// With `Epeck` every inserted point lies exactly on an input edge. The `vertex_origin_map`
// parameter receives, for each inserted vertex, that input edge and the parameter t of the point.

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Dynamic_property_map.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>

#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_exact_constructions_kernel K;
typedef CGAL::Polyhedron_3<K> Polyhedron;
typedef boost::graph_traits<Polyhedron>::vertex_descriptor vertex_descriptor;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef DM::Split_vertex_origin<vertex_descriptor> Origin;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/elephant.off";
  Polyhedron poly;
  if(!CGAL::IO::read_polygon_mesh(path, poly) || !CGAL::is_triangle_mesh(poly)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }

  // A vertex property map for the origins; vertices that are not inserted keep the default value
  // (a null `source`).
  auto origins = get(CGAL::dynamic_vertex_property_t<Origin>(), poly);
  const DM::Delaunay_mesh_traits_3<K> traits; // the default traits, passed explicitly here

  const DM::Refinement_statistics stats =
      DM::refine_to_delaunay_mesh(poly, DMP::vertex_origin_map(origins).geom_traits(traits));
  std::cout << path << ": " << stats.input_vertices << " -> " << num_vertices(poly) << " vertices, "
            << stats.splits << " splits, " << stats.flips << " flips, " << stats.seconds << " s\n";

  std::size_t inserted = 0, shown = 0;
  const auto on_segment = traits.construct_point_on_segment_3_object();
  for(vertex_descriptor v : vertices(poly)) {
    const Origin o = get(origins, v);
    if(o.source == vertex_descriptor())
      continue; // an input vertex
    ++inserted;
    const K::Point_3& p = v->point();
    const K::Point_3& a = o.source->point();
    const K::Point_3& b = o.target->point();
    // Exact kernel: the point is exactly on the input segment [a, b], and is recomputed exactly
    // from a, b and t.
    if(!CGAL::collinear(a, b, p) || !CGAL::collinear_are_strictly_ordered_along_line(a, p, b) ||
       on_segment(a, b, o.t) != p) {
      std::cerr << "error: an inserted vertex is not where its origin says\n";
      return 1;
    }
    if(shown++ < 5)
      std::cout << "  new vertex (" << CGAL::to_double(p.x()) << ", " << CGAL::to_double(p.y()) << ", "
                << CGAL::to_double(p.z()) << ") at t = " << o.t << " on the input edge from ("
                << CGAL::to_double(a.x()) << ", " << CGAL::to_double(a.y()) << ", " << CGAL::to_double(a.z())
                << ") to (" << CGAL::to_double(b.x()) << ", " << CGAL::to_double(b.y()) << ", "
                << CGAL::to_double(b.z()) << ")\n";
  }
  std::cout << "  " << inserted << " inserted vertices, all exactly on their input edge\n";

  if(inserted != stats.splits || !DM::is_delaunay_mesh(poly)) {
    std::cerr << "error: unexpected result\n";
    return 1;
  }
  std::cout << "  the result is a Delaunay mesh (exact predicates on exact points)\n";
  return 0;
}
