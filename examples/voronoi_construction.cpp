// The three constructions of Liu et al. 2015 side by side, and Theorem 1's Delaunay mesh condition
// before and after.
//
//   voronoi_construction [IN.off] [--ply PREFIX]
//
// refine_to_delaunay_mesh_by_voronoi() runs, on a copy of IN each,
//   - Construction::EDGE_REFINEMENT   (Algorithm 2, what refine_to_delaunay_mesh() does),
//   - Construction::GEODESIC_VORONOI  (Algorithm 1: the geodesic Voronoi diagram of the vertices,
//                                      with samples added until every cell is inside its 1-ring),
//   - Construction::NAIVE_SAMPLING    (Theorem 2: every candidate sample of every edge; skipped
//                                      when its pools are too large),
// and prints their splits and times, and whether the result is a Delaunay mesh.
//
// voronoi_cells_outside_one_rings() then asks Theorem 1's question on the input mesh: which
// generators have a geodesic Voronoi cell that leaves the open 1-ring of the generator? Before
// (generators = the input vertices only), and after, with the vertices each construction inserted
// as samples (their input edge and parameter come from the vertex_origin_map).
//
// With --ply PREFIX, the example also draws the geodesic Voronoi diagrams, as in the paper's
// Figure 6: PREFIX_before.ply (the input, generators = its vertices) and PREFIX_after.ply (the
// Delaunay mesh of Algorithm 1, generators = its vertices: the input vertices and the samples).
// Every face is cut into small triangles, each coloured by the generator nearest to its centre,
// by exact polyhedral geodesic distances (CGAL's Surface_mesh_shortest_path, with all generators
// as sources); a cell of a generator that the query lists is drawn in red where it leaves the
// 1-ring of its generator. The input's edges are drawn dark and the generators as black dots.
// Render them with f3d: f3d PREFIX_before.ply --scalars=RGB --comp=-2 --cells.

#include <CGAL/Delaunay_mesh/geodesic_voronoi_condition.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Face_index face_descriptor;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
typedef DM::Split_vertex_origin<vertex_descriptor> Origin;

typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Shortest_path_traits;
typedef CGAL::Surface_mesh_shortest_path<Shortest_path_traits> Shortest_path;

// The samples a construction inserted: the origins of the vertices after the input's, in the order
// of insertion (Surface_mesh appends new vertices), `count` of them at most.
std::vector<Origin> inserted_samples(const Mesh& refined, std::size_t input_vertices,
                                     Mesh::Property_map<vertex_descriptor, Origin> origin, std::size_t count)
{
  std::vector<Origin> samples;
  for(const vertex_descriptor v : vertices(refined))
    if(std::size_t(v) >= input_vertices && samples.size() < count)
      samples.push_back(origin[v]);
  return samples;
}

// --- the picture ------------------------------------------------------------------------------------

typedef std::array<unsigned char, 3> Rgb;

// A pastel colour for generator `i`, hues spread by the golden ratio.
Rgb generator_color(std::size_t i)
{
  const double h = std::fmod(double(i) * 0.618033988749895, 1.) * 6.;
  const double s = (i % 3 == 0) ? 0.45 : (i % 3 == 1 ? 0.6 : 0.3), v = 1.;
  const int sector = int(h);
  const double f = h - sector, p = v * (1 - s), q = v * (1 - s * f), t = v * (1 - s * (1 - f));
  double r = v, g = t, b = p;
  switch(sector % 6) {
    case 0: r = v; g = t; b = p; break;
    case 1: r = q; g = v; b = p; break;
    case 2: r = p; g = v; b = t; break;
    case 3: r = p; g = q; b = v; break;
    case 4: r = t; g = p; b = v; break;
    default: r = v; g = p; b = q; break;
  }
  return {{(unsigned char)(255 * r), (unsigned char)(255 * g), (unsigned char)(255 * b)}};
}

struct Picture
{
  std::vector<std::array<float, 3> > points;
  std::vector<std::array<std::uint32_t, 3> > triangles;
  std::vector<Rgb> colors;

  bool write(const std::string& path, const std::string& comment) const
  {
    std::ofstream os(path, std::ios::binary);
    os << "ply\nformat binary_little_endian 1.0\ncomment " << comment << "\nelement vertex " << points.size()
       << "\nproperty float x\nproperty float y\nproperty float z\nelement face " << triangles.size()
       << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\n"
          "property uchar blue\nend_header\n";
    for(const auto& p : points)
      os.write(reinterpret_cast<const char*>(p.data()), 12);
    for(std::size_t i = 0; i < triangles.size(); ++i) {
      const unsigned char three = 3;
      os.write(reinterpret_cast<const char*>(&three), 1);
      for(const std::uint32_t j : triangles[i]) {
        const std::int32_t k = std::int32_t(j);
        os.write(reinterpret_cast<const char*>(&k), 4);
      }
      os.write(reinterpret_cast<const char*>(colors[i].data()), 3);
    }
    return bool(os);
  }
};

// Draws the geodesic Voronoi diagram of the vertices of `mesh` (the generators). Each face is cut
// into k^2 small triangles (k from `spacing`, their size), each coloured by the nearest generator of
// its centre (exact geodesics, all vertices as sources); `line` is the width of the edges drawn,
// `dot` the radius of the generators. `outside(g, f)`: whether generator g leaves its
// 1-ring in face f (drawn red); `on_input_edge(h)`: whether the halfedge h of `mesh` lies on an
// edge of the input (drawn dark).
template <class Outside, class On_input_edge>
Picture draw_voronoi_cells(const Mesh& mesh, double spacing, double line, double dot, Outside outside,
                           On_input_edge on_input_edge)
{
  Shortest_path shortest_path(mesh);
  std::unordered_map<const void*, vertex_descriptor> generator_of;
  for(const vertex_descriptor v : vertices(mesh)) {
    const Shortest_path::Source_point_iterator it = shortest_path.add_source_point(v);
    generator_of[&*it] = v;
  }
  shortest_path.build_sequence_tree();

  Picture pic;
  const Rgb red = {{220, 30, 30}};
  const Rgb black = {{20, 20, 20}};
  for(const face_descriptor f : faces(mesh)) {
    std::array<Point, 3> p;
    std::array<Mesh::Halfedge_index, 3> h; // h[i] is the halfedge opposite p[i]
    Mesh::Halfedge_index hf = halfedge(f, mesh);
    for(int i = 0; i < 3; ++i) {
      p[std::size_t(i)] = mesh.point(source(hf, mesh));
      h[std::size_t((i + 2) % 3)] = hf; // source(hf) = p[i], target = p[i+1]: opposite p[i+2]
      hf = next(hf, mesh);
    }
    // The face location of CGAL's shortest paths orders the vertices from halfedge(f) on as well.
    const double longest = std::sqrt((std::max)({CGAL::squared_distance(p[0], p[1]), CGAL::squared_distance(p[1], p[2]),
                                                 CGAL::squared_distance(p[2], p[0])}));
    const int k = (std::max)(2, int(std::ceil(longest / spacing)));
    // The height of the face over each edge (for the width of the lines).
    const double area = std::sqrt(CGAL::squared_area(p[0], p[1], p[2]));
    std::array<double, 3> height;
    for(int e = 0; e < 3; ++e)
      height[std::size_t(e)] = 2. * area / std::sqrt(CGAL::squared_distance(p[std::size_t((e + 1) % 3)], p[std::size_t((e + 2) % 3)]));
    // Lattice points (i, j), i + j <= k, barycentric ((k - i - j), i, j) / k.
    auto lattice = [&](int i, int j) {
      const double a = double(k - i - j) / k, b = double(i) / k, c = double(j) / k;
      return std::array<float, 3>{{float(a * p[0].x() + b * p[1].x() + c * p[2].x()),
                                   float(a * p[0].y() + b * p[1].y() + c * p[2].y()),
                                   float(a * p[0].z() + b * p[1].z() + c * p[2].z())}};
    };
    std::map<std::pair<int, int>, std::uint32_t> index;
    auto point_index = [&](int i, int j) {
      const auto it = index.find({i, j});
      if(it != index.end())
        return it->second;
      const std::uint32_t n = std::uint32_t(pic.points.size());
      pic.points.push_back(lattice(i, j));
      index[{i, j}] = n;
      return n;
    };
    // One small triangle of lattice corners (i_m, j_m): its colour from its centre.
    auto add = [&](std::array<std::pair<int, int>, 3> c) {
      double b1 = 0, b2 = 0;
      for(const auto& q : c) {
        b1 += q.first;
        b2 += q.second;
      }
      b1 /= 3. * k;
      b2 /= 3. * k;
      const double b0 = 1. - b1 - b2;
      const Shortest_path::Shortest_path_result r =
          shortest_path.shortest_distance_to_source_points(f, CGAL::make_array(b0, b1, b2));
      const vertex_descriptor g = generator_of.at(&*r.second);
      Rgb color = outside(g, f) ? red : generator_color(std::size_t(g));
      // The generators as dots, the input's edges as dark lines (the small triangles near them).
      const std::array<double, 3> bary = {{b0, b1, b2}};
      for(int e = 0; e < 3; ++e)
        if(bary[std::size_t(e)] * height[std::size_t(e)] < line && on_input_edge(h[std::size_t(e)]))
          for(auto& x : color)
            x = (unsigned char)(x * 0.4);
      const Point centre = CGAL::barycenter(p[0], b0, p[1], b1, p[2], b2);
      for(int v = 0; v < 3; ++v)
        if(CGAL::squared_distance(centre, p[std::size_t(v)]) < dot * dot)
          color = black;
      pic.triangles.push_back({{point_index(c[0].first, c[0].second), point_index(c[1].first, c[1].second),
                                point_index(c[2].first, c[2].second)}});
      pic.colors.push_back(color);
    };
    for(int i = 0; i < k; ++i)
      for(int j = 0; i + j < k; ++j) {
        add({{{i, j}, {i + 1, j}, {i, j + 1}}});
        if(i + j + 1 < k)
          add({{{i + 1, j}, {i + 1, j + 1}, {i, j + 1}}});
      }
  }
  return pic;
}

int main(int argc, char** argv)
{
  std::string path = DELAUNAY_MESH_DATA_DIR "/nefertiti.off", prefix;
  for(int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if(a == "--ply" && i + 1 < argc)
      prefix = argv[++i];
    else
      path = a;
  }
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || !CGAL::is_triangle_mesh(input)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  const std::size_t n = input.number_of_vertices();
  std::cout << path << ": " << n << " vertices, " << input.number_of_faces() << " faces, "
            << DM::count_non_locally_delaunay_edges(input).total() << " NLD edges\n";

  // Theorem 1 before: the generators are the input vertices only.
  const auto before = DM::voronoi_cells_outside_one_rings(input, std::vector<Origin>());
  std::cout << "before: " << before.size() << " of " << n << " Voronoi cells of the vertices leave their 1-ring\n";

  const std::size_t naive_cap = 2000000; // Theorem 2 is skipped above this many samples
  Mesh algorithm_1;
  Mesh::Property_map<vertex_descriptor, Origin> algorithm_1_origin;
  bool ok = true;
  for(const DM::Construction c :
      {DM::Construction::EDGE_REFINEMENT, DM::Construction::GEODESIC_VORONOI, DM::Construction::NAIVE_SAMPLING}) {
    const char* name = c == DM::Construction::EDGE_REFINEMENT    ? "Algorithm 2 (edge refinement)"
                       : c == DM::Construction::GEODESIC_VORONOI ? "Algorithm 1 (geodesic Voronoi)"
                                                                 : "Theorem 2 (naive sampling)";
    Mesh mesh = input;
    auto origin = mesh.add_property_map<vertex_descriptor, Origin>("v:origin", Origin()).first;
    DM::Voronoi_refinement_statistics s;
    try {
      s = DM::refine_to_delaunay_mesh_by_voronoi(
          mesh, DMP::construction(c, DMP::vertex_origin_map(origin, DMP::maximum_number_of_splits(naive_cap))));
    } catch(const DM::Split_limit_exceeded&) {
      std::cout << std::setw(32) << std::left << name << "skipped: more than " << naive_cap << " samples\n";
      continue;
    }
    const bool delaunay = DM::is_delaunay_mesh(mesh);
    ok = ok && delaunay;
    // Theorem 1 after: the construction's own samples (Algorithm 2: all its splits; the others: their
    // sample set S, without the repair splits, which come last).
    const std::size_t count = c == DM::Construction::EDGE_REFINEMENT ? s.splits : s.samples;
    const auto after = DM::voronoi_cells_outside_one_rings(input, inserted_samples(mesh, n, origin, count));
    std::cout << std::setw(32) << std::left << name << std::right << std::setw(7) << s.splits << " splits ("
              << s.repair_splits << " repairs), " << std::setw(5) << s.flips << " flips, " << std::fixed
              << std::setprecision(3) << s.seconds << " s, Delaunay mesh: " << (delaunay ? "yes" : "NO")
              << "; after: " << after.size() << " of " << n + count << " cells leave their 1-ring\n";
    std::cout.unsetf(std::ios::fixed);
    if(c == DM::Construction::GEODESIC_VORONOI) {
      ok = ok && after.empty();
      algorithm_1 = mesh;
      algorithm_1_origin = algorithm_1.property_map<vertex_descriptor, Origin>("v:origin").first;
    }
  }
  if(prefix.empty())
    return ok ? 0 : 1;

  // The pictures (Figure 6): small triangles of about 1/24 of the mean input edge.
  double mean = 0;
  for(const auto e : edges(input))
    mean += std::sqrt(CGAL::to_double(CGAL::squared_distance(input.point(source(halfedge(e, input), input)),
                                                             input.point(target(halfedge(e, input), input)))));
  mean /= double(input.number_of_edges());
  const double spacing = mean / 24., line = mean / 40., dot = mean / 20.;
  // Before: a point of face f nearest to vertex g is outside the open 1-ring of g unless g is a vertex of f.
  std::set<vertex_descriptor> listed;
  for(const auto& x : before)
    listed.insert(x.vertex);
  auto is_vertex_of = [](const Mesh& m, vertex_descriptor g, face_descriptor f) {
    for(const vertex_descriptor v : vertices_around_face(halfedge(f, m), m))
      if(v == g)
        return true;
    return false;
  };
  const Picture before_picture = draw_voronoi_cells(
      input, spacing, line, dot, [&](vertex_descriptor g, face_descriptor f) { return listed.count(g) && !is_vertex_of(input, g, f); },
      [](Mesh::Halfedge_index) { return true; });
  // After: the Delaunay mesh of Algorithm 1 (generators = its vertices, the same surface). The query
  // listed no cell, so nothing is red; the input's edges are the edges of the DM that lie on them.
  auto carrier = [&](vertex_descriptor v) {
    return std::size_t(v) < n ? std::make_pair(v, v) : std::make_pair(algorithm_1_origin[v].source, algorithm_1_origin[v].target);
  };
  auto on_input_edge = [&](Mesh::Halfedge_index h) {
    const vertex_descriptor a = source(h, algorithm_1), b = target(h, algorithm_1);
    if(std::size_t(a) < n && std::size_t(b) < n)
      return halfedge(a, b, input).second;
    const auto e = std::size_t(a) >= n ? carrier(a) : carrier(b);
    const vertex_descriptor other = std::size_t(a) >= n ? b : a;
    if(std::size_t(other) < n)
      return other == e.first || other == e.second;
    const auto o = carrier(other);
    return (o.first == e.first && o.second == e.second) || (o.first == e.second && o.second == e.first);
  };
  const Picture after_picture = draw_voronoi_cells(
      algorithm_1, spacing, line, dot, [](vertex_descriptor, face_descriptor) { return false; }, on_input_edge);
  const bool written =
      before_picture.write(prefix + "_before.ply", "geodesic Voronoi cells of the input vertices (red: outside the 1-ring)") &&
      after_picture.write(prefix + "_after.ply", "geodesic Voronoi cells after Algorithm 1 (vertices and samples)");
  std::cout << (written ? "wrote " : "could not write ") << prefix << "_before.ply (" << before_picture.triangles.size()
            << " triangles) and " << prefix << "_after.ply (" << after_picture.triangles.size() << " triangles)\n";
  return ok && written ? 0 : 1;
}
