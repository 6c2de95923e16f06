// Writes the meshes rendered for the figures of the user manual (doc/Delaunay_mesh/fig/), as
// ASCII PLY files with one colour per face (see make_figures.sh, which compiles and runs it and
// renders the files with f3d):
//
//   make_figure_meshes IN.off OUT_PREFIX [LEVEL ...]
//
//   OUT_PREFIX_input.ply   the input; faces next to a non-flippable NLD edge in red, next to a
//                          flippable NLD edge in blue, next to a boundary NLD edge in orange
//   OUT_PREFIX_dm.ply      refine_to_delaunay_mesh() of it; faces around an inserted vertex in
//                          yellow
//   OUT_PREFIX_dm_dyer.ply the same with Split_rule::DYER
//   OUT_PREFIX_N.ply       for each LEVEL N: simplify_delaunay_mesh() of the DM at N vertices
//
// Not part of the build; it only uses the package's public headers.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>

#include <array>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef std::array<unsigned char, 3> Rgb;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

static const Rgb grey{{215, 215, 215}}, red{{220, 30, 30}}, blue{{40, 90, 230}}, orange{{250, 140, 0}},
    yellow{{250, 215, 40}};

static void write_ply(const std::string& file, const Mesh& m, const std::map<Mesh::Face_index, Rgb>& colour)
{
  std::ofstream out(file);
  std::map<Mesh::Vertex_index, std::size_t> id;
  for(auto v : m.vertices())
    id.emplace(v, id.size());
  out << "ply\nformat ascii 1.0\nelement vertex " << m.number_of_vertices()
      << "\nproperty double x\nproperty double y\nproperty double z\nelement face " << m.number_of_faces()
      << "\nproperty list uchar int vertex_indices\nproperty uchar red\nproperty uchar green\nproperty uchar blue\n"
         "end_header\n"
      << std::setprecision(17);
  for(auto v : m.vertices())
    out << m.point(v) << "\n";
  for(auto f : m.faces()) {
    out << 3;
    for(auto v : vertices_around_face(m.halfedge(f), m))
      out << " " << id[v];
    const auto it = colour.find(f);
    const Rgb c = it == colour.end() ? grey : it->second;
    out << " " << int(c[0]) << " " << int(c[1]) << " " << int(c[2]) << "\n";
  }
  std::cout << "wrote " << file << " (" << m.number_of_vertices() << " V)\n";
}

int main(int argc, char** argv)
{
  if(argc < 3) {
    std::cerr << "usage: make_figure_meshes IN.off OUT_PREFIX [LEVEL ...]\n";
    return 1;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh)) {
    std::cerr << "cannot read " << argv[1] << "\n";
    return 1;
  }
  const std::string prefix = argv[2];

  // The input and its NLD edges, by class.
  std::map<Mesh::Face_index, Rgb> colour;
  for(auto e : mesh.edges()) {
    const DM::Edge_class c = DM::classify_edge(e, mesh);
    if(c == DM::Edge_class::LOCALLY_DELAUNAY)
      continue;
    const Rgb col = c == DM::Edge_class::FLIPPABLE_NLD ? blue : c == DM::Edge_class::BOUNDARY_NLD ? orange : red;
    for(auto h : {mesh.halfedge(e), mesh.opposite(mesh.halfedge(e))})
      if(!mesh.is_border(h))
        colour[mesh.face(h)] = col;
  }
  write_ply(prefix + "_input.ply", mesh, colour);

  // The Delaunay meshes, with each split rule; Surface_mesh appends the new vertices after the input's.
  const std::size_t n_input = mesh.number_of_vertices();
  const auto refine = [&](Mesh& m, DM::Split_rule rule, const std::string& file) {
    const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(m, DMP::split_rule(rule));
    std::cout << s.splits << " splits, " << s.flips << " flips, Delaunay: " << DM::is_delaunay_mesh(m) << "\n";
    std::map<Mesh::Face_index, Rgb> new_faces;
    for(auto f : m.faces())
      for(auto v : vertices_around_face(m.halfedge(f), m))
        if(std::size_t(v) >= n_input)
          new_faces[f] = yellow;
    write_ply(file, m, new_faces);
  };
  Mesh dyer = mesh;
  refine(dyer, DM::Split_rule::DYER, prefix + "_dm_dyer.ply");
  refine(mesh, DM::Split_rule::GEOMETRY_AWARE, prefix + "_dm.ply");

  // Levels of the simplification, in one pass.
  std::vector<std::size_t> levels;
  for(int i = 3; i < argc; ++i)
    levels.push_back(std::strtoul(argv[i], nullptr, 10));
  if(!levels.empty()) {
    struct Writer : DM::Default_simplification_visitor
    {
      const std::string* prefix;
      void on_level(std::size_t n, const Mesh& tm)
      {
        Mesh copy = tm;
        copy.collect_garbage();
        write_ply(*prefix + "_" + std::to_string(n) + ".ply", copy, {});
      }
    } writer;
    writer.prefix = &prefix;
    const DM::Simplification_statistics ss = DM::simplify_delaunay_mesh(mesh, DMP::levels(levels).visitor(writer));
    std::cout << ss.type_I_removals << " type-I, " << ss.type_II_removals << " type-II removals\n";
  }
  return 0;
}
