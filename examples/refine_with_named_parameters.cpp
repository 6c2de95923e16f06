// The named parameters of refine_to_delaunay_mesh(): split rule, processing order, a visitor, a
// cap on the number of splits, the tolerance for nearly planar parts (cosine_of_maximum_angle),
// the moves that keep right angles under rounding (right_angle_points), and the removal of the
// split vertices the result does not need (remove_redundant_splits, with a visitor told of it).
//
//   refine_with_named_parameters [IN.off [CAD.off [OTHER.off]]]

#include <CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

// A visitor counting what the refinement does. Visitors are copied, so the counts live behind a
// shared pointer; only the callbacks of interest hide those of Default_refinement_visitor.
struct Counts
{
  std::size_t flips = 0, splits = 0, progress_calls = 0;
};
struct Counting_visitor : DM::Default_refinement_visitor
{
  std::shared_ptr<Counts> counts = std::make_shared<Counts>();

  template <class HalfedgeDescriptor>
  void on_flip(HalfedgeDescriptor) { ++counts->flips; }
  template <class VertexDescriptor>
  void on_split(VertexDescriptor, const DM::Split_vertex_origin<VertexDescriptor>&) { ++counts->splits; }
  void on_progress(std::size_t /*splits*/, std::size_t /*pending*/) { ++counts->progress_calls; }
};

int main(int argc, char** argv)
{
  const std::string path = argc > 1 ? argv[1] : DELAUNAY_MESH_DATA_DIR "/elephant.off";
  Mesh input;
  if(!CGAL::IO::read_polygon_mesh(path, input) || !CGAL::is_triangle_mesh(input)) {
    std::cerr << "cannot read a triangle mesh from " << path << "\n";
    return 1;
  }
  std::cout << path << ": " << num_vertices(input) << " vertices\n\n"
            << "rule      order   splits  flips  vertices  seconds\n";

  // 1. Both split rules in both orders. Package parameters take an optional pack to extend, and
  //    CGAL's own parameters (.visitor(), .geom_traits(), .vertex_point_map()) chain onto any pack.
  const std::pair<DM::Split_rule, const char*> rules[] = {{DM::Split_rule::GEOMETRY_AWARE, "geometry"},
                                                          {DM::Split_rule::DYER, "dyer"}};
  const std::pair<DM::Processing_order, const char*> orders[] = {{DM::Processing_order::STACK, "stack"},
                                                                 {DM::Processing_order::QUEUE, "queue"}};
  for(const auto& rule : rules) {
    for(const auto& order : orders) {
      Mesh mesh = input;
      Counting_visitor visitor;
      const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(
          mesh, DMP::processing_order(order.first, DMP::split_rule(rule.first))
                    .visitor(visitor)
                    .vertex_point_map(get(CGAL::vertex_point, mesh))
                    .geom_traits(DM::Delaunay_mesh_traits_3<K>()));
      std::printf("%-9s %-7s %6zu %6zu %9zu %8.3f\n", rule.second, order.second, s.splits, s.flips,
                  std::size_t(num_vertices(mesh)), s.seconds);
      // The visitor saw every operation the statistics count.
      if(visitor.counts->splits != s.splits || visitor.counts->flips != s.flips ||
         !DM::is_delaunay_mesh(mesh)) {
        std::cerr << "error: unexpected result\n";
        return 1;
      }
    }
  }

  // 2. A cap on the number of splits. When it is reached, Split_limit_exceeded is thrown, after the
  //    refinement has undone its splits and flips: the mesh is the input again (same vertices and
  //    points, same triangles; a Surface_mesh keeps the removed elements until collect_garbage()).
  Mesh mesh = input;
  const std::size_t cap = 3;
  try {
    const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(mesh, DMP::maximum_number_of_splits(cap));
    std::cout << "\nwith at most " << cap << " splits: done, " << s.splits << " were enough\n";
  } catch(const DM::Split_limit_exceeded& e) {
    std::cout << "\nwith at most " << e.limit() << " splits: " << e.what() << "\n"
              << "  the mesh is still valid (" << std::boolalpha << CGAL::is_valid_polygon_mesh(mesh)
              << "), has " << mesh.number_of_vertices() << " vertices (the input has "
              << input.number_of_vertices() << ") and " << DM::count_non_locally_delaunay_edges(mesh).total()
              << " NLD edges, as the input\n";
    if(mesh.number_of_vertices() != input.number_of_vertices())
      return 1;
    // Refining again (without a cap) does the whole job.
    DM::refine_to_delaunay_mesh(mesh);
    std::cout << "  refined again: " << mesh.number_of_vertices() << " vertices, Delaunay mesh: "
              << DM::is_delaunay_mesh(mesh) << "\n";
  }

  // 3. Where doubles cannot represent what is needed, Precision_limit_reached says why, where and
  //    with which sizes, and the mesh is given back as it came in. A triangle whose apex is 1e-10
  //    off its long side, in general position: the points that would make its long edge Delaunay
  //    lie within about 1e-20 of the foot of the apex, far below the spacing of doubles.
  Mesh cap_triangle;
  cap_triangle.add_face(cap_triangle.add_vertex(K::Point_3(0.1, 0.2, 0.3)), cap_triangle.add_vertex(K::Point_3(1.1, 0.7, 0.5)),
                        cap_triangle.add_vertex(K::Point_3(0.6, 0.45 + 1e-10, 0.4)));
  try {
    // the paper's rule: its split points run into the rounding of doubles here (the default
    // adaptive rule keeps splitting instead, up to the cap; without a cap, up to its safety net,
    // Work_limit_reached; with Epeck, the exact foot of the apex makes it Delaunay in one split)
    DM::refine_to_delaunay_mesh(cap_triangle, DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE).maximum_number_of_splits(10000));
    std::cout << "\nthe cap triangle: refined\n";
  } catch(const DM::Precision_limit_reached& e) {
    std::cout << "\nthe cap triangle: " << e.what() << "\n  the triangle is unchanged: "
              << cap_triangle.number_of_vertices() << " vertices\n";
  } catch(const DM::Split_limit_exceeded& e) {
    std::cout << "\nthe cap triangle: " << e.what() << "\n";
  }

  // 4. A flat part that is not exactly flat: a disk fanned from a boundary vertex into 400 thin
  //    triangles, tilted so that its coordinates are rounded. Exactly, nothing is flippable and the
  //    Delaunay mesh is huge; with faces within 0.01 degree counted as coplanar, flips suffice, and
  //    the output lies within largest_surface_deviation of the input.
  Mesh disk;
  {
    const double pi = 3.14159265358979323846, c = std::cos(0.3), s = std::sin(0.3);
    std::vector<Mesh::Vertex_index> rim;
    for(int i = 0; i < 402; ++i) {
      const double x = std::cos(2 * pi * i / 402), y = std::sin(2 * pi * i / 402);
      rim.push_back(disk.add_vertex(K::Point_3(x, c * y, s * y))); // the disk rotated about the x axis
    }
    for(int i = 1; i + 1 < 402; ++i)
      disk.add_face(rim[0], rim[std::size_t(i)], rim[std::size_t(i + 1)]);
  }
  const DM::Refinement_statistics flat =
      DM::refine_to_delaunay_mesh(disk, DMP::cosine_of_maximum_angle(std::cos(0.01 * 3.14159265358979323846 / 180.)));
  std::cout << "\nthe tilted fan of 400 triangles, faces within 0.01 degree coplanar: " << flat.splits << " splits, "
            << flat.flips << " flips; the output is within " << flat.largest_surface_deviation
            << " of the input (largest move of one flip: " << flat.largest_flip_deviation << ")\n";
  if(!DM::is_delaunay_mesh(disk))
    return 1;

  // 5. A visitor that accepts restarts. When the splits of the adaptive rule cascade (CAD meshes
  //    with long thin fans), its last resort undoes the run and tries other rules, keeping the
  //    smallest result. A visitor that declares on_restart() is told each time and sees every run;
  //    any other visitor (Counting_visitor above) sees one run, without that last resort. The
  //    default order of the adaptive rule, BEST_OF_PRIORITY_AND_STACK, also needs such a visitor:
  //    the priority run is undone and the stack run made, the smaller result kept.
  struct Restartable_visitor : Counting_visitor
  {
    std::shared_ptr<std::size_t> runs = std::make_shared<std::size_t>(1);
    void on_restart() // the operations reported so far were undone: the mesh is the input again
    {
      *counts = Counts();
      ++*runs;
    }
  };
  const std::string cad_path = argc > 2 ? argv[2] : DELAUNAY_MESH_DATA_DIR "/pinion.off";
  Mesh cad;
  if(CGAL::IO::read_polygon_mesh(cad_path, cad) && CGAL::is_triangle_mesh(cad)) {
    Mesh one_run = cad, priority_only = cad;
    Counting_visitor plain;
    const DM::Refinement_statistics s1 = DM::refine_to_delaunay_mesh(one_run, DMP::visitor(plain));
    Restartable_visitor restartable;
    const DM::Refinement_statistics s2 = DM::refine_to_delaunay_mesh(cad, DMP::visitor(restartable));
    Restartable_visitor priority_visitor;
    const DM::Refinement_statistics s3 = DM::refine_to_delaunay_mesh(
        priority_only, DMP::processing_order(DM::Processing_order::PRIORITY).visitor(priority_visitor));
    std::cout << "\n" << cad_path << ": " << s1.splits << " splits with a visitor that sees one run, " << s2.splits
              << " with one that accepts restarts (" << *restartable.runs << " runs), " << s3.splits
              << " with the priority order alone (" << *priority_visitor.runs << " runs)\n";
    if(s2.splits > s3.splits || !DM::is_delaunay_mesh(priority_only))
      return 1;
    // What the restartable visitor saw since its last on_restart() is the result.
    if(restartable.counts->splits != s2.splits || restartable.counts->flips != s2.flips || s2.splits > s1.splits ||
       !DM::is_delaunay_mesh(cad) || !DM::is_delaunay_mesh(one_run))
      return 1;
  }

  // 6. Right angles kept by a move off the edge. Rows of squashed triangles on a cylinder (circles
  //    of 12 points, every other one turned by half a step, 16 times closer than in an equilateral
  //    tessellation): both apexes of each chord see it at a right angle from the same foot, which a
  //    double point on the chord misses by a rounding error. By default the adaptive rule moves such
  //    split points off their chords by a few ulps (right_angle_splits counts them), and one split
  //    per chord is enough; right_angle_points(false) keeps every split point within the rounding
  //    of its edge, and the splits cascade.
  Mesh rows;
  {
    const double pi = 3.14159265358979323846, h = std::sqrt(3.) / 2. * (2. * pi / 12.) / 16.;
    std::vector<Mesh::Vertex_index> v;
    for(int j = 0; j <= 100; ++j)
      for(int i = 0; i < 12; ++i)
        v.push_back(rows.add_vertex(K::Point_3(std::cos(2. * pi * (i + 0.5 * (j % 2)) / 12.),
                                               std::sin(2. * pi * (i + 0.5 * (j % 2)) / 12.), h * j)));
    const auto at = [&v](int i, int j) { return v[std::size_t(12 * j + i % 12)]; };
    for(int j = 0; j < 100; ++j)
      for(int i = 0; i < 12; ++i) {
        const bool even = j % 2 == 0;
        rows.add_face(at(i, j), at(i + 1, j), even ? at(i, j + 1) : at(i + 1, j + 1));
        rows.add_face(even ? at(i + 1, j) : at(i, j), at(i + 1, j + 1), at(i, j + 1));
      }
  }
  Mesh rows_on_edges = rows;
  const DM::Refinement_statistics moved = DM::refine_to_delaunay_mesh(rows);
  const DM::Refinement_statistics on_edges =
      DM::refine_to_delaunay_mesh(rows_on_edges, DMP::right_angle_points(false));
  std::cout << "\nsquashed rows on a cylinder (" << num_vertices(rows_on_edges) - on_edges.splits << " vertices): "
            << moved.splits << " splits (" << moved.right_angle_splits << " moved off their edges by at most "
            << moved.largest_split_point_deviation << "), " << on_edges.splits
            << " with right_angle_points(false) (largest distance of a split point from its edge: "
            << on_edges.largest_split_point_deviation << ")\n";
  if(!DM::is_delaunay_mesh(rows) || !DM::is_delaunay_mesh(rows_on_edges) || on_edges.right_angle_splits != 0)
    return 1;

  // 7. Redundant splits. Once the mesh is Delaunay, the adaptive rule removes again every inserted
  //    vertex it does not need (an exact test; the surface does not change). A visitor is told of
  //    each removal by on_removal(); one without it (Counting_visitor) keeps every vertex it saw.
  //    remove_redundant_splits(false) keeps them all.
  struct Removal_visitor : Restartable_visitor
  {
    std::shared_ptr<std::size_t> removals = std::make_shared<std::size_t>(0);
    void on_removal(Mesh::Vertex_index) { ++*removals; } // called before the vertex goes
  };
  const std::string pig_path = argc > 3 ? argv[3] : DELAUNAY_MESH_DATA_DIR "/pig.off";
  Mesh all_kept, watched;
  if(CGAL::IO::read_polygon_mesh(pig_path, all_kept) && CGAL::is_triangle_mesh(all_kept)) {
    watched = all_kept;
    Mesh by_default = all_kept;
    const DM::Refinement_statistics d = DM::refine_to_delaunay_mesh(by_default);
    const DM::Refinement_statistics k = DM::refine_to_delaunay_mesh(all_kept, DMP::remove_redundant_splits(false));
    Removal_visitor removal_visitor;
    const DM::Refinement_statistics w = DM::refine_to_delaunay_mesh(watched, DMP::visitor(removal_visitor));
    std::cout << "\n" << pig_path << ": " << d.splits << " new vertices, " << d.removed_splits
              << " more made and removed again; " << k.splits << " with remove_redundant_splits(false)\n";
    // The same runs, with or without the removal; a Surface_mesh under the default visitor has no
    // removed elements left, one under a visitor with on_removal() keeps them until collect_garbage().
    if(d.splits + d.removed_splits != k.splits || w.removed_splits != d.removed_splits ||
       *removal_visitor.removals != w.removed_splits || by_default.has_garbage() ||
       watched.number_of_vertices() != by_default.number_of_vertices() || !DM::is_delaunay_mesh(by_default) ||
       !DM::is_delaunay_mesh(all_kept) || !DM::is_delaunay_mesh(watched))
      return 1;
  }
  return DM::is_delaunay_mesh(mesh) ? 0 : 1;
}
