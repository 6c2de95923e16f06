// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The analogue of Figure 12a of Liu et al. 2015: over every libcgal-demo mesh that is a manifold
// triangle mesh (closed or with boundary), the ratio of split vertices (splits / input vertices)
// against the ratio of NLD edges that must be split (non-flippable and boundary NLD edges / input
// edges), with a least-squares line.
//
//   split_ratio_benchmark [--data DIR] [--out FILE.md] [--png FILE.png] [--plot-data FILE.dat]
//                         [--timeout SEC] [--max-splits-per-vertex K] [--no-fork]
//
// Every file of DIR ending in .off, .ply or .stl (a .ply or .stl whose stem also has a .off is the
// same mesh and skipped) is read as a polygon soup; it is measured if it is a triangle mesh whose
// soup is an oriented (or orientable) manifold mesh without duplicated vertices and that passes
// validate_input_mesh(); isolated vertices are removed first. Each refinement
// (refine_to_delaunay_mesh(), default parameters, Surface_mesh<Epick>, or Surface_mesh<Epeck> with --kernel epeck) runs in a forked child
// with a time-out and a split limit (--max-splits-per-vertex times the input's vertices); every
// output is checked with is_delaunay_mesh().
//
// The program prints a markdown fragment and writes it to --out; with --png it writes the
// points (--plot-data) and a gnuplot script and runs gnuplot.

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/IO/polygon_soup_io.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/version.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <dirent.h>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark_support.h"

namespace {

using namespace dm_bench;
namespace CH = dm_bench::child;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef Epick::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Surface_mesh<CGAL::Exact_predicates_exact_constructions_kernel::Point_3> Exact_mesh;

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

const char* const reproduce_command =
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
    "cmake --build build -j2 --target split_ratio_benchmark && "
    "./build/bin/split_ratio_benchmark --compare --out split_ratio.md --png benchmark/fig/split_ratio.png";

// Plain data, so that a child process can send it through a pipe.
struct Result
{
  int status = CH::NOT_RUN;
  char message[200] = {0};
  std::size_t vertices = 0, edges = 0, faces = 0, border_edges = 0;
  std::size_t nld_flippable = 0, nld_non_flippable = 0, nld_boundary = 0;
  std::size_t splits = 0, boundary_splits = 0, flips = 0, nld_after = 0;
  bool delaunay = false;
  double seconds = 0.;

  bool ok() const { return status == CH::OK; }
  double x() const { return safe_ratio(double(nld_non_flippable + nld_boundary), double(edges)); }
  double x_interior() const { return safe_ratio(double(nld_non_flippable), double(edges)); }
  double y() const { return safe_ratio(double(splits), double(vertices)); }
};

struct Entry
{
  std::string file;
  std::string skip_reason; // empty: measured
  Result r;                  // the rule of --rule (default: the default rule)
  std::vector<Result> by_rule; // with --compare: one per rule of `compared_rules`
};

// --compare: every rule on every mesh; the first is the default.
const std::pair<DM::Split_rule, const char*> compared_rules[] = {{DM::Split_rule::ADAPTIVE, "adaptive (default)"},
                                                                  {DM::Split_rule::GEOMETRY_AWARE, "geometry-aware"},
                                                                  {DM::Split_rule::DYER, "Dyer"},
                                                                  {DM::Split_rule::MIDPOINT, "midpoint"}};
const std::size_t n_compared = sizeof(compared_rules) / sizeof(compared_rules[0]);

bool parse_rule(const std::string& name, DM::Split_rule& rule)
{
  if(name == "adaptive") rule = DM::Split_rule::ADAPTIVE;
  else if(name == "geometry") rule = DM::Split_rule::GEOMETRY_AWARE;
  else if(name == "dyer") rule = DM::Split_rule::DYER;
  else if(name == "midpoint") rule = DM::Split_rule::MIDPOINT;
  else return false;
  return true;
}

std::string stem_of(const std::string& file) { return file.substr(0, file.find_last_of('.')); }
std::string extension_of(const std::string& file)
{
  const std::size_t dot = file.find_last_of('.');
  std::string e = dot == std::string::npos ? std::string() : file.substr(dot + 1);
  for(char& c : e)
    c = char(std::tolower(static_cast<unsigned char>(c)));
  return e;
}

// Reads `path` into `mesh` if it is a manifold triangle mesh; otherwise returns why not.
std::string load(const std::string& path, Mesh& mesh)
{
  std::vector<Point> points;
  std::vector<std::vector<std::size_t> > polygons;
  if(!CGAL::IO::read_polygon_soup(path, points, polygons, CGAL::parameters::verbose(false)))
    return "unreadable";
  if(polygons.empty())
    return "no face";
  for(const auto& p : polygons)
    if(p.size() != 3)
      return "not a triangle mesh (polygon faces)";
  for(const auto& p : polygons)
    for(const std::size_t v : p)
      if(v >= points.size())
        return "face index out of range";
  for(const auto& p : polygons)
    if(p[0] == p[1] || p[1] == p[2] || p[2] == p[0])
      return "zero-area face (repeated vertex)";
  if(!PMP::is_polygon_soup_a_polygon_mesh(polygons)) {
    const std::size_t n = points.size();
    if(!PMP::orient_polygon_soup(points, polygons) || points.size() != n)
      return "non-manifold or non-orientable";
  }
  mesh.clear();
  PMP::polygon_soup_to_polygon_mesh(points, polygons, mesh);
  std::vector<Mesh::Vertex_index> isolated;
  for(const auto v : mesh.vertices())
    if(mesh.is_isolated(v))
      isolated.push_back(v);
  for(const auto v : isolated)
    mesh.remove_vertex(v);
  mesh.collect_garbage();
  try {
    DM::validate_input_mesh(mesh);
  } catch(const DM::Invalid_input& e) {
    return std::string("invalid input: ") + DM::to_string(e.problem());
  }
  return std::string();
}

bool order_given = false;                                 // --order; else each rule's default order
DM::Processing_order order = DM::Processing_order::STACK; // --order
bool exact_kernel = false;                                // --kernel epeck: Surface_mesh<Epeck>

template <class TM>
DM::Refinement_statistics refine_and_time(TM& tm, std::size_t max_splits, DM::Split_rule rule, Result& r)
{
  const double start = now_seconds();
  const auto np = DMP::maximum_number_of_splits(max_splits, DMP::split_rule(rule));
  const DM::Refinement_statistics s = order_given ? DM::refine_to_delaunay_mesh(tm, DMP::processing_order(order, np))
                                                  : DM::refine_to_delaunay_mesh(tm, np);
  r.seconds = now_seconds() - start;
  r.delaunay = DM::is_delaunay_mesh(tm);
  return s;
}

Result measure(const Mesh& input, std::size_t max_splits_per_vertex, DM::Split_rule rule)
{
  Result r;
  try {
    r.vertices = input.number_of_vertices();
    r.edges = input.number_of_edges();
    r.faces = input.number_of_faces();
    for(const auto e : input.edges())
      if(input.is_border(e))
        ++r.border_edges;
    const std::size_t cap = max_splits_per_vertex * r.vertices + 1000;
    DM::Refinement_statistics s;
    if(exact_kernel) {
      Exact_mesh tm; // the same points, converted exactly
      CGAL::copy_face_graph(input, tm);
      s = refine_and_time(tm, cap, rule, r);
    } else {
      Mesh tm = input;
      s = refine_and_time(tm, cap, rule, r);
    }
    r.nld_flippable = s.nld_before.flippable;
    r.nld_non_flippable = s.nld_before.non_flippable;
    r.nld_boundary = s.nld_before.boundary;
    r.splits = s.splits;
    r.boundary_splits = s.boundary_splits;
    r.flips = s.flips;
    r.nld_after = s.nld_after;
    r.status = CH::OK;
  } catch(const DM::Split_limit_exceeded& e) {
    r.status = CH::EXCEPTION;
    CH::set_message(r.message, std::string("split limit: ") + e.what());
  } catch(const std::exception& e) {
    r.status = CH::EXCEPTION;
    CH::set_message(r.message, e.what());
  }
  return r;
}

// The non-flippable NLD counts need the input's classification even when the refinement fails.
void count_input(const Mesh& mesh, Result& r)
{
  r.vertices = mesh.number_of_vertices();
  r.edges = mesh.number_of_edges();
  r.faces = mesh.number_of_faces();
  r.border_edges = 0;
  for(const auto e : mesh.edges())
    if(mesh.is_border(e))
      ++r.border_edges;
  const DM::NLD_edge_counts c = DM::count_non_locally_delaunay_edges(mesh);
  r.nld_flippable = c.flippable;
  r.nld_non_flippable = c.non_flippable;
  r.nld_boundary = c.boundary;
}

double median_y_over_x(const std::vector<Entry>& entries)
{
  std::vector<double> q;
  for(const Entry& e : entries)
    if(e.skip_reason.empty() && e.r.ok() && e.r.x() > 0.)
      q.push_back(e.r.y() / e.r.x());
  return median(q);
}

std::string g4(double x)
{
  if(!std::isfinite(x))
    return "–";
  return fmt(std::fabs(x) >= 100. ? "%.1f" : "%.4g", x);
}

void write_plot(const std::vector<Entry>& entries, const Linear_fit& fit, const Linear_fit& power,
                const std::string& data_path, const std::string& png_path)
{
  double max_x = 0., max_y = 0.;
  {
    std::ofstream d(data_path);
    d << "# split_ratio_benchmark: x = (non-flippable + boundary NLD edges) / input edges, y = splits / input "
         "vertices, name\n";
    for(const Entry& e : entries)
      if(e.skip_reason.empty() && e.r.ok()) {
        d << e.r.x() << " " << e.r.y() << " " << stem_of(e.file) << "\n";
        max_x = (std::max)(max_x, e.r.x());
        max_y = (std::max)(max_y, e.r.y());
      }
  }
  const std::string script = data_path + ".gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 1400,640 enhanced font 'Sans,11'\n";
    g << "set output '" << png_path << "'\n";
    g << "set multiplot layout 1,2 title 'refine\\_to\\_delaunay\\_mesh on " << fit.n
      << " libcgal-demo meshes: split-vertex ratio vs NLD-edge ratio (cf. Liu et al. 2015, Fig. 12a)'\n";
    g << "set grid\nset key at graph 0.62, graph 0.97\n";
    g << "set xlabel '(non-flippable + boundary NLD edges) / input edges'\n";
    g << "set ylabel 'splits / input vertices'\n";
    g << "f(x) = " << fit.slope << " * x + " << fit.intercept << "\n";
    g << "set title 'linear axes'\n";
    g << "plot '" << data_path << "' using 1:2 with points pt 7 ps 1 lc rgb '#1f77b4' title 'meshes', \\\n"
      << "     f(x) with lines lw 2 lc rgb '#d62728' title sprintf('y = %.3g x %+.3g, R^2 = %.3f', " << fit.slope
      << ", " << fit.intercept << ", " << fit.r2 << ")\n";
    g << "set title 'log-log axes (meshes with x > 0 and y > 0)'\n";
    g << "set logscale xy\nset format x '10^{%L}'\nset format y '10^{%L}'\nunset key\nset key inside top left\n";
    g << "p(x) = exp(" << power.intercept << ") * x**" << power.slope << "\n";
    g << "plot '" << data_path << "' using ($1 > 0 ? $1 : NaN):($2 > 0 ? $2 : NaN) with points pt 7 ps 1 lc rgb "
         "'#1f77b4' title 'meshes', \\\n"
      << "     p(x) with lines lw 2 lc rgb '#2ca02c' title sprintf('log-log fit: y = %.3g x^{%.2f}, R^2 = %.3f', "
      << std::exp(power.intercept) << ", " << power.slope << ", " << power.r2 << "), \\\n"
      << "     '" << data_path << "' using ($1 > 0 && $2 > 5 ? $1 : NaN):2:3 with labels "
         "offset 0,0.8 font 'Sans,8' noenhanced notitle\n";
    g << "unset multiplot\n";
  }
  (void)max_x;
  (void)max_y;
  if(report::run_gnuplot(script))
    std::cerr << "plot written to " << png_path << " (data: " << data_path << ")\n";
}

void write_report(std::ostream& out, const std::vector<Entry>& entries, const Linear_fit& fit,
                  const Linear_fit& fit_interior, const Linear_fit& power, const std::string& command_line, const std::string& date,
                  const std::string& load_before, const std::string& load_after, double wall_seconds,
                  const std::string& data_dir, const std::string& png_path, int timeout, std::size_t k)
{
  out << "# Split-vertex ratio against NLD-edge ratio on all libcgal-demo meshes (Figure 12a)\n\n";
  report::write_run_header(out, reproduce_command, date, load_before, load_after, DELAUNAY_MESH_BENCHMARK_BUILD_TYPE,
                           DELAUNAY_MESH_BENCHMARK_REVISION, CGAL_VERSION_STR, command_line, wall_seconds);

  std::size_t measured = 0, failed = 0, all = entries.size();
  std::map<std::string, std::vector<std::string> > skipped;
  for(const Entry& e : entries) {
    if(!e.skip_reason.empty())
      skipped[e.skip_reason].push_back(e.file);
    else if(e.r.ok())
      ++measured;
    else
      ++failed;
  }
  std::size_t n_skipped = 0;
  for(const auto& s : skipped)
    n_skipped += s.second.size();

  out << "Every file of `" << data_dir << "` (" << all << " files: .off, and .ply/.stl whose stem has no .off) "
      << "is read as a polygon soup; the " << (measured + failed)
      << " that are manifold triangle meshes (closed or with boundary, isolated vertices removed) are refined with "
         "the default parameters (unless --rule or --order says otherwise: adaptive rule with its default order (the better of priority and stack), the other rules with the stack order, Surface_mesh<Epick>, or Surface_mesh<Epeck> with --kernel epeck), each in a forked child "
         "(time-out "
      << timeout << " s, split limit " << k << " × V + 1000). " << n_skipped << " files are skipped:\n\n";
  for(const auto& s : skipped) {
    out << "- " << s.first << " (" << s.second.size() << "): ";
    for(std::size_t i = 0; i < s.second.size(); ++i)
      out << (i ? ", " : "") << "`" << s.second[i] << "`";
    out << "\n";
  }
  out << "\n";

  out << "x = (non-flippable + boundary NLD edges of the input) / input edges (the edges that must be split; "
         "the paper's Figure 12a plots the non-flippable ones, boundary NLD edges cannot be flipped either), "
         "y = splits / input vertices. Least-squares line over the "
      << fit.n << " refined meshes:\n\n";
  out << "- **y = " << g4(fit.slope) << " x " << (fit.intercept < 0 ? "− " : "+ ") << g4(std::fabs(fit.intercept))
      << "**, R² = " << fmt("%.3f", fit.r2) << "\n";
  out << "- with x = non-flippable NLD edges / input edges only (boundary NLD edges left out of x): y = "
      << g4(fit_interior.slope) << " x " << (fit_interior.intercept < 0 ? "− " : "+ ")
      << g4(std::fabs(fit_interior.intercept)) << ", R² = " << fmt("%.3f", fit_interior.r2) << "\n";
  out << "- a power law fitted on log-log axes (the " << power.n << " meshes with x > 0 and y > 0, least squares on "
         "log y = p log x + log c): y = " << g4(std::exp(power.intercept)) << " x^" << fmt("%.3f", power.slope)
      << ", R² = " << fmt("%.3f", power.r2) << " (in log space)\n\n";
  out << "The linear fit is dominated by a few CAD meshes (`mpi_triang`, `pinion`, `pinion_small`, `anchor`, "
         "`handle`, ...) whose long thin triangles need tens of splits per NLD edge; the paper's line is over "
         "common models with fair triangulations. The median y / x over the meshes with x > 0 is "
      << ratio(median_y_over_x(entries)) << ".\n\n";
  if(!png_path.empty())
    out << "![split ratio](" << png_path.substr(png_path.find_last_of('/') == std::string::npos ? 0 : png_path.find_last_of('/') + 1)
        << ")\n\n";

  std::vector<const Entry*> rows;
  for(const Entry& e : entries)
    if(e.skip_reason.empty())
      rows.push_back(&e);
  std::sort(rows.begin(), rows.end(), [](const Entry* a, const Entry* b) {
    const double xa = a->r.ok() ? a->r.x() : -1., xb = b->r.ok() ? b->r.x() : -1.;
    return xa != xb ? xa < xb : a->file < b->file;
  });
  Table t;
  t.header = {"mesh", "V", "E", "border E", "NLD flippable", "NLD non-flippable", "NLD boundary", "x = NLD to split / E",
              "splits", "y = splits / V", "y / x", "time (ms)", "DM"};
  for(const Entry* e : rows) {
    const Result& r = e->r;
    if(!r.ok()) {
      t.rows.push_back({"`" + e->file + "`", count(r.vertices), count(r.edges), count(r.border_edges),
                        count(r.nld_flippable), count(r.nld_non_flippable), count(r.nld_boundary),
                        fmt("%.4f", r.x()), std::string(CH::status_word(r.status)) + ": " + r.message, "", "", "", ""});
      continue;
    }
    t.rows.push_back({"`" + e->file + "`", count(r.vertices), count(r.edges), count(r.border_edges),
                      count(r.nld_flippable), count(r.nld_non_flippable), count(r.nld_boundary), fmt("%.4f", r.x()),
                      count(r.splits), fmt("%.4f", r.y()), ratio(safe_ratio(r.y(), r.x())), ms(r.seconds),
                      r.delaunay && r.nld_after == 0 ? "ok" : "**FAIL**"});
  }
  out << "Per mesh, in increasing x (\"DM\": `is_delaunay_mesh()` holds on the output; y / x = splits per NLD edge to "
         "split × E / V):\n\n";
  t.print(out);

  std::vector<std::string> problems;
  for(const Entry* e : rows) {
    if(!e->r.ok())
      problems.push_back("`" + e->file + "`: " + CH::status_word(e->r.status) + " (" + e->r.message + ")");
    else if(!e->r.delaunay || e->r.nld_after != 0)
      problems.push_back("`" + e->file + "`: the output is not a Delaunay mesh");
  }
  out << "Failures: ";
  if(problems.empty())
    out << "none — every refined output is a Delaunay mesh (exact check).\n\n";
  else {
    out << "\n\n";
    for(const std::string& p : problems)
      out << "- " << p << "\n";
    out << "\n";
  }
}

// --compare: total splits of each rule over the meshes on which every rule ran, and per mesh the
// default rule's splits over the best of the others.
void write_comparison(std::ostream& out, const std::vector<Entry>& entries)
{
  std::vector<std::size_t> total(n_compared, 0);
  std::size_t n_all = 0, n_within = 0;
  double worst = 0.;
  std::string worst_mesh;
  std::vector<std::string> not_all;
  Table t;
  t.header = {"mesh", "V"};
  for(const auto& r : compared_rules)
    t.header.push_back(r.second);
  t.header.push_back("default / best other");
  t.header.push_back("default time (ms)");
  for(const Entry& e : entries) {
    if(!e.skip_reason.empty() || e.by_rule.size() != n_compared)
      continue;
    bool all_ok = true;
    for(const Result& r : e.by_rule)
      all_ok = all_ok && r.ok() && r.delaunay && r.nld_after == 0;
    std::vector<std::string> row = {"`" + stem_of(e.file) + "`", count(e.by_rule[0].vertices)};
    for(const Result& r : e.by_rule)
      row.push_back(r.ok() ? count(r.splits) : std::string(CH::status_word(r.status)));
    if(!all_ok) {
      not_all.push_back(stem_of(e.file));
      row.push_back("–");
      row.push_back(e.by_rule[0].ok() ? ms(e.by_rule[0].seconds) : "–");
      t.rows.push_back(row);
      continue;
    }
    ++n_all;
    std::size_t best_other = (std::numeric_limits<std::size_t>::max)();
    for(std::size_t i = 0; i < n_compared; ++i) {
      total[i] += e.by_rule[i].splits;
      if(i > 0)
        best_other = (std::min)(best_other, e.by_rule[i].splits);
    }
    const double q = best_other == 0 ? (e.by_rule[0].splits == 0 ? 1. : std::numeric_limits<double>::infinity())
                                     : double(e.by_rule[0].splits) / double(best_other);
    if(q <= 1.05)
      ++n_within;
    if(q > worst) {
      worst = q;
      worst_mesh = stem_of(e.file);
    }
    row.push_back(fmt("%.3f", q));
    row.push_back(ms(e.by_rule[0].seconds));
    t.rows.push_back(row);
  }
  out << "### The split rules side by side\n\n";
  out << "Total splits over the " << n_all << " meshes on which every rule ran (Surface_mesh<" << (exact_kernel ? "Epeck" : "Epick") << ">, each rule with its default order: adaptive the better of priority and stack, the others stack):\n\n";
  for(std::size_t i = 0; i < n_compared; ++i)
    out << "- " << compared_rules[i].second << ": **" << count(total[i]) << "**"
        << (i > 0 ? " (default / this: " + fmt("%.3f", safe_ratio(double(total[0]), double(total[i]))) + ")" : "")
        << "\n";
  out << "\nThe default is within 1.05× the best of the other rules on " << n_within << " of " << n_all
      << " meshes; the worst ratio is " << fmt("%.3f", worst) << " (`" << worst_mesh << "`).";
  if(!not_all.empty()) {
    out << " Not every rule ran on:";
    for(const std::string& m : not_all)
      out << " `" << m << "`";
    out << ".";
  }
  out << "\n\n";
  t.print(out);
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Command_line::Wording wording;
  wording.data = "directory of the meshes";
  wording.out = "also write the markdown fragment to FILE.md";
  wording.measurement = "one mesh";
  wording.no_fork = "refine in this process (a crash ends the benchmark)";
  Command_line command("split_ratio_benchmark", DELAUNAY_MESH_DATA_DIR, 300, wording);
  std::string png_path, rule_name, order_name, kernel_name = "epick";
  std::string plot_data_path = std::string(DELAUNAY_MESH_BENCHMARK_BINARY_DIR) + "/split_ratio.dat";
  std::size_t k = 500;
  std::vector<std::string> only_lists;
  command.own()("png", po::value<std::string>(&png_path)->value_name("FILE.png"),
                "draw the scatter plot and the fitted line with gnuplot")(
      "plot-data", po::value<std::string>(&plot_data_path)->value_name("FILE"),
      "the points and the gnuplot script (default " DELAUNAY_MESH_BENCHMARK_BINARY_DIR "/split_ratio.dat)")(
      "max-splits-per-vertex", po::value<std::size_t>(&k)->value_name("K"),
      "split limit K x V + 1000 per mesh (default 500)")(
      "rule", po::value<std::string>(&rule_name)->value_name("NAME"),
      "adaptive (default), geometry, dyer or midpoint")(
      "order", po::value<std::string>(&order_name)->value_name("ORDER"),
      "stack, queue, priority or best (default: each rule's default, best (of priority and stack) for adaptive, stack for the others)")(
      "compare", "also run every rule on every mesh and compare their splits")(
      "kernel", po::value<std::string>(&kernel_name)->value_name("K"),
      "epick (default) or epeck: refine Surface_mesh<Epeck> copies (exact split points)")(
      "only", po::value<std::vector<std::string> >(&only_lists)->composing()->value_name("NAMES"),
      "only the meshes whose file name contains one of the comma-separated NAMES");
  command.parse(argc, argv);
  const std::string &data_dir = command.data_dir, &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork, compare = command.has("compare");
  DM::Split_rule rule = DM::Split_rule::ADAPTIVE;
  if(!rule_name.empty() && !parse_rule(rule_name, rule)) {
    std::cerr << "--rule: unknown rule " << rule_name << " (adaptive, geometry, dyer or midpoint)\n";
    return 1;
  }
  if(kernel_name != "epick" && kernel_name != "epeck") {
    std::cerr << "--kernel: unknown kernel " << kernel_name << " (epick or epeck)\n";
    return 1;
  }
  exact_kernel = kernel_name == "epeck";
  if(!order_name.empty()) {
    order_given = true;
    if(order_name == "queue") order = DM::Processing_order::QUEUE;
    else if(order_name == "stack") order = DM::Processing_order::STACK;
    else if(order_name == "priority") order = DM::Processing_order::PRIORITY;
    else if(order_name == "best") order = DM::Processing_order::BEST_OF_PRIORITY_AND_STACK;
    else {
      std::cerr << "--order: unknown order " << order_name << " (stack, queue, priority or best)\n";
      return 2;
    }
  }
  std::vector<std::string> only;
  for(const std::string& list : only_lists) {
    std::stringstream ss(list);
    std::string item;
    while(std::getline(ss, item, ','))
      only.push_back(item);
  }

  // The files: .off, plus .ply/.stl whose stem has no .off.
  std::vector<std::string> files;
  {
    std::vector<std::string> all;
    if(DIR* d = opendir(data_dir.c_str())) {
      while(dirent* e = readdir(d)) {
        const std::string name = e->d_name;
        const std::string ext = extension_of(name);
        if(ext == "off" || ext == "ply" || ext == "stl")
          all.push_back(name);
      }
      closedir(d);
    }
    std::set<std::string> off_stems;
    for(const std::string& f : all)
      if(extension_of(f) == "off")
        off_stems.insert(stem_of(f));
    for(const std::string& f : all)
      if(extension_of(f) == "off" || !off_stems.count(stem_of(f)))
        files.push_back(f);
    std::sort(files.begin(), files.end());
  }
  if(files.empty()) {
    std::cerr << "no mesh in " << data_dir << "\n";
    return 2;
  }

  const std::string date = utc_date();
  const std::string load_before = load_average();
  const double wall_start = now_seconds();
  std::vector<Entry> entries;
  for(const std::string& f : files) {
    if(!only.empty() && std::none_of(only.begin(), only.end(), [&](const std::string& o) { return f.find(o) != std::string::npos; }))
      continue;
    Entry e;
    e.file = f;
    Mesh mesh;
    e.skip_reason = load(data_dir + "/" + f, mesh);
    if(!e.skip_reason.empty()) {
      std::cerr << f << ": skipped (" << e.skip_reason << ")\n";
      entries.push_back(e);
      continue;
    }
    std::cerr << f << " (" << mesh.number_of_vertices() << " V): " << std::flush;
    e.r = CH::run<Result>([&]() { return measure(mesh, k, rule); }, use_fork, timeout);
    if(compare) {
      for(std::size_t i = 0; i < n_compared; ++i) {
        if(compared_rules[i].first == rule)
          e.by_rule.push_back(e.r);
        else
          e.by_rule.push_back(CH::run<Result>([&]() { return measure(mesh, k, compared_rules[i].first); }, use_fork, timeout));
        std::cerr << (i ? " / " : "[") << (e.by_rule.back().ok() ? std::to_string(e.by_rule.back().splits) : "fail");
      }
      std::cerr << "] ";
    }
    if(!e.r.ok()) {
      Result partial = e.r;
      count_input(mesh, partial);
      e.r = partial;
      std::cerr << CH::status_word(e.r.status) << " " << e.r.message << "\n";
    } else {
      std::cerr << e.r.splits << " splits, " << ms(e.r.seconds) << " ms\n";
    }
    entries.push_back(e);
  }

  std::vector<double> xs, xis, ys;
  for(const Entry& e : entries)
    if(e.skip_reason.empty() && e.r.ok()) {
      xs.push_back(e.r.x());
      xis.push_back(e.r.x_interior());
      ys.push_back(e.r.y());
    }
  const Linear_fit fit = fit_line(xs, ys);
  const Linear_fit fit_interior = fit_line(xis, ys);
  std::vector<double> lx, ly;
  for(std::size_t i = 0; i < xs.size(); ++i)
    if(xs[i] > 0. && ys[i] > 0.) {
      lx.push_back(std::log(xs[i]));
      ly.push_back(std::log(ys[i]));
    }
  const Linear_fit power = fit_line(lx, ly);
  if(!png_path.empty())
    write_plot(entries, fit, power, plot_data_path, png_path);

  std::ostringstream report;
  write_report(report, entries, fit, fit_interior, power, command_line, date, load_before, load_average(),
               now_seconds() - wall_start, data_dir, png_path, timeout, k);
  if(compare)
    write_comparison(report, entries);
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
  for(const Entry& e : entries)
    if(e.skip_reason.empty() && (!e.r.ok() || !e.r.delaunay))
      return 2;
  return 0;
}
