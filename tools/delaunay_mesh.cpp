// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// delaunay_mesh: the command-line tool of the package. `delaunay_mesh --help` describes it.

#include "mesh_io.h"
#include "mesh_report.h"

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

namespace {

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
using dm_tool::Tool_error;

const char* const help_text =
    "delaunay_mesh - turn a manifold triangle mesh into a Delaunay mesh with the same surface\n"
    "\n"
    "Usage:\n"
    "  delaunay_mesh refine IN OUT [options]  refine IN into a Delaunay mesh written to OUT\n"
    "  delaunay_mesh check IN                 exit 0 iff IN is a Delaunay mesh; print its NLD edges\n"
    "  delaunay_mesh stats IN                 print sizes, topology, NLD edges, angles, edge lengths\n"
    "  delaunay_mesh help | --help | -h       print this help\n"
    "\n"
    "Options of refine:\n"
    "  --kernel epick|epeck   epick (default): split points constructed in double;\n"
    "                         epeck: constructed exactly, rounded to doubles on output\n"
    "                         (and refined again where the rounding broke an edge)\n"
    "  --rule geometry|dyer   split rule: Liu et al. 2015 (default) or Dyer et al. 2007\n"
    "  --order stack|queue    order of the work list of edges to split (default: stack)\n"
    "  --max-splits N         stop with exit code 3 once N splits are not enough\n"
    "  --stats FILE.json      write the refinement statistics to FILE.json\n"
    "\n"
    "An edge is locally Delaunay when its two opposite angles sum to at most pi (at most pi/2 for\n"
    "a boundary edge); NLD edges are the others. Every test is exact on the stored coordinates.\n"
    "\n"
    "Formats (by extension): IN is .off, .ply, .obj or .stl; OUT is .off, .obj (17 significant\n"
    "digits) or .ply (binary doubles). Input vertices keep their order and their coordinates bit\n"
    "for bit; new vertices follow them. OUT and FILE.json are written only on success.\n"
    "\n"
    "Exit codes:\n"
    "  0  success (check: the mesh is a Delaunay mesh)\n"
    "  1  usage error\n"
    "  2  input error: unreadable file, polygon faces, non-manifold or non-orientable surface,\n"
    "     non-finite coordinate, zero-area face\n"
    "  3  processing error: the refinement failed or reached --max-splits\n"
    "  4  output error: OUT or FILE.json could not be written\n"
    "  5  check: the mesh is valid but not a Delaunay mesh\n";

Tool_error usage_error(const std::string& message)
{
  return Tool_error(dm_tool::EXIT_USAGE, message + " (see delaunay_mesh --help)");
}

// The command line after the subcommand: positional arguments and "--name value" options.
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  Arguments(int argc, char** argv, const std::vector<std::string>& known)
  {
    for(int i = 2; i < argc; ++i) {
      std::string arg = argv[i];
      if(arg.size() < 2 || arg.compare(0, 2, "--") != 0) {
        positional.push_back(arg);
        continue;
      }
      std::string value;
      const std::size_t equal = arg.find('=');
      if(equal != std::string::npos) {
        value = arg.substr(equal + 1);
        arg.erase(equal);
      } else if(i + 1 < argc) {
        value = argv[++i];
      } else {
        throw usage_error("option " + arg + " needs a value");
      }
      if(std::find(known.begin(), known.end(), arg) == known.end())
        throw usage_error("unknown option " + arg);
      options[arg] = value;
    }
  }

  std::string get(const std::string& name, const std::string& fallback) const
  {
    const auto it = options.find(name);
    return it == options.end() ? fallback : it->second;
  }
};

struct Refine_options
{
  std::string input, output, stats, kernel = "epick", rule = "geometry", order = "stack";
  std::size_t max_splits = (std::numeric_limits<std::size_t>::max)();
};

// The message of an `Invalid_input` thrown on a mesh read with `report`, with the file's numbering.
Tool_error input_error(const std::string& path, const DM::Invalid_input& e, const dm_tool::Read_report& report)
{
  const bool on_vertex = e.problem() == DM::Input_problem::NON_MANIFOLD_VERTEX ||
                         e.problem() == DM::Input_problem::NON_FINITE_COORDINATE;
  if(on_vertex && e.element_index() < report.file_index.size())
    return Tool_error(dm_tool::EXIT_INPUT, path + ": invalid input: " + DM::to_string(e.problem()) +
                                               " at vertex #" + std::to_string(report.file_index[e.element_index()]));
  return Tool_error(dm_tool::EXIT_INPUT, path + ": " + e.what());
}

template <class Mesh>
dm_tool::Read_report read_valid_mesh(const std::string& path, Mesh& mesh)
{
  const dm_tool::Read_report report = dm_tool::read_triangle_mesh(path, mesh);
  if(report.reversed_faces > 0)
    std::cerr << "delaunay_mesh: note: " << path << ": reversed " << report.reversed_faces
              << " face(s) to orient the surface consistently\n";
  try {
    DM::validate_input_mesh(mesh);
  } catch(const DM::Invalid_input& e) {
    throw input_error(path, e, report);
  }
  return report;
}

std::string plural(std::size_t n, const std::string& noun)
{
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}

std::string seconds_string(double seconds)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(seconds < 10. ? 3 : 1) << seconds << " s";
  return os.str();
}

template <class K>
int refine(const Refine_options& o)
{
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  Mesh mesh;
  const dm_tool::Read_report report = read_valid_mesh(o.input, mesh);

  dm_tool::Progress_visitor visitor;
  const auto np = DMP::maximum_number_of_splits(
                      o.max_splits,
                      DMP::processing_order(o.order == "queue" ? DM::Processing_order::QUEUE
                                                                : DM::Processing_order::STACK,
                                            DMP::split_rule(o.rule == "dyer" ? DM::Split_rule::DYER
                                                                             : DM::Split_rule::GEOMETRY_AWARE)))
                      .visitor(visitor);
  DM::Refinement_statistics s;
  try {
    s = DM::refine_to_delaunay_mesh(mesh, np);
  } catch(const DM::Invalid_input& e) {
    visitor.line->finish();
    throw input_error(o.input, e, report);
  } catch(const std::exception& e) {
    visitor.line->finish();
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": " + e.what());
  }
  visitor.line->finish();
  if constexpr(std::is_same<K, CGAL::Exact_predicates_exact_constructions_kernel>::value) {
    // Exact split points are rounded to doubles on output, which can break the Delaunay property
    // of a few edges; refine the rounded mesh again (its points are now exact doubles) until the
    // coordinates that get written pass the exact check.
    for(int round = 0; round < 16; ++round) {
      for(const auto v : vertices(mesh)) {
        const auto& p = mesh.point(v);
        mesh.point(v) = typename K::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      }
      if(DM::is_delaunay_mesh(mesh))
        break;
      DM::Refinement_statistics again;
      try {
        again = DM::refine_to_delaunay_mesh(mesh, DMP::maximum_number_of_splits(o.max_splits - (std::min)(o.max_splits, s.splits)));
      } catch(const std::exception& e) {
        throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": after rounding: " + e.what());
      }
      s.splits += again.splits;
      s.boundary_splits += again.boundary_splits;
      s.flips += again.flips;
      s.candidate_misses += again.candidate_misses;
      s.seconds += again.seconds;
      s.nld_after = again.nld_after;
    }
  }
  if(s.nld_after != 0)
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": the refinement left " + std::to_string(s.nld_after) +
                                                   " edges that are not locally Delaunay");

  std::vector<dm_tool::Double_point> points;
  dm_tool::Triangles triangles;
  dm_tool::to_double_soup(mesh, report, points, triangles);
  dm_tool::write_triangle_soup(o.output, points, triangles);

  // Inserted points constructed exactly (epeck) are rounded on output: say if that matters.
  std::size_t nld_rounded = 0;
  if(o.kernel == "epeck") {
    CGAL::Surface_mesh<dm_tool::Double_point> rounded;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, rounded);
    nld_rounded = DM::count_non_locally_delaunay_edges(rounded).total();
  }

  if(!o.stats.empty())
    dm_tool::write_atomically(o.stats, [&](std::ofstream& os) {
      dm_tool::write_json(os, o.input, o.output, o.kernel, o.rule, o.order, report.file_vertices,
                          report.isolated.size(), points.size(), s);
      return bool(os);
    });

  std::cout << "refined " << o.input << ": " << report.file_vertices << " V -> " << points.size() << " V, "
            << plural(s.nld_before.total(), "NLD edge") << " (" << dm_tool::describe(s.nld_before) << "), "
            << plural(s.splits, "split") << " (" << s.boundary_splits << " on the boundary), "
            << plural(s.flips, "flip") << ", "
            << s.nld_after << " NLD left, " << seconds_string(s.seconds) << " -> " << o.output << "\n";
  if(nld_rounded != 0)
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.output + ": rounding the inserted points to doubles left " +
                                                   std::to_string(nld_rounded) + " edge(s) not locally Delaunay");
  return dm_tool::EXIT_OK;
}

int run_refine(int argc, char** argv)
{
  const Arguments a(argc, argv, {"--kernel", "--rule", "--order", "--stats", "--max-splits"});
  if(a.positional.size() != 2)
    throw usage_error("refine needs an input and an output file");
  Refine_options o;
  o.input = a.positional[0];
  o.output = a.positional[1];
  o.kernel = a.get("--kernel", o.kernel);
  o.rule = a.get("--rule", o.rule);
  o.order = a.get("--order", o.order);
  o.stats = a.get("--stats", "");
  if(o.kernel != "epick" && o.kernel != "epeck")
    throw usage_error("--kernel must be epick or epeck, not '" + o.kernel + "'");
  if(o.rule != "geometry" && o.rule != "dyer")
    throw usage_error("--rule must be geometry or dyer, not '" + o.rule + "'");
  if(o.order != "stack" && o.order != "queue")
    throw usage_error("--order must be stack or queue, not '" + o.order + "'");
  if(a.options.count("--max-splits")) {
    const std::string n = a.get("--max-splits", "");
    char* end = nullptr;
    const unsigned long long value = std::strtoull(n.c_str(), &end, 10);
    if(n.empty() || n[0] == '-' || *end != '\0')
      throw usage_error("--max-splits needs a non-negative integer, not '" + n + "'");
    o.max_splits = std::size_t(value);
  }
  if(!dm_tool::is_writable_format(dm_tool::extension(o.output)))
    throw usage_error("cannot write '" + o.output + "': the output must end in .off, .ply or .obj");
  if(o.kernel == "epeck")
    return refine<CGAL::Exact_predicates_exact_constructions_kernel>(o);
  return refine<CGAL::Exact_predicates_inexact_constructions_kernel>(o);
}

std::string single_input(int argc, char** argv, const char* command)
{
  const Arguments a(argc, argv, {});
  if(a.positional.size() != 1)
    throw usage_error(std::string(command) + " needs exactly one input file");
  return a.positional[0];
}

int run_check(int argc, char** argv)
{
  const std::string input = single_input(argc, argv, "check");
  CGAL::Surface_mesh<dm_tool::Double_point> mesh;
  read_valid_mesh(input, mesh);
  const DM::NLD_edge_counts c = DM::count_non_locally_delaunay_edges(mesh);
  if(c.total() == 0) {
    std::cout << input << ": Delaunay mesh (all " << num_edges(mesh) << " edges are locally Delaunay)\n";
    return dm_tool::EXIT_OK;
  }
  std::cout << input << ": not a Delaunay mesh: " << c.total() << " of " << num_edges(mesh)
            << " edges are not locally Delaunay (" << dm_tool::describe(c) << ")\n";
  return dm_tool::EXIT_NOT_DELAUNAY;
}

int run_stats(int argc, char** argv)
{
  const std::string input = single_input(argc, argv, "stats");
  CGAL::Surface_mesh<dm_tool::Double_point> mesh;
  const dm_tool::Read_report report = read_valid_mesh(input, mesh);
  dm_tool::Mesh_summary s = dm_tool::summarize(mesh);
  s.vertices = report.file_vertices;
  s.isolated_vertices = report.isolated.size();
  const DM::NLD_edge_counts c = DM::count_non_locally_delaunay_edges(mesh);
  std::cout << "file:              " << input << "\n"
            << "vertices:          " << s.vertices << " (" << s.isolated_vertices << " isolated)\n"
            << "edges:             " << s.edges << "\n"
            << "faces:             " << s.faces << "\n"
            << "boundary cycles:   " << s.boundary_cycles << "\n"
            << "components:        " << s.components << "\n"
            << "NLD edges:         " << c.total() << " (" << dm_tool::describe(c) << ")\n"
            << "Delaunay mesh:     " << (c.total() == 0 ? "yes" : "no") << "\n"
            << std::setprecision(6) << "angles:            " << s.min_angle << " .. " << s.max_angle << " degrees\n"
            << "edge lengths:      " << s.min_edge_length << " .. " << s.max_edge_length << "\n";
  return dm_tool::EXIT_OK;
}

} // namespace

int main(int argc, char** argv)
{
  const std::string command = argc > 1 ? argv[1] : "";
  try {
    if(command == "refine")
      return run_refine(argc, argv);
    if(command == "check")
      return run_check(argc, argv);
    if(command == "stats")
      return run_stats(argc, argv);
    if(command == "help" || command == "--help" || command == "-h") {
      std::cout << help_text;
      return dm_tool::EXIT_OK;
    }
    throw usage_error(command.empty() ? "no command given" : "unknown command '" + command + "'");
  } catch(const Tool_error& e) {
    std::cerr << "delaunay_mesh: " << e.what() << "\n";
    return e.code;
  } catch(const std::exception& e) {
    std::cerr << "delaunay_mesh: error: " << e.what() << "\n";
    return dm_tool::EXIT_PROCESSING;
  }
}
