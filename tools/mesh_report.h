// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Mesh statistics, the progress line and the JSON report of the `delaunay_mesh` tool.

#ifndef DELAUNAY_MESH_TOOLS_MESH_REPORT_H
#define DELAUNAY_MESH_TOOLS_MESH_REPORT_H

#include <CGAL/Delaunay_mesh/refine_by_geodesic_voronoi.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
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

  // Boundary cycles: walk each border loop once.
  std::vector<bool> seen(mesh.number_of_halfedges(), false);
  for(const Halfedge h : halfedges(mesh)) {
    if(!is_border(h, mesh) || seen[std::size_t(h)])
      continue;
    ++s.boundary_cycles;
    for(Halfedge g = h; !seen[std::size_t(g)]; g = next(g, mesh))
      seen[std::size_t(g)] = true;
  }

  // Connected components of faces, by a depth-first walk across edges.
  std::vector<bool> reached(mesh.number_of_faces(), false);
  std::vector<Face> stack;
  for(const Face f : faces(mesh)) {
    if(reached[std::size_t(f)])
      continue;
    ++s.components;
    reached[std::size_t(f)] = true;
    stack.push_back(f);
    while(!stack.empty()) {
      const Face g = stack.back();
      stack.pop_back();
      for(const Halfedge h : halfedges_around_face(halfedge(g, mesh), mesh)) {
        const Face n = face(opposite(h, mesh), mesh);
        if(n != Mesh::null_face() && !reached[std::size_t(n)]) {
          reached[std::size_t(n)] = true;
          stack.push_back(n);
        }
      }
    }
  }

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
    std::fprintf(stderr, "\r  refining [%s] %zu splits, %zu edges pending, %.1f s   ", bar.c_str(), splits,
                 pending, std::chrono::duration<double>(now - start_).count());
    std::fflush(stderr);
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
/// those of `Surface_mesh` do).
struct Progress_visitor : CGAL::Delaunay_mesh::Default_refinement_visitor
{
  std::shared_ptr<Progress_line> line = std::make_shared<Progress_line>();
  std::shared_ptr<std::vector<Split_record> > splits;
  void on_progress(std::size_t done, std::size_t pending) { line->update(done, pending); }
  template <class VertexDescriptor>
  void on_split(VertexDescriptor v, const CGAL::Delaunay_mesh::Split_vertex_origin<VertexDescriptor>& origin)
  {
    if(splits)
      splits->push_back({std::size_t(v), std::size_t(origin.source), std::size_t(origin.target)});
  }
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

inline std::string json_string(const std::string& s)
{
  std::string out = "\"";
  for(const char c : s) {
    if(c == '"' || c == '\\')
      out += std::string("\\") + c;
    else if(static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      out += buffer;
    } else
      out += c;
  }
  return out + "\"";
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
  os << "{\n"
     << "  \"input\": " << json_string(input) << ",\n"
     << "  \"output\": " << json_string(output) << ",\n"
     << "  \"kernel\": " << json_string(kernel) << ",\n"
     << "  \"split_rule\": " << json_string(rule) << ",\n"
     << "  \"processing_order\": " << json_string(order) << ",\n"
     << "  \"construction\": " << json_string(construction) << ",\n";
  if(voronoi)
    os << "  \"samples\": " << voronoi->samples << ",\n"
       << "  \"repair_splits\": " << voronoi->repair_splits << ",\n"
       << "  \"candidate_pool_size\": " << voronoi->candidate_pool_size << ",\n"
       << "  \"cells_examined\": " << voronoi->cells_examined << ",\n"
       << "  \"cells_outside\": " << voronoi->cells_outside << ",\n"
       << "  \"sampling_seconds\": " << voronoi->sampling_seconds << ",\n";
  os << "  \"file_vertices\": " << file_vertices << ",\n"
     << "  \"isolated_vertices\": " << isolated_vertices << ",\n"
     << "  \"input_vertices\": " << s.input_vertices << ",\n"
     << "  \"input_edges\": " << s.input_edges << ",\n"
     << "  \"nld_before\": {\"flippable\": " << b.flippable << ", \"non_flippable\": " << b.non_flippable
     << ", \"boundary\": " << b.boundary << ", \"total\": " << b.total() << "},\n"
     << "  \"flips\": " << s.flips << ",\n"
     << "  \"splits\": " << s.splits << ",\n"
     << "  \"boundary_splits\": " << s.boundary_splits << ",\n"
     << "  \"candidate_misses\": " << s.candidate_misses << ",\n"
     << "  \"nld_after\": " << s.nld_after << ",\n"
     << "  \"largest_split_point_deviation\": " << s.largest_split_point_deviation << ",\n"
     << "  \"largest_relative_split_point_deviation\": " << s.largest_relative_split_point_deviation << ",\n"
     << "  \"output_vertices\": " << output_vertices << ",\n"
     << "  \"seconds\": " << s.seconds << "\n"
     << "}\n";
}

/// Writes the statistics of one `simplify` run as a JSON object: the fields of
/// `Simplification_statistics`, plus the refinement done first (0 splits if IN was a Delaunay
/// mesh) and the level files written.
inline void write_simplification_json(std::ostream& os, const std::string& input, const std::string& output,
                                      const std::string& kernel, std::size_t file_vertices, bool refined_first,
                                      std::size_t refinement_splits, std::size_t target, double maximum_error,
                                      const std::vector<std::pair<std::size_t, std::string> >& levels,
                                      const CGAL::Delaunay_mesh::Simplification_statistics& s)
{
  os << "{\n"
     << "  \"input\": " << json_string(input) << ",\n"
     << "  \"output\": " << json_string(output) << ",\n"
     << "  \"kernel\": " << json_string(kernel) << ",\n"
     << "  \"file_vertices\": " << file_vertices << ",\n"
     << "  \"refined_first\": " << (refined_first ? "true" : "false") << ",\n"
     << "  \"refinement_splits\": " << refinement_splits << ",\n"
     << "  \"target_vertices\": " << target << ",\n"
     << "  \"maximum_error\": ";
  if(std::isfinite(maximum_error))
    os << maximum_error;
  else
    os << "null";
  os << ",\n  \"levels\": [";
  for(std::size_t i = 0; i < levels.size(); ++i)
    os << (i ? ", " : "") << "{\"vertices\": " << levels[i].first << ", \"file\": " << json_string(levels[i].second) << "}";
  os << "],\n"
     << "  \"input_vertices\": " << s.input_vertices << ",\n"
     << "  \"output_vertices\": " << s.output_vertices << ",\n"
     << "  \"type_I_removals\": " << s.type_I_removals << ",\n"
     << "  \"type_II_removals\": " << s.type_II_removals << ",\n"
     << "  \"final_error\": " << s.final_error << ",\n"
     << "  \"stop\": " << json_string(describe(s.stop)) << ",\n"
     << "  \"seconds\": " << s.seconds << "\n"
     << "}\n";
}

} // namespace dm_tool

#endif // DELAUNAY_MESH_TOOLS_MESH_REPORT_H
