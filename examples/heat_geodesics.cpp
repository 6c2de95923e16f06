// Geodesic distances by the heat method on an input mesh, on CGAL's intrinsic Delaunay
// triangulation of it, and on its Delaunay mesh (the paper's Table 2, for one mesh and one source).
//
//   heat_geodesics [IN.off] [SOURCE_VERTEX_INDEX]
//
// The heat method (CGAL Heat_method_3, Crane et al. 2013) needs the cotangent Laplacian, whose
// weights are non-negative only on a Delaunay triangulation. CGAL offers two modes:
//   - Direct: the input mesh as it is;
//   - Intrinsic_Delaunay: an abstract copy whose edges are flipped until they are intrinsically
//     Delaunay (the same vertices; the edges become geodesics that cross the input's triangles).
// Our Delaunay mesh (DM) is a third way: refine_to_delaunay_mesh() splits the input's edges until
// every edge is locally Delaunay; the result is an ordinary mesh with exactly the input's surface,
// so the Direct mode runs on it unchanged. The input's vertices keep their descriptors, so the
// distances of all three runs are compared at the same points: the input's vertices.
//
// Reference: exact polyhedral geodesic distances from CGAL Surface_mesh_shortest_path (Xin–Wang
// exact algorithm) on the input.
// Error measure, for each run: over every input vertex v other than the source, reached by the
// exact algorithm (d*(v) > 0),
//   mean relative error  = mean of |d(v) - d*(v)| / d*(v)
//   max relative error   = max of the same ratio
// Time step: CGAL sets t = h^2, h the mean edge length of the mesh it runs on. The DM's split edges
// are often short, so it runs at a smaller t than the input, and the heat method's error depends on t
// (benchmark/PAYOFF_RESULTS.md compares the three at the same t too). The ratio is printed.
// Times: "pre-processing" is the construction of Surface_mesh_geodesic_distances_3 (matrices,
// time step, factorisations; for Intrinsic_Delaunay also the flips; for the DM not the refinement,
// printed on its own), "solve" is one estimate_geodesic_distances() call for the source.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <iostream>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
namespace DM = CGAL::Delaunay_mesh;
namespace HM = CGAL::Heat_method_3;

typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Shortest_path_traits;
typedef CGAL::Surface_mesh_shortest_path<Shortest_path_traits> Shortest_path;

double seconds_since(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

struct Heat_result
{
  double preprocessing = 0., solve = 0.;
  std::vector<double> distance; // indexed by the input's vertex index
};

// Runs the heat method of the given mode on `mesh` from `source`, and returns the distances of the
// first `n` vertices (the input's vertices, on a refined mesh).
template <class Mode>
Heat_result run_heat_method(Mesh& mesh, vertex_descriptor source, std::size_t n)
{
  Heat_result r;
  auto start = std::chrono::steady_clock::now();
  HM::Surface_mesh_geodesic_distances_3<Mesh, Mode> heat(mesh);
  r.preprocessing = seconds_since(start);

  auto distances = mesh.add_property_map<vertex_descriptor, double>("v:heat_distance", 0.).first;
  start = std::chrono::steady_clock::now();
  heat.add_source(source);
  heat.estimate_geodesic_distances(distances);
  r.solve = seconds_since(start);

  r.distance.resize(n);
  for(std::size_t i = 0; i < n; ++i)
    r.distance[i] = distances[vertex_descriptor(static_cast<Mesh::size_type>(i))];
  mesh.remove_property_map(distances);
  return r;
}

// The mean edge length h of `mesh`: CGAL's heat method uses the time step t = h^2.
double mean_edge_length(const Mesh& mesh)
{
  double sum = 0.;
  for(Mesh::Edge_index e : edges(mesh))
    sum += std::sqrt(CGAL::squared_distance(mesh.point(mesh.vertex(e, 0)), mesh.point(mesh.vertex(e, 1))));
  return sum / double(mesh.number_of_edges());
}

// The mean and max of |d - d*| / d* over the vertices with d* > 0 (the source excluded).
void relative_errors(const std::vector<double>& d, const std::vector<double>& exact, double& mean, double& max)
{
  double sum = 0.;
  std::size_t count = 0;
  max = 0.;
  for(std::size_t i = 0; i < exact.size(); ++i) {
    if(!(exact[i] > 0.))
      continue; // the source, or a vertex of another connected component (exact = -1)
    const double e = std::abs(d[i] - exact[i]) / exact[i];
    sum += e;
    max = (std::max)(max, e);
    ++count;
  }
  mean = count ? sum / double(count) : 0.;
}

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/camel.off";
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || !CGAL::is_triangle_mesh(input) || input.is_empty()) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  const std::size_t n = input.number_of_vertices();
  const std::size_t source_index = argc > 2 ? std::strtoul(argv[2], nullptr, 10) : 0;
  if(source_index >= n) {
    std::cerr << "the source vertex index must be below " << n << "\n";
    return 1;
  }
  const vertex_descriptor source(static_cast<Mesh::size_type>(source_index));

  // The Delaunay mesh: a copy of the input, refined. Vertex i of the input is vertex i of dm, with
  // the same point; the new vertices come after them.
  Mesh dm = input;
  const auto refine_start = std::chrono::steady_clock::now();
  const DM::Refinement_statistics stats = DM::refine_to_delaunay_mesh(dm);
  const double refine_seconds = seconds_since(refine_start);
  if(!DM::is_delaunay_mesh(dm)) {
    std::cerr << "error: the refined mesh is not a Delaunay mesh\n";
    return 1;
  }

  // Exact distances on the input, at its vertices.
  auto start = std::chrono::steady_clock::now();
  std::vector<double> exact(n);
  {
    Shortest_path shortest_paths(input);
    shortest_paths.add_source_point(source);
    shortest_paths.build_sequence_tree();
    for(std::size_t i = 0; i < n; ++i)
      exact[i] = shortest_paths.shortest_distance_to_source_points(vertex_descriptor(static_cast<Mesh::size_type>(i))).first;
  }
  const double exact_seconds = seconds_since(start);

  const Heat_result on_input = run_heat_method<HM::Direct>(input, source, n);
  const Heat_result on_idt = run_heat_method<HM::Intrinsic_Delaunay>(input, source, n);
  const Heat_result on_dm = run_heat_method<HM::Direct>(dm, source, n);

  std::cout << path << ": " << n << " vertices, source vertex " << source_index << "\n"
            << "  Delaunay mesh: " << dm.number_of_vertices() << " vertices (" << stats.splits << " splits, "
            << stats.flips << " flips) in " << std::setprecision(3) << refine_seconds << " s; its time step t = h^2 is "
            << CGAL::square(mean_edge_length(dm) / mean_edge_length(input)) << " x the input's\n"
            << "  exact distances (Surface_mesh_shortest_path): " << exact_seconds << " s\n"
            << "  heat method on                mean rel. error  max rel. error  pre-processing (s)  solve (s)\n";
  struct Row { const char* name; const Heat_result* r; };
  double dm_error = 0., idt_error = 0., input_error = 0.;
  for(const Row row : {Row{"input (Direct)             ", &on_input},
                       Row{"input (Intrinsic_Delaunay) ", &on_idt}, Row{"Delaunay mesh (Direct)     ", &on_dm}}) {
    double mean = 0., max = 0.;
    relative_errors(row.r->distance, exact, mean, max);
    std::cout << "  " << row.name << "  " << std::fixed << std::setprecision(3) << std::setw(7) << 100. * mean
              << " %       " << std::setw(7) << 100. * max << " %        " << std::setw(8) << row.r->preprocessing
              << "    " << std::setw(7) << row.r->solve << "\n"
              << std::defaultfloat;
    (row.r == &on_input ? input_error : row.r == &on_idt ? idt_error : dm_error) = mean;
  }
  std::cout << "  the Delaunay mesh's error is " << std::setprecision(3) << dm_error / input_error
            << " x the input's and " << dm_error / idt_error << " x the intrinsic Delaunay triangulation's\n";
  return 0;
}
