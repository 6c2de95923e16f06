// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Mesh statistics, the progress line and the JSON report of the `delaunay_mesh` tool.

#ifndef DELAUNAY_MESH_TOOLS_MESH_REPORT_H
#define DELAUNAY_MESH_TOOLS_MESH_REPORT_H

#include <CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/connected_components.h>

#include <boost/property_map/property_map.hpp>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iterator>
#include <limits>
#include <memory>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace dm_tool {

/// Combinatorial and geometric summary of a mesh (angles in degrees, computed in double).
struct Mesh_summary
{
  std::size_t vertices = 0, edges = 0, faces = 0;
  std::size_t isolated_vertices = 0, boundary_cycles = 0, components = 0;
  double min_angle = 180., max_angle = 0.;
  double min_edge_length = std::numeric_limits<double>::infinity(), max_edge_length = 0.;
};

/// Boundary cycles and components by `PMP::extract_boundary_cycles()` and
/// `PMP::connected_components()`.
template <class Mesh>
Mesh_summary summarize(const Mesh& mesh)
{
  typedef typename Mesh::Halfedge_index Halfedge;
  typedef typename Mesh::Face_index Face;
  Mesh_summary s;
  s.vertices = num_vertices(mesh);
  s.edges = num_edges(mesh);
  s.faces = num_faces(mesh);
  for(const auto v : vertices(mesh))
    if(mesh.is_isolated(v))
      ++s.isolated_vertices;

  std::vector<Halfedge> cycles;
  CGAL::Polygon_mesh_processing::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  s.boundary_cycles = cycles.size();
  std::vector<std::size_t> component(num_faces(mesh));
  s.components = CGAL::Polygon_mesh_processing::connected_components(
      mesh, boost::make_iterator_property_map(component.begin(), get(CGAL::face_index, mesh)));

  const double degrees = 180. / std::acos(-1.);
  for(const Face f : faces(mesh)) {
    for(const Halfedge h : halfedges_around_face(halfedge(f, mesh), mesh)) {
      // angle at target(h) between the edges to source(h) and to target(next(h))
      const auto& p = mesh.point(target(h, mesh));
      const auto& a = mesh.point(source(h, mesh));
      const auto& b = mesh.point(target(next(h, mesh), mesh));
      double u[3], w[3], uu = 0., ww = 0., uw = 0.;
      for(int i = 0; i < 3; ++i) {
        u[i] = CGAL::to_double(a[i]) - CGAL::to_double(p[i]);
        w[i] = CGAL::to_double(b[i]) - CGAL::to_double(p[i]);
        uu += u[i] * u[i];
        ww += w[i] * w[i];
        uw += u[i] * w[i];
      }
      const double c = std::max(-1., std::min(1., uw / std::sqrt(uu * ww)));
      const double angle = std::acos(c) * degrees;
      s.min_angle = std::min(s.min_angle, angle);
      s.max_angle = std::max(s.max_angle, angle);
    }
  }
  for(const auto e : edges(mesh)) {
    const auto& a = mesh.point(source(halfedge(e, mesh), mesh));
    const auto& b = mesh.point(target(halfedge(e, mesh), mesh));
    double l2 = 0.;
    for(int i = 0; i < 3; ++i) {
      const double d = CGAL::to_double(b[i]) - CGAL::to_double(a[i]);
      l2 += d * d;
    }
    s.min_edge_length = std::min(s.min_edge_length, std::sqrt(l2));
    s.max_edge_length = std::max(s.max_edge_length, std::sqrt(l2));
  }
  return s;
}

/// "16 non-flippable, 3 flippable, 0 boundary"
inline std::string describe(const CGAL::Delaunay_mesh::NLD_edge_counts& c)
{
  return std::to_string(c.non_flippable) + " non-flippable, " + std::to_string(c.flippable) +
         " flippable, " + std::to_string(c.boundary) + " boundary";
}

/// A one-line progress bar on stderr, shown only when stderr is a terminal and the run has
/// lasted half a second; refreshed at most ten times a second, erased at the end.
class Progress_line
{
public:
  Progress_line() : enabled_(::isatty(2) == 1), start_(Clock::now()), last_(start_) {}

  void update(std::size_t splits, std::size_t pending)
  {
    if(!enabled_)
      return;
    // The work list has no known final size: the bar shows how much of its largest size is done.
    peak_ = (std::max)(peak_, pending);
    const Clock::time_point now = Clock::now();
    if(now - start_ < std::chrono::milliseconds(500) || now - last_ < std::chrono::milliseconds(100))
      return;
    last_ = now;
    shown_ = true;
    const int width = 20;
    const int done = peak_ == 0 ? width : int(width * (1. - double(pending) / double(peak_)));
    const std::string bar = std::string(std::size_t(done), '#') + std::string(std::size_t(width - done), '.');
    std::fprintf(stderr, "\r  refining (run %d) [%s] %zu splits, %zu edges pending, %.1f s   ", run_, bar.c_str(),
                 splits, pending, std::chrono::duration<double>(now - start_).count());
    std::fflush(stderr);
  }

  /// a new run of the refinement starts on the input (the last resort of the adaptive rule)
  void restart()
  {
    peak_ = 0;
    ++run_;
  }

  void finish()
  {
    if(shown_)
      std::fprintf(stderr, "\r%90s\r", "");
    shown_ = false;
  }

private:
  typedef std::chrono::steady_clock Clock;
  bool enabled_;
  bool shown_ = false;
  std::size_t peak_ = 0;
  int run_ = 1;
  Clock::time_point start_, last_;
};

/// A vertex inserted by the refinement and the input edge it lies on, as vertex indices.
struct Split_record
{
  std::size_t vertex, source, target;
};

/// The refinement visitor of the tool: forwards progress to a shared `Progress_line` (visitors are
/// copied, so the state lives behind a pointer) and, if `splits` is set, records every inserted
/// vertex with its input edge (for `--colored-ply`; the descriptors must convert to indices, as
/// those of `Surface_mesh` do). It has `on_restart()`, so the library may undo a run and start
/// another (the last resort of the adaptive rule): the records of the undone run are dropped.
struct Progress_visitor : CGAL::Delaunay_mesh::Default_refinement_visitor
{
  std::shared_ptr<Progress_line> line = std::make_shared<Progress_line>();
  std::shared_ptr<std::vector<Split_record> > splits;
  void on_progress(std::size_t done, std::size_t pending) { line->update(done, pending); }
  void on_restart()
  {
    line->restart();
    if(splits)
      splits->clear();
  }
  template <class VertexDescriptor>
  void on_split(VertexDescriptor v, const CGAL::Delaunay_mesh::Split_vertex_origin<VertexDescriptor>& origin)
  {
    if(splits)
      splits->push_back({std::size_t(v), std::size_t(origin.source), std::size_t(origin.target)});
  }
  // Declared so that the redundant split vertices are removed (parameters::remove_redundant_splits());
  // the record of a removed vertex is never read: the mesh keeps it as a removed element, and the
  // writers only visit live vertices.
  template <class VertexDescriptor>
  void on_removal(VertexDescriptor)
  {}
};

/// "removed k of m" on stderr every 1000 removals of a simplification, only when stderr is a
/// terminal; erased at the end.
class Removal_progress
{
public:
  explicit Removal_progress(std::size_t to_remove) : enabled_(::isatty(2) == 1), total_(to_remove) {}

  void removed(std::size_t k)
  {
    if(!enabled_ || k % 1000 != 0)
      return;
    shown_ = true;
    std::fprintf(stderr, "\r  simplifying: removed %zu of %zu vertices   ", k, total_);
    std::fflush(stderr);
  }

  void finish()
  {
    if(shown_)
      std::fprintf(stderr, "\r%70s\r", "");
    shown_ = false;
  }

private:
  bool enabled_;
  bool shown_ = false;
  std::size_t total_;
};

/// The words of a stop reason: "target reached", "error bound reached", "no removable vertex left".
inline std::string describe(CGAL::Delaunay_mesh::Simplification_stop stop)
{
  switch(stop) {
  case CGAL::Delaunay_mesh::Simplification_stop::TARGET_REACHED:
    return "target reached";
  case CGAL::Delaunay_mesh::Simplification_stop::ERROR_BOUND:
    return "error bound reached";
  case CGAL::Delaunay_mesh::Simplification_stop::NO_REMOVABLE_VERTEX:
    return "no removable vertex left";
  }
  return "unknown";
}

/// Writes the statistics of one `refine` run as a JSON object: the fields of
/// `Refinement_statistics` (on the mesh without isolated vertices), plus the vertex counts of the
/// input and output files.
inline void write_json(std::ostream& os, const std::string& input, const std::string& output,
                       const std::string& kernel, const std::string& rule, const std::string& order,
                       std::size_t file_vertices, std::size_t isolated_vertices, std::size_t output_vertices,
                       const CGAL::Delaunay_mesh::Refinement_statistics& s,
                       const CGAL::Delaunay_mesh::Voronoi_refinement_statistics* voronoi = nullptr,
                       const std::string& construction = "edge-refinement")
{
  const auto& b = s.nld_before;
  nlohmann::ordered_json j;
  j["input"] = input;
  j["output"] = output;
  j["kernel"] = kernel;
  j["split_rule"] = rule;
  j["processing_order"] = order;
  j["construction"] = construction;
  if(voronoi) {
    j["samples"] = voronoi->samples;
    j["repair_splits"] = voronoi->repair_splits;
    j["candidate_pool_size"] = voronoi->candidate_pool_size;
    j["cells_examined"] = voronoi->cells_examined;
    j["cells_outside"] = voronoi->cells_outside;
    j["sampling_seconds"] = voronoi->sampling_seconds;
  }
  j["file_vertices"] = file_vertices;
  j["isolated_vertices"] = isolated_vertices;
  j["input_vertices"] = s.input_vertices;
  j["input_edges"] = s.input_edges;
  j["nld_before"] = {{"flippable", b.flippable}, {"non_flippable", b.non_flippable}, {"boundary", b.boundary},
                     {"total", b.total()}};
  j["flips"] = s.flips;
  j["splits"] = s.splits;
  j["boundary_splits"] = s.boundary_splits;
  j["removed_splits"] = s.removed_splits;
  j["candidate_misses"] = s.candidate_misses;
  j["right_angle_splits"] = s.right_angle_splits;
  j["nld_after"] = s.nld_after;
  j["largest_split_point_deviation"] = s.largest_split_point_deviation;
  j["largest_relative_split_point_deviation"] = s.largest_relative_split_point_deviation;
  j["largest_flip_deviation"] = s.largest_flip_deviation;
  j["largest_surface_deviation"] = s.largest_surface_deviation;
  j["output_vertices"] = output_vertices;
  j["seconds"] = s.seconds;
  os << j.dump(2) << "\n";
}

/// Writes the statistics of one `simplify` run as a JSON object: the fields of
/// `Simplification_statistics`, plus the refinement done first (0 splits if IN was a Delaunay
/// mesh) and the level files written. An unbounded `maximum_error` is written as null.
inline void write_simplification_json(std::ostream& os, const std::string& input, const std::string& output,
                                      const std::string& kernel, std::size_t file_vertices, bool refined_first,
                                      std::size_t refinement_splits, std::size_t target, double maximum_error,
                                      const std::vector<std::pair<std::size_t, std::string> >& levels,
                                      const CGAL::Delaunay_mesh::Simplification_statistics& s,
                                      const std::string& placement = "half-edge",
                                      const std::string& route = "removals")
{
  nlohmann::ordered_json j;
  j["input"] = input;
  j["output"] = output;
  j["kernel"] = kernel;
  j["route"] = route;
  j["placement"] = placement;
  j["file_vertices"] = file_vertices;
  j["refined_first"] = refined_first;
  j["refinement_splits"] = refinement_splits;
  j["target_vertices"] = target;
  j["maximum_error"] = std::isfinite(maximum_error) ? nlohmann::ordered_json(maximum_error) : nlohmann::ordered_json();
  j["levels"] = nlohmann::ordered_json::array();
  for(const auto& level : levels)
    j["levels"].push_back({{"vertices", level.first}, {"file", level.second}});
  j["input_vertices"] = s.input_vertices;
  j["output_vertices"] = s.output_vertices;
  j["type_I_removals"] = s.type_I_removals;
  j["type_II_removals"] = s.type_II_removals;
  j["relocations"] = s.relocations;
  j["collapsed_vertices"] = s.collapsed_vertices;
  j["collapse_refinement_splits"] = s.refinement_splits;
  j["final_error"] = s.final_error;
  j["stop"] = describe(s.stop);
  j["seconds"] = s.seconds;
  os << j.dump(2) << "\n";
}

} // namespace dm_tool

#endif // DELAUNAY_MESH_TOOLS_MESH_REPORT_H
