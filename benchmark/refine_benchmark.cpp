// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Benchmark of refine_to_delaunay_mesh() on the libcgal-demo meshes.
//
//   refine_benchmark [--data DIR] [--out FILE.md] [--repeat N] [--timeout SEC] [--no-fork]
//                    [mesh names...]
//
// For every mesh (read once into a Surface_mesh<Epick>), it measures
//   - the input: V, E, the NLD edges by class, the time of copying the mesh (copy_face_graph into a
//     fresh Surface_mesh), the floor any in-place refinement is compared with;
//   - the split rules {adaptive (default), geometry-aware (paper), Dyer, midpoint}, each with its default order (adaptive: the better of priority and stack; the others: stack),
//     on Surface_mesh<Epick>: splits, flips, splits per non-flippable NLD edge (boundary NLD edges
//     counted with them), time;
//   - the default configuration (adaptive, stack) on Surface_mesh<Epeck> and on
//     Polyhedron_3<Epick>.
// Every time is the median of --repeat runs, each on a fresh copy of the loaded mesh, timing only
// the refine_to_delaunay_mesh() call. Every output is checked with is_delaunay_mesh().
//
// Each measurement (one mesh, one configuration, all its repeats) runs in a forked child process,
// so that a crash or a run-away configuration (--timeout) is reported in the tables instead of
// ending the benchmark. The whole run happens in one invocation, so all numbers share the
// machine's conditions at that time.
//
// The program prints a markdown report (tables, then a summary checking the targets) and writes
// it to --out if given.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polyhedron_3.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/boost/graph/graph_traits_Polyhedron_3.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties_Polyhedron_3.h>
#include <CGAL/version.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <exception>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "benchmark_support.h"

namespace {

using namespace dm_bench;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;
typedef CGAL::Surface_mesh<Epick::Point_3> Mesh;
typedef CGAL::Surface_mesh<Epeck::Point_3> Exact_mesh;
typedef CGAL::Polyhedron_3<Epick> Polyhedron;

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

const char* const reproduce_command =
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
    "cmake --build build -j2 --target refine_benchmark && "
    "./build/bin/refine_benchmark --out build/refine.md";

const char* const default_meshes[] = {
    "elephant", "fandisk", "camel", "armadillo", "cow", "homer", "man", "ChineseDragon-10kv",
    "lion-head", "triceratops", "elephant-with-holes", "mech-holes-shark", "bunny00"};

// The meshes the split targets are checked on (the list).
const char* const target_meshes[] = {"armadillo", "camel", "cow", "homer", "man",
                                     "ChineseDragon-10kv", "lion-head", "triceratops"};

const double target_splits_per_nld = 2.3; // issue 9: the level of the paper's Table 1
const double target_geometry_over_dyer = 0.25;
const double target_refine_over_copy = 10.;
const double target_epeck_over_epick = 5.;

// ------------------------------------------------------------------------------------------------
// Measurements

enum Config_index { GEOMETRY_STACK, GEOMETRY_QUEUE, DYER_STACK, DYER_QUEUE, EPECK, POLYHEDRON, NUM_CONFIGS };

struct Config
{
  const char* name;
  DM::Split_rule rule;
  DM::Processing_order order;
};

const Config configs[NUM_CONFIGS] = {
    {"adaptive (default)", DM::Split_rule::ADAPTIVE, DM::Processing_order::BEST_OF_PRIORITY_AND_STACK},
    {"geometry-aware (paper)", DM::Split_rule::GEOMETRY_AWARE, DM::Processing_order::STACK},
    {"Dyer", DM::Split_rule::DYER, DM::Processing_order::STACK},
    {"midpoint", DM::Split_rule::MIDPOINT, DM::Processing_order::STACK},
    {"Epeck, adaptive", DM::Split_rule::ADAPTIVE, DM::Processing_order::BEST_OF_PRIORITY_AND_STACK},
    {"Polyhedron_3, adaptive", DM::Split_rule::ADAPTIVE, DM::Processing_order::BEST_OF_PRIORITY_AND_STACK}};
// The slots keep their historical names: GEOMETRY_STACK is the default rule (adaptive, with its
// default order, BEST_OF_PRIORITY_AND_STACK), GEOMETRY_QUEUE the paper's rule, DYER_QUEUE the midpoint rule, these
// with their default order, the stack.

// The forked child per measurement, its Status and status_word(): benchmark_support.h.
using namespace dm_bench::child;

// Plain data, so that a child process can send it through a pipe.
struct Measurement
{
  int status = NOT_RUN;
  char message[240] = {0};

  std::size_t input_vertices = 0, input_edges = 0;
  std::size_t nld_flippable = 0, nld_non_flippable = 0, nld_boundary = 0;
  std::size_t flips = 0, splits = 0, boundary_splits = 0, candidate_misses = 0, nld_after = 0;
  std::size_t output_vertices = 0;
  int runs = 0;
  bool deterministic = true;   // the same splits and flips in every run
  bool delaunay = true;        // is_delaunay_mesh() held on every output
  int failed_checks = 0;
  double median_seconds = 0., min_seconds = 0., max_seconds = 0.;

  bool ok() const { return status == OK; }
  std::size_t nld_to_split() const { return nld_non_flippable + nld_boundary; }
};

struct Mesh_result
{
  std::string name;
  bool loaded = false;
  std::string load_error;
  std::size_t vertices = 0, edges = 0, faces = 0, border_edges = 0;
  double copy_seconds = 0.;
  Measurement m[NUM_CONFIGS];
};



// Runs `repeat` times: make_copy(fresh mesh), then the timed refine call, then the exact check.
template <class TriangleMesh, class MakeCopy>
Measurement measure(const MakeCopy& make_copy, const Config& config, int repeat)
{
  Measurement r;
  std::vector<double> times;
  try {
    for(int i = 0; i < repeat; ++i) {
      TriangleMesh tm;
      make_copy(tm);
      const auto np = DMP::processing_order(config.order, DMP::split_rule(config.rule));
      const double start = now_seconds();
      const DM::Refinement_statistics s = DM::refine_to_delaunay_mesh(tm, np);
      times.push_back(now_seconds() - start);

      const bool delaunay = DM::is_delaunay_mesh(tm);
      if(!delaunay) {
        r.delaunay = false;
        ++r.failed_checks;
      }
      if(i == 0) {
        r.input_vertices = s.input_vertices;
        r.input_edges = s.input_edges;
        r.nld_flippable = s.nld_before.flippable;
        r.nld_non_flippable = s.nld_before.non_flippable;
        r.nld_boundary = s.nld_before.boundary;
        r.flips = s.flips;
        r.splits = s.splits;
        r.boundary_splits = s.boundary_splits;
        r.candidate_misses = s.candidate_misses;
        r.nld_after = s.nld_after;
        r.output_vertices = num_vertices(tm);
      } else if(s.splits != r.splits || s.flips != r.flips || s.nld_after != r.nld_after) {
        r.deterministic = false;
      }
      ++r.runs;
    }
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  } catch(...) {
    r.status = EXCEPTION;
    set_message(r.message, "unknown exception");
  }
  if(!times.empty()) {
    r.median_seconds = median(times);
    r.min_seconds = *std::min_element(times.begin(), times.end());
    r.max_seconds = *std::max_element(times.begin(), times.end());
  }
  return r;
}

// ------------------------------------------------------------------------------------------------
// Formatting



std::string percent(double x) { return std::isfinite(x) ? fmt("%.1f %%", 100. * x) : "–"; }

// A table cell for a measurement that did not produce a value.
std::string failed_cell(const Measurement& m) { return status_word(m.status); }




double splits_per_nld(const Measurement& m)
{
  return m.ok() ? safe_ratio(double(m.splits), double(m.nld_to_split())) : std::numeric_limits<double>::quiet_NaN();
}

bool is_target_mesh(const std::string& name)
{
  for(const char* t : target_meshes)
    if(name == t)
      return true;
  return false;
}

// ------------------------------------------------------------------------------------------------
// Machine and build description



int available_cpus() // what `nproc` prints
{
  cpu_set_t set;
  CPU_ZERO(&set);
  if(sched_getaffinity(0, sizeof(set), &set) == 0)
    return CPU_COUNT(&set);
  return static_cast<int>(sysconf(_SC_NPROCESSORS_ONLN));
}





// ------------------------------------------------------------------------------------------------
// The report

void write_report(std::ostream& out, const std::vector<Mesh_result>& results, int repeat,
                  const std::string& command_line, const std::string& date, const std::string& load_before,
                  const std::string& load_after, double wall_seconds, const std::string& data_dir)
{
  out << "# Delaunay_mesh benchmark: `refine_to_delaunay_mesh()` on the libcgal-demo meshes\n\n";
  out << "Simplification (`simplify_delaunay_mesh()` vs CGAL Garland–Heckbert): see "
         "[SIMPLIFY_RESULTS.md](SIMPLIFY_RESULTS.md).\n\n";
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
      << ", CMAKE_BUILD_TYPE=" << (std::strlen(DELAUNAY_MESH_BENCHMARK_BUILD_TYPE) ? DELAUNAY_MESH_BENCHMARK_BUILD_TYPE : "(empty)")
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
  out << "Each time is the median of " << repeat << " runs, each on a fresh copy of the mesh loaded once "
         "(only the `refine_to_delaunay_mesh()` call is timed; it includes the input validation and the "
         "final exact NLD count). All numbers come from this one run of the program, so they share the "
         "machine's load at that time. The machine is shared: between runs of this program the times of one "
         "mesh varied by up to 2×, most for the smallest meshes and for the copy floor (a few ms), while the "
         "split and flip counts are deterministic. "
         "\"NLD to split\" counts the non-flippable and the boundary NLD edges of the input; "
         "\"splits / NLD\" is splits / (non-flippable + boundary NLD edges). Every output was checked "
         "with `is_delaunay_mesh()` (see the verification table).\n\n";

  // --- input
  {
    Table t;
    t.header = {"mesh", "V", "E", "F", "border edges", "NLD flippable", "NLD non-flippable", "NLD boundary",
                "NLD to split", "copy (ms)"};
    for(const Mesh_result& r : results) {
      if(!r.loaded) {
        t.rows.push_back({r.name, "not loaded: " + r.load_error, "", "", "", "", "", "", "", ""});
        continue;
      }
      const Measurement& d = r.m[GEOMETRY_STACK];
      const bool ok = d.ok();
      t.rows.push_back({r.name, count(r.vertices), count(r.edges), count(r.faces), count(r.border_edges),
                        ok ? count(d.nld_flippable) : failed_cell(d), ok ? count(d.nld_non_flippable) : "",
                        ok ? count(d.nld_boundary) : "", ok ? count(d.nld_to_split()) : "", ms(r.copy_seconds)});
    }
    out << "## Input meshes\n\n";
    t.print(out);
  }

  // --- splits, splits per NLD edge, flips, times of the four Epick configurations
  const Config_index epick_configs[] = {GEOMETRY_STACK, GEOMETRY_QUEUE, DYER_STACK, DYER_QUEUE};
  struct Family
  {
    const char* title;
    const char* note;
    std::string (*cell)(const Measurement&);
  };
  const Family families[] = {
      {"Splits (inserted vertices), Surface_mesh<Epick>", "", [](const Measurement& m) { return count(m.splits); }},
      {"Splits per NLD edge to split, Surface_mesh<Epick>",
       "splits / (non-flippable + boundary NLD edges of the input).",
       [](const Measurement& m) { return ratio(splits_per_nld(m)); }},
      {"Flips, Surface_mesh<Epick>", "", [](const Measurement& m) { return count(m.flips); }},
      {"Refinement time (ms, median), Surface_mesh<Epick>", "",
       [](const Measurement& m) { return ms(m.median_seconds); }},
      {"Boundary splits and candidate misses, Surface_mesh<Epick>",
       "boundary splits / splits whose candidate sample fell outside the chosen interval.",
       [](const Measurement& m) { return count(m.boundary_splits) + " / " + count(m.candidate_misses); }}};
  for(const Family& f : families) {
    Table t;
    t.header = {"mesh"};
    for(Config_index c : epick_configs)
      t.header.push_back(configs[c].name);
    for(const Mesh_result& r : results) {
      if(!r.loaded)
        continue;
      std::vector<std::string> row = {r.name};
      for(Config_index c : epick_configs)
        row.push_back(r.m[c].ok() ? f.cell(r.m[c]) : failed_cell(r.m[c]));
      t.rows.push_back(row);
    }
    out << "## " << f.title << "\n\n";
    if(*f.note)
      out << f.note << "\n\n";
    t.print(out);
  }

  // --- geometry rule vs Dyer rule
  {
    Table t;
    t.header = {"mesh", "default / Dyer splits", "paper's rule / Dyer splits"};
    for(const Mesh_result& r : results) {
      if(!r.loaded)
        continue;
      auto cell = [&](Config_index g, Config_index d) {
        if(!r.m[g].ok() || !r.m[d].ok())
          return std::string("–");
        return percent(safe_ratio(double(r.m[g].splits), double(r.m[d].splits)));
      };
      t.rows.push_back({r.name, cell(GEOMETRY_STACK, DYER_STACK), cell(GEOMETRY_QUEUE, DYER_STACK)});
    }
    out << "## Default and paper's rule against the Dyer rule\n\n";
    t.print(out);
  }

  // --- kernels and mesh types, default configuration
  {
    Table t;
    t.header = {"mesh", "Epick splits", "Epeck splits", "Epick (ms)", "Epeck (ms)", "Epeck / Epick",
                "Polyhedron_3<Epick> (ms)", "Polyhedron / Surface_mesh"};
    for(const Mesh_result& r : results) {
      if(!r.loaded)
        continue;
      const Measurement& a = r.m[GEOMETRY_STACK];
      const Measurement& e = r.m[EPECK];
      const Measurement& p = r.m[POLYHEDRON];
      t.rows.push_back({r.name, a.ok() ? count(a.splits) : failed_cell(a), e.ok() ? count(e.splits) : failed_cell(e),
                        a.ok() ? ms(a.median_seconds) : "–", e.ok() ? ms(e.median_seconds) : "–",
                        a.ok() && e.ok() ? ratio(safe_ratio(e.median_seconds, a.median_seconds)) : "–",
                        p.ok() ? ms(p.median_seconds) : failed_cell(p),
                        a.ok() && p.ok() ? ratio(safe_ratio(p.median_seconds, a.median_seconds)) : "–"});
    }
    out << "## Kernels and mesh types (default rule and order)\n\n";
    out << "Surface_mesh<Epeck> and Polyhedron_3<Epick> refine a copy (copy_face_graph) of the loaded "
           "Surface_mesh<Epick>, made before the timed call.\n\n";
    t.print(out);
  }

  // --- the copy floor
  {
    Table t;
    t.header = {"mesh", "copy (ms)", "refine, Epick (ms)", "refine / copy"};
    for(const Mesh_result& r : results) {
      if(!r.loaded)
        continue;
      const Measurement& a = r.m[GEOMETRY_STACK];
      t.rows.push_back({r.name, ms(r.copy_seconds), a.ok() ? ms(a.median_seconds) : failed_cell(a),
                        a.ok() ? ratio(safe_ratio(a.median_seconds, r.copy_seconds)) : "–"});
    }
    out << "## Refinement against copying the mesh (default rule and order, Surface_mesh<Epick>)\n\n";
    out << "The copy is `CGAL::copy_face_graph()` into a fresh Surface_mesh<Epick> (median of " << repeat
        << " runs).\n\n";
    t.print(out);
  }

  // --- verification
  {
    Table t;
    t.header = {"mesh"};
    for(int c = 0; c < NUM_CONFIGS; ++c)
      t.header.push_back(configs[c].name);
    for(const Mesh_result& r : results) {
      if(!r.loaded)
        continue;
      std::vector<std::string> row = {r.name};
      for(int c = 0; c < NUM_CONFIGS; ++c) {
        const Measurement& m = r.m[c];
        std::string cell;
        if(!m.ok())
          cell = std::string(status_word(m.status)) + ": " + m.message;
        else {
          cell = m.delaunay ? "ok" : "**FAIL** (" + std::to_string(m.failed_checks) + "/" + std::to_string(m.runs) + ")";
          if(m.nld_after != 0)
            cell += ", nld_after = " + count(m.nld_after);
          if(!m.deterministic)
            cell += ", runs differ";
        }
        row.push_back(cell);
      }
      t.rows.push_back(row);
    }
    out << "## Verification: `is_delaunay_mesh()` on every output\n\n";
    out << "\"ok\": every output of every run is a Delaunay mesh (exact check) and all runs did the same "
           "splits and flips.\n\n";
    t.print(out);
  }

  // --- summary
  out << "## Summary: the targets\n\n";
  auto verdict = [](bool met) { return met ? std::string("**MET**") : std::string("**MISSED**"); };
  auto verdict_if = [&](bool measured, bool met) { return measured ? verdict(met) : std::string("**NOT MEASURED**"); };

  // Targets 1 and 2, over the target meshes.
  {
    double sum_ratio = 0.;
    int n_ratio = 0;
    std::size_t total_splits = 0, total_nld = 0, geo_splits = 0, dyer_splits = 0;
    std::vector<std::string> per_mesh_spn, per_mesh_gd, missing;
    int n_gd = 0, gd_met = 0;
    bool gd_complete = true;
    for(const char* name : target_meshes) {
      const Mesh_result* r = nullptr;
      for(const Mesh_result& x : results)
        if(x.name == name)
          r = &x;
      if(!r || !r->loaded || !r->m[GEOMETRY_STACK].ok()) {
        missing.push_back(name);
        gd_complete = false;
        continue;
      }
      const Measurement& g = r->m[GEOMETRY_STACK];
      const double spn = splits_per_nld(g);
      if(std::isfinite(spn)) {
        sum_ratio += spn;
        ++n_ratio;
      }
      total_splits += g.splits;
      total_nld += g.nld_to_split();
      per_mesh_spn.push_back(std::string(name) + " " + ratio(spn));
      const Measurement& d = r->m[DYER_STACK];
      if(d.ok()) {
        geo_splits += g.splits;
        dyer_splits += d.splits;
        const double q = safe_ratio(double(g.splits), double(d.splits));
        per_mesh_gd.push_back(std::string(name) + " " + percent(q));
        ++n_gd;
        if(q <= target_geometry_over_dyer)
          ++gd_met;
      } else {
        per_mesh_gd.push_back(std::string(name) + " " + failed_cell(d));
        gd_complete = false;
      }
    }
    const double mean = n_ratio > 0 ? sum_ratio / n_ratio : std::numeric_limits<double>::quiet_NaN();
    out << "Split targets over " << (sizeof(target_meshes) / sizeof(target_meshes[0])) << " meshes (";
    for(std::size_t i = 0; i < sizeof(target_meshes) / sizeof(target_meshes[0]); ++i)
      out << (i ? ", " : "") << target_meshes[i];
    out << "), default configuration (default rule and order):\n\n";
    if(!missing.empty()) {
      out << "- (not measured: ";
      for(std::size_t i = 0; i < missing.size(); ++i)
        out << (i ? ", " : "") << missing[i];
      out << ")\n";
    }
    out << "1. Splits per NLD edge to split ≤ " << ratio(target_splits_per_nld) << " on average: "
        << verdict_if(n_ratio > 0 && missing.empty(), mean <= target_splits_per_nld) << " — mean of the per-mesh ratios "
        << ratio(mean) << " (all splits / all NLD edges: " << ratio(safe_ratio(double(total_splits), double(total_nld)))
        << "; per mesh: ";
    for(std::size_t i = 0; i < per_mesh_spn.size(); ++i)
      out << (i ? ", " : "") << per_mesh_spn[i];
    out << "). For reference: the paper reports about 2.3, a public port 1.7–4.9.\n";
    const double overall = safe_ratio(double(geo_splits), double(dyer_splits));
    out << "2. Default rule ≤ " << percent(target_geometry_over_dyer) << " of the Dyer rule's splits: "
        << verdict_if(gd_complete, overall <= target_geometry_over_dyer) << " — overall " << percent(overall) << " ("
        << geo_splits << " / " << dyer_splits << " splits, each rule with its default order), met on " << gd_met << " of " << n_gd
        << " meshes (per mesh: ";
    for(std::size_t i = 0; i < per_mesh_gd.size(); ++i)
      out << (i ? ", " : "") << per_mesh_gd[i];
    out << ").\n";
  }

  // Targets 3 and 4, over all measured meshes.
  {
    std::vector<double> rc, ee;
    std::vector<std::string> rc_missed, ee_missed;
    for(const Mesh_result& r : results) {
      if(!r.loaded || !r.m[GEOMETRY_STACK].ok())
        continue;
      const Measurement& a = r.m[GEOMETRY_STACK];
      const double q = safe_ratio(a.median_seconds, r.copy_seconds);
      rc.push_back(q);
      if(!(q <= target_refine_over_copy))
        rc_missed.push_back(r.name + " " + ratio(q) + "×");
      if(r.m[EPECK].ok()) {
        const double e = safe_ratio(r.m[EPECK].median_seconds, a.median_seconds);
        ee.push_back(e);
        if(!(e <= target_epeck_over_epick))
          ee_missed.push_back(r.name + " " + ratio(e) + "×");
      } else {
        ee_missed.push_back(r.name + " " + failed_cell(r.m[EPECK]));
      }
    }
    auto list = [](const std::vector<std::string>& v) {
      std::string s;
      for(std::size_t i = 0; i < v.size(); ++i)
        s += (i ? ", " : "") + v[i];
      return s.empty() ? std::string("none") : s;
    };
    const double rc_med = median(rc), ee_med = median(ee);
    out << "\nTime targets over all " << rc.size() << " measured meshes (default rule and order):\n\n";
    out << "3. Refine (Surface_mesh<Epick>) ≤ " << ratio(target_refine_over_copy) << "× the copy: median "
        << verdict_if(!rc.empty(), rc_med <= target_refine_over_copy) << " (" << ratio(rc_med)
        << "×); per mesh " << verdict_if(!rc.empty(), rc_missed.empty()) << ", met on "
        << (rc.size() - rc_missed.size()) << " of " << rc.size() << " meshes (above the target: " << list(rc_missed)
        << ").\n";
    out << "4. Epeck ≤ " << ratio(target_epeck_over_epick) << "× Epick: median "
        << verdict_if(!ee.empty(), ee_med <= target_epeck_over_epick) << " (" << ratio(ee_med) << "×); per mesh "
        << verdict_if(!ee.empty(), ee_missed.empty()) << ", met on " << (rc.size() - ee_missed.size()) << " of "
        << rc.size() << " meshes (above the target: " << list(ee_missed) << ").\n";
  }

  // Anything that went wrong, and differences between kernels and mesh types.
  {
    std::vector<std::string> problems, differences;
    for(const Mesh_result& r : results) {
      if(!r.loaded) {
        problems.push_back(r.name + ": not loaded (" + r.load_error + ")");
        continue;
      }
      for(int c = 0; c < NUM_CONFIGS; ++c) {
        const Measurement& m = r.m[c];
        const std::string where = r.name + ", " + configs[c].name;
        if(!m.ok())
          problems.push_back(where + ": " + status_word(m.status) + " (" + m.message + ")");
        else if(!m.delaunay)
          problems.push_back(where + ": is_delaunay_mesh() FAIL on " + std::to_string(m.failed_checks) + " of " +
                             std::to_string(m.runs) + " runs");
        else if(!m.deterministic)
          problems.push_back(where + ": the runs did not all do the same splits and flips");
        if(m.ok() && c != GEOMETRY_STACK && r.m[GEOMETRY_STACK].ok() &&
           (m.nld_non_flippable != r.m[GEOMETRY_STACK].nld_non_flippable ||
            m.nld_boundary != r.m[GEOMETRY_STACK].nld_boundary ||
            m.nld_flippable != r.m[GEOMETRY_STACK].nld_flippable))
          differences.push_back(where + ": counts the input's NLD edges differently from Surface_mesh<Epick>");
      }
      if(r.m[EPECK].ok() && r.m[GEOMETRY_STACK].ok() && r.m[EPECK].splits != r.m[GEOMETRY_STACK].splits)
        differences.push_back(r.name + ": Epeck makes " + count(r.m[EPECK].splits) + " splits, Epick " +
                           count(r.m[GEOMETRY_STACK].splits));
      if(r.m[POLYHEDRON].ok() && r.m[GEOMETRY_STACK].ok() && r.m[POLYHEDRON].splits != r.m[GEOMETRY_STACK].splits)
        differences.push_back(r.name + ": Polyhedron_3 makes " + count(r.m[POLYHEDRON].splits) +
                           " splits, Surface_mesh " + count(r.m[GEOMETRY_STACK].splits));
    }
    out << "\nFailures: ";
    if(problems.empty())
      out << "none — every output of every configuration passed `is_delaunay_mesh()`; no crash, exception "
             "or time-out; all runs of a configuration did the same splits and flips.\n";
    else {
      out << "\n\n";
      for(const std::string& p : problems)
        out << "- " << p << "\n";
    }
    out << "\nDifferences from Surface_mesh<Epick> (not failures: Epick rounds every inserted point to "
           "doubles and the exact predicates then decide on those rounded coordinates, Epeck keeps the "
           "points exactly on the input edges, so a few decisions can differ): ";
    if(differences.empty())
      out << "none, Epeck and Polyhedron_3 make the same splits.\n";
    else {
      out << "\n\n";
      for(const std::string& p : differences)
        out << "- " << p << "\n";
    }
  }
}

} // namespace

int main(int argc, char** argv)
{
  namespace po = boost::program_options;
  Command_line::Wording wording;
  wording.measurement = "one mesh and configuration";
  wording.no_fork = "run every measurement in this process (a crash ends the benchmark)";
  Command_line command("refine_benchmark", DELAUNAY_MESH_DATA_DIR, 300, wording);
  int repeat = 5;
  command.own()("repeat", po::value<int>(&repeat)->value_name("N"),
                "runs per timing, the median is reported (default 5)");
  command.accept_positional("[mesh names...]", "names of DIR/NAME.off (default: the 13 meshes of the report)");
  command.parse(argc, argv);
  const std::string &data_dir = command.data_dir, &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork;
  std::vector<std::string> names = command.positional;
  if(repeat < 1) {
    std::cerr << "--repeat must be at least 1\n";
    return 1;
  }
  if(names.empty())
    names.assign(std::begin(default_meshes), std::end(default_meshes));

  const std::string date = utc_date();
  const std::string load_before = load_average();
  const double wall_start = now_seconds();

  std::vector<Mesh_result> results;
  for(const std::string& name : names) {
    Mesh_result r;
    r.name = name;
    const std::string path = data_dir + "/" + name + ".off";
    Mesh mesh;
    if(!CGAL::IO::read_polygon_mesh(path, mesh)) {
      r.load_error = "cannot read " + path;
    } else if(!CGAL::is_triangle_mesh(mesh)) {
      r.load_error = "not a triangle mesh";
    } else {
      r.loaded = true;
    }
    if(!r.loaded) {
      std::cerr << name << ": " << r.load_error << "\n";
      results.push_back(r);
      continue;
    }
    r.vertices = num_vertices(mesh);
    r.edges = num_edges(mesh);
    r.faces = num_faces(mesh);
    for(const auto e : edges(mesh))
      if(is_border(e, mesh))
        ++r.border_edges;
    std::cerr << name << " (" << r.vertices << " V, " << r.edges << " E):" << std::flush;

    // The floor: copying the mesh.
    {
      std::vector<double> times;
      for(int i = 0; i < repeat; ++i) {
        Mesh copy;
        const double start = now_seconds();
        CGAL::copy_face_graph(mesh, copy);
        times.push_back(now_seconds() - start);
      }
      r.copy_seconds = median(times);
    }

    for(int c = 0; c < NUM_CONFIGS; ++c) {
      const Config& config = configs[c];
      const double start = now_seconds();
      if(c == EPECK) {
        r.m[c] = run<Measurement>([&]() {
          return measure<Exact_mesh>([&](Exact_mesh& tm) { CGAL::copy_face_graph(mesh, tm); }, config, repeat);
        }, use_fork, timeout);
      } else if(c == POLYHEDRON) {
        r.m[c] = run<Measurement>([&]() {
          return measure<Polyhedron>([&](Polyhedron& tm) { CGAL::copy_face_graph(mesh, tm); }, config, repeat);
        }, use_fork, timeout);
      } else {
        r.m[c] = run<Measurement>([&]() {
          return measure<Mesh>([&](Mesh& tm) { CGAL::copy_face_graph(mesh, tm); }, config, repeat);
        }, use_fork, timeout);
      }
      const Measurement& m = r.m[c];
      std::cerr << " [" << config.name << ": ";
      if(m.ok())
        std::cerr << m.splits << " splits, " << ms(m.median_seconds) << " ms" << (m.delaunay ? "" : ", FAIL");
      else
        std::cerr << status_word(m.status) << " " << m.message;
      std::cerr << ", " << fmt("%.1f", now_seconds() - start) << " s]" << std::flush;
    }
    std::cerr << "\n";
    results.push_back(r);
  }

  std::ostringstream report;
  write_report(report, results, repeat, command_line, date, load_before, load_average(), now_seconds() - wall_start,
               data_dir);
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

  // Exit status: 0 when every measurement ran and every output is a Delaunay mesh.
  for(const Mesh_result& r : results) {
    if(!r.loaded)
      return 2;
    for(const Measurement& m : r.m)
      if(!m.ok() || !m.delaunay)
        return 2;
  }
  return 0;
}
