// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// delaunay_mesh: the command-line tool of the package. `delaunay_mesh --help` describes it.

#include "mesh_io.h"
#include "mesh_report.h"

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/validate_input_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>

#include <boost/program_options.hpp>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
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
#include <utility>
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
    "  delaunay_mesh simplify IN OUT --vertices N [options]\n"
    "                                         simplify IN to N vertices, keeping it a Delaunay mesh\n"
    "  delaunay_mesh check IN [--colored-ply FILE.ply]\n"
    "                                         exit 0 iff IN is a Delaunay mesh; print its NLD edges\n"
    "  delaunay_mesh stats IN                 print sizes, topology, NLD edges, angles, edge lengths\n"
    "  delaunay_mesh help | --help | -h       print this help\n"
    "\n"
    "Options of refine:\n"
    "  --kernel epick|epeck   epick (default): split points constructed in double\n"
    "                         (within 5*2^-53*|coordinate| of their input edge);\n"
    "                         epeck: constructed exactly and rounded to the nearest\n"
    "                         doubles as they are made (half an ulp at most). Either way,\n"
    "                         next to a boundary corner of angle theta whose neighbours at\n"
    "                         distance r would have to agree within r theta^2 < the\n"
    "                         rounding (a cap or needle triangle in general position), no\n"
    "                         rounded point ends the splits: exit 3 at once, naming the\n"
    "                         corner (the library keeps exact points with Epeck and ends\n"
    "                         there, but those are not doubles a file could hold)\n"
    "  --rule adaptive|geometry|dyer|midpoint\n"
    "                         split rule: the library's default (adaptive: look-ahead,\n"
    "                         with its last resort when the splits cascade),\n"
    "                         Liu et al. 2015, Dyer et al. 2007 or the midpoint in I_s\n"
    "  --order stack|queue|priority|best\n"
    "                         order of the work list of edges to split (default: the\n"
    "                         rule's, best for adaptive, stack for the others); best:\n"
    "                         priority, then stack, the smaller result kept (two runs)\n"
    "  --construction edge-refinement|geodesic-voronoi|naive-sampling\n"
    "                         Liu et al. 2015: Algorithm 2, splits of NLD edges (default);\n"
    "                         Algorithm 1, samples until every geodesic Voronoi cell of the\n"
    "                         vertices and samples is inside its 1-ring; Theorem 2, every\n"
    "                         candidate sample of every edge (huge). --rule and --order are\n"
    "                         options of edge-refinement only\n"
    "  --max-splits N         stop with exit code 3 once N splits are not enough (replaces the\n"
    "                         safety net: 2^22 + 2^11 per input edge edges examined)\n"
    "  --coplanar-angle DEG   flip the edges of nearly planar parts too: input faces whose\n"
    "                         normals are within DEG degrees (of their region's first face\n"
    "                         and of their neighbour's) count as coplanar (e.g. 0.01 for\n"
    "                         flat CAD parts under rounding); the output is then within\n"
    "                         the reported distance of the input instead of on it (off)\n"
    "  --redundant-splits remove|keep\n"
    "                         remove (default with the adaptive rule): once the mesh is\n"
    "                         Delaunay, remove every new vertex it does not need (exact\n"
    "                         test; the surface and the input vertices do not change);\n"
    "                         keep (default with the other rules): every split stays\n"
    "  --right-angle-points on|off\n"
    "                         on (default): with the adaptive rule, a rounded split point whose\n"
    "                         edge's two apexes have the same foot may move off the edge, by\n"
    "                         at most 2^16 + 4 ulps, to keep the four angles at it right;\n"
    "                         off: every new vertex within the rounding of its input edge\n"
    "  --stats FILE.json      write the refinement statistics to FILE.json\n"
    "  --colored-ply FILE.ply also write OUT with colours, for viewing: new vertices red; faces along\n"
    "                         the input's NLD edges coloured by class (see check), the other faces\n"
    "                         at a new vertex light red\n"
    "\n"
    "check --colored-ply FILE.ply writes IN with colours, for viewing: the faces at an NLD edge in\n"
    "orange (non-flippable), purple (boundary) or blue (flippable), the others grey. Both PLY files\n"
    "have float coordinates and per-vertex and per-face colours (VTK and f3d read both as \"RGB\":\n"
    "f3d FILE.ply --scalars=RGB --comp=-2 [--cells] --edges); isolated vertices are left out.\n"
    "\n"
    "simplify (Liu et al. 2015, Algorithm 3) removes vertices by edge collapses in the order of\n"
    "least quadric error while the mesh stays a Delaunay mesh; by default no point is moved or\n"
    "created, so the output's vertices are input vertices, bit for bit, in their input order\n"
    "(isolated vertices are dropped); with --placement optimal some of them move to points of lower\n"
    "error (written as doubles, bit for bit what the Delaunay tests used). If IN is not a Delaunay mesh, it is refined first (default options), which is said\n"
    "on stdout. If no vertex can be removed any more, or --max-error stops it, it writes the mesh\n"
    "where it stopped, says why on stderr, and exits 0. Options of simplify:\n"
    "  --vertices N           the number of vertices of OUT (required; 4 <= N <= vertices of IN)\n"
    "  --levels N1,N2,...     also write the mesh at each of these vertex counts (each >= N), in the\n"
    "                         same run, to <OUT stem>_<Ni>.<ext> (out.off -> out_1000.off)\n"
    "  --max-error E          stop before a removal of quadric error above E\n"
    "  --placement half-edge|optimal\n"
    "                         where a collapse leaves the vertex it keeps: half-edge (default) keeps\n"
    "                         its input point; optimal moves it to the quadric optimum or the best\n"
    "                         point of the edge when the mesh stays Delaunay (lower error)\n"
    "  --route removals|collapse-refine\n"
    "                         removals (default): the above; collapse-refine: a Delaunay mesh of N\n"
    "                         vertices near IN by simplify_to_delaunay_mesh(): Garland-Heckbert\n"
    "                         edge collapse of IN to N, 0.7 N, 0.5 N (twice) and the count whose\n"
    "                         refinement lands just above N, each refined into a Delaunay mesh and\n"
    "                         simplified to N as above, the nearest to IN kept;\n"
    "                         closer to IN on most meshes, but every vertex is a new point (written\n"
    "                         as doubles), no --levels or --max-error, --placement optimal by default\n"
    "  --kernel epick|epeck   the kernel of the predicates (and of the refinement, if any)\n"
    "  --stats FILE.json      write the simplification statistics to FILE.json\n"
    "\n"
    "An edge is locally Delaunay when its two opposite angles sum to at most pi (at most pi/2 for\n"
    "a boundary edge); NLD edges are the others. Every test is exact on the stored coordinates.\n"
    "\n"
    "Formats (by extension): IN is .off, .ply, .obj or .stl; OUT is .off, .obj (17 significant\n"
    "digits) or .ply (binary doubles). Input vertices keep their order and their coordinates bit\n"
    "for bit; refine's new vertices follow them. IN must hold exactly the elements its header\n"
    "declares (OFF, PLY): a vertex or face more or less, or content after them, is an input error\n"
    "naming the line (comments and blank lines are fine), as is a face index out of range.\n"
    "\n"
    "Outputs are all or nothing: OUT, FILE.json, FILE.ply and simplify's level files are written\n"
    "to temporary files next to them (NAME.partial-PID) and renamed into place only once every one\n"
    "is written; if one cannot be written, or the run fails, none is created or changed. Their\n"
    "directories are checked before the work starts; they must be distinct files.\n"
    "\n"
    "Exit codes:\n"
    "  0  success (check: the mesh is a Delaunay mesh)\n"
    "  1  usage error (simplify: also N or a level above the vertices of IN; two outputs that are\n"
    "     the same file)\n"
    "  2  input error: unreadable or malformed file (element counts that do not match the header,\n"
    "     trailing content, an index out of range), polygon faces, non-manifold or non-orientable\n"
    "     surface (e.g. a Moebius strip), non-finite coordinate, zero-area face\n"
    "  3  processing error: the refinement failed or reached --max-splits, or the simplification failed\n"
    "  4  output error: OUT, a level file, FILE.json or FILE.ply could not be written (the message\n"
    "     names it); no output file was created or changed\n"
    "  5  check: the mesh is valid but not a Delaunay mesh\n";

Tool_error usage_error(const std::string& message)
{
  return Tool_error(dm_tool::EXIT_USAGE, message + " (see delaunay_mesh --help)");
}

// Before any work: the outputs of a command, as (what, path), empty paths left out, are distinct
// files (else a usage error) and each can be written (else Tool_error(EXIT_OUTPUT)).
void check_outputs(const std::vector<std::pair<std::string, std::string> >& outputs)
{
  for(std::size_t i = 0; i < outputs.size(); ++i)
    for(std::size_t j = i + 1; j < outputs.size(); ++j)
      if(!outputs[i].second.empty() && !outputs[j].second.empty() &&
         dm_tool::Output_files::same_file(outputs[i].second, outputs[j].second))
        throw usage_error(outputs[i].first + " (" + outputs[i].second + ") and " + outputs[j].first + " (" +
                          outputs[j].second + ") are the same file");
  for(const auto& output : outputs)
    if(!output.second.empty())
      dm_tool::Output_files::check_writable(output.second);
}

// The command line after the subcommand, tokenized by Boost.Program_options: the positional
// arguments, and the options named in `known` (each "--name value" or "--name=value", at most
// once, never abbreviated; there are no short options), by their full name ("--kernel"). The
// values stay strings: each command checks its own and says what it expected.
struct Arguments
{
  std::vector<std::string> positional;
  std::map<std::string, std::string> options;

  Arguments(int argc, char** argv, const std::vector<std::string>& known)
  {
    namespace po = boost::program_options;
    po::options_description all;
    for(const std::string& name : known)
      all.add_options()(name.substr(2).c_str(), po::value<std::string>());
    all.add_options()("positional", po::value<std::vector<std::string> >(&positional));
    po::positional_options_description in_order;
    in_order.add("positional", -1);
    const int style = po::command_line_style::unix_style & ~po::command_line_style::allow_guessing;
    po::variables_map values;
    try {
      po::store(po::command_line_parser(std::vector<std::string>(argv + (std::min)(argc, 2), argv + argc))
                    .options(all)
                    .positional(in_order)
                    .style(style)
                    .run(),
                values);
      po::notify(values);
    } catch(const po::unknown_option& e) {
      throw usage_error("unknown option " + e.get_option_name());
    } catch(const po::error& e) {
      throw usage_error(e.what());
    }
    for(const auto& value : values)
      if(value.first != "positional")
        options["--" + value.first] = value.second.as<std::string>();
  }

  std::string get(const std::string& name, const std::string& fallback) const
  {
    const auto it = options.find(name);
    return it == options.end() ? fallback : it->second;
  }
};

struct Refine_options
{
  std::string input, output, stats, colored_ply, kernel = "epick", rule = "adaptive", order;
  std::size_t max_splits = (std::numeric_limits<std::size_t>::max)();
  double coplanar_angle = 0.; // degrees; 0: off
  bool right_angle_points = true; // --right-angle-points on|off
  std::string redundant_splits;   // --redundant-splits remove|keep (empty: the rule's default)
  std::string construction = "edge-refinement"; // or geodesic-voronoi, naive-sampling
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

std::string deviation_string(double d)
{
  std::ostringstream os;
  os << std::setprecision(2) << d;
  return os.str();
}

std::string seconds_string(double seconds)
{
  std::ostringstream os;
  os << std::fixed << std::setprecision(seconds < 10. ? 3 : 1) << seconds << " s";
  return os.str();
}

// Refines `mesh` (read from o.input with `report`) into a Delaunay mesh with the options of `o`.
// With an exact kernel every split point is rounded to the nearest double point as it is made
// (`round_split_points`), and every decision is taken on the rounded points: what gets written is
// a Delaunay mesh as it is, each new vertex the rounding of a point exactly on its input edge.
// --construction geodesic-voronoi or naive-sampling runs refine_to_delaunay_mesh_by_voronoi() instead
// (with the same rounding, cap and visitor); its statistics then hold the construction's numbers.
template <class Mesh>
DM::Voronoi_refinement_statistics refine_mesh(Mesh& mesh, const Refine_options& o, const dm_tool::Read_report& report,
                                      std::shared_ptr<std::vector<dm_tool::Split_record> > record = nullptr)
{
  dm_tool::Progress_visitor visitor;
  visitor.splits = record;
  const bool remove_redundant = o.redundant_splits.empty() ? o.rule == "adaptive" : o.redundant_splits == "remove";
  const auto np = DMP::remove_redundant_splits(remove_redundant, DMP::right_angle_points(o.right_angle_points, DMP::cosine_of_maximum_angle(
                      o.coplanar_angle > 0. ? std::cos(o.coplanar_angle * 3.14159265358979323846 / 180.) : 0.,
                      DMP::round_split_points(
                      o.kernel == "epeck",
                      DMP::maximum_number_of_splits(
                          o.max_splits,
                          DMP::processing_order(o.order == "queue"      ? DM::Processing_order::QUEUE
                                                : o.order == "priority" ? DM::Processing_order::PRIORITY
                                                : o.order == "stack"    ? DM::Processing_order::STACK
                                                : o.order == "best"     ? DM::Processing_order::BEST_OF_PRIORITY_AND_STACK
                                                : o.rule == "adaptive"  ? DM::Processing_order::BEST_OF_PRIORITY_AND_STACK
                                                                        : DM::Processing_order::STACK,
                                                DMP::split_rule(o.rule == "dyer"       ? DM::Split_rule::DYER
                                                                : o.rule == "adaptive" ? DM::Split_rule::ADAPTIVE
                                                                : o.rule == "midpoint" ? DM::Split_rule::MIDPOINT
                                                                                       : DM::Split_rule::GEOMETRY_AWARE)))))))
                      .visitor(visitor);
  DM::Voronoi_refinement_statistics s;
  try {
    if(o.construction == "edge-refinement")
      static_cast<DM::Refinement_statistics&>(s) = DM::refine_to_delaunay_mesh(mesh, np);
    else
      s = DM::refine_to_delaunay_mesh_by_voronoi(
          mesh, DMP::construction(o.construction == "naive-sampling" ? DM::Construction::NAIVE_SAMPLING
                                                                     : DM::Construction::GEODESIC_VORONOI,
                                  np));
  } catch(const DM::Invalid_input& e) {
    visitor.line->finish();
    throw input_error(o.input, e, report);
  } catch(const std::exception& e) {
    visitor.line->finish();
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": " + e.what());
  }
  visitor.line->finish();
  // The visitor's on_removal() keeps the removed split vertices as removed elements (their indices
  // are in `record`); without a record, they are collected, for what follows (the simplification).
  if(!record)
    mesh.collect_garbage();
  if(s.nld_after != 0)
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": the refinement left " + std::to_string(s.nld_after) +
                                                   " edges that are not locally Delaunay");
  return s;
}

// --- colours for --colored-ply ---------------------------------------------------------------------

const dm_tool::Rgb plain_color = {{200, 200, 200}};
const dm_tool::Rgb new_vertex_color = {{220, 20, 20}};
const dm_tool::Rgb new_vertex_face_color = {{235, 80, 80}};

// The colour of a face along an NLD edge of class c (plain_color for a locally Delaunay edge).
dm_tool::Rgb class_color(DM::Edge_class c)
{
  switch(c) {
    case DM::Edge_class::NON_FLIPPABLE_NLD: return {{245, 130, 20}};
    case DM::Edge_class::BOUNDARY_NLD: return {{150, 60, 210}};
    case DM::Edge_class::FLIPPABLE_NLD: return {{40, 120, 235}};
    case DM::Edge_class::LOCALLY_DELAUNAY: break;
  }
  return plain_color;
}

// Which of two classes a face shows: non-flippable before boundary before flippable.
int class_rank(DM::Edge_class c)
{
  switch(c) {
    case DM::Edge_class::NON_FLIPPABLE_NLD: return 3;
    case DM::Edge_class::BOUNDARY_NLD: return 2;
    case DM::Edge_class::FLIPPABLE_NLD: return 1;
    case DM::Edge_class::LOCALLY_DELAUNAY: break;
  }
  return 0;
}

std::pair<std::size_t, std::size_t> edge_key(std::size_t a, std::size_t b)
{
  return a < b ? std::make_pair(a, b) : std::make_pair(b, a);
}

// The classes of the NLD edges of `mesh`, by the indices of their vertices.
template <class Mesh>
std::map<std::pair<std::size_t, std::size_t>, DM::Edge_class> nld_edges(const Mesh& mesh)
{
  std::map<std::pair<std::size_t, std::size_t>, DM::Edge_class> result;
  for(const auto e : edges(mesh)) {
    const DM::Edge_class c = DM::classify_edge(e, mesh);
    if(c != DM::Edge_class::LOCALLY_DELAUNAY)
      result.emplace(edge_key(std::size_t(mesh.source(halfedge(e, mesh))), std::size_t(mesh.target(halfedge(e, mesh)))), c);
  }
  return result;
}

// Writes `mesh` (a Surface_mesh without removed elements) with the colours `vertex_color(index)`
// and `face_color(face)` to `path`, in the output set `files`.
template <class Mesh, class VertexColor, class FaceColor>
void write_colored(dm_tool::Output_files& files, const std::string& path, const Mesh& mesh, VertexColor vertex_color,
                   FaceColor face_color, const std::string& comment)
{
  std::vector<dm_tool::Double_point> points;
  std::vector<dm_tool::Rgb> vertex_colors, face_colors;
  dm_tool::Triangles triangles;
  std::vector<std::size_t> slot(num_vertices(mesh), std::size_t(-1));
  for(const auto v : vertices(mesh)) {
    slot[std::size_t(v)] = points.size();
    const auto& p = mesh.point(v);
    points.emplace_back(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
    vertex_colors.push_back(vertex_color(std::size_t(v)));
  }
  for(const auto f : faces(mesh)) {
    std::array<std::size_t, 3> t;
    int i = 0;
    for(const auto v : vertices_around_face(halfedge(f, mesh), mesh))
      t[std::size_t(i++)] = slot[std::size_t(v)];
    triangles.push_back(t);
    face_colors.push_back(face_color(f));
  }
  dm_tool::write_colored_ply(files, path, points, vertex_colors, triangles, face_colors, comment);
}

// The refined mesh with its new vertices in red and, in the colour of the input edge's class,
// every face with an edge on an NLD edge of the input (an edge whose two ends are the input edge's
// endpoints or vertices inserted on it); the other faces at a new vertex (splits of input edges
// that were locally Delaunay, made necessary by earlier splits) in light red.
template <class Mesh>
void write_colored_refinement(dm_tool::Output_files& files, const std::string& path, const Mesh& mesh,
                              std::size_t input_vertices,
                              const std::map<std::pair<std::size_t, std::size_t>, DM::Edge_class>& input_nld,
                              const std::vector<dm_tool::Split_record>& splits)
{
  const std::size_t none = std::size_t(-1);
  std::vector<std::pair<std::size_t, std::size_t> > carrier(num_vertices(mesh), std::make_pair(none, none));
  for(const dm_tool::Split_record& r : splits)
    if(r.vertex < carrier.size())
      carrier[r.vertex] = edge_key(r.source, r.target);
  // The input edge the mesh edge (a, b) lies on, or (none, none).
  auto on_input_edge = [&](std::size_t a, std::size_t b) {
    const bool a_new = a >= input_vertices, b_new = b >= input_vertices;
    if(!a_new && !b_new)
      return edge_key(a, b);
    const auto e = a_new ? carrier[a] : carrier[b];
    const std::size_t other = a_new ? b : a;
    if(e.first == none)
      return std::make_pair(none, none);
    if(other == e.first || other == e.second || (other >= input_vertices && carrier[other] == e))
      return e;
    return std::make_pair(none, none);
  };
  auto face_color = [&](typename Mesh::Face_index f) {
    DM::Edge_class best = DM::Edge_class::LOCALLY_DELAUNAY;
    for(const auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      const auto e = on_input_edge(std::size_t(mesh.source(h)), std::size_t(mesh.target(h)));
      const auto it = input_nld.find(e);
      if(it != input_nld.end() && class_rank(it->second) > class_rank(best))
        best = it->second;
    }
    if(best == DM::Edge_class::LOCALLY_DELAUNAY)
      for(const auto v : vertices_around_face(halfedge(f, mesh), mesh))
        if(std::size_t(v) >= input_vertices)
          return new_vertex_face_color;
    return class_color(best);
  };
  auto vertex_color = [&](std::size_t v) { return v >= input_vertices ? new_vertex_color : plain_color; };
  write_colored(files, path, mesh, vertex_color, face_color,
                "delaunay_mesh refine: vertex colours: new vertices red; face colours: faces along the input's NLD "
                "edges (orange non-flippable, purple boundary, blue flippable), other faces at a new vertex light red");
}

template <class K>
int refine(const Refine_options& o)
{
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  Mesh mesh;
  const dm_tool::Read_report report = read_valid_mesh(o.input, mesh);
  std::map<std::pair<std::size_t, std::size_t>, DM::Edge_class> input_nld;
  std::shared_ptr<std::vector<dm_tool::Split_record> > record;
  const std::size_t input_vertices = num_vertices(mesh);
  if(!o.colored_ply.empty()) {
    input_nld = nld_edges(mesh);
    record = std::make_shared<std::vector<dm_tool::Split_record> >();
  }
  const DM::Voronoi_refinement_statistics s = refine_mesh(mesh, o, report, record);

  std::vector<dm_tool::Double_point> points;
  dm_tool::Triangles triangles;
  dm_tool::to_double_soup(mesh, report, points, triangles);
  // An independent check of what will be written (the doubles of the file, read back as a mesh):
  // with round_split_points the stored points are these doubles, so it can only fail on a bug.
  {
    CGAL::Surface_mesh<dm_tool::Double_point> written;
    CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(points, triangles, written);
    const std::size_t nld_written = DM::count_non_locally_delaunay_edges(written).total();
    if(nld_written != 0)
      throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": the double coordinates to be written leave " +
                                                     std::to_string(nld_written) +
                                                     " edge(s) not locally Delaunay; nothing written");
  }
  dm_tool::Output_files outputs; // OUT, FILE.ply and FILE.json: all or nothing
  dm_tool::write_triangle_soup(outputs, o.output, points, triangles);
  if(!o.colored_ply.empty())
    write_colored_refinement(outputs, o.colored_ply, mesh, input_vertices, input_nld, *record);

  if(!o.stats.empty())
    outputs.write(o.stats, [&](std::ofstream& os) {
      dm_tool::write_json(os, o.input, o.output, o.kernel, o.rule, o.order, report.file_vertices,
                          report.isolated.size(), points.size(), s,
                          o.construction == "edge-refinement" ? nullptr : &s, o.construction);
      return bool(os);
    });
  outputs.commit();

  std::cout << "refined " << o.input << ": " << report.file_vertices << " V -> " << points.size() << " V, "
            << plural(s.nld_before.total(), "NLD edge") << " (" << dm_tool::describe(s.nld_before) << "), "
            << plural(s.splits, "split") << " (" << s.boundary_splits << " on the boundary"
            << (s.removed_splits > 0 ? "; " + std::to_string(s.removed_splits) + " more made and removed again" : std::string())
            << "), "
            << plural(s.flips, "flip") << ", "
            << s.nld_after << " NLD left, " << seconds_string(s.seconds) << " -> " << o.output << "\n";
  if(s.splits > 0)
    std::cout << "  new vertices: at most " << deviation_string(s.largest_split_point_deviation) << " ("
              << deviation_string(100. * s.largest_relative_split_point_deviation)
              << " % of the shortest edge there) from the exact point of their input edge"
              << (o.kernel == "epeck" ? " (rounded to nearest: half an ulp per coordinate at most)"
                                      : " (constructed in double: 5 * 2^-53 * |coordinate| at most)")
              << (s.right_angle_splits > 0
                      ? "; " + std::to_string(s.right_angle_splits) + " of them" +
                            " moved off the edge to keep right angles (2^16 + 4 ulps of the edge's largest coordinate at most)"
                      : std::string())
              << "\n";
  if(o.coplanar_angle > 0.)
    std::cout << "  faces within " << o.coplanar_angle << " degrees of coplanar: flips moved the surface by at most "
              << deviation_string(s.largest_flip_deviation) << "; the output is within "
              << deviation_string(s.largest_surface_deviation) << " of the input\n";
  if(o.construction != "edge-refinement")
    std::cout << "  " << o.construction << ": " << plural(s.samples, "sample") << " of "
              << std::setprecision(3) << s.candidate_pool_size << std::setprecision(6) << " candidates, "
              << plural(s.repair_splits, "repair split") << ", "
              << "Voronoi cells outside their 1-ring: " << s.cells_outside << " ("
              << seconds_string(s.sampling_seconds) << " of sampling)\n";
  return dm_tool::EXIT_OK;
}

int run_refine(int argc, char** argv)
{
  const Arguments a(argc, argv, {"--kernel", "--rule", "--order", "--stats", "--max-splits", "--colored-ply",
                                 "--construction", "--coplanar-angle", "--right-angle-points", "--redundant-splits"});
  if(a.positional.size() != 2)
    throw usage_error("refine needs an input and an output file");
  Refine_options o;
  o.input = a.positional[0];
  o.output = a.positional[1];
  o.kernel = a.get("--kernel", o.kernel);
  o.rule = a.get("--rule", o.rule);
  o.order = a.get("--order", o.order);
  o.stats = a.get("--stats", "");
  o.colored_ply = a.get("--colored-ply", "");
  if(o.kernel != "epick" && o.kernel != "epeck")
    throw usage_error("--kernel must be epick or epeck, not '" + o.kernel + "'");
  if(!o.colored_ply.empty() && dm_tool::extension(o.colored_ply) != "ply")
    throw usage_error("--colored-ply needs a file ending in .ply, not '" + o.colored_ply + "'");
  if(o.rule != "geometry" && o.rule != "dyer" && o.rule != "adaptive" && o.rule != "midpoint")
    throw usage_error("--rule must be geometry, dyer, adaptive or midpoint, not '" + o.rule + "'");
  if(o.order.empty()) // the library's default order of the rule
    o.order = o.rule == "adaptive" ? "best" : "stack";
  if(o.order != "stack" && o.order != "queue" && o.order != "priority" && o.order != "best")
    throw usage_error("--order must be stack, queue, priority or best, not '" + o.order + "'");
  o.construction = a.get("--construction", o.construction);
  if(o.construction != "edge-refinement" && o.construction != "geodesic-voronoi" && o.construction != "naive-sampling")
    throw usage_error("--construction must be edge-refinement, geodesic-voronoi or naive-sampling, not '" +
                      o.construction + "'");
  if(o.construction != "edge-refinement" && (a.options.count("--rule") || a.options.count("--order")))
    throw usage_error("--rule and --order are options of --construction edge-refinement, not " + o.construction);
  if(a.options.count("--max-splits")) {
    const std::string n = a.get("--max-splits", "");
    char* end = nullptr;
    const unsigned long long value = std::strtoull(n.c_str(), &end, 10);
    if(n.empty() || n[0] == '-' || *end != '\0')
      throw usage_error("--max-splits needs a non-negative integer, not '" + n + "'");
    o.max_splits = std::size_t(value);
  }
  if(a.options.count("--coplanar-angle")) {
    const std::string d = a.get("--coplanar-angle", "");
    char* end = nullptr;
    const double value = std::strtod(d.c_str(), &end);
    if(d.empty() || *end != '\0' || !(value > 0. && value < 90.))
      throw usage_error("--coplanar-angle needs an angle in degrees in (0, 90), not '" + d + "'");
    if(o.construction != "edge-refinement")
      throw usage_error("--coplanar-angle is an option of --construction edge-refinement, not " + o.construction);
    o.coplanar_angle = value;
  }
  if(a.options.count("--right-angle-points")) {
    const std::string v = a.get("--right-angle-points", "");
    if(v != "on" && v != "off")
      throw usage_error("--right-angle-points must be on or off, not '" + v + "'");
    if(o.construction != "edge-refinement")
      throw usage_error("--right-angle-points is an option of --construction edge-refinement, not " + o.construction);
    o.right_angle_points = v == "on";
  }
  if(a.options.count("--redundant-splits")) {
    o.redundant_splits = a.get("--redundant-splits", "");
    if(o.redundant_splits != "remove" && o.redundant_splits != "keep")
      throw usage_error("--redundant-splits must be remove or keep, not '" + o.redundant_splits + "'");
    if(o.construction != "edge-refinement")
      throw usage_error("--redundant-splits is an option of --construction edge-refinement, not " + o.construction);
  }
  if(!dm_tool::is_writable_format(dm_tool::extension(o.output)))
    throw usage_error("cannot write '" + o.output + "': the output must end in .off, .ply or .obj");
  check_outputs({{"OUT", o.output}, {"--stats", o.stats}, {"--colored-ply", o.colored_ply}});
  if(o.kernel == "epeck")
    return refine<CGAL::Exact_predicates_exact_constructions_kernel>(o);
  return refine<CGAL::Exact_predicates_inexact_constructions_kernel>(o);
}

// --- simplify -----------------------------------------------------------------------------------

struct Simplify_options
{
  std::string input, output, stats, kernel = "epick";
  std::size_t target = 0;
  std::vector<std::size_t> levels; // decreasing, distinct
  double max_error = std::numeric_limits<double>::infinity();
  DM::Placement placement = DM::Placement::HALF_EDGE;
  bool collapse_route = false; // --route collapse-refine: simplify_to_delaunay_mesh()
};

// `<OUT stem>_<n>.<ext>`: the file of level n, next to OUT.
std::string level_path(const std::string& output, std::size_t n)
{
  const std::string ext = dm_tool::extension(output);
  return output.substr(0, output.size() - ext.size() - 1) + "_" + std::to_string(n) + "." +
         output.substr(output.size() - ext.size());
}

std::size_t parse_count(const std::string& option, const std::string& text)
{
  char* end = nullptr;
  errno = 0;
  const unsigned long long value = std::strtoull(text.c_str(), &end, 10);
  if(text.empty() || !std::isdigit(static_cast<unsigned char>(text[0])) || *end != '\0' || errno == ERANGE)
    throw usage_error(option + " needs a vertex count (a non-negative integer), not '" + text + "'");
  return std::size_t(value);
}

// The vertices of the mesh when the simplification starts, by name (their position in
// `vertices(mesh)`, which is the name `Removal` uses), and which of them are removed so far. The
// simplification never moves a point but may move it to another descriptor (a collapse keeps
// either end's descriptor), so a live vertex is found back by its point.
struct Named_vertices
{
  typedef std::array<std::uint64_t, 3> Key; // the bit patterns of the three coordinates
  std::vector<Key> key;
  std::vector<dm_tool::Double_point> point;
  std::vector<bool> removed;

  static Key key_of(const dm_tool::Double_point& p)
  {
    Key k;
    for(int i = 0; i < 3; ++i) {
      const double x = p[i];
      std::memcpy(&k[std::size_t(i)], &x, sizeof x);
    }
    return k;
  }

  template <class Point>
  static dm_tool::Double_point to_double(const Point& p)
  {
    return dm_tool::Double_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }

  template <class Mesh>
  explicit Named_vertices(const Mesh& mesh)
  {
    for(const auto v : vertices(mesh)) {
      point.push_back(to_double(mesh.point(v)));
      key.push_back(key_of(point.back()));
    }
    removed.assign(point.size(), false);
  }

  // The soup of the live part of `mesh` (which may hold removed elements): the vertices not
  // removed, in the order of their names (so input vertices keep their relative order in the
  // file, and refinement vertices follow), with their points bit for bit.
  template <class Mesh>
  void soup(const Mesh& mesh, std::vector<dm_tool::Double_point>& points, dm_tool::Triangles& triangles) const
  {
    std::map<Key, std::vector<std::size_t> > free; // live names of each point, in decreasing order
    points.clear();
    std::vector<std::size_t> slot(point.size(), 0);
    for(std::size_t n = point.size(); n-- > 0;)
      if(!removed[n])
        free[key[n]].push_back(n);
    for(std::size_t n = 0; n < point.size(); ++n)
      if(!removed[n]) {
        slot[n] = points.size();
        points.push_back(point[n]);
      }
    std::map<typename Mesh::Vertex_index, std::size_t> index;
    for(const auto v : vertices(mesh)) {
      auto it = free.find(key_of(to_double(mesh.point(v))));
      if(it == free.end() || it->second.empty())
        throw Tool_error(dm_tool::EXIT_PROCESSING, "internal error: a vertex left by the simplification is not an input vertex");
      index.emplace(v, slot[it->second.back()]);
      it->second.pop_back();
    }
    face_triangles(mesh, index, triangles);
  }

  // The faces of `mesh` as triples of the indices `index` gives their vertices.
  template <class Mesh, class Index>
  static void face_triangles(const Mesh& mesh, const Index& index, dm_tool::Triangles& triangles)
  {
    triangles.clear();
    for(const auto f : faces(mesh)) {
      std::array<std::size_t, 3> t;
      int i = 0;
      for(const auto v : vertices_around_face(halfedge(f, mesh), mesh))
        t[std::size_t(i++)] = index.at(v);
      triangles.push_back(t);
    }
  }
};

// Tracks the removals (for the progress line and `Named_vertices::removed`) and writes one file
// per level when the simplification reaches it, to a temporary file of `files` (renamed into place
// with OUT at the end). Visitors are copied: the state is shared.
struct Simplify_visitor : DM::Default_simplification_visitor
{
  struct State
  {
    Named_vertices* names;
    const std::string* output;
    dm_tool::Output_files* files;
    dm_tool::Removal_progress progress;
    std::size_t removals = 0;
    std::vector<std::pair<std::size_t, std::string> > written;
    State(Named_vertices* n, const std::string* o, dm_tool::Output_files* f, std::size_t to_remove)
        : names(n), output(o), files(f), progress(to_remove) {}
  };
  std::shared_ptr<State> state;

  void on_removal(const DM::Removal& r)
  {
    state->names->removed[r.removed] = true;
    if(r.moved) { // --placement optimal: the kept vertex has a new point, written as it is
      state->names->point[r.kept] = dm_tool::Double_point(r.point[0], r.point[1], r.point[2]);
      state->names->key[r.kept] = Named_vertices::key_of(state->names->point[r.kept]);
    }
    state->progress.removed(++state->removals);
  }

  template <class Mesh>
  void on_level(std::size_t n, const Mesh& mesh)
  {
    std::vector<dm_tool::Double_point> points;
    dm_tool::Triangles triangles;
    state->names->soup(mesh, points, triangles);
    const std::string path = level_path(*state->output, n);
    dm_tool::write_triangle_soup(*state->files, path, points, triangles);
    state->written.emplace_back(n, path);
  }
};

// --route collapse-refine: simplify_to_delaunay_mesh() on IN as it is (Delaunay or not); the
// output's vertices are new points, written as doubles in the order of the result.
template <class K>
int simplify_by_collapse(const Simplify_options& o)
{
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  Mesh mesh;
  const dm_tool::Read_report report = read_valid_mesh(o.input, mesh);
  const std::size_t V = mesh.number_of_vertices();
  if(o.target > V)
    throw usage_error("--vertices " + std::to_string(o.target) + " is more than the " + std::to_string(V) +
                      " vertices of " + o.input);
  DM::Simplification_statistics s;
  try {
    s = DM::simplify_to_delaunay_mesh(mesh, DMP::target_number_of_vertices(o.target).placement(o.placement));
  } catch(const DM::Invalid_input& e) {
    throw input_error(o.input, e, report);
  } catch(const std::exception& e) {
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": " + e.what());
  }
  std::vector<dm_tool::Double_point> points;
  dm_tool::Triangles triangles;
  std::map<typename Mesh::Vertex_index, std::size_t> index;
  for(const auto v : vertices(mesh)) {
    index.emplace(v, points.size());
    points.push_back(Named_vertices::to_double(mesh.point(v)));
  }
  Named_vertices::face_triangles(mesh, index, triangles);
  dm_tool::Output_files outputs; // OUT and FILE.json: all or nothing
  dm_tool::write_triangle_soup(outputs, o.output, points, triangles);
  if(!o.stats.empty())
    outputs.write(o.stats, [&](std::ofstream& os) {
      dm_tool::write_simplification_json(os, o.input, o.output, o.kernel, report.file_vertices, false, 0, o.target,
                                         o.max_error, {}, s,
                                         o.placement == DM::Placement::OPTIMAL ? "optimal" : "half-edge",
                                         "collapse-refine");
      return bool(os);
    });
  outputs.commit();
  std::cout << "simplified " << o.input << " (collapse, refine, Delaunay removals): " << s.input_vertices << " V -> "
            << s.output_vertices << " V, " << s.collapsed_vertices << " collapsed, "
            << plural(s.refinement_splits, "split") << " by the refinement, "
            << plural(s.type_I_removals, "type-I removal") << ", " << plural(s.type_II_removals, "type-II removal")
            << ", " << dm_tool::describe(s.stop) << ", " << seconds_string(s.seconds) << " -> " << o.output << "\n";
  if(s.stop != DM::Simplification_stop::TARGET_REACHED)
    std::cerr << "delaunay_mesh: stopped at " << s.output_vertices << " vertices: " << dm_tool::describe(s.stop)
              << "; target was " << o.target << "\n";
  return dm_tool::EXIT_OK;
}

template <class K>
int simplify(const Simplify_options& o)
{
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  Mesh mesh;
  const dm_tool::Read_report report = read_valid_mesh(o.input, mesh);

  // The simplification needs a Delaunay mesh: refine IN first if it is not one.
  const bool refined_first = !DM::is_delaunay_mesh(mesh);
  std::size_t splits = 0;
  if(refined_first) {
    Refine_options r;
    r.input = o.input;
    r.kernel = o.kernel;
    splits = refine_mesh(mesh, r, report).splits;
    std::cout << o.input << " is not a Delaunay mesh: refined first (" << plural(splits, "split") << ", "
              << report.file_index.size() << " V -> " << mesh.number_of_vertices() << " V)\n";
  }

  const std::size_t V = mesh.number_of_vertices();
  if(o.target > V)
    throw usage_error("--vertices " + std::to_string(o.target) + " is more than the " + std::to_string(V) +
                      " vertices of " + (refined_first ? "the refined " : "") + o.input);
  for(const std::size_t n : o.levels)
    if(n > V)
      throw usage_error("level " + std::to_string(n) + " of --levels is more than the " + std::to_string(V) +
                        " vertices of " + (refined_first ? "the refined " : "") + o.input);

  Named_vertices names(mesh);
  dm_tool::Output_files outputs; // the level files, OUT and FILE.json: all or nothing
  Simplify_visitor visitor;
  visitor.state = std::make_shared<Simplify_visitor::State>(&names, &o.output, &outputs, V - o.target);
  DM::Simplification_statistics s;
  try {
    s = DM::simplify_delaunay_mesh(
        mesh, DMP::target_number_of_vertices(o.target, DMP::maximum_error(o.max_error, DMP::levels(o.levels)))
                  .placement(o.placement)
                  .visitor(visitor));
  } catch(const Tool_error&) { // writing a level failed
    visitor.state->progress.finish();
    throw;
  } catch(const DM::Invalid_input& e) {
    visitor.state->progress.finish();
    throw input_error(o.input, e, report);
  } catch(const std::exception& e) {
    visitor.state->progress.finish();
    throw Tool_error(dm_tool::EXIT_PROCESSING, o.input + ": " + e.what());
  }
  visitor.state->progress.finish();

  std::vector<dm_tool::Double_point> points;
  dm_tool::Triangles triangles;
  names.soup(mesh, points, triangles);
  dm_tool::write_triangle_soup(outputs, o.output, points, triangles);
  const auto& written = visitor.state->written;
  if(!o.stats.empty())
    outputs.write(o.stats, [&](std::ofstream& os) {
      dm_tool::write_simplification_json(os, o.input, o.output, o.kernel, report.file_vertices, refined_first,
                                         splits, o.target, o.max_error, written, s,
                                         o.placement == DM::Placement::OPTIMAL ? "optimal" : "half-edge");
      return bool(os);
    });
  outputs.commit();

  std::ostringstream error;
  error << std::setprecision(3) << s.final_error;
  std::cout << "simplified " << o.input << ": " << s.input_vertices << " V -> " << s.output_vertices << " V, "
            << plural(s.type_I_removals, "type-I removal")
            << (o.placement == DM::Placement::OPTIMAL ? " (" + std::to_string(s.relocations) + " moved)" : std::string())
            << ", " << plural(s.type_II_removals, "type-II removal")
            << ", final error " << error.str() << ", " << dm_tool::describe(s.stop) << ", "
            << seconds_string(s.seconds) << " -> " << o.output;
  if(!written.empty())
    std::cout << " (+ " << plural(written.size(), "level file") << ")";
  std::cout << "\n";
  if(s.stop != DM::Simplification_stop::TARGET_REACHED) {
    std::cerr << "delaunay_mesh: stopped at " << s.output_vertices << " vertices: " << dm_tool::describe(s.stop)
              << (s.stop == DM::Simplification_stop::ERROR_BOUND ? " (--max-error)" : "") << "; target was "
              << o.target;
    std::string missing;
    for(const std::size_t n : o.levels)
      if(n < s.output_vertices)
        missing += (missing.empty() ? "" : ", ") + std::to_string(n);
    if(!missing.empty())
      std::cerr << "; levels not written: " << missing;
    std::cerr << "\n";
  }
  return dm_tool::EXIT_OK;
}

int run_simplify(int argc, char** argv)
{
  const Arguments a(argc, argv, {"--vertices", "--levels", "--max-error", "--kernel", "--stats", "--placement", "--route"});
  if(a.positional.size() != 2)
    throw usage_error("simplify needs an input and an output file");
  Simplify_options o;
  o.input = a.positional[0];
  o.output = a.positional[1];
  o.kernel = a.get("--kernel", o.kernel);
  o.stats = a.get("--stats", "");
  if(o.kernel != "epick" && o.kernel != "epeck")
    throw usage_error("--kernel must be epick or epeck, not '" + o.kernel + "'");
  const std::string route = a.get("--route", "removals");
  if(route == "collapse-refine")
    o.collapse_route = true;
  else if(route != "removals")
    throw usage_error("--route must be removals or collapse-refine, not '" + route + "'");
  const std::string placement = a.get("--placement", o.collapse_route ? "optimal" : "half-edge");
  if(o.collapse_route && (a.options.count("--levels") || a.options.count("--max-error")))
    throw usage_error("--route collapse-refine takes no --levels and no --max-error (the removals route has both)");
  if(placement == "optimal")
    o.placement = DM::Placement::OPTIMAL;
  else if(placement != "half-edge")
    throw usage_error("--placement must be half-edge or optimal, not '" + placement + "'");
  if(!a.options.count("--vertices"))
    throw usage_error("simplify needs --vertices N, the number of vertices to keep");
  o.target = parse_count("--vertices", a.get("--vertices", ""));
  if(o.target < 4)
    throw usage_error("--vertices " + std::to_string(o.target) + ": a Delaunay mesh keeps at least 4 vertices");
  if(a.options.count("--levels")) {
    const std::string list = a.get("--levels", "");
    std::size_t start = 0;
    while(true) {
      const std::size_t comma = list.find(',', start);
      const std::size_t n = parse_count("--levels", list.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
      if(n < o.target)
        throw usage_error("level " + std::to_string(n) + " of --levels is below --vertices " + std::to_string(o.target) +
                          " (the simplification stops there)");
      o.levels.push_back(n);
      if(comma == std::string::npos)
        break;
      start = comma + 1;
    }
    std::sort(o.levels.begin(), o.levels.end(), std::greater<std::size_t>());
    o.levels.erase(std::unique(o.levels.begin(), o.levels.end()), o.levels.end());
  }
  if(a.options.count("--max-error")) {
    const std::string e = a.get("--max-error", "");
    char* end = nullptr;
    o.max_error = std::strtod(e.c_str(), &end);
    if(e.empty() || *end != '\0' || !(o.max_error >= 0.))
      throw usage_error("--max-error needs a non-negative number, not '" + e + "'");
  }
  if(!dm_tool::is_writable_format(dm_tool::extension(o.output)))
    throw usage_error("cannot write '" + o.output + "': the output must end in .off, .ply or .obj");
  std::vector<std::pair<std::string, std::string> > outputs = {{"OUT", o.output}, {"--stats", o.stats}};
  for(const std::size_t n : o.levels)
    outputs.emplace_back("the file of level " + std::to_string(n), level_path(o.output, n));
  check_outputs(outputs);
  if(o.collapse_route)
    return o.kernel == "epeck" ? simplify_by_collapse<CGAL::Exact_predicates_exact_constructions_kernel>(o)
                               : simplify_by_collapse<CGAL::Exact_predicates_inexact_constructions_kernel>(o);
  if(o.kernel == "epeck")
    return simplify<CGAL::Exact_predicates_exact_constructions_kernel>(o);
  return simplify<CGAL::Exact_predicates_inexact_constructions_kernel>(o);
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
  const Arguments a(argc, argv, {"--colored-ply"});
  if(a.positional.size() != 1)
    throw usage_error("check needs exactly one input file");
  const std::string input = a.positional[0];
  const std::string colored = a.get("--colored-ply", "");
  if(!colored.empty() && dm_tool::extension(colored) != "ply")
    throw usage_error("--colored-ply needs a file ending in .ply, not '" + colored + "'");
  check_outputs({{"--colored-ply", colored}});
  CGAL::Surface_mesh<dm_tool::Double_point> mesh;
  read_valid_mesh(input, mesh);
  const DM::NLD_edge_counts c = DM::count_non_locally_delaunay_edges(mesh);
  if(!colored.empty()) {
    typedef CGAL::Surface_mesh<dm_tool::Double_point> Mesh;
    auto face_color = [&](Mesh::Face_index f) {
      DM::Edge_class best = DM::Edge_class::LOCALLY_DELAUNAY;
      for(const auto h : halfedges_around_face(halfedge(f, mesh), mesh)) {
        const DM::Edge_class k = DM::classify_edge(edge(h, mesh), mesh);
        if(class_rank(k) > class_rank(best))
          best = k;
      }
      return class_color(best);
    };
    dm_tool::Output_files outputs;
    write_colored(outputs, colored, mesh, [](std::size_t) { return plain_color; }, face_color,
                  "delaunay_mesh check: face colours: faces at NLD edges (orange non-flippable, purple boundary, "
                  "blue flippable)");
    outputs.commit();
  }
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
    if(command == "simplify")
      return run_simplify(argc, argv);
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
