// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Issue 10: near-degenerate and near-planar inputs, with and without the coplanarity tolerance
// (named parameter `cosine_of_maximum_angle`).
//
//   near_planar_benchmark [--out FILE.md] [--timeout SEC] [--angle DEG] [--seed N] [--no-fork]
//                         [--only NAME] [--rules adaptive,geometry] [--kernels epick,epeck]
//                         [--tolerance off|on|both] [--max-splits N]
//
// Inputs (test/near_planar_inputs.h): a cap and a needle triangle, a fan of 1,200 thin triangles,
// a cone of 1,500 thin triangles closed by a fan, a cylinder of 200 long quads with fanned caps, a
// zigzag double cone of 1,000 rim vertices, a flat strip of 1,000 thin triangles, libcgal-demo
// blade.off and cheese.off, and cylinder.off after 300 random edge flips; each unrotated and under
// a random rotation (seed --seed). Every refinement runs in a forked child with a time-out, on
// Surface_mesh<Epick> and Surface_mesh<Epeck> (exact split points), with the rules `adaptive` (the
// library's default) and `geometry` (the CLI's default, the paper's), without and with the option
// (--angle, default 0.01 degree). Reported: the outcome, splits, flips, time, the library's
// `largest_flip_deviation` and `largest_surface_deviation` (its bound on the output's distance
// from the input), and an independent measure of the output's distance from the input (an
// AABB tree of the input triangles in double, queried at 9 points of every output edge and the
// centroid of every output face, and where that distance exceeds 1e-9 of the coordinates, also the
// distance to the input edges, the smaller kept; at most 20,000 edges and 20,000 faces are sampled,
// evenly spread). The time-out covers the refinement and this measure; the time column is the
// refinement's.

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Real_timer.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark_support.h"
#include "near_planar_inputs.h"

namespace {

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace CH = dm_bench::child;
typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;

struct Result
{
  int status = CH::NOT_RUN;
  char message[400] = "";
  std::size_t splits = 0, flips = 0, vertices = 0;
  double seconds = 0., flip_deviation = 0., surface_deviation = 0., measured_deviation = 0.;
  bool delaunay = false;
};

template <class Mesh>
Mesh build(const near_planar::Triangles& t)
{
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor VD;
  typedef typename Mesh::Point Point;
  Mesh tm;
  std::vector<VD> vs;
  for(const auto& p : t.points)
    vs.push_back(tm.add_vertex(Point(p[0], p[1], p[2])));
  for(const auto& f : t.faces)
    if(CGAL::Euler::add_face(std::vector<VD>{vs[f[0]], vs[f[1]], vs[f[2]]}, tm) == Mesh::null_face())
      throw std::runtime_error("the generated input is not a manifold mesh");
  return tm;
}

/// At most this many edges and faces (each) are sampled by measured_deviation().
constexpr std::size_t maximum_sampled = 20000;

/// The largest distance from the output (9 points per edge, the centroid of each face) to the input.
template <class Mesh>
double measured_deviation(const Mesh& out, const near_planar::Triangles& in)
{
  typedef CGAL::Surface_mesh<Epick::Point_3> Input;
  typedef CGAL::AABB_face_graph_triangle_primitive<Input> Primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Epick, Primitive> > Tree;
  const Input input = build<Input>(in);
  Tree tree(faces(input).first, faces(input).second, input);
  tree.accelerate_distance_queries();
  // CGAL's point-triangle distance in double is unreliable on needles and caps (their normal is
  // tiny); on those the nearest point is on an edge, so the distance to the input edges, robust in
  // double, is taken too, and the smaller of the two kept.
  typedef std::vector<Epick::Segment_3>::const_iterator Segment_iterator;
  typedef CGAL::AABB_segment_primitive<Epick, Segment_iterator> Segment_primitive;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<Epick, Segment_primitive> > Segment_tree;
  std::vector<Epick::Segment_3> segments;
  for(const auto e : edges(input))
    segments.emplace_back(input.point(source(halfedge(e, input), input)), input.point(target(halfedge(e, input), input)));
  Segment_tree segment_tree(segments.begin(), segments.end());
  segment_tree.accelerate_distance_queries();
  auto point = [&out](typename Mesh::Vertex_index v) {
    const auto& p = out.point(v);
    return Epick::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  double worst = 0.;
  double scale = 0.;
  for(const auto& p : in.points)
    for(double x : p)
      scale = (std::max)(scale, std::abs(x));
  const double suspicious = 1e-18 * scale * scale; // (1e-9 scale)^2: worth a second opinion
  auto query = [&](const Epick::Point_3& x) {
    double d2 = tree.squared_distance(x);
    if(d2 > suspicious)
      d2 = (std::min)(d2, segment_tree.squared_distance(x));
    worst = (std::max)(worst, d2);
  };
  const std::size_t ne = out.number_of_edges(), nf = out.number_of_faces();
  // At most about 20,000 edges and 20,000 faces: on cheese.off (130,000 splits rotated) the full
  // measure took 10 s of CPU, more than its refinement, and cut its rows at the time-out.
  const std::size_t edge_stride = (std::max<std::size_t>)(1, ne / maximum_sampled),
                    face_stride = (std::max<std::size_t>)(1, nf / maximum_sampled);
  std::size_t i = 0;
  for(const auto e : edges(out)) {
    if(i++ % edge_stride)
      continue;
    const Epick::Point_3 a = point(source(halfedge(e, out), out)), b = point(target(halfedge(e, out), out));
    for(int k = 1; k < 10; ++k)
      query(a + (double(k) / 10.) * (b - a));
  }
  i = 0;
  for(const auto f : faces(out)) {
    if(i++ % face_stride)
      continue;
    const auto h = halfedge(f, out);
    query(CGAL::centroid(point(source(h, out)), point(target(h, out)), point(target(next(h, out), out))));
  }
  return std::sqrt(worst);
}

template <class Mesh>
Result refine(const near_planar::Triangles& input, DM::Split_rule rule, double cosine, std::size_t max_splits)
{
  Result r;
  try {
    Mesh tm = build<Mesh>(input);
    CGAL::Real_timer timer;
    timer.start();
    // a cap replaces the default work bound: only when asked for
    const DM::Refinement_statistics st =
        max_splits == std::size_t(-1)
            ? DM::refine_to_delaunay_mesh(tm, DMP::split_rule(rule).cosine_of_maximum_angle(cosine))
            : DM::refine_to_delaunay_mesh(
                  tm, DMP::split_rule(rule).cosine_of_maximum_angle(cosine).maximum_number_of_splits(max_splits));
    r.seconds = timer.time();
    r.splits = st.splits;
    r.flips = st.flips;
    r.flip_deviation = st.largest_flip_deviation;
    r.surface_deviation = st.largest_surface_deviation;
    r.vertices = tm.number_of_vertices();
    r.delaunay = DM::is_delaunay_mesh(tm);
    r.measured_deviation = measured_deviation(tm, input);
    r.status = r.delaunay ? CH::OK : CH::EXCEPTION;
    if(!r.delaunay)
      CH::set_message(r.message, "output not Delaunay");
  } catch(const DM::Precision_limit_reached& e) {
    r.status = CH::EXCEPTION;
    CH::set_message(r.message, std::string("Precision_limit_reached: ") + e.what());
  } catch(const DM::Work_limit_reached& e) {
    r.status = CH::EXCEPTION;
    CH::set_message(r.message, std::string("Work_limit_reached: ") + e.what());
  } catch(const std::exception& e) {
    r.status = CH::EXCEPTION;
    CH::set_message(r.message, e.what());
  }
  return r;
}

struct Input
{
  std::string name;
  near_planar::Triangles mesh;
};

std::string outcome(const Result& r)
{
  if(r.status == CH::OK)
    return "ok";
  if(r.status == CH::EXCEPTION && std::strncmp(r.message, "Precision_limit_reached", 23) == 0)
    return "Precision_limit_reached";
  if(r.status == CH::EXCEPTION && std::strncmp(r.message, "Work_limit_reached", 18) == 0)
    return "Work_limit_reached";
  return CH::status_word(r.status);
}

std::string deviation(double d) { return d == 0. ? "0" : dm_bench::fmt("%.1e", d); }

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  dm_bench::Command_line::Wording wording;
  wording.has_data = false; // generated inputs, and blade and cheese from DELAUNAY_MESH_DATA_DIR
  wording.measurement = "one refinement and its distance measure";
  wording.no_fork = "refine in this process (a crash ends the benchmark)";
  dm_bench::Command_line command("near_planar_benchmark", "", 60, wording);
  std::string only, tolerance_runs = "both", rules_list = "adaptive,geometry", kernels_list = "epick,epeck";
  double angle_degrees = 0.01;
  unsigned seed = 1;
  std::size_t max_splits = std::size_t(-1);
  command.own()("angle", po::value<double>(&angle_degrees)->value_name("DEG"),
                "the option's angle, cosine_of_maximum_angle = cos(DEG) (default 0.01)")(
      "seed", po::value<unsigned>(&seed)->value_name("N"), "the seed of the random rotations (default 1)")(
      "only", po::value<std::string>(&only)->value_name("NAME"), "only the inputs whose name contains NAME")(
      "rules", po::value<std::string>(&rules_list)->value_name("R1,R2"),
      "the split rules, comma-separated: adaptive or geometry (default adaptive,geometry)")(
      "kernels", po::value<std::string>(&kernels_list)->value_name("K1,K2"),
      "the kernels, comma-separated: epick, epeck (default epick,epeck)")(
      "tolerance", po::value<std::string>(&tolerance_runs)->value_name("off|on|both"),
      "run without the option, with it, or both (default both)")(
      "max-splits", po::value<std::size_t>(&max_splits)->value_name("N"),
      "maximum_number_of_splits (default: the library's work bound)");
  command.parse(argc, argv);
  const std::string &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork;
  auto split = [](const std::string& s) {
    std::vector<std::string> v;
    std::stringstream ss(s);
    std::string w;
    while(std::getline(ss, w, ','))
      v.push_back(w);
    return v;
  };
  const std::vector<std::string> rules = split(rules_list), kernels = split(kernels_list);
  const double cosine = std::cos(angle_degrees * near_planar::pi / 180.);

  std::vector<Input> inputs;
  auto add = [&](const std::string& name, const near_planar::Triangles& t, bool with_unrotated) {
    if(with_unrotated)
      inputs.push_back({name, t});
    inputs.push_back({name + ", rotated", near_planar::rotated(t, seed)});
  };
  add("cap (1 triangle, apex 1e-10 off its long side)", near_planar::cap(), false);
  add("needle (1 triangle, 1e6 x 1e-9)", near_planar::needle(), true);
  add("butterfly: a cap below the rounding next to a triangle", near_planar::sub_ulp_cap_butterfly(seed), true);
  add("fan of 1,200 thin triangles", near_planar::fan(1200), true);
  add("cone of 1,500 thin triangles + fan", near_planar::cone(1500), true);
  add("cylinder of 200 quads (h 50), fanned caps", near_planar::cylinder(200), true);
  add("zigzag double cone (1,000 rim vertices)", near_planar::zigzag_cone(1000), true);
  add("flat strip of 1,000 thin triangles", near_planar::strip(1000), true);
  for(const std::string file : {"blade.off", "cheese.off", "cylinder.off"}) {
    near_planar::Triangles t;
    if(!near_planar::read_off_triangles(std::string(DELAUNAY_MESH_DATA_DIR) + "/" + file, t)) {
      std::cerr << "cannot read " << file << " from " << DELAUNAY_MESH_DATA_DIR << "\n";
      continue;
    }
    if(file == "cylinder.off")
      add("cylinder.off + 300 random flips", near_planar::randomly_flipped(t, 300, seed), true);
    else
      add(file, t, true);
  }

  const std::string load_before = dm_bench::load_average();
  CGAL::Real_timer wall;
  wall.start();
  std::ostringstream table;
  table << "| input | kernel | rule | tolerance | outcome | splits | flips | time (s) | largest flip deviation | "
           "largest surface deviation (bound) | measured deviation |\n|---|---|---|---|---|---:|---:|---:|---:|---:|---:|\n";
  std::vector<std::string> notes;
  for(const Input& in : inputs) {
    if(!only.empty() && in.name.find(only) == std::string::npos)
      continue;
    for(const std::string& kernel : kernels)
      for(const std::string& rule_name : rules)
        for(const bool tolerance : {false, true}) {
          if((tolerance && tolerance_runs == "off") || (!tolerance && tolerance_runs == "on"))
            continue;
          const DM::Split_rule rule = rule_name == "geometry" ? DM::Split_rule::GEOMETRY_AWARE : DM::Split_rule::ADAPTIVE;
          const double c = tolerance ? cosine : -1.;
          const Result r = CH::run<Result>(
              [&]() {
                return kernel == "epeck" ? refine<CGAL::Surface_mesh<Epeck::Point_3> >(in.mesh, rule, c, max_splits)
                                         : refine<CGAL::Surface_mesh<Epick::Point_3> >(in.mesh, rule, c, max_splits);
              },
              use_fork, timeout);
          std::ostringstream row;
          row << "| " << in.name << " | " << kernel << " | " << rule_name << " | "
              << (tolerance ? dm_bench::fmt("%g deg", angle_degrees) : std::string("off")) << " | " << outcome(r) << " | ";
          if(r.status == CH::OK)
            row << r.splits << " | " << r.flips << " | " << dm_bench::fmt("%.2f", r.seconds) << " | "
                << deviation(r.flip_deviation) << " | " << deviation(r.surface_deviation) << " | "
                << deviation(r.measured_deviation) << " |";
          else
            row << "- | - | - | - | - | - |";
          table << row.str() << "\n";
          std::cout << row.str() << std::endl;
          if(r.status != CH::OK) {
            notes.push_back(in.name + ", " + kernel + ", " + rule_name + (tolerance ? ", tolerance" : "") + ": " +
                            r.message);
            std::cout << "    " << r.message << std::endl;
          }
        }
  }
  const double wall_seconds = wall.time();

  std::ostringstream report;
  report << "## Near-degenerate and near-planar inputs (issue 10)\n\n";
  char date[64];
  const std::time_t now = std::time(nullptr);
  std::strftime(date, sizeof(date), "%Y-%m-%d %H:%M UTC", std::gmtime(&now));
  dm_bench::report::write_run_header(report,
                                     "cmake --build build --target near_planar_benchmark\nbuild/bin/" + command_line,
                                     date, load_before, dm_bench::load_average(),
                                     DELAUNAY_MESH_BENCHMARK_BUILD_TYPE, DELAUNAY_MESH_BENCHMARK_REVISION,
                                     CGAL_VERSION_STR, command_line, wall_seconds);
  report << table.str() << "\n";
  if(!notes.empty()) {
    report << "Messages of the runs that did not finish with a Delaunay mesh:\n\n";
    for(const std::string& n : notes)
      report << "- " << n << "\n";
    report << "\n";
  }
  if(!out_path.empty()) {
    std::ofstream f(out_path);
    f << report.str();
  }
  return 0;
}
