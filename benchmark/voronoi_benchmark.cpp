// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The three constructions of Liu et al. 2015 side by side (Theorem 2 / Algorithm 1 / Algorithm 2):
// splits and times on the refine benchmark's meshes up to ~20 K vertices, and the growth of
// Algorithm 1's time with n (loop subdivisions of one mesh).
//
//   voronoi_benchmark [--out FILE.md] [--naive-cap N] [--timeout S] [--no-fork] [mesh names...]
//
// Every output is checked with is_delaunay_mesh() and, for the two sampling constructions,
// with voronoi_cells_outside_one_rings() on its sample set (Theorem 1's condition).

#include "benchmark_support.h"

#include <CGAL/Delaunay_mesh/geodesic_voronoi_condition.h>
#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Subdivision_method_3/subdivision_methods_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/version.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

using namespace dm_bench;
using namespace dm_bench::child;
using namespace dm_bench::report;
namespace DM = CGAL::Delaunay_mesh;
typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
typedef DM::Split_vertex_origin<vertex_descriptor> Origin;
namespace DMP = CGAL::Delaunay_mesh::parameters;

const char* const default_meshes[] = {"elephant", "bunny00", "fandisk", "cow", "homer", "triceratops",
                                      "mech-holes-shark", "camel"};

struct Result
{
  int status = OK;
  char message[256] = {0};
  double splits = 0, samples = 0, repair = 0, pool = 0, seconds = 0, sampling_seconds = 0;
  double cells_examined = 0, cells_outside = 0;
  bool delaunay = false;
  double output_vertices = 0;
};

Result run_one(const Mesh& input, DM::Construction c, std::size_t naive_cap)
{
  Result r;
  try {
    Mesh m = input;
    auto origin = m.add_property_map<vertex_descriptor, Origin>("v:origin", Origin()).first;
    const DM::Voronoi_refinement_statistics s = DM::refine_to_delaunay_mesh_by_voronoi(
        m, DMP::construction(c, DMP::vertex_origin_map(origin, DMP::maximum_number_of_splits(naive_cap))));
    r.splits = double(s.splits);
    r.samples = double(s.samples);
    r.repair = double(s.repair_splits);
    r.pool = s.candidate_pool_size;
    r.seconds = s.seconds;
    r.sampling_seconds = s.sampling_seconds;
    r.cells_examined = double(s.cells_examined);
    r.delaunay = DM::is_delaunay_mesh(m);
    r.output_vertices = double(m.number_of_vertices());
    if(c != DM::Construction::EDGE_REFINEMENT) {
      std::vector<Origin> samples;
      for(const vertex_descriptor v : m.vertices())
        if(std::size_t(v) >= input.number_of_vertices())
          samples.push_back(origin[v]);
      // Theorem 1 on the construction's own samples (repair splits excluded: they come last).
      samples.resize(std::size_t(s.samples));
      r.cells_outside = double(DM::voronoi_cells_outside_one_rings(input, samples).size());
    }
  } catch(const DM::Split_limit_exceeded& e) {
    r.status = EXCEPTION;
    set_message(r.message, "over the cap");
    r.pool = 0;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  return r;
}

std::string cell(const Result& r, double value)
{
  if(r.status != OK)
    return std::string("(") + r.message + ")";
  return count(std::size_t(value));
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Command_line command("voronoi_benchmark", DELAUNAY_MESH_DATA_DIR, 900);
  double naive_cap_value = 20000000.;
  command.own()("naive-cap", po::value<double>(&naive_cap_value)->value_name("N"),
                "the split cap of Theorem 2 (every candidate sample; default 2e7): beyond it, the row says so");
  command.accept_positional("[MESH ...]");
  command.parse(argc, argv);
  const std::string& out_path = command.out_path;
  const std::size_t naive_cap = std::size_t(naive_cap_value);
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork;
  std::vector<std::string> names = command.positional;
  if(names.empty())
    names.assign(std::begin(default_meshes), std::end(default_meshes));
  const double t0 = now_seconds();
  const std::string load_before = load_average();

  std::ostringstream out;
  Table table;
  table.header = {"mesh", "V", "Theorem 2: pool Σ|C_e|", "Theorem 2: splits", "Theorem 2: s", "Algorithm 1: splits",
               "(repair)", "Algorithm 1: s", "Algorithm 2: splits", "Algorithm 2: s", "Alg. 1 / Alg. 2 splits",
               "all DM", "Theorem 1 violations (Thm 2 / Alg 1)"};
  std::vector<double> growth_n, growth_t;
  for(const std::string& name : names) {
    Mesh input;
    if(!CGAL::IO::read_polygon_mesh(command.data_dir + "/" + name + ".off", input)) {
      std::cerr << "cannot read " << name << "\n";
      continue;
    }
    std::cerr << name << " (" << input.number_of_vertices() << " V)..." << std::flush;
    const Result naive = run<Result>([&] { return run_one(input, DM::Construction::NAIVE_SAMPLING, naive_cap); },
                                     use_fork, timeout);
    const Result alg1 = run<Result>([&] { return run_one(input, DM::Construction::GEODESIC_VORONOI, naive_cap); },
                                    use_fork, timeout);
    const Result alg2 = run<Result>([&] { return run_one(input, DM::Construction::EDGE_REFINEMENT, naive_cap); },
                                    use_fork, timeout);
    const double pool = alg1.status == OK ? alg1.pool : naive.pool;
    const bool all_dm = (naive.status != OK || naive.delaunay) && alg1.status == OK && alg1.delaunay &&
                        alg2.status == OK && alg2.delaunay;
    table.rows.push_back({name, count(input.number_of_vertices()), fmt("%.3g", pool), cell(naive, naive.splits),
               naive.status == OK ? fmt("%.3f", naive.seconds) : "–", cell(alg1, alg1.splits),
               alg1.status == OK ? count(std::size_t(alg1.repair)) : "–",
               alg1.status == OK ? fmt("%.3f", alg1.seconds) : "–", cell(alg2, alg2.splits),
               alg2.status == OK ? fmt("%.3f", alg2.seconds) : "–",
               (alg1.status == OK && alg2.status == OK) ? ratio(safe_ratio(alg1.splits, alg2.splits)) : "–",
               all_dm ? "yes" : "**no**",
               (naive.status == OK ? count(std::size_t(naive.cells_outside)) : std::string("–")) + " / " +
                   (alg1.status == OK ? count(std::size_t(alg1.cells_outside)) : std::string("–"))});
    std::cerr << " done\n";
  }

  // Growth of Algorithm 1's time with n: loop subdivisions of one mesh (same shape, 4x the faces).
  Table growth;
  growth.header = {"mesh", "V", "Algorithm 1: splits", "Algorithm 1: s", "s per 1000 V", "Algorithm 2: splits",
                   "Algorithm 2: s"};
  {
    Mesh base;
    if(CGAL::IO::read_polygon_mesh(std::string(DELAUNAY_MESH_DATA_DIR) + "/elephant.off", base)) {
      for(int level = 0; level <= 3; ++level) {
        Mesh m = base;
        if(level > 0)
          CGAL::Subdivision_method_3::Sqrt3_subdivision(m, CGAL::parameters::number_of_iterations(level));
        const Result a1 = run<Result>([&] { return run_one(m, DM::Construction::GEODESIC_VORONOI, naive_cap); },
                                      use_fork, timeout);
        const Result a2 = run<Result>([&] { return run_one(m, DM::Construction::EDGE_REFINEMENT, naive_cap); },
                                      use_fork, timeout);
        growth.rows.push_back({"elephant, sqrt(3) x" + std::to_string(level), count(m.number_of_vertices()),
                    cell(a1, a1.splits), a1.status == OK ? fmt("%.3f", a1.seconds) : "–",
                    a1.status == OK ? fmt("%.4f", 1000. * a1.seconds / double(m.number_of_vertices())) : "–",
                    cell(a2, a2.splits), a2.status == OK ? fmt("%.3f", a2.seconds) : "–"});
        if(a1.status == OK) {
          growth_n.push_back(std::log(double(m.number_of_vertices())));
          growth_t.push_back(std::log(a1.seconds));
        }
      }
    }
  }

  out << "## The three constructions side by side (Theorem 2, Algorithm 1, Algorithm 2)\n\n";
  write_run_header(out, "cmake --build build --target voronoi_benchmark && build/bin/voronoi_benchmark --out build/voronoi.md",
                   utc_date(), load_before, load_average(), DELAUNAY_MESH_BENCHMARK_BUILD_TYPE,
                   DELAUNAY_MESH_BENCHMARK_REVISION, CGAL_VERSION_STR, "voronoi_benchmark", now_seconds() - t0);
  out << "`refine_to_delaunay_mesh_by_voronoi()` with `Construction::NAIVE_SAMPLING` (Theorem 2), "
         "`GEODESIC_VORONOI` (Algorithm 1) and `EDGE_REFINEMENT` (Algorithm 2 = `refine_to_delaunay_mesh()`), "
         "Surface_mesh<Epick>, one run each in a child process. Splits = inserted vertices (Algorithm 1's include "
         "its repair splits, shown apart). The naive construction is skipped above "
      << naive_cap << " samples (its pool size Σ|C_e| is shown either way). \"Theorem 1 violations\": generators of "
         "the construction's sample set whose cell leaves its 1-ring (`voronoi_cells_outside_one_rings()`).\n\n";
  table.print(out);
  out << "\n### Algorithm 1's time against n\n\n";
  growth.print(out);
  if(growth_n.size() >= 2) {
    const Linear_fit f = fit_line(growth_n, growth_t);
    out << "\nlog-log slope of Algorithm 1's time against V: " << fmt("%.2f", f.slope) << "\n";
  }
  std::cout << out.str();
  if(!out_path.empty()) {
    std::ofstream f(out_path);
    f << out.str();
  }
  return 0;
}
