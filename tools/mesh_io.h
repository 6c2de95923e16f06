// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading and writing of triangle meshes for the `delaunay_mesh` tool.
//
// Reading goes through a polygon soup so that nothing is repaired behind the user's back: polygon
// faces, out-of-range or repeated indices, non-manifold edges and vertices are reported, not
// triangulated or duplicated away. Writing goes to a temporary file renamed over the output only
// once everything is written, with 17 significant digits (text formats) or raw doubles (PLY).

#ifndef DELAUNAY_MESH_TOOLS_MESH_IO_H
#define DELAUNAY_MESH_TOOLS_MESH_IO_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/IO/STL.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <unistd.h>

namespace dm_tool {

/// Exit codes of the tool (documented in `delaunay_mesh --help` and the README).
enum Exit_code
{
  EXIT_OK = 0,
  EXIT_USAGE = 1,         // bad command line
  EXIT_INPUT = 2,         // input unreadable or not a valid manifold triangle mesh
  EXIT_PROCESSING = 3,    // refinement failed (e.g. --max-splits reached)
  EXIT_OUTPUT = 4,        // output could not be written
  EXIT_NOT_DELAUNAY = 5   // `check`: the mesh is valid but not a Delaunay mesh
};

/// An error that ends the tool with `code` after printing `what()`.
struct Tool_error : std::runtime_error
{
  Tool_error(int exit_code, const std::string& message) : std::runtime_error(message), code(exit_code) {}
  int code;
};

typedef CGAL::Exact_predicates_inexact_constructions_kernel Double_kernel;
typedef Double_kernel::Point_3 Double_point;
typedef std::vector<std::array<std::size_t, 3> > Triangles;

/// The lower-case extension of `path` without the dot ("" if none).
inline std::string extension(const std::string& path)
{
  const std::size_t slash = path.find_last_of('/');
  const std::size_t dot = path.find_last_of('.');
  if(dot == std::string::npos || (slash != std::string::npos && dot < slash))
    return std::string();
  std::string ext = path.substr(dot + 1);
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

inline bool is_readable_format(const std::string& ext)
{
  return ext == "off" || ext == "ply" || ext == "obj" || ext == "stl";
}

inline bool is_writable_format(const std::string& ext) { return ext == "off" || ext == "ply" || ext == "obj"; }

namespace internal {

// CGAL's text readers fail silently on "nan" or "inf": find the first such token to say why.
inline std::string find_non_finite_token(const std::string& path)
{
  std::ifstream in(path);
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number) {
    std::string token;
    for(std::size_t i = 0; i <= line.size(); ++i) {
      if(i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) {
        token += char(std::tolower(static_cast<unsigned char>(line[i])));
        continue;
      }
      const std::size_t start = (!token.empty() && (token[0] == '-' || token[0] == '+')) ? 1 : 0;
      const std::string word = token.substr(start);
      if(word == "nan" || word.compare(0, 4, "nan(") == 0 || word == "inf" || word == "infinity")
        return "line " + std::to_string(number) + ": '" + token + "'";
      token.clear();
    }
  }
  return std::string();
}

inline void read_soup(const std::string& path, std::vector<Double_point>& points,
                      std::vector<std::vector<std::size_t> >& polygons)
{
  const std::string ext = extension(path);
  if(!is_readable_format(ext))
    throw Tool_error(EXIT_INPUT, path + ": unsupported format '" + ext + "' (use .off, .ply, .obj or .stl)");
  {
    std::ifstream probe(path, std::ios::binary);
    if(!probe)
      throw Tool_error(EXIT_INPUT, path + ": cannot open: " + std::strerror(errno));
  }
  bool ok = false;
  if(ext == "off")
    ok = CGAL::IO::read_OFF(path, points, polygons);
  else if(ext == "obj")
    ok = CGAL::IO::read_OBJ(path, points, polygons);
  else if(ext == "ply")
    ok = CGAL::IO::read_PLY(path, points, polygons);
  else
    ok = CGAL::IO::read_STL(path, points, polygons);
  if(!ok) {
    const std::string bad = (ext == "off" || ext == "obj") ? find_non_finite_token(path) : std::string();
    if(!bad.empty())
      throw Tool_error(EXIT_INPUT, path + ": non-finite coordinate (NaN or infinity) at " + bad);
    throw Tool_error(EXIT_INPUT, path + ": cannot parse the file as " + ext +
                                     " (malformed header, face or vertex index out of range?)");
  }
  if(polygons.empty())
    throw Tool_error(EXIT_INPUT, path + ": the file has no face");
}

// Counts the reasons why CGAL's soup orientation would have to duplicate vertices.
struct Manifoldness_visitor : CGAL::Polygon_mesh_processing::Default_orientation_visitor
{
  std::size_t* reversed;
  std::set<std::pair<std::size_t, std::size_t> >* non_manifold_edges;
  std::vector<std::size_t>* non_manifold_vertices;

  void non_manifold_edge(std::size_t a, std::size_t b, std::size_t) // once per face at the edge
  {
    non_manifold_edges->emplace((std::min)(a, b), (std::max)(a, b));
  }
  void non_manifold_vertex(std::size_t v, std::size_t) { non_manifold_vertices->push_back(v); }
  void polygon_orientation_reversed(std::size_t) { ++*reversed; }
};

} // namespace internal

/// What reading a file found besides the mesh itself.
struct Read_report
{
  std::size_t file_vertices = 0;   ///< vertices in the file
  std::size_t reversed_faces = 0;  ///< faces reoriented to orient the surface consistently
  /// vertices that no face uses, as (index in the file, point): kept out of the mesh (they are not
  /// part of the surface) and put back at their place on output
  std::vector<std::pair<std::size_t, Double_point> > isolated;
  std::vector<std::size_t> file_index; ///< index in the file of the i-th vertex of the mesh
};

/// Reads the triangle mesh of `path` (OFF, PLY, OBJ or STL, by extension) into `mesh`, a
/// `Surface_mesh` of any kernel: the vertices used by faces, in the order of the file, and face `j`
/// of the file as face `j`. Throws `Tool_error(EXIT_INPUT)` on anything that is not a manifold
/// triangle mesh with finite coordinates; vertex and face numbers in messages are the file's.
template <class Mesh>
Read_report read_triangle_mesh(const std::string& path, Mesh& mesh)
{
  typedef typename boost::property_traits<
      typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;

  std::vector<Double_point> points;
  std::vector<std::vector<std::size_t> > polygons;
  internal::read_soup(path, points, polygons);
  Read_report report;
  report.file_vertices = points.size();

  Triangles triangles;
  triangles.reserve(polygons.size());
  std::size_t non_triangles = 0, first_non_triangle = 0;
  for(std::size_t f = 0; f < polygons.size(); ++f) {
    const std::vector<std::size_t>& p = polygons[f];
    if(p.size() != 3) {
      if(non_triangles++ == 0)
        first_non_triangle = f;
      continue;
    }
    for(const std::size_t v : p)
      if(v >= points.size())
        throw Tool_error(EXIT_INPUT, path + ": face #" + std::to_string(f) + " refers to vertex #" +
                                         std::to_string(v) + " of " + std::to_string(points.size()));
    if(p[0] == p[1] || p[1] == p[2] || p[2] == p[0])
      throw Tool_error(EXIT_INPUT, path + ": zero-area face #" + std::to_string(f) + " (a vertex is repeated)");
    triangles.push_back({{p[0], p[1], p[2]}});
  }
  if(non_triangles > 0)
    throw Tool_error(EXIT_INPUT, path + ": not a triangle mesh: " + std::to_string(non_triangles) +
                                     " face(s) are polygons (face #" + std::to_string(first_non_triangle) +
                                     " has " + std::to_string(polygons[first_non_triangle].size()) +
                                     " vertices); triangulate the mesh first");
  for(std::size_t v = 0; v < points.size(); ++v)
    if(!std::isfinite(points[v].x()) || !std::isfinite(points[v].y()) || !std::isfinite(points[v].z()))
      throw Tool_error(EXIT_INPUT, path + ": non-finite coordinate (NaN or infinity) at vertex #" + std::to_string(v));

  if(!CGAL::Polygon_mesh_processing::is_polygon_soup_a_polygon_mesh(triangles)) {
    // Orient a copy: if CGAL must duplicate vertices to do it, the input is not a manifold mesh.
    std::vector<Double_point> oriented_points = points;
    Triangles oriented = triangles;
    std::set<std::pair<std::size_t, std::size_t> > bad_edges;
    std::vector<std::size_t> bad_vertices;
    internal::Manifoldness_visitor visitor;
    visitor.reversed = &report.reversed_faces;
    visitor.non_manifold_edges = &bad_edges;
    visitor.non_manifold_vertices = &bad_vertices;
    const bool manifold = CGAL::Polygon_mesh_processing::orient_polygon_soup(
        oriented_points, oriented, CGAL::parameters::visitor(visitor));
    if(!bad_edges.empty())
      throw Tool_error(EXIT_INPUT, path + ": non-manifold input: " + std::to_string(bad_edges.size()) +
                                       " edge(s) have more than two faces (first: vertices #" +
                                       std::to_string(bad_edges.begin()->first) + " and #" +
                                       std::to_string(bad_edges.begin()->second) + ")");
    if(!bad_vertices.empty())
      throw Tool_error(EXIT_INPUT, path + ": non-manifold input: " + std::to_string(bad_vertices.size()) +
                                       " vertex(es) whose faces do not form one fan (first: vertex #" +
                                       std::to_string(bad_vertices.front()) + ")");
    if(!manifold || oriented_points.size() != points.size())
      throw Tool_error(EXIT_INPUT, path + ": the faces cannot be oriented consistently "
                                          "(non-orientable or non-manifold surface)");
    triangles.swap(oriented);
  }

  // The mesh gets the vertices used by faces, in file order.
  const std::size_t unused = std::size_t(-1);
  std::vector<std::size_t> mesh_index(points.size(), unused);
  for(const auto& t : triangles)
    for(const std::size_t v : t)
      mesh_index[v] = 0;
  std::vector<Point> mesh_points;
  for(std::size_t v = 0; v < points.size(); ++v) {
    if(mesh_index[v] == unused) {
      report.isolated.emplace_back(v, points[v]);
      continue;
    }
    mesh_index[v] = mesh_points.size();
    report.file_index.push_back(v);
    mesh_points.emplace_back(points[v].x(), points[v].y(), points[v].z());
  }
  for(auto& t : triangles)
    for(std::size_t& v : t)
      v = mesh_index[v];
  mesh.clear();
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(mesh_points, triangles, mesh);
  return report;
}

/// The output soup of `mesh` (a `Surface_mesh` read by `read_triangle_mesh()` with `report`, then
/// possibly refined): the file's vertices in the file's order (isolated ones included), then the
/// vertices added to the mesh; points rounded to the nearest double, which is exact for every
/// point read from the file.
template <class Mesh>
void to_double_soup(const Mesh& mesh, const Read_report& report, std::vector<Double_point>& points,
                    Triangles& triangles)
{
  const std::size_t input = report.file_index.size();
  points.assign(report.file_vertices + (num_vertices(mesh) - input), Double_point(0, 0, 0));
  for(const auto& iso : report.isolated)
    points[iso.first] = iso.second;
  std::map<typename Mesh::Vertex_index, std::size_t> index;
  std::size_t k = 0;
  for(const auto v : vertices(mesh)) {
    const std::size_t i = k < input ? report.file_index[k] : report.file_vertices + (k - input);
    ++k;
    index.emplace(v, i);
    const auto& p = mesh.point(v);
    points[i] = Double_point(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  }
  triangles.clear();
  for(const auto f : faces(mesh)) {
    std::array<std::size_t, 3> t;
    int i = 0;
    for(const auto v : vertices_around_face(halfedge(f, mesh), mesh))
      t[i++] = index.at(v);
    triangles.push_back(t);
  }
}

/// Calls `write(std::ofstream&)` on a temporary file next to `path` and renames it to `path` if
/// `write` returned true and the stream is good; otherwise removes it and throws
/// `Tool_error(EXIT_OUTPUT)`. So `path` is either complete or untouched.
template <class Writer>
void write_atomically(const std::string& path, Writer write)
{
  const std::string temporary = path + ".partial-" + std::to_string(::getpid());
  errno = 0;
  bool ok = false;
  {
    std::ofstream os(temporary, std::ios::binary);
    if(os) {
      ok = write(os);
      os.close();
      ok = ok && !os.fail();
    }
  }
  if(!ok || std::rename(temporary.c_str(), path.c_str()) != 0) {
    const std::string reason = errno != 0 ? std::strerror(errno) : "write error";
    std::remove(temporary.c_str());
    throw Tool_error(EXIT_OUTPUT, path + ": cannot write: " + reason);
  }
}

/// Writes the soup of a mesh to `path` in the format of its extension (OFF, PLY or OBJ), so that
/// every coordinate reads back bit for bit: 17 significant digits in OFF and OBJ, raw
/// little-endian doubles in (binary) PLY.
inline void write_triangle_soup(const std::string& path, const std::vector<Double_point>& points,
                                const Triangles& triangles)
{
  const std::string ext = extension(path);
  if(!is_writable_format(ext))
    throw Tool_error(EXIT_USAGE, path + ": cannot write format '" + ext + "' (use .off, .ply or .obj)");
  write_atomically(path, [&](std::ofstream& os) {
    const auto np = CGAL::parameters::stream_precision(17);
    if(ext == "off")
      return CGAL::IO::write_OFF(os, points, triangles, np);
    if(ext == "obj")
      return CGAL::IO::write_OBJ(os, points, triangles, np);
    CGAL::IO::set_binary_mode(os);
    return CGAL::IO::write_PLY(os, points, triangles, np);
  });
}

/// An RGB colour.
typedef std::array<unsigned char, 3> Rgb;

/// Writes a binary little-endian PLY for viewing (e.g. with f3d or ParaView): float coordinates,
/// per-vertex and per-face `red green blue` colours (VTK reads both as an array named "RGB").
/// Written atomically, like every output of the tool.
inline void write_colored_ply(const std::string& path, const std::vector<Double_point>& points,
                              const std::vector<Rgb>& vertex_colors, const Triangles& triangles,
                              const std::vector<Rgb>& face_colors, const std::string& comment)
{
  write_atomically(path, [&](std::ofstream& os) {
    os << "ply\nformat binary_little_endian 1.0\ncomment " << comment << "\n"
       << "element vertex " << points.size() << "\n"
       << "property float x\nproperty float y\nproperty float z\n"
       << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
       << "element face " << triangles.size() << "\n"
       << "property list uchar int vertex_indices\n"
       << "property uchar red\nproperty uchar green\nproperty uchar blue\n"
       << "end_header\n";
    auto put = [&](const void* data, std::size_t n) { os.write(static_cast<const char*>(data), std::streamsize(n)); };
    for(std::size_t i = 0; i < points.size(); ++i) { // x86 and ARM: the host order is little-endian
      const float xyz[3] = {float(points[i].x()), float(points[i].y()), float(points[i].z())};
      put(xyz, sizeof xyz);
      put(vertex_colors[i].data(), 3);
    }
    for(std::size_t f = 0; f < triangles.size(); ++f) {
      const unsigned char three = 3;
      put(&three, 1);
      const std::int32_t ids[3] = {std::int32_t(triangles[f][0]), std::int32_t(triangles[f][1]),
                                   std::int32_t(triangles[f][2])};
      put(ids, sizeof ids);
      put(face_colors[f].data(), 3);
    }
    return bool(os);
  });
}

} // namespace dm_tool

#endif // DELAUNAY_MESH_TOOLS_MESH_IO_H
