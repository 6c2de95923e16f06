// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The analogue of Figure 18 of Liu et al. 2015: the same shape tessellated with growing
// anisotropy, and the size of its Delaunay mesh.
//
//   anisotropy_benchmark [--out FILE.md] [--png FILE.png] [--plot-data FILE.dat] [--vertices N]
//                        [--timeout SEC] [--max-splits-per-vertex K] [--no-fork] [--write-meshes DIR]
//
// Two shapes, each with about N vertices (default 25000, the size of the paper's bunny) for every
// anisotropy tau in 1, 2, 4, ..., 64:
//   - a cylinder of radius 1 and height 6 pi (open: two boundary circles);
//   - a torus of radii 3 and 1 (closed).
// The tessellation is the regular triangulation of rows offset by half a step (equilateral
// triangles for tau = 1 in the cylinder's flat metric) squashed by tau across the rows: each
// triangle has a base b along the circles of the shape and a height (sqrt 3 / 2) b / tau, so its
// apex angle is 2 atan(tau / sqrt 3) (60 degrees at tau = 1, 176.9 at tau = 64). The vertex count
// is kept: the rows get tau times denser, the circles sqrt(tau) times coarser (for the torus, the
// base is measured on the circle of radius 3, so tau varies by a factor 4/3 .. 2/3 between the
// outer and the inner equator). Nothing is perturbed: the curvature of the shape alone makes the
// squashed triangles non-flippable NLD edges.
//
// Every refinement (refine_to_delaunay_mesh(), default parameters, Surface_mesh<Epick>) runs in a
// forked child with a time-out and a split limit; every output is checked with is_delaunay_mesh().
// The program prints a markdown fragment and writes it to --out; with --png it draws DM size and
// splits against tau with gnuplot.

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/version.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "benchmark_support.h"

namespace {

using namespace dm_bench;
namespace CH = dm_bench::child;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef Epick::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Surface_mesh<Epeck::Point_3> EMesh;


namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

DM::Split_rule bench_rule = DM::Split_rule::ADAPTIVE; // --rule
bool bench_round = false;                              // --round-split-points (with --kernel epeck)
bool bench_epeck = false;                              // --kernel epeck

const char* const reproduce_command =
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
    "cmake --build build -j2 --target anisotropy_benchmark && "
    "./build/bin/anisotropy_benchmark --out anisotropy.md --png benchmark/fig/anisotropy.png";

const double pi = 3.14159265358979323846;
const int taus[] = {1, 2, 4, 8, 16, 32, 64};
enum { NUM_TAUS = sizeof(taus) / sizeof(taus[0]) };
enum Shape { CYLINDER, TORUS, NUM_SHAPES };
const char* const shape_names[NUM_SHAPES] = {"cylinder", "torus"};

// Plain data, so that a child process can send it through a pipe.
struct Result
{
  int status = CH::NOT_RUN;
  char message[200] = {0};
  int around = 0, rows = 0;          // vertices on a circle, circles
  std::size_t vertices = 0, edges = 0, border_edges = 0;
  double min_angle = 0., max_angle = 0.; // degrees
  std::size_t nld_flippable = 0, nld_non_flippable = 0, nld_boundary = 0;
  std::size_t splits = 0, boundary_splits = 0, flips = 0, nld_after = 0, output_vertices = 0;
  bool delaunay = false;
  double seconds = 0.;

  bool ok() const { return status == CH::OK; }
};

// The tessellation of `shape` with anisotropy `tau` and about `target` vertices.
void make_shape(Shape shape, double tau, std::size_t target, Mesh& mesh, int& around, int& rows)
{
  // The circles are 2 pi (cylinder) or 6 pi (torus, on its radius 3) long, the shape across them
  // 6 pi (the cylinder's height) or 2 pi (the torus's tube); b = the base: around = along / b,
  // rows = across / h with h = (sqrt 3 / 2) b / tau, around * rows = target.
  const double across = shape == CYLINDER ? 6. * pi : 2. * pi; // length across the circles
  const double along = shape == CYLINDER ? 2. * pi : 6. * pi;  // length of a circle
  const double s3 = std::sqrt(3.) / 2.;
  const double b = std::sqrt(along * across * tau / (s3 * double(target)));
  around = (std::max)(3, int(std::lround(along / b)));
  const double h = s3 * (along / around) / tau;
  rows = int(std::lround(across / h));
  if(shape == TORUS)
    rows = (std::max)(4, rows + (rows % 2)); // even: the offset rows close up
  else
    rows = (std::max)(1, rows);
  const int circles = shape == TORUS ? rows : rows + 1;

  std::vector<Point> points;
  for(int j = 0; j < circles; ++j)
    for(int i = 0; i < around; ++i) {
      const double u = 2. * pi * (double(i) + 0.5 * double(j % 2)) / double(around);
      if(shape == CYLINDER) {
        const double z = across * double(j) / double(rows);
        points.emplace_back(std::cos(u), std::sin(u), z);
      } else {
        const double v = 2. * pi * double(j) / double(rows);
        const double R = 3. + std::cos(v);
        points.emplace_back(R * std::cos(u), R * std::sin(u), std::sin(v));
      }
    }
  auto id = [&](int i, int j) {
    return std::size_t((j % circles) * around + ((i % around) + around) % around);
  };
  std::vector<std::vector<std::size_t> > triangles;
  for(int j = 0; j < rows; ++j)
    for(int i = 0; i < around; ++i) {
      if(j % 2 == 0) { // row j at i, row j + 1 at i + 1/2
        triangles.push_back({id(i, j), id(i + 1, j), id(i, j + 1)});
        triangles.push_back({id(i + 1, j), id(i + 1, j + 1), id(i, j + 1)});
      } else { // row j at i + 1/2, row j + 1 at i
        triangles.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        triangles.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    }
  if(!PMP::is_polygon_soup_a_polygon_mesh(triangles))
    PMP::orient_polygon_soup(points, triangles);
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, triangles, mesh);
}

void angle_range(const Mesh& mesh, double& lo, double& hi)
{
  lo = 180.;
  hi = 0.;
  for(const auto h : mesh.halfedges()) {
    if(mesh.is_border(h))
      continue;
    const Point& a = mesh.point(mesh.source(h));
    const Point& o = mesh.point(mesh.target(h));
    const Point& c = mesh.point(mesh.target(mesh.next(h)));
    const Epick::Vector_3 u = a - o, w = c - o;
    const double cosine = (u * w) / std::sqrt(u.squared_length() * w.squared_length());
    const double deg = std::acos((std::max)(-1., (std::min)(1., cosine))) * 180. / pi;
    lo = (std::min)(lo, deg);
    hi = (std::max)(hi, deg);
  }
}

Result measure(Shape shape, int tau, std::size_t target, std::size_t k, const std::string& write_dir)
{
  Result r;
  try {
    Mesh tm;
    make_shape(shape, double(tau), target, tm, r.around, r.rows);
    r.vertices = tm.number_of_vertices();
    r.edges = tm.number_of_edges();
    for(const auto e : tm.edges())
      if(tm.is_border(e))
        ++r.border_edges;
    angle_range(tm, r.min_angle, r.max_angle);
    if(!write_dir.empty())
      CGAL::IO::write_polygon_mesh(write_dir + "/" + shape_names[shape] + "_tau" + std::to_string(tau) + ".off", tm,
                                   CGAL::parameters::stream_precision(17));
    const auto np =
        DMP::maximum_number_of_splits(k * r.vertices + 1000, DMP::split_rule(bench_rule)).round_split_points(bench_round);
    DM::Refinement_statistics s;
    if(bench_epeck) { // the same mesh, refined with exact constructions
      EMesh em;
      CGAL::copy_face_graph(tm, em);
      const double start = now_seconds();
      s = DM::refine_to_delaunay_mesh(em, np);
      r.seconds = now_seconds() - start;
      if(!DM::is_delaunay_mesh(em))
        throw std::runtime_error("Epeck output is not a Delaunay mesh");
      tm.clear();
      CGAL::copy_face_graph(em, tm); // the rounded copy only for the counts and the files
    } else {
      const double start = now_seconds();
      s = DM::refine_to_delaunay_mesh(tm, np);
      r.seconds = now_seconds() - start;
    }
    r.nld_flippable = s.nld_before.flippable;
    r.nld_non_flippable = s.nld_before.non_flippable;
    r.nld_boundary = s.nld_before.boundary;
    r.splits = s.splits;
    r.boundary_splits = s.boundary_splits;
    r.flips = s.flips;
    r.nld_after = s.nld_after;
    r.output_vertices = tm.number_of_vertices();
    r.delaunay = bench_epeck || DM::is_delaunay_mesh(tm); // Epeck: checked on the exact output above
    if(!write_dir.empty())
      CGAL::IO::write_polygon_mesh(write_dir + "/" + shape_names[shape] + "_tau" + std::to_string(tau) + "_dm.off",
                                   tm, CGAL::parameters::stream_precision(17));
    r.status = CH::OK;
  } catch(const std::exception& e) {
    r.status = CH::EXCEPTION;
    CH::set_message(r.message, e.what());
  }
  return r;
}

void write_plot(const Result (&results)[NUM_SHAPES][NUM_TAUS], const std::string& data_path,
                const std::string& png_path)
{
  {
    std::ofstream d(data_path);
    d << "# anisotropy_benchmark: tau V_input V_DM splits NLD_to_split, one block per shape\n";
    for(int s = 0; s < NUM_SHAPES; ++s) {
      d << "# " << shape_names[s] << "\n";
      for(int t = 0; t < NUM_TAUS; ++t) {
        const Result& r = results[s][t];
        if(r.ok())
          d << taus[t] << " " << r.vertices << " " << r.output_vertices << " " << r.splits << " "
            << (r.nld_non_flippable + r.nld_boundary) << "\n";
        else
          d << taus[t] << " NaN NaN NaN NaN\n";
      }
      d << "\n\n";
    }
  }
  const std::string script = data_path + ".gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 1400,600 enhanced font 'Sans,11'\n";
    g << "set output '" << png_path << "'\n";
    g << "set multiplot layout 1,2 title 'refine\\_to\\_delaunay\\_mesh on the same shape tessellated with growing "
         "anisotropy {/Symbol t} (cf. Liu et al. 2015, Fig. 18)'\n";
    g << "set logscale x 2\nset grid\nset key top left\nset xlabel 'anisotropy {/Symbol t} (apex angle 2 atan({/Symbol t}/"
         "sqrt 3))'\n";
    g << "set xrange [0.8:80]\n";
    g << "set title 'vertices'\nset logscale y\nset ylabel 'vertices'\n";
    g << "plot ";
    for(int s = 0; s < NUM_SHAPES; ++s)
      g << (s ? ", \\\n     " : "") << "'" << data_path << "' index " << s << " using 1:3 with linespoints lw 2 pt 7 lc "
        << s + 1 << " title '" << shape_names[s] << ": Delaunay mesh', '" << data_path << "' index " << s
        << " using 1:2 with linespoints lw 1 dt 2 pt 6 lc " << s + 1 << " title '" << shape_names[s] << ": input'";
    g << "\n";
    g << "set title 'Delaunay-mesh vertices per input vertex'\nset ylabel 'DM vertices / input vertices'\n";
    g << "plot ";
    for(int s = 0; s < NUM_SHAPES; ++s)
      g << (s ? ", \\\n     " : "") << "'" << data_path << "' index " << s << " using 1:($3/$2) with linespoints lw 2 pt 7 lc "
        << s + 1 << " title '" << shape_names[s] << "'";
    g << "\nunset multiplot\n";
  }
  if(report::run_gnuplot(script))
    std::cerr << "plot written to " << png_path << " (data: " << data_path << ")\n";
}

void write_report(std::ostream& out, const Result (&results)[NUM_SHAPES][NUM_TAUS], std::size_t target,
                  const std::string& command_line, const std::string& date, const std::string& load_before,
                  const std::string& load_after, double wall_seconds, const std::string& png_path, int timeout,
                  std::size_t k)
{
  out << "# Delaunay-mesh size against the anisotropy of the input (Figure 18)\n\n";
  report::write_run_header(out, reproduce_command, date, load_before, load_after, DELAUNAY_MESH_BENCHMARK_BUILD_TYPE,
                           DELAUNAY_MESH_BENCHMARK_REVISION, CGAL_VERSION_STR, command_line, wall_seconds);
  out << "The same shape, about " << target
      << " vertices each time, tessellated by rows of triangles offset by half a step: for anisotropy τ, "
         "each triangle has its base b along the shape's circles and height (√3/2) b / τ, so its apex angle is "
         "2 atan(τ/√3) (60° at τ = 1, 176.9° at τ = 64), and the rows are τ times denser while the circles get "
         "√τ times fewer vertices. *cylinder*: radius 1, height 6π, open (two boundary circles), τ exact; "
         "*torus*: radii 3 and 1, closed, τ measured on the circle of radius 3 (×4/3 on the outer equator, ×2/3 "
         "on the inner one). No perturbation: the curvature alone makes the squashed triangles' edges non-flippable. "
         "Refinement with the default parameters (the rule of --rule, adaptive by default, with its default order; "
         "Surface_mesh<Epick>, or a copy in Surface_mesh<Epeck> with --kernel epeck, whose split points are exact "
         "points of their input edges unless --round-split-points gives `round_split_points(true)`: "
      << (bench_round ? "given" : "not given") << " in this run), each in a "
         "forked child (time-out "
      << timeout << " s, split limit " << k << " × V + 1000); every output checked with `is_delaunay_mesh()`.\n\n";
  if(!png_path.empty())
    out << "![anisotropy](" << png_path.substr(png_path.find_last_of('/') == std::string::npos ? 0 : png_path.find_last_of('/') + 1)
        << ")\n\n";
  for(int s = 0; s < NUM_SHAPES; ++s) {
    Table t;
    t.header = {"τ", "around × rows", "V", "E", "angles (°)", "NLD flippable", "NLD non-flippable", "NLD boundary",
                "splits", "DM V", "DM V / V", "splits / NLD to split", "time (ms)", "DM"};
    for(int i = 0; i < NUM_TAUS; ++i) {
      const Result& r = results[s][i];
      if(!r.ok()) {
        t.rows.push_back({std::to_string(taus[i]), std::to_string(r.around) + " × " + std::to_string(r.rows),
                          count(r.vertices), "", "", "", "", "", std::string(CH::status_word(r.status)) + ": " + r.message,
                          "", "", "", "", ""});
        continue;
      }
      t.rows.push_back({std::to_string(taus[i]), std::to_string(r.around) + " × " + std::to_string(r.rows),
                        count(r.vertices), count(r.edges), fmt("%.1f", r.min_angle) + " – " + fmt("%.1f", r.max_angle),
                        count(r.nld_flippable), count(r.nld_non_flippable), count(r.nld_boundary), count(r.splits),
                        count(r.output_vertices), ratio(safe_ratio(double(r.output_vertices), double(r.vertices))),
                        ratio(safe_ratio(double(r.splits), double(r.nld_non_flippable + r.nld_boundary))),
                        ms(r.seconds), r.delaunay && r.nld_after == 0 ? "ok" : "**FAIL**"});
    }
    out << "## " << shape_names[s] << "\n\n";
    t.print(out);
  }
  // The growth: log-log slope of DM V / V against tau over tau >= 4.
  out << "Growth of the output with the anisotropy (least squares of log(DM V / V) on log τ, τ ≥ 4): ";
  for(int s = 0; s < NUM_SHAPES; ++s) {
    std::vector<double> x, y;
    for(int i = 0; i < NUM_TAUS; ++i)
      if(taus[i] >= 4 && results[s][i].ok() && results[s][i].output_vertices > 0) {
        x.push_back(std::log(double(taus[i])));
        y.push_back(std::log(double(results[s][i].output_vertices) / double(results[s][i].vertices)));
      }
    const Linear_fit f = fit_line(x, y);
    out << (s ? "; " : "") << shape_names[s] << " exponent " << fmt("%.2f", f.slope) << " (R² " << fmt("%.3f", f.r2)
        << ", " << f.n << " points)";
  }
  out << ".\n\n";
  std::vector<std::string> problems;
  for(int s = 0; s < NUM_SHAPES; ++s)
    for(int i = 0; i < NUM_TAUS; ++i) {
      const Result& r = results[s][i];
      const std::string where = std::string(shape_names[s]) + ", τ = " + std::to_string(taus[i]);
      if(!r.ok())
        problems.push_back(where + ": " + CH::status_word(r.status) + " (" + r.message + ")");
      else if(!r.delaunay || r.nld_after != 0)
        problems.push_back(where + ": the output is not a Delaunay mesh");
    }
  out << "Failures: ";
  if(problems.empty())
    out << "none — every output is a Delaunay mesh (exact check).\n\n";
  else {
    out << "\n\n";
    for(const std::string& p : problems)
      out << "- " << p << "\n";
    out << "\n";
  }
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Command_line::Wording wording;
  wording.has_data = false; // every input is generated
  wording.out = "also write the markdown fragment to FILE.md";
  wording.measurement = "one tessellation";
  wording.no_fork = "refine in this process (a crash ends the benchmark)";
  Command_line command("anisotropy_benchmark", "", 300, wording);
  std::string png_path, write_dir, kernel_name, rule_name;
  std::string plot_data_path = std::string(DELAUNAY_MESH_BENCHMARK_BINARY_DIR) + "/anisotropy.dat";
  std::size_t target = 25000, k = 500;
  command.own()("png", po::value<std::string>(&png_path)->value_name("FILE.png"),
                "draw DM size and splits against the anisotropy with gnuplot")(
      "plot-data", po::value<std::string>(&plot_data_path)->value_name("FILE"),
      "the curve data and the gnuplot script (default " DELAUNAY_MESH_BENCHMARK_BINARY_DIR "/anisotropy.dat)")(
      "vertices", po::value<std::size_t>(&target)->value_name("N"), "vertices of every tessellation (default 25000)")(
      "max-splits-per-vertex", po::value<std::size_t>(&k)->value_name("K"), "split limit K x V + 1000 (default 500)")(
      "kernel", po::value<std::string>(&kernel_name)->value_name("K"),
      "epick (default) or epeck (the same meshes, exact constructions)")(
      "rule", po::value<std::string>(&rule_name)->value_name("NAME"), "adaptive (default), geometry, dyer or midpoint")(
      "round-split-points", po::bool_switch(&bench_round),
      "with --kernel epeck: round_split_points(true), every split point stored as the nearest doubles (as the "
      "command-line tool's --kernel epeck does), which lets the right-angle points of the adaptive rule apply")(
      "write-meshes", po::value<std::string>(&write_dir)->value_name("DIR"),
      "also write every input and its Delaunay mesh as OFF files into DIR");
  command.parse(argc, argv);
  const std::string &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork;
  bench_epeck = kernel_name == "epeck";
  bench_rule = rule_name == "geometry"   ? DM::Split_rule::GEOMETRY_AWARE
               : rule_name == "dyer"     ? DM::Split_rule::DYER
               : rule_name == "midpoint" ? DM::Split_rule::MIDPOINT
                                         : DM::Split_rule::ADAPTIVE;
  if(bench_round && !bench_epeck) {
    std::cerr << "--round-split-points needs --kernel epeck (Epick stores doubles anyway)\n";
    return 1;
  }
  if(target < 100) {
    std::cerr << "--vertices must be at least 100\n";
    return 1;
  }

  const std::string date = utc_date();
  const std::string load_before = load_average();
  const double wall_start = now_seconds();
  Result results[NUM_SHAPES][NUM_TAUS];
  for(int s = 0; s < NUM_SHAPES; ++s)
    for(int i = 0; i < NUM_TAUS; ++i) {
      std::cerr << shape_names[s] << ", tau = " << taus[i] << ": " << std::flush;
      Result r = CH::run<Result>([&]() { return measure(Shape(s), taus[i], target, k, write_dir); }, use_fork, timeout);
      if(!r.ok()) { // the input's description for the table
        Mesh tm;
        make_shape(Shape(s), double(taus[i]), target, tm, r.around, r.rows);
        r.vertices = tm.number_of_vertices();
        std::cerr << CH::status_word(r.status) << " " << r.message << "\n";
      } else {
        std::cerr << r.vertices << " V, " << r.splits << " splits, " << ms(r.seconds) << " ms\n";
      }
      results[s][i] = r;
    }
  if(!png_path.empty())
    write_plot(results, plot_data_path, png_path);

  std::ostringstream report;
  write_report(report, results, target, command_line, date, load_before, load_average(), now_seconds() - wall_start,
               png_path, timeout, k);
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
  for(const auto& row : results)
    for(const Result& r : row)
      if(!r.ok() || !r.delaunay)
        return 2;
  return 0;
}
