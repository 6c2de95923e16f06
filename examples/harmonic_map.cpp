// Harmonic maps of a disk-topology mesh onto the unit disk: on the input, on its Delaunay mesh, and
// on a simplified Delaunay mesh with the input's vertex count (the paper's Figure 19).
//
//   harmonic_map [IN.off]      (IN: a mesh with one boundary cycle and genus 0)
//
// CGAL's Discrete_conformal_map_parameterizer_3 fixes the boundary on the unit circle
// (Circular_border_arc_length_parameterizer_3: arc-length spacing) and solves the Laplace equation
// with cotangent weights for the inner vertices: the discrete harmonic map. A negative cotangent
// weight (an edge that is not locally Delaunay) breaks the discrete maximum principle, and triangles
// can fold over. On a Delaunay mesh every weight is non-negative. All three meshes have exactly the
// same surface.
//
// Distortion of one triangle: let J be the Jacobian of the affine map from the 3D triangle (in a
// 2D frame of its plane) to its uv triangle, with the uv coordinates scaled so that the total uv
// area equals the total 3D area; let s1 >= s2 >= 0 be the singular values of J.
//   angle distortion = s1 / s2                  (1 iff the triangle's angles are kept)
//   area distortion  = max(s1 s2, 1 / (s1 s2))  (1 iff its area is kept, up to the global scale)
// Both are >= 1, "closer to 1 is better", as in Figure 19. The means printed are weighted by the
// 3D triangle areas, so that different triangulations of the same surface are compared as
// surfaces (a Delaunay mesh adds many small triangles). A triangle whose uv orientation is
// negative (det J <= 0) is counted as flipped; it is included in the means with |det J|.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

struct Distortion
{
  double angle = 0., area = 0.; // area-weighted means
  std::size_t flipped = 0;      // uv triangles with det J <= 0
  bool ok = false;
};

// The harmonic map of `mesh` (one boundary cycle) onto the unit disk, and its distortion.
Distortion harmonic_map_distortion(Mesh& mesh)
{
  typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Border;
  typedef SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border> Harmonic_map;
  Distortion d;
  auto uv = mesh.add_property_map<vertex_descriptor, Point_2>("v:uv").first;
  const Mesh::Halfedge_index border = PMP::longest_border(mesh).first;
  if(SMP::parameterize(mesh, Harmonic_map(), border, uv) != SMP::OK)
    return d;

  // Per triangle: 3D area, uv signed area, singular values of the Jacobian.
  struct Triangle { double area_3d, det, s1, s2; };
  std::vector<Triangle> triangles;
  double total_3d = 0., total_uv = 0.;
  for(face_descriptor f : faces(mesh)) {
    const Mesh::Halfedge_index h = mesh.halfedge(f);
    const vertex_descriptor v0 = mesh.source(h), v1 = mesh.target(h), v2 = mesh.target(mesh.next(h));
    const Vector_3 e1 = mesh.point(v1) - mesh.point(v0), e2 = mesh.point(v2) - mesh.point(v0);
    // The 3D triangle in a 2D frame of its plane: P0 = (0, 0), P1 = (l1, 0), P2 = (x2, y2).
    const double l1 = std::sqrt(e1.squared_length());
    const double x2 = (e1 * e2) / l1;
    const double y2 = std::sqrt(CGAL::cross_product(e1, e2).squared_length()) / l1;
    // The uv triangle, relative to uv(v0).
    const double a1 = uv[v1].x() - uv[v0].x(), b1 = uv[v1].y() - uv[v0].y();
    const double a2 = uv[v2].x() - uv[v0].x(), b2 = uv[v2].y() - uv[v0].y();
    // J maps (l1, 0) to (a1, b1) and (x2, y2) to (a2, b2).
    const double j00 = a1 / l1, j10 = b1 / l1;
    const double j01 = (a2 - j00 * x2) / y2, j11 = (b2 - j10 * x2) / y2;
    const double E = 0.5 * (j00 + j11), F = 0.5 * (j00 - j11), G = 0.5 * (j10 + j01), H = 0.5 * (j10 - j01);
    const double Q = std::hypot(E, H), R = std::hypot(F, G);
    const Triangle t{0.5 * l1 * y2, j00 * j11 - j01 * j10, Q + R, std::abs(Q - R)};
    total_3d += t.area_3d;
    total_uv += 0.5 * std::abs(t.det) * l1 * y2;
    if(!(t.det > 0.))
      ++d.flipped;
    triangles.push_back(t);
  }
  // Scale uv so that its total area is the 3D one: the singular values scale by sqrt(3D / uv).
  const double scale = std::sqrt(total_3d / total_uv);
  for(const Triangle& t : triangles) {
    const double s1 = scale * t.s1, s2 = scale * t.s2;
    const double angle = s2 > 0. ? s1 / s2 : 1e30;     // a degenerate uv triangle: "infinite"
    const double area = s1 * s2 > 0. ? (std::max)(s1 * s2, 1. / (s1 * s2)) : 1e30;
    d.angle += t.area_3d * (std::min)(angle, 1e30);
    d.area += t.area_3d * (std::min)(area, 1e30);
  }
  d.angle /= total_3d;
  d.area /= total_3d;
  d.ok = true;
  mesh.remove_property_map(uv);
  return d;
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/three_peaks.off";
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || !CGAL::is_triangle_mesh(input)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  std::vector<Mesh::Halfedge_index> cycles;
  PMP::extract_boundary_cycles(input, std::back_inserter(cycles));
  const long euler = long(input.number_of_vertices()) - long(input.number_of_edges()) + long(input.number_of_faces());
  if(cycles.size() != 1 || euler != 1) {
    std::cerr << path << " is not a topological disk (" << cycles.size() << " boundary cycles, Euler characteristic "
              << euler << ")\n";
    return 1;
  }

  // The Delaunay mesh, and the Delaunay mesh simplified back to the input's vertex count (every
  // vertex left is an input vertex or a split vertex, at its exact point; the mesh stays Delaunay).
  Mesh dm = input;
  const DM::Refinement_statistics refined = DM::refine_to_delaunay_mesh(dm);
  Mesh simplified = dm;
  const DM::Simplification_statistics s = DM::simplify_delaunay_mesh(
      simplified, DMP::target_number_of_vertices(input.number_of_vertices()));
  simplified.collect_garbage(); // the removed elements are still stored: compact before use
  if(!DM::is_delaunay_mesh(dm) || !DM::is_delaunay_mesh(simplified)) {
    std::cerr << "error: a refined or simplified mesh is not a Delaunay mesh\n";
    return 1;
  }

  std::cout << path << ": " << input.number_of_vertices() << " vertices, "
            << DM::count_non_locally_delaunay_edges(input).total() << " non-locally-Delaunay edges\n"
            << "  Delaunay mesh: " << dm.number_of_vertices() << " vertices (" << refined.splits << " splits)\n"
            << "  simplified Delaunay mesh: " << simplified.number_of_vertices() << " vertices"
            << (s.stop == DM::Simplification_stop::TARGET_REACHED ? "" : " (the target could not be reached)") << "\n"
            << "  harmonic map to the unit disk   angle distortion   area distortion   flipped triangles\n";
  struct Row { const char* name; Mesh* mesh; };
  for(const Row row : {Row{"input                 ", &input}, Row{"Delaunay mesh         ", &dm},
                       Row{"simplified DM         ", &simplified}}) {
    const Distortion d = harmonic_map_distortion(*row.mesh);
    if(!d.ok) {
      std::cerr << "error: the parameterization of the " << row.name << " failed\n";
      return 1;
    }
    std::cout << "  " << row.name << "          " << std::fixed << std::setprecision(4) << std::setw(8) << d.angle
              << "          " << std::setw(8) << d.area << "          " << std::setw(6) << d.flipped << "\n"
              << std::defaultfloat;
  }
  return 0;
}
