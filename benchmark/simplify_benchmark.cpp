// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Benchmark of simplify_delaunay_mesh() against CGAL's Garland-Heckbert edge collapse.
//
//   simplify_benchmark [--data DIR] [--out FILE.md] [--png FILE.png] [--plot-data FILE.dat]
//                      [--repeat N] [--orders K] [--timeout SEC] [--no-fork] [mesh names...]
//
// For every mesh (read once into a Surface_mesh<Epick>):
//   - D = refine_to_delaunay_mesh(input), the Delaunay mesh every method below starts from;
//   - at the targets 50 %, 10 %, 2 % of the INPUT's vertex count and 500 vertices:
//     (a) ours: simplify_delaunay_mesh(copy of D, target_number_of_vertices(target));
//     (b) CGAL Surface_mesh_simplification::edge_collapse with GarlandHeckbert_plane_policies and a
//         Count_stop_predicate, on a copy of D, to the same vertex count (the edge threshold is
//         derived from the vertex count with Euler's formula; the meshes are closed);
//     (c) the naive route: the same GH collapse on the original input, then
//         refine_to_delaunay_mesh(), which adds vertices back (the overshoot over the target);
//     (d) the tuned naive route: (c) with the GH target N' searched until the refined mesh has at
//         most `target` vertices and at least 99 % of it (run_tuned_naive());
//   - for the error curve: one levels() pass of ours over 8 vertex counts and 8 separate GH runs
//     on copies of D to the same counts;
//   - with --orders K: simplify_to_delaunay_mesh() also from K - 1 copies of the input with their
//     faces in other orders (reordered_copy()), to show how much a result owes to the order.
// Every time is the median of --repeat runs, each on a fresh copy, timing only the simplification
// call (GH: building the policies and the collapse; naive: GH on the input plus the refinement).
// Every output is measured against the ORIGINAL input: symmetric Hausdorff distance and mean
// distance, both relative to the input's bounding-box diagonal, on the same sampling density for
// every mesh; and its NLD edges and its folded edges (dihedral angle below 30 degrees, the
// package's Is_folded_3, exact) are counted.
//
// The work of one mesh runs in a forked child process, so a crash or a time-out is reported in
// the tables instead of ending the benchmark. The program prints a markdown report and writes it to
// --out; with --png it writes the curve data (--plot-data) and a gnuplot script and runs gnuplot.

#include <CGAL/Random.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplification_visitor.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_to_delaunay_mesh.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/distance.h>
#include <CGAL/Polygon_mesh_processing/measure.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Count_stop_predicate.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/spatial_sort.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchmark_support.h"

namespace {

using namespace dm_bench;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef Epick::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;
namespace SMS = CGAL::Surface_mesh_simplification;

const char* const reproduce_command =
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
    "cmake --build build -j2 --target simplify_benchmark && "
    "./build/bin/simplify_benchmark --out build/simplify.md --png benchmark/fig/simplify_error.png";

const char* const default_meshes[] = {"armadillo", "camel", "man", "fandisk", "bunny00"};

const double target_time_ratio = 1.5;      // ours' time ≤ 1.5× GH's
const double target_hausdorff_ratio = 1.3; // ours' Hausdorff ≤ 1.3× GH's, where ours reached the count

// The sampling of every distance evaluation: this many points per area of the input (on the faces,
// uniformly at random with a fixed seed, plus the vertices), the same density for every mesh
// compared with that input.
const double samples_per_input_area = 20000.;

enum { NUM_TARGETS = 4, NUM_LEVELS = 8, MAX_ORDERS = 5 };
const char* const target_names[NUM_TARGETS] = {"50 %", "10 %", "2 %", "500"};

// The forked child per mesh, its Status, set_message() and status_word(): benchmark_support.h.
using namespace dm_bench::child;

// Plain data, so that a child process can send it through a pipe.
struct Method_result
{
  int status = NOT_RUN;
  char message[160] = {0};
  double median_seconds = 0., min_seconds = 0., max_seconds = 0.;
  std::size_t vertices = 0;    // vertices of the output (after collect_garbage)
  double hausdorff = -1.;      // symmetric, relative to the input's bbox diagonal
  double mean_distance = -1.;  // mean of the two one-sided mean distances, relative
  std::size_t nld = 0;         // count_non_locally_delaunay_edges(output).total()
  std::size_t folds = 0;       // count_folded_edges(output)
  bool deterministic = true;   // the same output vertex count in every run
  // ours only
  int stop = 0;
  std::size_t type_I = 0, type_II = 0, relocations = 0;
  double final_error = 0.;
  // naive only: the GH output before the refinement
  std::size_t gh_vertices = 0;
  double gh_seconds = 0.;
  // tuned naive only: the GH target N' it settled on, the GH + refinement runs it took, the time of
  // all of them (the search) and whether the result is within 1 % of the target
  std::size_t n_prime = 0;
  int runs = 0;
  double search_seconds = 0.;
  bool within = false;
  // simplify_to_delaunay_mesh() only: the vertices its collapse removed and its refinement added
  std::size_t collapsed = 0, splits = 0;

  bool ok() const { return status == OK; }
};

struct Curve_point
{
  std::size_t vertices = 0;
  double hausdorff = -1., mean_distance = -1.;
  std::size_t nld = 0, folds = 0;
  std::size_t type_I = 0, type_II = 0; // ours: removals of each type since the previous level (Figure 12b)
};

struct Mesh_result
{
  int status = NOT_RUN;
  char message[240] = {0};
  std::size_t input_vertices = 0, input_edges = 0, input_faces = 0, input_border_edges = 0;
  double diagonal = 0.;
  std::size_t samples_on_input = 0;
  std::size_t D_vertices = 0, D_nld = 0, D_folds = 0;
  double D_seconds = 0., D_hausdorff = -1.;
  std::size_t targets[NUM_TARGETS] = {0};
  Method_result ours[NUM_TARGETS], gh[NUM_TARGETS], naive[NUM_TARGETS];
  Method_result tuned[NUM_TARGETS]; // the tuned naive route
  Method_result ours_opt[NUM_TARGETS]; // ours with Placement::OPTIMAL
  Method_result gh_endpoint[NUM_TARGETS]; // GH onto the better end point (once: distances only)
  Method_result to_dm_D[NUM_TARGETS], to_dm_input[NUM_TARGETS]; // simplify_to_delaunay_mesh() from D, from the input
  // --orders K: simplify_to_delaunay_mesh() from the input on K - 1 other element orders of it
  int orders = 1;
  Method_result to_dm_orders[NUM_TARGETS][MAX_ORDERS - 1];
  // error curves
  std::size_t level_counts[NUM_LEVELS] = {0};
  Curve_point ours_curve[NUM_LEVELS], gh_curve[NUM_LEVELS];
  int ours_levels_reached = 0;
  double levels_seconds = 0.;
  int levels_stop = 0;
  std::size_t levels_final_vertices = 0, levels_type_I = 0, levels_type_II = 0;
  double evaluation_seconds = 0.; // total time spent in the distance evaluations
  int evaluations = 0;

  bool ok() const { return status == OK; }
};



void set_times(Method_result& r, const std::vector<double>& times)
{
  if(times.empty())
    return;
  r.median_seconds = median(times);
  r.min_seconds = *std::min_element(times.begin(), times.end());
  r.max_seconds = *std::max_element(times.begin(), times.end());
}

// ------------------------------------------------------------------------------------------------
// Distances to the original input

typedef CGAL::AABB_face_graph_triangle_primitive<Mesh> Primitive;
typedef CGAL::AABB_traits<Epick, Primitive> Tree_traits;
typedef CGAL::AABB_tree<Tree_traits> Tree;

std::vector<Point> sample(const Mesh& m, double density)
{
  std::vector<Point> points;
  // CGAL 5.5.1's random sampler draws the face from the seeded generator, but the point inside
  // the face from CGAL::get_default_random() (seeded from the clock; Generic_random_point_generator
  // constructs Random_points_in_triangle_3 without its generator): seeded here too, or the
  // distances of the same meshes differ from run to run (by several per cent; benchmark/RESULTS.md)
  CGAL::get_default_random() = CGAL::Random(1);
  PMP::sample_triangle_mesh(m, std::back_inserter(points),
                            CGAL::parameters::number_of_points_per_area_unit(density)
                                .do_sample_vertices(true)
                                .do_sample_edges(false)
                                .do_sample_faces(true)
                                .random_seed(1));
  CGAL::spatial_sort(points.begin(), points.end());
  return points;
}

// max and sum of the distances of `points` (spatially sorted) to the mesh of `tree`
void distances(const std::vector<Point>& points, const Tree& tree, double& max_d, double& sum_d)
{
  max_d = 0.;
  sum_d = 0.;
  if(points.empty())
    return;
  Point hint = tree.closest_point(points.front());
  for(const Point& p : points) {
    hint = tree.closest_point(p, hint);
    const double d = std::sqrt(CGAL::to_double(CGAL::squared_distance(p, hint)));
    max_d = (std::max)(max_d, d);
    sum_d += d;
  }
}

// The input, sampled once, with its AABB tree.
struct Reference
{
  const Mesh* input = nullptr;
  double diagonal = 1., density = 1.;
  std::vector<Point> samples;
  Tree tree;
  double* evaluation_seconds = nullptr;
  int* evaluations = nullptr;

  void init(const Mesh& m)
  {
    input = &m;
    const CGAL::Bbox_3 b = PMP::bbox(m);
    diagonal = std::sqrt(CGAL::square(b.xmax() - b.xmin()) + CGAL::square(b.ymax() - b.ymin()) +
                         CGAL::square(b.zmax() - b.zmin()));
    density = samples_per_input_area / CGAL::to_double(PMP::area(m));
    samples = sample(m, density);
    tree.insert(faces(m).first, faces(m).second, m);
    tree.accelerate_distance_queries();
  }

  // symmetric Hausdorff distance and mean distance between `m` (no removed elements) and the input,
  // both relative to the input's bounding-box diagonal
  void evaluate(const Mesh& m, double& hausdorff, double& mean) const
  {
    const double start = now_seconds();
    Tree mtree(faces(m).first, faces(m).second, m);
    mtree.accelerate_distance_queries();
    double max1 = 0., sum1 = 0., max2 = 0., sum2 = 0.;
    distances(samples, mtree, max1, sum1);
    const std::vector<Point> msamples = sample(m, density);
    distances(msamples, tree, max2, sum2);
    hausdorff = (std::max)(max1, max2) / diagonal;
    mean = 0.5 * (sum1 / double(samples.size()) + sum2 / double((std::max)(std::size_t(1), msamples.size()))) /
           diagonal;
    if(evaluation_seconds)
      *evaluation_seconds += now_seconds() - start;
    if(evaluations)
      ++*evaluations;
  }
};

// ------------------------------------------------------------------------------------------------
// The methods

Mesh copy_of(const Mesh& m)
{
  Mesh c;
  CGAL::copy_face_graph(m, c);
  return c;
}

// A placement for CGAL's edge collapse that keeps one of the two end points, the one of lesser
// cost: GH restricted to half-edge collapses onto existing vertices, as ours is, but free of the
// Delaunay constraint. It separates the two costs of ours against GH: no new positions, and the
// Delaunay condition.
template <class Cost>
struct Endpoint_placement
{
  Cost cost;
  template <class Profile>
  boost::optional<typename Profile::Point> operator()(const Profile& profile) const
  {
    typedef boost::optional<typename Profile::Point> Placement;
    const auto c0 = cost(profile, Placement(profile.p0()));
    const auto c1 = cost(profile, Placement(profile.p1()));
    if(!c0 && !c1)
      return boost::none;
    if(!c1 || (c0 && *c0 <= *c1))
      return profile.p0();
    return profile.p1();
  }
};

// GH edge collapse of `m` to `target` vertices (Count_stop_predicate on the edge count that a closed
// mesh has at that vertex count: each interior collapse removes one vertex and three edges), with
// GH's optimal placement, or (`endpoint`) onto the better end point of each edge.
void gh_collapse(Mesh& m, std::size_t target, bool endpoint = false)
{
  typedef SMS::GarlandHeckbert_plane_policies<Mesh, Epick> GH;
  const std::size_t v = m.number_of_vertices(), e = m.number_of_edges();
  const std::size_t removed = v > target ? v - target : 0;
  const std::size_t edge_target = e > 3 * removed ? e - 3 * removed : 0;
  GH gh(m);
  SMS::Count_stop_predicate<Mesh> stop(edge_target + 1); // stops as soon as #edges <= edge_target
  if(endpoint)
    SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(gh.get_cost())
                                    .get_placement(Endpoint_placement<typename GH::Get_cost>{gh.get_cost()}));
  else
    SMS::edge_collapse(m, stop, CGAL::parameters::get_cost(gh.get_cost()).get_placement(gh.get_placement()));
}

// Interior edges whose two triangles make a dihedral angle below 30 degrees (normals more than 150
// degrees apart): the folded edges, by the exact predicate simplify_delaunay_mesh() uses.
std::size_t count_folded_edges(const Mesh& m)
{
  const auto is_folded = DM::Delaunay_mesh_traits_3<Epick>().is_folded_3_object();
  std::size_t n = 0;
  for(const auto e : edges(m)) {
    const auto h = halfedge(e, m), o = opposite(h, m);
    if(is_border(h, m) || is_border(o, m))
      continue;
    if(is_folded(m.point(source(h, m)), m.point(target(h, m)), m.point(target(next(h, m), m)),
                 m.point(target(next(o, m), m))))
      ++n;
  }
  return n;
}

// A method's results against the targets, over the pairs: its Hausdorff error against GH on
// D and against the tuned naive route, its time against GH's.
struct Target_tally
{
  std::vector<double> h_gh, h_tuned, t_gh;
  std::vector<std::string> tuned_missed, time_missed;
  int n = 0, tuned_met = 0, time_met = 0;

  void add(const std::string& where, const Method_result& a, const Method_result& gh, const Method_result& tuned,
           double time_target)
  {
    ++n;
    h_gh.push_back(safe_ratio(a.hausdorff, gh.hausdorff));
    const double ht = safe_ratio(a.hausdorff, tuned.hausdorff);
    h_tuned.push_back(ht);
    if(ht <= 1.)
      ++tuned_met;
    else
      tuned_missed.push_back(where + " " + ratio(ht) + "×");
    const double tr = safe_ratio(a.median_seconds, gh.median_seconds);
    t_gh.push_back(tr);
    if(tr <= time_target)
      ++time_met;
    else
      time_missed.push_back(where + " " + ratio(tr) + "×");
  }
  static double median_of(const std::vector<double>& v)
  {
    return v.empty() ? std::numeric_limits<double>::quiet_NaN() : median(v);
  }
};

void finish(Method_result& r, Mesh& out, const Reference& ref)
{
  out.collect_garbage();
  r.vertices = out.number_of_vertices();
  r.nld = DM::count_non_locally_delaunay_edges(out).total();
  r.folds = count_folded_edges(out);
  ref.evaluate(out, r.hausdorff, r.mean_distance);
}

// `repeat` runs of `simplify(m)` (returning its Simplification_statistics), each on a fresh copy of
// `start_mesh`; the statistics of the first run, the last output measured.
template <class Simplify>
Method_result run_simplification(const Mesh& start_mesh, int repeat, const Reference& ref, const Simplify& simplify)
{
  Method_result r;
  std::vector<double> times;
  try {
    Mesh last;
    for(int i = 0; i < repeat; ++i) {
      Mesh m = copy_of(start_mesh);
      const double start = now_seconds();
      const DM::Simplification_statistics s = simplify(m);
      times.push_back(now_seconds() - start);
      if(i == 0) {
        r.stop = static_cast<int>(s.stop);
        r.type_I = s.type_I_removals;
        r.type_II = s.type_II_removals;
        r.final_error = s.final_error;
        r.vertices = s.output_vertices;
        r.relocations = s.relocations;
        r.collapsed = s.collapsed_vertices;
        r.splits = s.refinement_splits;
      } else if(s.output_vertices != r.vertices || s.type_I_removals != r.type_I ||
                s.type_II_removals != r.type_II || s.collapsed_vertices != r.collapsed) {
        r.deterministic = false;
      }
      if(i + 1 == repeat)
        last = std::move(m);
    }
    finish(r, last, ref);
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  set_times(r, times);
  return r;
}

Method_result run_ours(const Mesh& D, std::size_t target, int repeat, const Reference& ref,
                       DM::Placement placement = DM::Placement::HALF_EDGE)
{
  return run_simplification(D, repeat, ref, [&](Mesh& m) {
    return DM::simplify_delaunay_mesh(m, DMP::target_number_of_vertices(target).placement(placement));
  });
}

Method_result run_gh(const Mesh& start_mesh, std::size_t target, int repeat, const Reference& ref,
                     bool endpoint = false)
{
  Method_result r;
  std::vector<double> times;
  try {
    Mesh last;
    for(int i = 0; i < repeat; ++i) {
      Mesh m = copy_of(start_mesh);
      const double start = now_seconds();
      gh_collapse(m, target, endpoint);
      times.push_back(now_seconds() - start);
      if(i == 0)
        r.vertices = m.number_of_vertices();
      else if(m.number_of_vertices() != r.vertices)
        r.deterministic = false;
      if(i + 1 == repeat)
        last = std::move(m);
    }
    finish(r, last, ref);
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  set_times(r, times);
  return r;
}

Method_result run_naive(const Mesh& input, std::size_t target, int repeat, const Reference& ref)
{
  Method_result r;
  std::vector<double> times, gh_times;
  try {
    Mesh last;
    for(int i = 0; i < repeat; ++i) {
      Mesh m = copy_of(input);
      const double start = now_seconds();
      gh_collapse(m, target);
      const double middle = now_seconds();
      m.collect_garbage(); // part of the route: the refinement gets a compact mesh
      DM::refine_to_delaunay_mesh(m);
      times.push_back(now_seconds() - start);
      gh_times.push_back(middle - start);
      if(i == 0)
        r.vertices = m.number_of_vertices();
      else if(m.number_of_vertices() != r.vertices)
        r.deterministic = false;
      if(i + 1 == repeat)
        last = std::move(m);
    }
    {
      Mesh g = copy_of(input);
      gh_collapse(g, target);
      r.gh_vertices = g.number_of_vertices();
    }
    finish(r, last, ref);
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  set_times(r, times);
  r.gh_seconds = median(gh_times);
  return r;
}

// The tuned naive route: GH on the input to N', then refine_to_delaunay_mesh(), with N' searched until
// the refined mesh has at most `target` vertices and at least 99 % of it. The refined size f(N') grows
// with N' but not strictly (nor always monotonically), so the search keeps a bracket lo < hi with
// f(lo) <= target < f(hi), guesses by interpolation (N' * target / f(N') from the last run, falling
// back to the middle of the bracket), and ends at the first N' within the 1 % band, or when the
// bracket closes (then the best N' met, the largest f <= target, is the result: `within` false).
// Every run is timed (GH + collect_garbage + refinement, on a fresh copy; the copy is not timed):
// their sum is `search_seconds`; the final N' is then re-run `repeat` times for `median_seconds`.
// simplify_to_delaunay_mesh(copy of start_mesh, target): collapse, refinement, Delaunay removals.
Method_result run_to_dm(const Mesh& start_mesh, std::size_t target, int repeat, const Reference& ref)
{
  return run_simplification(start_mesh, repeat, ref, [&](Mesh& m) {
    return DM::simplify_to_delaunay_mesh(m, DMP::target_number_of_vertices(target));
  });
}

// The same surface with its faces in another order, each face starting at another of its vertices
// (the vertices keep their order): the refinement and the removals depend on the order of the
// elements, so this measures how much a result owes to it. `seed` 0 gives the order of `m`.
Mesh reordered_copy(const Mesh& m, unsigned seed)
{
  if(seed == 0)
    return copy_of(m);
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  for(const auto v : vertices(m))
    points.push_back(m.point(v));
  for(const auto f : faces(m)) {
    std::array<std::size_t, 3> t;
    int i = 0;
    for(const auto v : CGAL::vertices_around_face(halfedge(f, m), m))
      t[i++] = std::size_t(v);
    triangles.push_back(t);
  }
  std::mt19937 random(seed);
  std::shuffle(triangles.begin(), triangles.end(), random);
  for(auto& t : triangles)
    std::rotate(t.begin(), t.begin() + random() % 3, t.end());
  Mesh out;
  PMP::polygon_soup_to_polygon_mesh(points, triangles, out); // the faces in this order
  if(out.number_of_faces() != m.number_of_faces() || !CGAL::is_valid_polygon_mesh(out))
    throw std::runtime_error("the faces of the input in another order do not make the same mesh");
  return out;
}

Method_result run_tuned_naive(const Mesh& input, std::size_t target, int repeat, const Reference& ref)
{
  Method_result r;
  try {
    const auto route = [&](std::size_t n_prime, double& seconds) {
      Mesh m = copy_of(input);
      const double start = now_seconds();
      gh_collapse(m, n_prime);
      m.collect_garbage();
      DM::refine_to_delaunay_mesh(m);
      seconds = now_seconds() - start;
      return m;
    };
    const std::size_t low_band = (target * 99 + 99) / 100; // ceil(0.99 target)
    std::size_t lo = 4, hi = input.number_of_vertices() + 1; // f(lo) <= target assumed, f(hi) > target
    std::size_t best = 0, best_f = 0, guess = target;
    Mesh best_mesh;
    for(int runs = 0; runs < 60 && hi > lo + 1; ++runs) {
      guess = (std::max)(lo + 1, (std::min)(hi - 1, guess));
      double seconds = 0.;
      Mesh m = route(guess, seconds);
      r.search_seconds += seconds;
      ++r.runs;
      const std::size_t f = m.number_of_vertices();
      if(f <= target) {
        lo = guess;
        if(f > best_f || best == 0) {
          best = guess;
          best_f = f;
          best_mesh = std::move(m);
        }
        if(f >= low_band)
          break;
      } else {
        hi = guess;
      }
      // interpolate from this run; bisect when that leaves the bracket
      std::size_t next = static_cast<std::size_t>(double(guess) * double(target) / double((std::max)(f, std::size_t(1))));
      if(next <= lo || next >= hi)
        next = lo + (hi - lo) / 2;
      guess = next;
    }
    // f jumps (a GH result that needs many more splits): when the bracket closed outside the band,
    // try up to 16 more N' on either side of it before settling for the best one met.
    if(best_f < low_band) {
      const std::size_t closed_lo = lo, closed_hi = hi;
      for(std::size_t d = 1; d <= 8; ++d) {
        bool found = false;
        for(const std::size_t n_prime : {closed_hi + d, closed_lo > 4 + d ? closed_lo - d : std::size_t(0)}) {
          if(n_prime == 0 || n_prime > input.number_of_vertices())
            continue;
          double seconds = 0.;
          Mesh m = route(n_prime, seconds);
          r.search_seconds += seconds;
          ++r.runs;
          const std::size_t f = m.number_of_vertices();
          if(f <= target && f > best_f) {
            best = n_prime;
            best_f = f;
            best_mesh = std::move(m);
          }
          if(best_f >= low_band) {
            found = true;
            break;
          }
        }
        if(found)
          break;
      }
    }
    if(best == 0) { // even N' = lo + 1 overshot: the result is the smallest tried
      double seconds = 0.;
      best = lo;
      best_mesh = route(best, seconds);
      r.search_seconds += seconds;
      ++r.runs;
    }
    r.n_prime = best;
    r.within = best_mesh.number_of_vertices() <= target && best_mesh.number_of_vertices() >= low_band;
    std::vector<double> times;
    for(int i = 0; i < repeat; ++i) {
      double seconds = 0.;
      const Mesh m = route(best, seconds);
      times.push_back(seconds);
      if(m.number_of_vertices() != best_mesh.number_of_vertices())
        r.deterministic = false;
    }
    set_times(r, times);
    finish(r, best_mesh, ref);
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  return r;
}

// Copies every level it sees, and counts the removals of each type between levels.
struct Level_collector : public DM::Default_simplification_visitor
{
  std::vector<Mesh>* meshes;
  std::vector<std::array<std::size_t, 2> >* types; // per level: type I, type II since the previous one
  std::array<std::size_t, 2>* running;
  Level_collector(std::vector<Mesh>& m, std::vector<std::array<std::size_t, 2> >& t, std::array<std::size_t, 2>& r)
    : meshes(&m), types(&t), running(&r)
  {}
  void on_removal(const DM::Removal& removal) { ++(*running)[removal.type == DM::Removal_type::TYPE_I ? 0 : 1]; }
  template <class TM>
  void on_level(std::size_t, const TM& tm)
  {
    meshes->emplace_back();
    CGAL::copy_face_graph(tm, meshes->back());
    types->push_back(*running);
    *running = {{0, 0}};
  }
};

Mesh_result run_mesh(const Mesh& input, int repeat, int orders)
{
  Mesh_result r;
  r.orders = orders;
  try {
    Reference ref;
    ref.evaluation_seconds = &r.evaluation_seconds;
    ref.evaluations = &r.evaluations;
    ref.init(input);
    r.diagonal = ref.diagonal;
    r.samples_on_input = ref.samples.size();
    r.input_vertices = input.number_of_vertices();
    r.input_edges = input.number_of_edges();
    r.input_faces = input.number_of_faces();
    for(const auto e : edges(input))
      if(is_border(e, input))
        ++r.input_border_edges;

    Mesh D = copy_of(input);
    const double start = now_seconds();
    DM::refine_to_delaunay_mesh(D);
    r.D_seconds = now_seconds() - start;
    D.collect_garbage();
    r.D_vertices = D.number_of_vertices();
    r.D_nld = DM::count_non_locally_delaunay_edges(D).total();
    r.D_folds = count_folded_edges(D);
    double mean = 0.;
    ref.evaluate(D, r.D_hausdorff, mean);

    const std::size_t n = r.input_vertices;
    r.targets[0] = (n * 50 + 50) / 100;
    r.targets[1] = (n * 10 + 50) / 100;
    r.targets[2] = (n * 2 + 50) / 100;
    r.targets[3] = 500;
    for(int t = 0; t < NUM_TARGETS; ++t) {
      std::cerr << " [" << target_names[t] << " = " << r.targets[t] << ":" << std::flush;
      r.ours[t] = run_ours(D, r.targets[t], repeat, ref);
      std::cerr << " ours " << r.ours[t].vertices << " V" << std::flush;
      r.ours_opt[t] = run_ours(D, r.targets[t], repeat, ref, DM::Placement::OPTIMAL);
      std::cerr << ", ours optimal " << r.ours_opt[t].vertices << " V" << std::flush;
      r.gh[t] = run_gh(D, r.targets[t], repeat, ref);
      std::cerr << ", GH " << r.gh[t].vertices << " V" << std::flush;
      r.gh_endpoint[t] = run_gh(D, r.targets[t], 1, ref, true);
      r.naive[t] = run_naive(input, r.targets[t], repeat, ref);
      std::cerr << ", naive " << r.naive[t].vertices << " V" << std::flush;
      r.tuned[t] = run_tuned_naive(input, r.targets[t], repeat, ref);
      std::cerr << ", tuned naive " << r.tuned[t].vertices << " V (N' " << r.tuned[t].n_prime << ", "
                << r.tuned[t].runs << " runs)" << std::flush;
      r.to_dm_D[t] = run_to_dm(D, r.targets[t], repeat, ref);
      r.to_dm_input[t] = run_to_dm(input, r.targets[t], repeat, ref);
      std::cerr << ", simplify_to_delaunay_mesh " << r.to_dm_D[t].vertices << " / " << r.to_dm_input[t].vertices
                << " V" << std::flush;
      for(int k = 1; k < orders; ++k) {
        Method_result& a = r.to_dm_orders[t][k - 1];
        try {
          a = run_to_dm(reordered_copy(input, unsigned(k)), r.targets[t], 1, ref);
        } catch(const std::exception& e) {
          a.status = EXCEPTION;
          set_message(a.message, e.what());
        }
      }
      std::cerr << "]" << std::flush;
    }

    // The curves: 8 vertex counts, geometric from 50 % of the input down to 250 vertices.
    const double hi = 0.5 * double(n), lo = (std::min)(250., 0.5 * hi);
    for(int i = 0; i < NUM_LEVELS; ++i)
      r.level_counts[i] =
          static_cast<std::size_t>(std::llround(hi * std::pow(lo / hi, double(i) / double(NUM_LEVELS - 1))));
    {
      std::vector<Mesh> level_meshes;
      std::vector<std::array<std::size_t, 2> > level_types;
      std::array<std::size_t, 2> running{{0, 0}};
      Mesh m = copy_of(D);
      const std::vector<std::size_t> counts(r.level_counts, r.level_counts + NUM_LEVELS);
      const double s0 = now_seconds();
      const DM::Simplification_statistics s =
          DM::simplify_delaunay_mesh(m, DMP::levels(counts).visitor(Level_collector(level_meshes, level_types, running)));
      r.levels_seconds = now_seconds() - s0; // includes the copies of the levels
      r.levels_stop = static_cast<int>(s.stop);
      r.levels_final_vertices = s.output_vertices;
      r.levels_type_I = s.type_I_removals;
      r.levels_type_II = s.type_II_removals;
      r.ours_levels_reached = static_cast<int>((std::min)(level_meshes.size(), std::size_t(NUM_LEVELS)));
      for(int i = 0; i < r.ours_levels_reached; ++i) {
        Mesh& lm = level_meshes[i];
        lm.collect_garbage();
        Curve_point& c = r.ours_curve[i];
        c.type_I = level_types[i][0];
        c.type_II = level_types[i][1];
        c.vertices = lm.number_of_vertices();
        c.nld = DM::count_non_locally_delaunay_edges(lm).total();
        c.folds = count_folded_edges(lm);
        ref.evaluate(lm, c.hausdorff, c.mean_distance);
      }
      // Where the levels pass stopped early, its final mesh is the last point of the curve.
      if(r.ours_levels_reached < NUM_LEVELS) {
        m.collect_garbage();
        Curve_point& c = r.ours_curve[r.ours_levels_reached];
        c.vertices = m.number_of_vertices();
        c.nld = DM::count_non_locally_delaunay_edges(m).total();
        c.folds = count_folded_edges(m);
        ref.evaluate(m, c.hausdorff, c.mean_distance);
      }
    }
    for(int i = 0; i < NUM_LEVELS; ++i) {
      Mesh m = copy_of(D);
      gh_collapse(m, r.level_counts[i]);
      m.collect_garbage();
      Curve_point& c = r.gh_curve[i];
      c.vertices = m.number_of_vertices();
      c.nld = DM::count_non_locally_delaunay_edges(m).total();
      c.folds = count_folded_edges(m);
      ref.evaluate(m, c.hausdorff, c.mean_distance);
    }
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  return r;
}

// ------------------------------------------------------------------------------------------------
// Formatting



// a relative distance, in units of 1e-3 of the bbox diagonal
std::string rel(double x) { return x >= 0. ? fmt(x * 1e3 >= 10. ? "%.1f" : "%.3f", x * 1e3) : "–"; }
std::string signed_count(long long n) { return (n > 0 ? "+" : "") + std::to_string(n); }


const char* stop_word(int stop)
{
  switch(static_cast<DM::Simplification_stop>(stop)) {
    case DM::Simplification_stop::TARGET_REACHED: return "target";
    case DM::Simplification_stop::ERROR_BOUND: return "error bound";
    case DM::Simplification_stop::NO_REMOVABLE_VERTEX: return "no removable vertex";
  }
  return "?";
}



const char* verdict(bool met) { return met ? "**MET**" : "**MISSED**"; }

// ------------------------------------------------------------------------------------------------
// Machine and build description



int available_cpus()
{
  cpu_set_t set;
  CPU_ZERO(&set);
  if(sched_getaffinity(0, sizeof(set), &set) == 0)
    return CPU_COUNT(&set);
  return static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
}





// ------------------------------------------------------------------------------------------------
// The report

struct Named_result
{
  std::string name;
  std::string load_error;
  Mesh_result r;
};

// The target k of a mesh as the tables name it, e.g. "977 (10 %)".
std::string target_label(const Mesh_result& r, int k)
{
  return count(r.targets[k]) + " (" + target_names[k] + ")";
}

void write_report(std::ostream& out, const std::vector<Named_result>& results, int repeat,
                  const std::string& command_line, const std::string& date, const std::string& load_before,
                  const std::string& load_after, double wall_seconds, const std::string& data_dir,
                  const std::string& png_path)
{
  out << "# Delaunay_mesh benchmark: `simplify_delaunay_mesh()` vs CGAL Garland–Heckbert edge collapse\n\n";
  out << "Reproduce (from the source directory):\n\n```sh\n" << reproduce_command << "\n```\n\n";
  out << "- Date: " << date << "\n";
  out << "- Machine: `nproc` = " << available_cpus() << ", CPU: " << cpu_model() << ", memory " << memory_total()
      << "; load average " << load_before << " before, " << load_after << " after the run\n";
  out << "- Build: CGAL " << CGAL_VERSION_STR << ", "
#if defined(__clang__)
      << "clang " << __clang_version__
#elif defined(__GNUC__)
      << "GCC " << __VERSION__
#else
      << "unknown compiler"
#endif
      << ", CMAKE_BUILD_TYPE="
      << (std::strlen(DELAUNAY_MESH_BENCHMARK_BUILD_TYPE) ? DELAUNAY_MESH_BENCHMARK_BUILD_TYPE : "(empty)")
#ifdef NDEBUG
      << " (NDEBUG)"
#else
      << " (**assertions on: not a release build, times are not representative**)"
#endif
      << "\n";
  out << "- Package revision: `" << DELAUNAY_MESH_BENCHMARK_REVISION << "` (at configure time; binary compiled "
      << __DATE__ << " " << __TIME__ << "); source tree at run time: " << git_description() << "\n";
  out << "- This run: `" << command_line << "`, data from `" << data_dir << "`, " << fmt("%.0f", wall_seconds)
      << " s in all\n\n";
  out << "Every method starts from D = `refine_to_delaunay_mesh(input)` except the naive route, which starts "
         "from the input. Targets are 50 %, 10 %, 2 % of the **input's** vertex count and 500 vertices. "
         "**ours** = `simplify_delaunay_mesh(copy of D, target_number_of_vertices(target))` (keeps the mesh "
         "Delaunay, never moves a vertex); **GH** = CGAL `Surface_mesh_simplification::edge_collapse` with "
         "`GarlandHeckbert_plane_policies` (optimal placement) and a `Count_stop_predicate` on a copy of D "
         "(the edge threshold is the edge count of a closed mesh at the target vertex count; it does not keep "
         "the mesh Delaunay); **naive** = the same GH collapse on the input, then `refine_to_delaunay_mesh()`, "
         "whose overshoot is the vertices it ends with minus the target. "
         "Each time is the median of " << repeat << " runs, each on a fresh copy (only the call is timed: ours "
         "includes its exact input check; GH includes building the policies; naive is GH plus "
         "`collect_garbage()` plus the refinement). "
         "Distances are to the **original input**, relative to its bounding-box diagonal and written in units "
         "of 10⁻³ (‰): the symmetric Hausdorff distance *H* and the mean distance (average of the two "
         "one-sided means), each from samples on both meshes (the vertices plus "
         << fmt("%.0f", samples_per_input_area) << " random points per input area, fixed seed, the same density "
         "for every mesh), each distance exact to the other mesh through an AABB tree. "
         "NLD = `count_non_locally_delaunay_edges(output).total()`; folds = the interior edges whose two "
         "triangles make a dihedral angle below 30° (normals more than 150° apart), by the exact predicate "
         "`Delaunay_mesh_traits_3::Is_folded_3` (ours never adds one: 0 wherever D has none). "
         "All numbers come from this one run "
         "(one forked child per mesh); the machine is shared, so times can vary by up to 2× between runs.\n\n";

  // --- input
  {
    Table t;
    t.header = {"mesh", "input V", "E", "border edges", "D = refined V", "D NLD", "D folds", "refine (ms)",
                "H(D, input) ‰", "bbox diagonal", "input samples", "distance evaluations (s)"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!nr.load_error.empty()) {
        t.rows.push_back({nr.name, "not loaded: " + nr.load_error, "", "", "", "", "", "", "", "", "", ""});
        continue;
      }
      if(!r.ok()) {
        t.rows.push_back({nr.name, std::string(status_word(r.status)) + ": " + r.message, "", "", "", "", "", "", "",
                          "", "", ""});
        continue;
      }
      t.rows.push_back({nr.name, count(r.input_vertices), count(r.input_edges), count(r.input_border_edges),
                        count(r.D_vertices), count(r.D_nld), count(r.D_folds), ms(r.D_seconds), rel(r.D_hausdorff),
                        fmt("%.4g", r.diagonal), count(r.samples_on_input),
                        fmt("%.1f", r.evaluation_seconds) + " (" + std::to_string(r.evaluations) + ")"});
    }
    out << "## Input meshes and their Delaunay meshes D\n\n";
    t.print(out);
  }

  // --- per target
  {
    Table t;
    t.header = {"mesh", "target", "V ours", "V GH", "time ours (ms)", "time GH (ms)", "ours / GH time",
                "H ours ‰", "H GH ‰", "ours / GH H", "mean ours ‰", "mean GH ‰", "NLD ours", "NLD GH",
                "folds ours", "folds GH", "ours: stop", "type I / II"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& a = r.ours[k];
        const Method_result& b = r.gh[k];
        const std::string target = target_label(r, k);
        std::vector<std::string> row = {nr.name, target};
        row.push_back(a.ok() ? count(a.vertices) : std::string(status_word(a.status)) + ": " + a.message);
        row.push_back(b.ok() ? count(b.vertices) : std::string(status_word(b.status)) + ": " + b.message);
        row.push_back(a.ok() ? ms(a.median_seconds) : "–");
        row.push_back(b.ok() ? ms(b.median_seconds) : "–");
        row.push_back(a.ok() && b.ok() ? ratio(safe_ratio(a.median_seconds, b.median_seconds)) : "–");
        row.push_back(a.ok() ? rel(a.hausdorff) : "–");
        row.push_back(b.ok() ? rel(b.hausdorff) : "–");
        row.push_back(a.ok() && b.ok() ? ratio(safe_ratio(a.hausdorff, b.hausdorff)) +
                                             (a.vertices > r.targets[k] ? " (count not reached)" : "")
                                       : "–");
        row.push_back(a.ok() ? rel(a.mean_distance) : "–");
        row.push_back(b.ok() ? rel(b.mean_distance) : "–");
        row.push_back(a.ok() ? count(a.nld) : "–");
        row.push_back(b.ok() ? count(b.nld) : "–");
        row.push_back(a.ok() ? count(a.folds) : "–");
        row.push_back(b.ok() ? count(b.folds) : "–");
        row.push_back(a.ok() ? stop_word(a.stop) : "–");
        row.push_back(a.ok() ? count(a.type_I) + " / " + count(a.type_II) : "–");
        t.rows.push_back(row);
      }
    }
    out << "## Ours vs CGAL GH on D, at each target\n\n";
    t.print(out);
  }

  // --- the optimal placement
  {
    Table t;
    t.header = {"mesh", "target", "V optimal", "relocations", "time optimal (ms)", "optimal / GH time",
                "H optimal ‰", "H half-edge ‰", "H GH ‰", "H tuned ‰", "optimal / GH H", "optimal / tuned H",
                "mean optimal ‰", "NLD optimal", "folds optimal", "stop", "type I / II"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& a = r.ours_opt[k];
        const Method_result& h = r.ours[k];
        const Method_result& b = r.gh[k];
        const Method_result& c = r.tuned[k];
        const std::string target = target_label(r, k);
        if(!a.ok()) {
          t.rows.push_back({nr.name, target, std::string(status_word(a.status)) + ": " + a.message, "", "", "", "",
                            "", "", "", "", "", "", "", "", "", ""});
          continue;
        }
        t.rows.push_back({nr.name, target, count(a.vertices), count(a.relocations), ms(a.median_seconds),
                          b.ok() ? ratio(safe_ratio(a.median_seconds, b.median_seconds)) : "–", rel(a.hausdorff),
                          h.ok() ? rel(h.hausdorff) : "–", b.ok() ? rel(b.hausdorff) : "–",
                          c.ok() ? rel(c.hausdorff) : "–",
                          b.ok() ? ratio(safe_ratio(a.hausdorff, b.hausdorff)) : "–",
                          c.ok() ? ratio(safe_ratio(a.hausdorff, c.hausdorff)) : "–", rel(a.mean_distance),
                          count(a.nld), count(a.folds), stop_word(a.stop),
                          count(a.type_I) + " / " + count(a.type_II)});
      }
    }
    out << "## Ours with `placement(Placement::OPTIMAL)`\n\n"
        << "The same simplification of D, but a type-I collapse may move the kept vertex to the optimum of the "
           "quadric or the best point of the collapsed edge (tried in the order of their quadric error, with the "
           "half-edge collapse, each by the exact tests on the stored coordinates); *relocations* counts the "
           "removals that moved it.\n\n";
    t.print(out);
  }

  // --- simplify_to_delaunay_mesh()
  {
    Table t;
    t.header = {"mesh", "target", "from", "V", "collapsed / refinement splits", "time (ms)", "/ GH time", "H ‰",
                "/ GH H", "/ tuned H", "/ optimal H", "mean ‰", "NLD", "folds", "stop"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& b = r.gh[k];
        const Method_result& c = r.tuned[k];
        const Method_result& o = r.ours_opt[k];
        const std::string target = target_label(r, k);
        for(int from = 0; from < 2; ++from) {
          const Method_result& a = from == 0 ? r.to_dm_D[k] : r.to_dm_input[k];
          const std::string where = from == 0 ? "D" : "input";
          if(!a.ok()) {
            t.rows.push_back({nr.name, target, where, std::string(status_word(a.status)) + ": " + a.message, "", "",
                              "", "", "", "", "", "", "", "", ""});
            continue;
          }
          t.rows.push_back({nr.name, target, where, count(a.vertices), count(a.collapsed) + " / " + count(a.splits),
                            ms(a.median_seconds), b.ok() ? ratio(safe_ratio(a.median_seconds, b.median_seconds)) : "–",
                            rel(a.hausdorff), b.ok() ? ratio(safe_ratio(a.hausdorff, b.hausdorff)) : "–",
                            c.ok() ? ratio(safe_ratio(a.hausdorff, c.hausdorff)) : "–",
                            o.ok() ? ratio(safe_ratio(a.hausdorff, o.hausdorff)) : "–", rel(a.mean_distance),
                            count(a.nld), count(a.folds), stop_word(a.stop)});
        }
      }
    }
    out << "## `simplify_to_delaunay_mesh()`: collapse below N, refine, Delaunay removals to N\n\n"
        << "`simplify_to_delaunay_mesh(copy, target_number_of_vertices(N))` from D and from the input: CGAL GH "
           "(with a bounded normal change) to N, 0.7 N and 0.5 N in one collapse, to 0.7 N and 0.5 N again in a collapse "
           "started from the one at N, and to the count whose refinement lands just above N, each refined by `refine_to_delaunay_mesh()` and "
           "taken to N by `simplify_delaunay_mesh()` with `Placement::OPTIMAL`, the trial nearest to the mesh "
           "given kept (by the largest distance of a vertex or face centroid of either surface to the other); *collapsed / refinement splits* are those of the trial kept. "
           "The ratios compare with GH on D, the tuned naive route and ours with `Placement::OPTIMAL` on D.\n\n";
    t.print(out);
  }

  // --- simplify_to_delaunay_mesh() on other element orders of the input (--orders)
  {
    int orders = 1;
    for(const Named_result& nr : results)
      if(nr.r.ok())
        orders = (std::max)(orders, nr.r.orders);
    if(orders > 1) {
      Table t;
      t.header = {"mesh", "target"};
      for(int k = 0; k < orders; ++k)
        t.header.push_back("H / GH, order " + std::to_string(k));
      for(const char* h : {"min", "median", "max", "max / min", "≤ tuned (orders)"})
        t.header.push_back(h);
      std::vector<double> medians, spreads;
      std::size_t all_at_or_below = 0, pairs = 0;
      for(const Named_result& nr : results) {
        const Mesh_result& r = nr.r;
        if(!r.ok())
          continue;
        for(int k = 0; k < NUM_TARGETS; ++k) {
          const Method_result& gh = r.gh[k];
          const Method_result& tuned = r.tuned[k];
          std::vector<std::string> row = {nr.name, target_label(r, k)};
          std::vector<double> h;
          int at_or_below = 0, made = 0;
          for(int o = 0; o < orders; ++o) {
            const Method_result& a = o == 0 ? r.to_dm_input[k] : r.to_dm_orders[k][o - 1];
            const double x = a.ok() && gh.ok() ? safe_ratio(a.hausdorff, gh.hausdorff) : std::nan("");
            row.push_back(a.ok() ? ratio(x) : status_word(a.status));
            if(std::isfinite(x))
              h.push_back(x);
            if(a.ok() && tuned.ok()) {
              ++made;
              if(a.hausdorff <= tuned.hausdorff)
                ++at_or_below;
            }
          }
          if(h.empty()) {
            for(int i = 0; i < 5; ++i)
              row.push_back("–");
          } else {
            const double lo = *std::min_element(h.begin(), h.end()), hi = *std::max_element(h.begin(), h.end());
            const double med = median(h);
            medians.push_back(med);
            spreads.push_back(safe_ratio(hi, lo));
            row.push_back(ratio(lo));
            row.push_back(ratio(med));
            row.push_back(ratio(hi));
            row.push_back(ratio(safe_ratio(hi, lo)));
            row.push_back(std::to_string(at_or_below) + " of " + std::to_string(made));
          }
          ++pairs;
          if(made == orders && at_or_below == orders)
            ++all_at_or_below;
          t.rows.push_back(row);
        }
      }
      out << "## `simplify_to_delaunay_mesh()` from the input on " << orders << " element orders\n\n"
          << "The refinement and the Delaunay removals depend on the order of the mesh's elements. Order 0 is "
             "the input as read (the table above); order k > 0 is the same surface with its faces shuffled and "
             "each face started at another of its vertices (`std::mt19937(k)`), one run each. *H / GH*: the "
             "Hausdorff error over that of GH on D (D made once, from order 0); *≤ tuned*: on how many orders "
             "the error is at most the tuned naive route's (from order 0).\n\n";
      t.print(out);
      out << "\nOver the " << pairs << " pairs: median of the per-pair medians "
          << (medians.empty() ? std::string("–") : ratio(median(medians))) << "×; median spread (max / min) "
          << (spreads.empty() ? std::string("–") : ratio(median(spreads))) << "×, largest "
          << (spreads.empty() ? std::string("–") : ratio(*std::max_element(spreads.begin(), spreads.end())))
          << "×; at or below the tuned naive route on every order: " << all_at_or_below << " of " << pairs
          << " pairs.\n\n";
    }
  }

  // --- where the Hausdorff gap comes from
  {
    Table t;
    t.header = {"mesh", "target", "H GH ‰", "H GH endpoint ‰", "H ours ‰", "GH endpoint / GH",
                "ours / GH endpoint", "NLD GH endpoint", "folds GH endpoint"};
    std::vector<double> placement, constraint;
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& a = r.ours[k];
        const Method_result& b = r.gh[k];
        const Method_result& c = r.gh_endpoint[k];
        const bool all = a.ok() && b.ok() && c.ok() && a.vertices <= r.targets[k];
        if(all) {
          placement.push_back(safe_ratio(c.hausdorff, b.hausdorff));
          constraint.push_back(safe_ratio(a.hausdorff, c.hausdorff));
        }
        t.rows.push_back({nr.name, target_label(r, k),
                          b.ok() ? rel(b.hausdorff) : "–", c.ok() ? rel(c.hausdorff) : "–",
                          a.ok() ? rel(a.hausdorff) : "–",
                          all ? ratio(safe_ratio(c.hausdorff, b.hausdorff)) : "–",
                          all ? ratio(safe_ratio(a.hausdorff, c.hausdorff)) : "–", c.ok() ? count(c.nld) : "–",
                          c.ok() ? count(c.folds) : "–"});
      }
    }
    out << "## Where the Hausdorff gap comes from\n\n"
        << "**GH endpoint** is the same CGAL GH collapse on D, but each edge collapses onto the end point of "
           "lesser quadric cost instead of the optimal point: a half-edge collapse onto existing vertices, "
           "as ours is, without the Delaunay condition. *GH endpoint / GH* is the price of creating no "
           "point (median "
        << (placement.empty() ? std::string("–") : ratio(median(placement)))
        << "×); *ours / GH endpoint* the price of keeping every edge locally Delaunay (median "
        << (constraint.empty() ? std::string("–") : ratio(median(constraint))) << "×).\n\n";
    t.print(out);
  }

  // --- naive route
  {
    Table t;
    t.header = {"mesh", "target", "V after GH", "V after refine", "overshoot", "overshoot / target",
                "time GH (ms)", "time GH + refine (ms)", "H naive ‰", "mean naive ‰", "NLD naive", "folds naive"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& c = r.naive[k];
        const std::string target = target_label(r, k);
        if(!c.ok()) {
          t.rows.push_back({nr.name, target, std::string(status_word(c.status)) + ": " + c.message, "", "", "", "",
                            "", "", "", "", ""});
          continue;
        }
        const long long over = (long long)c.vertices - (long long)r.targets[k];
        t.rows.push_back({nr.name, target, count(c.gh_vertices), count(c.vertices), signed_count(over),
                          fmt("%+.1f %%", 100. * double(over) / double(r.targets[k])), ms(c.gh_seconds),
                          ms(c.median_seconds), rel(c.hausdorff), rel(c.mean_distance), count(c.nld),
                          count(c.folds)});
      }
    }
    out << "## The naive route: GH on the input, then refine_to_delaunay_mesh()\n\n";
    t.print(out);
  }

  // --- the tuned naive route: the honest comparison at equal size
  {
    Table t;
    t.header = {"mesh", "target", "N' (GH)", "GH + refine runs", "V tuned", "within 1 %", "time all runs (ms)",
                "time last run (ms)", "H tuned ‰", "mean tuned ‰", "NLD tuned", "folds tuned", "V ours", "H ours ‰",
                "mean ours ‰", "time ours (ms)", "H GH on D ‰", "ours / tuned H", "ours / tuned mean"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& c = r.tuned[k];
        const Method_result& a = r.ours[k];
        const Method_result& b = r.gh[k];
        const std::string target = target_label(r, k);
        if(!c.ok()) {
          t.rows.push_back({nr.name, target, std::string(status_word(c.status)) + ": " + c.message, "", "", "", "",
                            "", "", "", "", "", "", "", "", "", "", "", ""});
          continue;
        }
        t.rows.push_back({nr.name, target, count(c.n_prime), std::to_string(c.runs), count(c.vertices),
                          c.within ? "yes" : "**no**", ms(c.search_seconds), ms(c.median_seconds), rel(c.hausdorff),
                          rel(c.mean_distance), count(c.nld), count(c.folds), a.ok() ? count(a.vertices) : "–",
                          a.ok() ? rel(a.hausdorff) : "–", a.ok() ? rel(a.mean_distance) : "–",
                          a.ok() ? ms(a.median_seconds) : "–", b.ok() ? rel(b.hausdorff) : "–",
                          a.ok() ? ratio(safe_ratio(a.hausdorff, c.hausdorff)) : "–",
                          a.ok() ? ratio(safe_ratio(a.mean_distance, c.mean_distance)) : "–"});
      }
    }
    out << "## The tuned naive route: GH on the input to N', then refine_to_delaunay_mesh(), N' searched\n\n"
        << "What a user who needs a Delaunay mesh of N vertices can do without this package's simplification: "
           "run CGAL GH on the input to some N', refine the result, and search N' until the Delaunay mesh has at "
           "most N vertices and at least 99 % of N (interpolation N'·N/f(N') from the last run inside a "
           "bracket, bisection when the guess leaves it, at most 60 runs; if the bracket closes outside the band, up to "
           "16 more N' next to it). *time all runs* is the whole search "
           "(each run GH + `collect_garbage()` + refinement on a fresh copy, timed once); *time last run* the "
           "median of " << repeat << " runs at the final N'. Ours starts from D, the tuned route from the "
           "input.\n\n";
    t.print(out);
  }

  // --- curves
  {
    Table t;
    t.header = {"mesh", "level", "V ours", "H ours ‰", "mean ours ‰", "NLD ours", "folds ours",
                "type I / II since the previous level", "V GH", "H GH ‰", "mean GH ‰", "NLD GH", "folds GH"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!r.ok())
        continue;
      for(int i = 0; i < NUM_LEVELS; ++i) {
        const Curve_point& a = r.ours_curve[i];
        const Curve_point& b = r.gh_curve[i];
        const bool has_a = a.vertices > 0;
        const bool reached = i < r.ours_levels_reached;
        t.rows.push_back({nr.name, count(r.level_counts[i]),
                          has_a ? count(a.vertices) + (reached ? "" : " (stopped)") : "not reached",
                          has_a ? rel(a.hausdorff) : "–", has_a ? rel(a.mean_distance) : "–",
                          has_a ? count(a.nld) : "–", has_a ? count(a.folds) : "–",
                          reached ? count(a.type_I) + " / " + count(a.type_II) : "–",
                          count(b.vertices), rel(b.hausdorff), rel(b.mean_distance),
                          count(b.nld), count(b.folds)});
      }
    }
    out << "## Error curves (one `levels()` pass of ours; one GH run on D per count)\n\n";
    out << "The column *type I / II* gives, for each level, the removals of each type made since the previous "
           "level (the data of the paper's Figure 12b).\n\n";
    if(!png_path.empty())
      out << "![relative Hausdorff error vs vertex count](" <<
          png_path.substr(png_path.find_last_of('/') == std::string::npos ? 0 : png_path.find_last_of('/') + 1)
          << ")\n\n";
    Table levels_table;
    levels_table.header = {"mesh", "levels pass (ms, incl. copies of the levels)", "stop", "final V",
                           "type I / II"};
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(r.ok())
        levels_table.rows.push_back({nr.name, ms(r.levels_seconds), stop_word(r.levels_stop),
                                     count(r.levels_final_vertices),
                                     count(r.levels_type_I) + " / " + count(r.levels_type_II)});
    }
    levels_table.print(out);
    t.print(out);
  }

  // --- summary
  out << "## Summary\n\n";
  {
    int n_time = 0, met_time = 0, n_h = 0, met_h = 0, not_reached = 0;
    std::vector<double> time_ratios, h_ratios;
    std::vector<std::string> time_missed, h_missed, reached_missed;
    std::vector<std::string> problems;
    for(const Named_result& nr : results) {
      const Mesh_result& r = nr.r;
      if(!nr.load_error.empty()) {
        problems.push_back(nr.name + ": not loaded (" + nr.load_error + ")");
        continue;
      }
      if(!r.ok()) {
        problems.push_back(nr.name + ": " + status_word(r.status) + " (" + r.message + ")");
        continue;
      }
      if(r.D_nld != 0)
        problems.push_back(nr.name + ": D has " + count(r.D_nld) + " NLD edges");
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& a = r.ours[k];
        const Method_result& b = r.gh[k];
        const std::string where = nr.name + " " + count(r.targets[k]);
        for(const Method_result* m : {&a, &b, &r.naive[k]})
          if(!m->ok())
            problems.push_back(where + ": " + status_word(m->status) + " (" + m->message + ")");
        if(a.ok() && a.nld != 0)
          problems.push_back(where + ": **ours' output has " + count(a.nld) + " NLD edges**");
        if(a.ok() && a.folds > r.D_folds)
          problems.push_back(where + ": **ours' output has " + count(a.folds) + " folded edges, D " +
                             count(r.D_folds) + "**");
        if(r.ours_opt[k].ok() && r.ours_opt[k].nld != 0)
          problems.push_back(where + ": **the optimal placement's output has " + count(r.ours_opt[k].nld) +
                             " NLD edges**");
        if(r.ours_opt[k].ok() && r.ours_opt[k].folds > r.D_folds)
          problems.push_back(where + ": **the optimal placement's output has " + count(r.ours_opt[k].folds) +
                             " folded edges, D " + count(r.D_folds) + "**");
        if(a.ok() && !a.deterministic)
          problems.push_back(where + ": ours' runs did not all remove the same vertices");
        if(r.naive[k].ok() && r.naive[k].nld != 0)
          problems.push_back(where + ": the naive route's output has " + count(r.naive[k].nld) + " NLD edges");
        if(!a.ok() || !b.ok())
          continue;
        const double tr = safe_ratio(a.median_seconds, b.median_seconds);
        ++n_time;
        time_ratios.push_back(tr);
        if(tr <= target_time_ratio)
          ++met_time;
        else
          time_missed.push_back(where + " " + ratio(tr) + "×");
        if(a.vertices > r.targets[k]) {
          ++not_reached;
          reached_missed.push_back(where + " (ours stopped at " + count(a.vertices) + ", " + stop_word(a.stop) + ")");
          continue;
        }
        const double hr = safe_ratio(a.hausdorff, b.hausdorff);
        ++n_h;
        h_ratios.push_back(hr);
        if(hr <= target_hausdorff_ratio)
          ++met_h;
        else
          h_missed.push_back(where + " " + ratio(hr) + "×");
      }
      for(int i = 0; i < NUM_LEVELS; ++i)
        if(r.ours_curve[i].vertices > 0 && r.ours_curve[i].nld != 0)
          problems.push_back(nr.name + " level " + count(r.level_counts[i]) + ": **ours has " +
                             count(r.ours_curve[i].nld) + " NLD edges**");
      for(int i = 0; i < NUM_LEVELS; ++i)
        if(r.ours_curve[i].vertices > 0 && r.ours_curve[i].folds > r.D_folds)
          problems.push_back(nr.name + " level " + count(r.level_counts[i]) + ": **ours has " +
                             count(r.ours_curve[i].folds) + " folded edges, D " + count(r.D_folds) + "**");
    }
    auto list = [](const std::vector<std::string>& v) {
      std::string s;
      for(std::size_t i = 0; i < v.size(); ++i)
        s += (i ? "; " : "") + v[i];
      return s.empty() ? std::string("none") : s;
    };
    out << "1. Ours' time ≤ " << ratio(target_time_ratio) << "× CGAL GH's to the same vertex count: "
        << verdict(n_time > 0 && met_time == n_time) << " — met on " << met_time << " of " << n_time
        << " (mesh, target) pairs; median ratio " << ratio(median(time_ratios)) << "× (above the target: "
        << list(time_missed) << ").\n";
    out << "2. Ours' Hausdorff ≤ " << ratio(target_hausdorff_ratio)
        << "× CGAL GH's at equal vertex count, where ours reached the count: "
        << verdict(n_h > 0 && met_h == n_h) << " — met on " << met_h << " of " << n_h
        << " pairs; median ratio " << ratio(median(h_ratios)) << "× (above the target: " << list(h_missed)
        << "). Ours did not reach the count on " << not_reached << " pairs: " << list(reached_missed) << ".\n";
    out << "3. The naive route's overshoot (vertices after the refinement − target): ";
    bool first = true;
    for(const Named_result& nr : results) {
      if(!nr.r.ok())
        continue;
      out << (first ? "" : "; ") << nr.name << " ";
      first = false;
      for(int k = 0; k < NUM_TARGETS; ++k) {
        const Method_result& c = nr.r.naive[k];
        out << (k ? ", " : "")
            << (c.ok() ? signed_count((long long)c.vertices - (long long)nr.r.targets[k]) : status_word(c.status));
      }
    }
    out << " (at the targets 50 %, 10 %, 2 %, 500).\n";
    {
      int n = 0, met = 0, within = 0;
      std::vector<double> ratios;
      std::vector<std::string> missed;
      for(const Named_result& nr : results) {
        if(!nr.r.ok())
          continue;
        for(int k = 0; k < NUM_TARGETS; ++k) {
          const Method_result& a = nr.r.ours[k];
          const Method_result& c = nr.r.tuned[k];
          if(!a.ok() || !c.ok())
            continue;
          ++n;
          within += c.within ? 1 : 0;
          const double hr = safe_ratio(a.hausdorff, c.hausdorff);
          ratios.push_back(hr);
          if(hr <= 1. && a.vertices <= nr.r.targets[k])
            ++met;
          else
            missed.push_back(nr.name + " " + count(nr.r.targets[k]) + " " + ratio(hr) + "×" +
                             (a.vertices > nr.r.targets[k] ? " (ours stopped at " + count(a.vertices) + ")" : ""));
        }
      }
      out << "4. Ours' Hausdorff ≤ 1.0× the tuned naive route's, at the target count: " << verdict(n > 0 && met == n)
          << " — met on " << met << " of " << n << " pairs; median ratio " << ratio(median(ratios))
          << "× (missed: " << list(missed) << "). The tuned route ended within 1 % of the target on " << within
          << " of " << n << " pairs.\n";
    }
    {
      // The optimal placement against the targets, and the exact-N / Delaunay check of both.
      Target_tally tally;
      int exact_he = 0, exact_opt = 0, dm_he = 0, dm_opt = 0;
      std::vector<std::string> short_he, short_opt;
      for(const Named_result& nr : results) {
        if(!nr.r.ok())
          continue;
        for(int k = 0; k < NUM_TARGETS; ++k) {
          const Method_result& a = nr.r.ours_opt[k];
          const Method_result& h = nr.r.ours[k];
          const Method_result& b = nr.r.gh[k];
          const Method_result& c = nr.r.tuned[k];
          const std::string where = nr.name + " " + count(nr.r.targets[k]);
          if(h.ok()) {
            exact_he += h.vertices == nr.r.targets[k] ? 1 : 0;
            dm_he += h.nld == 0 ? 1 : 0;
            if(h.vertices != nr.r.targets[k])
              short_he.push_back(where + " (" + count(h.vertices) + ")");
          }
          if(!a.ok() || !b.ok() || !c.ok())
            continue;
          tally.add(where, a, b, c, target_time_ratio);
          exact_opt += a.vertices == nr.r.targets[k] ? 1 : 0;
          dm_opt += a.nld == 0 ? 1 : 0;
          if(a.vertices != nr.r.targets[k])
            short_opt.push_back(where + " (" + count(a.vertices) + ")");
        }
      }
      const int n = tally.n;
      const double med = Target_tally::median_of(tally.h_gh);
      out << "5. With `Placement::OPTIMAL`: Hausdorff ≤ " << ratio(target_hausdorff_ratio)
          << "× GH on D (median over the pairs): " << verdict(med <= target_hausdorff_ratio) << " — median "
          << ratio(med) << "× over " << n << " pairs.\n";
      out << "6. With `Placement::OPTIMAL`: Hausdorff ≤ 1.0× the tuned naive route on every pair: "
          << verdict(n > 0 && tally.tuned_met == n) << " — met on " << tally.tuned_met << " of " << n << "; median "
          << ratio(Target_tally::median_of(tally.h_tuned)) << "× (missed: " << list(tally.tuned_missed) << ").\n";
      out << "7. With `Placement::OPTIMAL`: time ≤ " << ratio(target_time_ratio) << "× GH's on every pair: "
          << verdict(n > 0 && tally.time_met == n) << " — met on " << tally.time_met << " of " << n << "; median "
          << ratio(Target_tally::median_of(tally.t_gh)) << "× (missed: " << list(tally.time_missed) << ").\n";
      out << "8. Every output exactly Delaunay (0 NLD edges) at exactly N vertices: half-edge "
          << verdict(dm_he == exact_he && short_he.empty()) << " (" << dm_he << " Delaunay, " << exact_he
          << " at N; short: " << list(short_he) << "); optimal " << verdict(dm_opt == n && short_opt.empty()) << " ("
          << dm_opt << " Delaunay, " << exact_opt << " at N of " << n << "; short: " << list(short_opt) << ").\n";
    }
    for(int from = 0; from < 2; ++from) {
      // simplify_to_delaunay_mesh() against the same targets
      Target_tally tally;
      std::vector<std::string> short_n, not_dm;
      for(const Named_result& nr : results) {
        if(!nr.r.ok())
          continue;
        for(int k = 0; k < NUM_TARGETS; ++k) {
          const Method_result& a = from == 0 ? nr.r.to_dm_D[k] : nr.r.to_dm_input[k];
          const Method_result& b = nr.r.gh[k];
          const Method_result& c = nr.r.tuned[k];
          const std::string where = nr.name + " " + count(nr.r.targets[k]);
          if(!a.ok() || !b.ok() || !c.ok())
            continue;
          tally.add(where, a, b, c, target_time_ratio);
          if(a.vertices != nr.r.targets[k])
            short_n.push_back(where + " (" + count(a.vertices) + ")");
          if(a.nld != 0)
            not_dm.push_back(where);
        }
      }
      const int n = tally.n;
      const char* label = from == 0 ? "`simplify_to_delaunay_mesh()` from D" : "`simplify_to_delaunay_mesh()` from the input";
      const double med = Target_tally::median_of(tally.h_gh);
      out << (from == 0 ? "9" : "10") << ". " << label << ": Hausdorff ≤ " << ratio(target_hausdorff_ratio)
          << "× GH on D (median): " << verdict(med <= target_hausdorff_ratio) << " — median " << ratio(med) << "× over "
          << n << " pairs; ≤ 1.0× the tuned naive route on every pair: " << verdict(n > 0 && tally.tuned_met == n)
          << " — met on " << tally.tuned_met << " of " << n << ", median " << ratio(Target_tally::median_of(tally.h_tuned))
          << "× (missed: " << list(tally.tuned_missed) << "); time ≤ " << ratio(target_time_ratio)
          << "× GH's on every pair: " << verdict(n > 0 && tally.time_met == n) << " — met on " << tally.time_met << " of "
          << n << ", median " << ratio(Target_tally::median_of(tally.t_gh)) << "× (missed: " << list(tally.time_missed)
          << "); exactly Delaunay at exactly N: "
          << verdict(short_n.empty() && not_dm.empty()) << " (short: " << list(short_n) << "; not Delaunay: "
          << list(not_dm) << ").\n";
    }
    out << "\nFailures and oddities: ";
    if(problems.empty())
      out << "none — no crash, exception or time-out; every output of ours (each target and each level) has "
             "0 NLD edges and no more folded edges than D; the repeated runs of ours removed the same number of "
             "vertices of each type.\n";
    else {
      out << "\n\n";
      for(const std::string& p : problems)
        out << "- " << p << "\n";
    }
  }
}

// The curve data: one block per mesh (gnuplot index), columns method-wise.
void write_plot(const std::vector<Named_result>& results, const std::string& data_path, const std::string& png_path)
{
  std::vector<std::string> names;
  {
    std::ofstream d(data_path);
    d << "# simplify_benchmark: relative Hausdorff / mean distance to the input vs vertex count\n";
    d << "# columns: V_ours H_ours mean_ours V_gh H_gh mean_gh\n";
    for(const Named_result& nr : results) {
      if(!nr.r.ok())
        continue;
      names.push_back(nr.name);
      d << "# " << nr.name << "\n";
      for(int i = 0; i < NUM_LEVELS; ++i) {
        const Curve_point& a = nr.r.ours_curve[i];
        const Curve_point& b = nr.r.gh_curve[i];
        if(a.vertices > 0)
          d << a.vertices << " " << a.hausdorff << " " << a.mean_distance;
        else
          d << "NaN NaN NaN";
        d << " " << b.vertices << " " << b.hausdorff << " " << b.mean_distance << "\n";
      }
      d << "\n\n";
    }
  }
  const std::string script_path = data_path + ".gp";
  {
    std::ofstream g(script_path);
    g << "set terminal pngcairo size 1200,800 enhanced font 'Sans,11'\n";
    g << "set output '" << png_path << "'\n";
    g << "set title 'simplify\\_delaunay\\_mesh (ours, solid) vs CGAL Garland-Heckbert edge collapse (dashed), from "
         "D = refine\\_to\\_delaunay\\_mesh(input)'\n";
    g << "set logscale x\nset logscale y\nset grid\n";
    g << "set xlabel 'vertices'\nset ylabel 'symmetric Hausdorff distance to the input / bbox diagonal'\n";
    g << "set key outside right\n";
    g << "plot ";
    for(std::size_t i = 0; i < names.size(); ++i) {
      g << (i ? ", \\\n     " : "") << "'" << data_path << "' index " << i << " using 1:2 with linespoints lw 2 pt 7 lc "
        << i + 1 << " title '" << names[i] << " ours', \\\n     '" << data_path << "' index " << i
        << " using 4:5 with linespoints lw 2 dt 2 pt 6 lc " << i + 1 << " title '" << names[i] << " GH'";
    }
    g << "\n";
  }
  const std::string command = "gnuplot '" + script_path + "'";
  if(std::system(command.c_str()) != 0)
    std::cerr << "gnuplot failed (" << command << "); is gnuplot installed?\n";
  else
    std::cerr << "plot written to " << png_path << " (data: " << data_path << ")\n";
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Command_line::Wording wording;
  wording.measurement = "one mesh";
  wording.no_fork = "run every mesh in this process (a crash ends the benchmark)";
  Command_line command("simplify_benchmark", DELAUNAY_MESH_DATA_DIR, 300, wording);
  std::string png_path;
  std::string plot_data_path = std::string(DELAUNAY_MESH_BENCHMARK_BINARY_DIR) + "/simplify_error.dat";
  int repeat = 3;
  int orders = 1;
  command.own()("png", po::value<std::string>(&png_path)->value_name("FILE.png"),
                "draw the error curves with gnuplot into FILE.png")(
      "plot-data", po::value<std::string>(&plot_data_path)->value_name("FILE"),
      "the curve data and gnuplot script (default " DELAUNAY_MESH_BENCHMARK_BINARY_DIR "/simplify_error.dat)")(
      "repeat", po::value<int>(&repeat)->value_name("N"), "runs per timing, the median is reported (default 3)")(
      "orders", po::value<int>(&orders)->value_name("K"),
      "also run simplify_to_delaunay_mesh() from the input on K - 1 other orders of its faces (default 1, at most 5)");
  command.accept_positional("[mesh names...]",
                            "names of DIR/NAME.off (default: armadillo camel man fandisk bunny00)");
  command.parse(argc, argv);
  const std::string &data_dir = command.data_dir, &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork;
  std::vector<std::string> names = command.positional;
  if(repeat < 1) {
    std::cerr << "--repeat must be at least 1\n";
    return 1;
  }
  if(orders < 1 || orders > MAX_ORDERS) {
    std::cerr << "--orders must be between 1 and " << MAX_ORDERS << "\n";
    return 1;
  }
  if(names.empty())
    names.assign(std::begin(default_meshes), std::end(default_meshes));

  const std::string date = utc_date();
  const std::string load_before = load_average();
  const double wall_start = now_seconds();

  std::vector<Named_result> results;
  for(const std::string& name : names) {
    Named_result nr;
    nr.name = name;
    const std::string path = data_dir + "/" + name + ".off";
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(path, mesh))
      nr.load_error = "cannot read " + path;
    else if(!CGAL::is_triangle_mesh(mesh))
      nr.load_error = "not a triangle mesh";
    if(!nr.load_error.empty()) {
      std::cerr << name << ": " << nr.load_error << "\n";
      results.push_back(nr);
      continue;
    }
    std::cerr << name << " (" << mesh.number_of_vertices() << " V):" << std::flush;
    const double start = now_seconds();
    nr.r = run<Mesh_result>([&]() { return run_mesh(mesh, repeat, orders); }, use_fork, timeout);
    std::cerr << (nr.r.ok() ? "" : std::string(" ") + status_word(nr.r.status) + " " + nr.r.message) << " "
              << fmt("%.1f", now_seconds() - start) << " s\n";
    results.push_back(nr);
  }

  if(!png_path.empty())
    write_plot(results, plot_data_path, png_path);

  std::ostringstream report;
  write_report(report, results, repeat, command_line, date, load_before, load_average(), now_seconds() - wall_start,
               data_dir, png_path);
  std::cout << report.str();
  if(!out_path.empty()) {
    std::ofstream out(out_path);
    out << report.str();
    if(!out) {
      std::cerr << "cannot write " << out_path << "\n";
      return 1;
    }
    std::cerr << "report written to " << out_path << "\n";
  }

  // Exit status: 0 when every mesh ran, every output of ours (both placements) is a Delaunay mesh
  // without more folded edges than D, and every output of simplify_to_delaunay_mesh() is a Delaunay
  // mesh (its collapse may fold).
  for(const Named_result& nr : results) {
    if(!nr.load_error.empty() || !nr.r.ok())
      return 2;
    for(int k = 0; k < NUM_TARGETS; ++k)
      if(!nr.r.ours[k].ok() || nr.r.ours[k].nld != 0 || nr.r.ours[k].folds > nr.r.D_folds ||
         !nr.r.ours_opt[k].ok() || nr.r.ours_opt[k].nld != 0 || nr.r.ours_opt[k].folds > nr.r.D_folds ||
         !nr.r.to_dm_D[k].ok() || nr.r.to_dm_D[k].nld != 0 || !nr.r.to_dm_input[k].ok() ||
         nr.r.to_dm_input[k].nld != 0)
        return 2;
  }
  return 0;
}
