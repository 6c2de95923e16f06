// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Time and peak memory of refine_to_delaunay_mesh() and simplify_delaunay_mesh() from 0.1 M to
// 2 M vertices, with CGAL's intrinsic Delaunay triangulation (Heat_method_3) as a reference.
//
//   scale_benchmark [--data DIR] [--base NAME] [--sizes N1,N2,...] [--out FILE.md] [--png FILE.png]
//                   [--plot-data FILE.dat] [--timeout SEC] [--simplify-fraction F] [--no-simplify]
//                   [--no-idt] [--idt-memory-limit MIB] [--no-fork]
//
// The inputs are generated, never stored: every triangle of DIR/NAME.off (default elephant) is
// cut into n x n triangles (n = 2 is one step of midpoint subdivision), with n chosen so that the
// vertex count is nearest the target. The new vertices are moved along the normal (the face's,
// or the mean of the two faces' on an input edge) by a deterministic pseudo-random amount of at
// most 1 % of the sub-edge length, so that the pieces of an input triangle are not coplanar.
//
// For every size, three forked children each generate the input again and measure one thing:
//   refine    refine_to_delaunay_mesh() (default parameters, Surface_mesh<Epick>);
//   simplify  refine, then simplify_delaunay_mesh() to --simplify-fraction (default 10 %) of the
//             input's vertex count (only the simplification is measured);
//   IDT       construction of CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh,
//             Intrinsic_Delaunay> on the input (intrinsic flips, the cotangent Laplacian and the two
//             LDLT factorizations it does in its constructor), if built with Eigen, under an
//             address-space limit (--idt-memory-limit, default 8192 MiB).
// The peak memory of a phase is VmHWM of the child after the phase, reset (/proc/self/clear_refs)
// just before it, so it includes the mesh the phase starts from; "whole child" is ru_maxrss
// (generation included). Growth rates are least-squares slopes on log-log axes against the input's
// vertex count. The requirement checked: a 2 M-vertex refinement finishes under 2 GiB peak.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/version.h>
#ifdef DELAUNAY_MESH_WITH_EIGEN
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#endif

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <map>
#include <new>
#include <sstream>
#include <string>
#include <vector>

#include <malloc.h>
#include <sys/resource.h>

#include "benchmark_support.h"

namespace {

using namespace dm_bench;
namespace CH = dm_bench::child;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef Epick::Point_3 Point;
typedef Epick::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace PMP = CGAL::Polygon_mesh_processing;

const char* const reproduce_command =
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
    "cmake --build build -j2 --target scale_benchmark && "
    "./build/bin/scale_benchmark --out scale.md --png benchmark/fig/scale.png";

const double requirement_vertices = 2e6;
const double requirement_mib = 2048.;

// ------------------------------------------------------------------------------------------------
// The generated inputs

// Vertices of the n x n subdivision of a mesh with V vertices, E edges, F faces.
std::size_t subdivided_vertices(std::size_t V, std::size_t E, std::size_t F, std::size_t n)
{
  return V + E * (n - 1) + F * ((n - 1) * (n - 2) / 2);
}

// A deterministic number in [-1, 1] for index i (splitmix64).
double noise(std::uint64_t i)
{
  std::uint64_t z = i + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z = z ^ (z >> 31);
  return double(z >> 11) / double(1ULL << 52) - 1.;
}

// Cuts every triangle of `base` into n x n triangles into `out` (see the file's comment).
void subdivide(const Mesh& base, std::size_t n, double amplitude, Mesh& out)
{
  std::vector<Point> points;
  std::vector<std::array<std::size_t, 3> > triangles;
  std::map<Mesh::Vertex_index, std::size_t> vid;
  for(const auto v : base.vertices()) {
    vid[v] = points.size();
    points.push_back(base.point(v));
  }
  auto normal_of = [&](Mesh::Face_index f) {
    const auto h = base.halfedge(f);
    const Point& a = base.point(base.source(h));
    const Point& b = base.point(base.target(h));
    const Point& c = base.point(base.target(base.next(h)));
    Vector nv = CGAL::cross_product(b - a, c - a);
    const double l = std::sqrt(nv.squared_length());
    return l > 0. ? nv / l : Vector(0, 0, 0);
  };
  auto sub_length = [&](Mesh::Face_index f) {
    double s = 0.;
    for(const auto h : CGAL::halfedges_around_face(base.halfedge(f), base))
      s += std::sqrt(CGAL::squared_distance(base.point(base.source(h)), base.point(base.target(h))));
    return s / (3. * double(n));
  };
  // Edge points: for the edge (u, v), u < v, the point at k / n from u is edge_base + k - 1.
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> edge_base;
  for(const auto e : base.edges()) {
    const auto h = base.halfedge(e);
    std::size_t u = vid[base.source(h)], v = vid[base.target(h)];
    if(u > v)
      std::swap(u, v);
    Vector nv(0, 0, 0);
    double len = 0.;
    int faces = 0;
    for(const auto g : {h, base.opposite(h)})
      if(!base.is_border(g)) {
        nv = nv + normal_of(base.face(g));
        len += sub_length(base.face(g));
        ++faces;
      }
    const double l = std::sqrt(nv.squared_length());
    if(l > 0.)
      nv = nv / l;
    len /= double((std::max)(1, faces));
    edge_base[{u, v}] = points.size();
    for(std::size_t k = 1; k < n; ++k) {
      const double t = double(k) / double(n);
      const Point p = points[u] + t * (points[v] - points[u]);
      points.push_back(p + (amplitude * len * noise(points.size())) * nv);
    }
  }
  auto edge_point = [&](std::size_t p, std::size_t q, std::size_t k) { // at k / n from p
    if(p < q)
      return edge_base[{p, q}] + k - 1;
    return edge_base[{q, p}] + (n - k) - 1;
  };
  std::vector<std::size_t> grid((n + 1) * (n + 1));
  for(const auto f : base.faces()) {
    const auto h = base.halfedge(f);
    const std::size_t a = vid[base.source(h)], b = vid[base.target(h)], c = vid[base.target(base.next(h))];
    const Vector nv = normal_of(f);
    const double len = sub_length(f);
    auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return grid[i * (n + 1) + j]; };
    for(std::size_t i = 0; i <= n; ++i)
      for(std::size_t j = 0; i + j <= n; ++j) {
        if(i == 0 && j == 0)
          at(i, j) = a;
        else if(i == n)
          at(i, j) = b;
        else if(j == n)
          at(i, j) = c;
        else if(j == 0)
          at(i, j) = edge_point(a, b, i);
        else if(i == 0)
          at(i, j) = edge_point(a, c, j);
        else if(i + j == n)
          at(i, j) = edge_point(b, c, j);
        else {
          const Point p = points[a] + (double(i) / double(n)) * (points[b] - points[a]) +
                          (double(j) / double(n)) * (points[c] - points[a]);
          at(i, j) = points.size();
          points.push_back(p + (amplitude * len * noise(points.size())) * nv);
        }
      }
    for(std::size_t i = 0; i < n; ++i)
      for(std::size_t j = 0; i + j < n; ++j) {
        triangles.push_back({at(i, j), at(i + 1, j), at(i, j + 1)});
        if(i + j + 2 <= n)
          triangles.push_back({at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
      }
  }
  out.clear();
  PMP::polygon_soup_to_polygon_mesh(points, triangles, out);
}

struct Input_spec
{
  std::string base_path;
  std::size_t n = 1;
  double amplitude = 0.01;
};

bool load_base(const std::string& path, Mesh& base)
{
  return CGAL::IO::read_polygon_mesh(path, base) && CGAL::is_triangle_mesh(base) && !base.is_empty();
}

// Generates the input of `spec` and returns it as a fresh mesh, the generation's memory released.
void generate(const Input_spec& spec, Mesh& mesh, double& seconds)
{
  const double start = now_seconds();
  Mesh base;
  if(!load_base(spec.base_path, base))
    throw std::runtime_error("cannot read " + spec.base_path);
  subdivide(base, spec.n, spec.amplitude, mesh);
  seconds = now_seconds() - start;
  malloc_trim(0);
}

// ------------------------------------------------------------------------------------------------
// Measurements (plain data, so that a child process can send them through a pipe)

struct Phase
{
  int status = CH::NOT_RUN;
  char message[200] = {0};
  double seconds = 0.;
  double start_mib = -1.;   // resident memory at the start of the phase (the mesh it starts from)
  double peak_mib = -1.;    // VmHWM after the phase, reset at its start
  double child_peak_mib = -1.; // ru_maxrss of the child (generation included)
  bool peak_reset = false;  // the reset worked (otherwise peak_mib is the child's peak so far)
  // the input
  std::size_t vertices = 0, edges = 0, faces = 0;
  double generation_seconds = 0.;
  // refine
  std::size_t nld_flippable = 0, nld_non_flippable = 0, nld_boundary = 0;
  std::size_t splits = 0, flips = 0, nld_after = 0, output_vertices = 0;
  // simplify
  std::size_t simplify_input = 0, simplify_target = 0, simplify_output = 0, type_I = 0, type_II = 0;
  int stop = 0;
  std::size_t simplify_nld = 0;

  bool ok() const { return status == CH::OK; }
};

double child_peak_mib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return double(u.ru_maxrss) / 1024.;
}

void start_phase(Phase& p)
{
  malloc_trim(0);
  p.peak_reset = CH::reset_peak_memory();
  p.start_mib = CH::current_memory_mib();
}

void end_phase(Phase& p)
{
  p.peak_mib = CH::peak_memory_mib();
  p.child_peak_mib = child_peak_mib();
}

void describe_input(const Mesh& mesh, Phase& p)
{
  p.vertices = mesh.number_of_vertices();
  p.edges = mesh.number_of_edges();
  p.faces = mesh.number_of_faces();
}

Phase run_refine(const Input_spec& spec)
{
  Phase p;
  try {
    Mesh mesh;
    generate(spec, mesh, p.generation_seconds);
    describe_input(mesh, p);
    start_phase(p);
    const double start = now_seconds();
    const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(mesh);
    p.seconds = now_seconds() - start;
    end_phase(p);
    p.nld_flippable = s.nld_before.flippable;
    p.nld_non_flippable = s.nld_before.non_flippable;
    p.nld_boundary = s.nld_before.boundary;
    p.splits = s.splits;
    p.flips = s.flips;
    p.nld_after = s.nld_after;
    p.output_vertices = mesh.number_of_vertices();
    p.status = CH::OK;
  } catch(const std::bad_alloc&) {
    p.status = CH::EXCEPTION;
    CH::set_message(p.message, "out of memory (std::bad_alloc)");
  } catch(const std::exception& e) {
    p.status = CH::EXCEPTION;
    CH::set_message(p.message, e.what());
  }
  return p;
}

Phase run_simplify(const Input_spec& spec, double fraction)
{
  Phase p;
  try {
    Mesh mesh;
    generate(spec, mesh, p.generation_seconds);
    describe_input(mesh, p);
    const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(mesh);
    p.splits = s.splits;
    p.simplify_input = mesh.number_of_vertices();
    p.simplify_target = (std::max)(std::size_t(4), std::size_t(std::llround(fraction * double(p.vertices))));
    start_phase(p);
    const double start = now_seconds();
    const DM::Simplification_statistics t =
        DM::simplify_delaunay_mesh(mesh, DMP::target_number_of_vertices(p.simplify_target));
    p.seconds = now_seconds() - start;
    end_phase(p);
    p.simplify_output = t.output_vertices;
    p.type_I = t.type_I_removals;
    p.type_II = t.type_II_removals;
    p.stop = int(t.stop);
    mesh.collect_garbage();
    p.simplify_nld = DM::count_non_locally_delaunay_edges(mesh).total();
    p.status = CH::OK;
  } catch(const std::bad_alloc&) {
    p.status = CH::EXCEPTION;
    CH::set_message(p.message, "out of memory (std::bad_alloc)");
  } catch(const std::exception& e) {
    p.status = CH::EXCEPTION;
    CH::set_message(p.message, e.what());
  }
  return p;
}

#ifdef DELAUNAY_MESH_WITH_EIGEN
Phase run_idt(const Input_spec& spec, double memory_limit_mib)
{
  Phase p;
  try {
    Mesh mesh;
    generate(spec, mesh, p.generation_seconds);
    describe_input(mesh, p);
    if(memory_limit_mib > 0.) {
      rlimit limit;
      limit.rlim_cur = limit.rlim_max = rlim_t(memory_limit_mib * 1024. * 1024.);
      setrlimit(RLIMIT_AS, &limit);
    }
    start_phase(p);
    const double start = now_seconds();
    {
      CGAL::Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, CGAL::Heat_method_3::Intrinsic_Delaunay> hm(mesh);
      p.seconds = now_seconds() - start;
      end_phase(p);
    }
    p.status = CH::OK;
  } catch(const std::bad_alloc&) {
    p.status = CH::EXCEPTION;
    CH::set_message(p.message, "out of memory (std::bad_alloc) under the address-space limit");
  } catch(const std::exception& e) {
    p.status = CH::EXCEPTION;
    CH::set_message(p.message, e.what());
  }
  return p;
}
#endif

struct Size_result
{
  std::size_t target = 0, n = 0, expected_vertices = 0;
  Phase refine, simplify, idt;
};

// ------------------------------------------------------------------------------------------------
// Report

std::string mib(double x) { return x >= 0. ? fmt("%.0f", x) : std::string("–"); }
std::string sec(double x) { return fmt(x >= 100. ? "%.0f" : (x >= 10. ? "%.1f" : "%.2f"), x); }
std::string cell_or_status(const Phase& p, const std::string& value)
{
  return p.ok() ? value : std::string(CH::status_word(p.status)) + (p.message[0] ? std::string(": ") + p.message : "");
}

Linear_fit loglog(const std::vector<Size_result>& rs, const Phase Size_result::*phase, bool memory)
{
  std::vector<double> x, y;
  for(const Size_result& r : rs) {
    const Phase& p = r.*phase;
    const double value = memory ? p.peak_mib : p.seconds;
    if(p.ok() && p.vertices > 0 && value > 0.) {
      x.push_back(std::log(double(p.vertices)));
      y.push_back(std::log(value));
    }
  }
  return fit_line(x, y);
}

std::string slope_text(const Linear_fit& f)
{
  if(f.n < 2)
    return "– (fewer than 2 sizes)";
  return fmt("%.2f", f.slope) + " (R² " + fmt("%.3f", f.r2) + ", " + std::to_string(f.n) + " sizes)";
}

const char* stop_word(int stop)
{
  switch(DM::Simplification_stop(stop)) {
    case DM::Simplification_stop::TARGET_REACHED: return "target reached";
    case DM::Simplification_stop::ERROR_BOUND: return "error bound";
    case DM::Simplification_stop::NO_REMOVABLE_VERTEX: return "no removable vertex";
  }
  return "?";
}

void write_plot(const std::vector<Size_result>& rs, const std::string& data_path, const std::string& png_path,
                bool with_idt, const std::string& base_name)
{
  {
    std::ofstream d(data_path);
    d << "# scale_benchmark: V refine_s refine_MiB simplify_s simplify_MiB idt_s idt_MiB\n";
    for(const Size_result& r : rs) {
      auto v = [](const Phase& p, double x) { return p.ok() && x > 0. ? std::to_string(x) : std::string("NaN"); };
      d << r.refine.vertices << " " << v(r.refine, r.refine.seconds) << " " << v(r.refine, r.refine.peak_mib) << " "
        << v(r.simplify, r.simplify.seconds) << " " << v(r.simplify, r.simplify.peak_mib) << " "
        << v(r.idt, r.idt.seconds) << " " << v(r.idt, r.idt.peak_mib) << "\n";
    }
  }
  const std::string script = data_path + ".gp";
  {
    std::ofstream g(script);
    g << "set terminal pngcairo size 1400,600 enhanced font 'Sans,11'\n";
    g << "set output '" << png_path << "'\n";
    g << "set multiplot layout 1,2 title 'scale: generated inputs (subdivided " << base_name
      << "), one forked child per size and phase'\n";
    double lo = 1e300, hi = 0.;
    for(const Size_result& r : rs)
      if(r.expected_vertices > 0) {
        lo = (std::min)(lo, double(r.expected_vertices));
        hi = (std::max)(hi, double(r.expected_vertices));
      }
    if(hi > 0.)
      g << "set xrange [" << lo / 1.5 << ":" << hi * 1.5 << "]\n";
    g << "set logscale xy\nset grid\nset key top left\nset xlabel 'input vertices'\n";
    g << "set title 'time'\nset ylabel 'seconds'\n";
    g << "plot '" << data_path << "' using 1:2 with linespoints lw 2 pt 7 title 'refine\\_to\\_delaunay\\_mesh', '"
      << data_path << "' using 1:4 with linespoints lw 2 pt 5 title 'simplify\\_delaunay\\_mesh (DM to 10 %)'";
    if(with_idt)
      g << ", '" << data_path << "' using 1:6 with linespoints lw 2 pt 9 title 'CGAL Heat\\_method\\_3 IDT construction'";
    g << "\n";
    g << "set title 'peak memory of the phase (the mesh included)'\nset ylabel 'MiB'\n";
    g << "plot '" << data_path << "' using 1:3 with linespoints lw 2 pt 7 title 'refine', '" << data_path
      << "' using 1:5 with linespoints lw 2 pt 5 title 'simplify'";
    if(with_idt)
      g << ", '" << data_path << "' using 1:7 with linespoints lw 2 pt 9 title 'Heat\\_method\\_3 IDT'";
    g << ", " << requirement_mib << " with lines dt 2 lc rgb 'red' title '2 GiB'\n";
    g << "unset multiplot\n";
  }
  if(report::run_gnuplot(script))
    std::cerr << "plot written to " << png_path << " (data: " << data_path << ")\n";
}

void write_report(std::ostream& out, const std::vector<Size_result>& rs, const std::string& base_name,
                  std::size_t bV, std::size_t bE, std::size_t bF, double amplitude, double fraction, bool with_simplify,
                  bool with_idt, double idt_limit, const std::string& command_line, const std::string& date,
                  const std::string& load_before, const std::string& load_after, double wall_seconds,
                  const std::string& png_path, int timeout)
{
  out << "# Scale: refinement and simplification from 0.1 M to 2 M vertices\n\n";
  report::write_run_header(out, reproduce_command, date, load_before, load_after, DELAUNAY_MESH_BENCHMARK_BUILD_TYPE,
                           DELAUNAY_MESH_BENCHMARK_REVISION, CGAL_VERSION_STR, command_line, wall_seconds);
  out << "Inputs generated by the program (not stored): every triangle of `" << base_name << ".off` (" << bV << " V, "
      << bE << " E, " << bF << " F) cut into n × n triangles, the new vertices moved along the normal by a "
         "deterministic pseudo-random amount of at most "
      << fmt("%.0f", 100. * amplitude)
      << " % of the sub-edge length (so an input triangle's pieces are not coplanar; the obtuse input triangles "
         "give sub-triangles with the same obtuse angle, hence many non-flippable NLD edges). For every size, "
         "each phase runs in its own forked child that generates the input again (time-out "
      << timeout << " s). *peak* is the child's VmHWM after the phase, reset (`/proc/self/clear_refs`) at the start "
         "of the phase, so it includes the mesh the phase starts from; *start* is the resident memory then; "
         "*child* is the child's `ru_maxrss` (generation included). Refinement: `refine_to_delaunay_mesh()`, "
         "default parameters, Surface_mesh<Epick>. Simplification: `simplify_delaunay_mesh()` of the refined "
         "mesh to "
      << fmt("%.0f", 100. * fraction) << " % of the input's vertex count.";
  if(with_idt)
    out << " Reference: the construction of CGAL's `Heat_method_3::Surface_mesh_geodesic_distances_3<Mesh, "
           "Intrinsic_Delaunay>` on the input, which builds the intrinsic Delaunay triangulation (edge flips of an "
           "abstract copy, no vertex insertion), the cotangent Laplacian and mass matrix and the two LDLT "
           "factorizations (Eigen SimplicialLDLT) of its constructor — more work than the IDT alone, but what a "
           "user of that mode pays before the first query; run under an address-space limit of "
        << fmt("%.0f", idt_limit) << " MiB.";
  out << "\n\n";
  if(!png_path.empty())
    out << "![scale](" << png_path.substr(png_path.find_last_of('/') == std::string::npos ? 0 : png_path.find_last_of('/') + 1)
        << ")\n\n";

  {
    Table t;
    t.header = {"target", "n", "V", "E", "generation (s)", "NLD non-flippable", "NLD boundary", "splits", "DM V",
                "refine (s)", "µs / input V", "start (MiB)", "peak (MiB)", "child (MiB)", "bytes / DM V", "NLD left"};
    for(const Size_result& r : rs) {
      const Phase& p = r.refine;
      if(!p.ok()) {
        t.rows.push_back({count(r.target), count(r.n), count(r.expected_vertices), "", "", "", "", cell_or_status(p, ""),
                          "", "", "", "", "", "", "", ""});
        continue;
      }
      t.rows.push_back({count(r.target), count(r.n), count(p.vertices), count(p.edges), sec(p.generation_seconds),
                        count(p.nld_non_flippable), count(p.nld_boundary), count(p.splits), count(p.output_vertices),
                        sec(p.seconds), fmt("%.2f", 1e6 * p.seconds / double(p.vertices)), mib(p.start_mib),
                        mib(p.peak_mib) + (p.peak_reset ? "" : " (not reset)"), mib(p.child_peak_mib),
                        fmt("%.0f", p.peak_mib * 1048576. / double(p.output_vertices)), count(p.nld_after)});
    }
    out << "## Refinement\n\n";
    t.print(out);
  }
  if(with_simplify) {
    Table t;
    t.header = {"target", "V", "DM V", "to", "reached", "type I", "type II", "stop", "simplify (s)",
                "µs / removal", "start (MiB)", "peak (MiB)", "NLD of the output"};
    for(const Size_result& r : rs) {
      const Phase& p = r.simplify;
      if(!p.ok()) {
        t.rows.push_back({count(r.target), count(r.expected_vertices), "", "", cell_or_status(p, ""), "", "", "", "", "",
                          "", "", ""});
        continue;
      }
      const std::size_t removed = p.simplify_input - p.simplify_output;
      t.rows.push_back({count(r.target), count(p.vertices), count(p.simplify_input), count(p.simplify_target),
                        count(p.simplify_output), count(p.type_I), count(p.type_II), stop_word(p.stop), sec(p.seconds),
                        fmt("%.1f", 1e6 * p.seconds / double((std::max)(std::size_t(1), removed))), mib(p.start_mib),
                        mib(p.peak_mib), count(p.simplify_nld)});
    }
    out << "## Simplification of the refined mesh\n\n";
    t.print(out);
  }
  if(with_idt) {
    Table t;
    t.header = {"target", "V", "IDT construction (s)", "IDT / our refine", "start (MiB)", "peak (MiB)"};
    for(const Size_result& r : rs) {
      const Phase& p = r.idt;
      t.rows.push_back({count(r.target), count(p.ok() ? p.vertices : r.expected_vertices), cell_or_status(p, sec(p.seconds)),
                        p.ok() && r.refine.ok() ? ratio(safe_ratio(p.seconds, r.refine.seconds)) : "–",
                        p.ok() ? mib(p.start_mib) : "–", p.ok() ? mib(p.peak_mib) : "–"});
    }
    out << "## Peer: CGAL Heat_method_3 intrinsic Delaunay construction on the same inputs\n\n";
    t.print(out);
  }

  out << "## Growth rates and the requirement\n\n";
  out << "Least-squares slopes on log-log axes against the input's vertex count (1 = linear):\n\n";
  out << "- refine time: " << slope_text(loglog(rs, &Size_result::refine, false)) << "; refine peak memory: "
      << slope_text(loglog(rs, &Size_result::refine, true)) << "\n";
  if(with_simplify)
    out << "- simplify time: " << slope_text(loglog(rs, &Size_result::simplify, false)) << "; simplify peak memory: "
        << slope_text(loglog(rs, &Size_result::simplify, true)) << "\n";
  if(with_idt)
    out << "- Heat_method_3 IDT construction time: " << slope_text(loglog(rs, &Size_result::idt, false))
        << "; its peak memory: " << slope_text(loglog(rs, &Size_result::idt, true)) << "\n";
  out << "\n";
  const Size_result* big = nullptr;
  for(const Size_result& r : rs)
    if(r.target >= requirement_vertices && (!big || r.target < big->target))
      big = &r;
  out << "Requirement: a 2 M-vertex refinement finishes and stays under 2 GiB (" << fmt("%.0f", requirement_mib)
      << " MiB) peak memory: ";
  if(!big)
    out << "**NOT MEASURED** (no size of 2 M vertices or more in this run).\n\n";
  else if(!big->refine.ok())
    out << "**MISS** — " << cell_or_status(big->refine, "") << ".\n\n";
  else {
    const bool pass = big->refine.peak_mib <= requirement_mib && big->refine.nld_after == 0;
    out << (pass ? "**PASS**" : "**MISS**") << " — " << count(big->refine.vertices) << " input vertices, "
        << sec(big->refine.seconds) << " s, peak " << mib(big->refine.peak_mib) << " MiB during the refinement ("
        << mib(big->refine.start_mib) << " MiB of it the input mesh; whole child, generation included, "
        << mib(big->refine.child_peak_mib) << " MiB), " << count(big->refine.output_vertices) << " output vertices, "
        << count(big->refine.nld_after) << " NLD edges left.\n\n";
  }
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Command_line command("scale_benchmark", DELAUNAY_MESH_DATA_DIR, 1200);
  std::string base_name = "elephant", png_path, sizes = "100000,500000,1000000,2000000";
  std::string plot_data_path = std::string(DELAUNAY_MESH_BENCHMARK_BINARY_DIR) + "/scale.dat";
  double fraction = 0.1, idt_limit = 8192., amplitude = 0.01;
  command.own()("base", po::value<std::string>(&base_name)->value_name("NAME"),
                "the mesh subdivided (DIR/NAME.off, default elephant)")(
      "sizes", po::value<std::string>(&sizes)->value_name("N1,N2,..."),
      "target vertex counts (default 100000,500000,1000000,2000000)")(
      "png", po::value<std::string>(&png_path)->value_name("FILE.png"),
      "draw time and memory against the size with gnuplot")(
      "plot-data", po::value<std::string>(&plot_data_path)->value_name("FILE"),
      "the data and the gnuplot script (default " DELAUNAY_MESH_BENCHMARK_BINARY_DIR "/scale.dat)")(
      "simplify-fraction", po::value<double>(&fraction)->value_name("F"), "simplify to F x input vertices (default 0.1)")(
      "no-simplify", "skip the simplification phase")("no-idt", "skip the Heat_method_3 (intrinsic Delaunay) phase")(
      "idt-memory-limit", po::value<double>(&idt_limit)->value_name("MIB"),
      "address-space limit of the Heat_method_3 child (default 8192, 0: none)");
  command.parse(argc, argv);
  const std::string &data_dir = command.data_dir, &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork, with_simplify = !command.has("no-simplify");
#ifdef DELAUNAY_MESH_WITH_EIGEN
  bool with_idt = !command.has("no-idt");
#else
  bool with_idt = false;
#endif
  std::vector<std::size_t> targets;
  {
    std::stringstream ss(sizes);
    std::string item;
    while(std::getline(ss, item, ','))
      targets.push_back(std::size_t(std::atoll(item.c_str())));
  }
#ifndef DELAUNAY_MESH_WITH_EIGEN
  if(with_idt)
    with_idt = false;
#endif

  Input_spec spec;
  spec.base_path = data_dir + "/" + base_name + ".off";
  spec.amplitude = amplitude;
  Mesh base;
  if(!load_base(spec.base_path, base)) {
    std::cerr << "cannot read the triangle mesh " << spec.base_path << "\n";
    return 2;
  }
  const std::size_t bV = base.number_of_vertices(), bE = base.number_of_edges(), bF = base.number_of_faces();

  const std::string date = utc_date();
  const std::string load_before = load_average();
  const double wall_start = now_seconds();
  std::vector<Size_result> rs;
  for(const std::size_t target : targets) {
    Size_result r;
    r.target = target;
    std::size_t best = 1;
    for(std::size_t n = 1; n < 200; ++n) {
      const double d = std::fabs(double(subdivided_vertices(bV, bE, bF, n)) - double(target));
      if(d < std::fabs(double(subdivided_vertices(bV, bE, bF, best)) - double(target)))
        best = n;
    }
    r.n = best;
    r.expected_vertices = subdivided_vertices(bV, bE, bF, best);
    spec.n = best;
    std::cerr << "size " << target << " (n = " << best << ", " << r.expected_vertices << " V): refine " << std::flush;
    r.refine = CH::run<Phase>([&]() { return run_refine(spec); }, use_fork, timeout);
    std::cerr << (r.refine.ok() ? sec(r.refine.seconds) + " s, peak " + mib(r.refine.peak_mib) + " MiB"
                                : std::string(CH::status_word(r.refine.status)) + " " + r.refine.message)
              << std::flush;
    if(with_simplify) {
      std::cerr << "; simplify " << std::flush;
      r.simplify = CH::run<Phase>([&]() { return run_simplify(spec, fraction); }, use_fork, timeout);
      std::cerr << (r.simplify.ok() ? sec(r.simplify.seconds) + " s, peak " + mib(r.simplify.peak_mib) + " MiB"
                                    : std::string(CH::status_word(r.simplify.status)) + " " + r.simplify.message)
                << std::flush;
    }
#ifdef DELAUNAY_MESH_WITH_EIGEN
    if(with_idt) {
      std::cerr << "; IDT " << std::flush;
      r.idt = CH::run<Phase>([&]() { return run_idt(spec, idt_limit); }, use_fork, timeout);
      std::cerr << (r.idt.ok() ? sec(r.idt.seconds) + " s, peak " + mib(r.idt.peak_mib) + " MiB"
                               : std::string(CH::status_word(r.idt.status)) + " " + r.idt.message)
                << std::flush;
    }
#endif
    std::cerr << "\n";
    rs.push_back(r);
  }

  if(!png_path.empty())
    write_plot(rs, plot_data_path, png_path, with_idt, base_name);
  std::ostringstream report;
  write_report(report, rs, base_name, bV, bE, bF, amplitude, fraction, with_simplify, with_idt, idt_limit, command_line,
               date, load_before, load_average(), now_seconds() - wall_start, png_path, timeout);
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
  for(const Size_result& r : rs)
    if(!r.refine.ok() || r.refine.nld_after != 0)
      return 2;
  return 0;
}
