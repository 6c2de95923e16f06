// Progressive Delaunay meshes: refine a mesh into a Delaunay mesh, simplify it in one pass through
// several levels of detail (each a Delaunay mesh), record the removals, and rebuild a level later
// from the record alone.
//
//   simplify_progressive [IN.off]

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>

#include <iostream>
#include <iterator>
#include <memory>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

// Records every removal (through Simplification_recorder) and checks each level it is shown.
// Visitors are copied: what must outlive the copies lives behind pointers.
struct Level_checker : DM::Simplification_recorder
{
  std::shared_ptr<int> failures = std::make_shared<int>(0);
  explicit Level_checker(DM::Simplification_sequence& s) : DM::Simplification_recorder(s) {}

  template <class TriangleMesh>
  void on_level(std::size_t n, const TriangleMesh& tm)
  {
    // A Surface_mesh still holds the removed elements here, and CGAL's num_vertices(tm) counts
    // them; the ranges vertices(tm) and faces(tm) skip them.
    const std::size_t live = std::size_t(std::distance(vertices(tm).begin(), vertices(tm).end()));
    const std::size_t f = std::size_t(std::distance(faces(tm).begin(), faces(tm).end()));
    const bool ok = live == n && DM::is_delaunay_mesh(tm);
    std::cout << "  level " << n << ": " << live << " vertices, " << f << " faces, "
              << (ok ? "a Delaunay mesh" : "WRONG") << "\n";
    // To keep this level, copy it: `Mesh copy = tm; copy.collect_garbage();` then write `copy`.
    if(!ok)
      ++*failures;
  }
};

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/elephant.off";
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(path, mesh) || !CGAL::is_triangle_mesh(mesh)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  // The simplification needs a Delaunay mesh (it throws DM::Invalid_input otherwise).
  DM::refine_to_delaunay_mesh(mesh);
  const Mesh refined = mesh; // kept to replay the simplification on
  const std::size_t V = num_vertices(mesh);
  std::cout << path << ": a Delaunay mesh of " << V << " vertices after refinement\n";

  // Three levels in one pass: 50 %, 10 % and 500 vertices. Without target_number_of_vertices(),
  // the simplification stops at the smallest level (here 10 %).
  const std::vector<std::size_t> levels{V / 2, V / 10, 500};
  DM::Simplification_sequence sequence;
  Level_checker checker(sequence);
  const DM::Simplification_statistics s = DM::simplify_delaunay_mesh(mesh, DMP::levels(levels).visitor(checker));
  std::cout << "  " << s.input_vertices << " -> " << s.output_vertices << " vertices: " << s.type_I_removals
            << " type-I and " << s.type_II_removals << " type-II removals, last error " << s.final_error << "\n";
  // Each recorded removal says its kind: a type-I collapse, or a type-II collapse with its flips.
  std::size_t type_II = 0;
  for(const DM::Removal& r : sequence.removals)
    if(r.type == DM::Removal_type::TYPE_II)
      ++type_II;
  if(*checker.failures != 0 || s.stop != DM::Simplification_stop::TARGET_REACHED ||
     sequence.removals.size() != V - V / 10 || type_II != s.type_II_removals) {
    std::cerr << "error: a level was wrong or missing\n";
    return 1;
  }

  // Rebuild the 10 % level from the recorded removals, on a copy of the same refined mesh: no
  // priority queue, no geometric test, just the recorded collapses (and flips).
  Mesh replayed = refined;
  const std::size_t replayed_removals = DM::replay_simplification(replayed, sequence, V / 10);
  const bool ok = replayed.number_of_vertices() == V / 10 && DM::is_delaunay_mesh(replayed);
  std::cout << "  replayed " << replayed_removals << " removals: " << replayed.number_of_vertices() << " vertices, "
            << (ok ? "a Delaunay mesh" : "WRONG") << "\n";
  return ok ? 0 : 1;
}
