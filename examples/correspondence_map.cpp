// Carry per-vertex attributes of an input mesh to its Delaunay mesh, with the vertex_origin_map.
//
//   correspondence_map [IN.off] [OUT.ply]
//
// refine_to_delaunay_mesh() keeps every input vertex (same descriptor, same point) and inserts new
// vertices on input edges. With DMP::vertex_origin_map(m), m receives for each inserted vertex v
// its origin: the input edge (source, target) and the parameter t with
//   point(v) = point(source) + t * (point(target) - point(source)).
// Any attribute given at the input's vertices (a scalar field, a colour, texture coordinates, ...)
// is carried to v by linear interpolation along that edge:
//   a(v) = (1 - t) * a(source) + t * a(target),
// which is exactly what the piecewise-linear attribute of the input takes at point(v). So the
// Delaunay mesh, with the carried attributes, shows exactly the same field on exactly the same
// surface.
//
// The example checks this on two fields:
//   - a linear field f(p) = a . p: its interpolation must equal f(point(v)) up to rounding (the only
//     error is that point(v) is a rounded double);
//   - a non-linear field g(p) = sin(k x) cos(k y) + z/L: its interpolation differs from
//     g(point(v)) by the interpolation error of the input's piecewise-linear field (O(h^2)), which
//     is printed as information, not checked.
// With OUT.ply it writes the Delaunay mesh coloured by the carried linear field.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/Color.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef DM::Split_vertex_origin<vertex_descriptor> Origin;

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/camel.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  const CGAL::Bbox_3 box = CGAL::Polygon_mesh_processing::bbox(mesh);
  const double size = (std::max)({box.xmax() - box.xmin(), box.ymax() - box.ymin(), box.zmax() - box.zmin()});
  const Vector origin_shift(box.xmin(), box.ymin(), box.zmin());

  // The two fields, defined on all of space; the input stores their values at its vertices.
  const Vector a(0.3 / size, -0.5 / size, 0.8 / size); // f = a . p takes values in a range of about 1
  auto linear_field = [&](const Point& p) { return a * (p - CGAL::ORIGIN); };
  const double k = 12. / size;
  auto nonlinear_field = [&](const Point& p) {
    const Vector q = p - CGAL::ORIGIN - origin_shift;
    return std::sin(k * q.x()) * std::cos(k * q.y()) + q.z() / size;
  };
  auto f = mesh.add_property_map<vertex_descriptor, double>("v:f").first;
  auto g = mesh.add_property_map<vertex_descriptor, double>("v:g").first;
  for(vertex_descriptor v : vertices(mesh)) {
    f[v] = linear_field(mesh.point(v));
    g[v] = nonlinear_field(mesh.point(v));
  }
  const std::size_t input_vertices = mesh.number_of_vertices();

  // Refine in place, recording the origins of the inserted vertices. (The property maps f and g
  // grow with the mesh: the new vertices get the default value 0 until we fill them.)
  auto origins = mesh.add_property_map<vertex_descriptor, Origin>("v:origin").first;
  const DM::Refinement_statistics stats = DM::refine_to_delaunay_mesh(mesh, DMP::vertex_origin_map(origins));
  std::cout << path << ": " << input_vertices << " -> " << mesh.number_of_vertices() << " vertices ("
            << stats.splits << " splits, " << stats.flips << " flips), Delaunay mesh: " << std::boolalpha
            << DM::is_delaunay_mesh(mesh) << "\n";

  // Carry both fields to every inserted vertex, from the endpoints of its input edge, and compare
  // with the fields evaluated at the vertex's point.
  std::size_t inserted = 0;
  double worst_linear = 0., worst_nonlinear = 0., sum_nonlinear = 0.;
  for(vertex_descriptor v : vertices(mesh)) {
    const Origin o = origins[v];
    if(o.source == vertex_descriptor())
      continue; // an input vertex: it keeps its values
    ++inserted;
    if(std::size_t(o.source) >= input_vertices || std::size_t(o.target) >= input_vertices || !(o.t > 0. && o.t < 1.)) {
      std::cerr << "error: the origin of vertex " << v << " is not on an input edge\n";
      return 1;
    }
    f[v] = (1. - o.t) * f[o.source] + o.t * f[o.target];
    g[v] = (1. - o.t) * g[o.source] + o.t * g[o.target];
    worst_linear = (std::max)(worst_linear, std::abs(f[v] - linear_field(mesh.point(v))));
    const double e = std::abs(g[v] - nonlinear_field(mesh.point(v)));
    worst_nonlinear = (std::max)(worst_nonlinear, e);
    sum_nonlinear += e;
  }
  if(inserted != stats.splits) {
    std::cerr << "error: " << inserted << " vertices have an origin, " << stats.splits << " splits\n";
    return 1;
  }
  // f takes values of magnitude about 1 here; rounding the point to doubles moves f by a few units
  // in the last place of the coordinates times |a|, far below this bound.
  const double tolerance = 1e-12;
  std::cout << "  " << inserted << " inserted vertices, each given the interpolated values of its input edge\n"
            << "  linear field f = a.p:      max |interpolated - f(point)| = " << worst_linear
            << (worst_linear <= tolerance ? " (exact up to rounding)" : " (TOO LARGE)") << "\n"
            << "  non-linear field g:        max |interpolated - g(point)| = " << worst_nonlinear << ", mean "
            << (inserted ? sum_nonlinear / double(inserted) : 0.)
            << " (the input's own piecewise-linear interpolation error)\n";
  if(worst_linear > tolerance)
    return 1;

  // Optionally write the Delaunay mesh coloured by the carried linear field (blue -> red).
  if(argc > 2) {
    double lo = std::numeric_limits<double>::max(), hi = -lo;
    for(vertex_descriptor v : vertices(mesh)) {
      lo = (std::min)(lo, f[v]);
      hi = (std::max)(hi, f[v]);
    }
    auto colors = mesh.add_property_map<vertex_descriptor, CGAL::IO::Color>("v:color").first;
    for(vertex_descriptor v : vertices(mesh)) {
      const double s = hi > lo ? (f[v] - lo) / (hi - lo) : 0.5;
      colors[v] = CGAL::IO::Color(static_cast<unsigned char>(255. * s), 64, static_cast<unsigned char>(255. * (1. - s)));
    }
    if(!CGAL::IO::write_polygon_mesh(argv[2], mesh,
                                     CGAL::parameters::vertex_color_map(colors).stream_precision(17))) {
      std::cerr << "cannot write " << argv[2] << "\n";
      return 1;
    }
    std::cout << "  written to " << argv[2] << " (coloured by f)\n";
  }
  return 0;
}
