// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading and writing of triangle meshes for the `delaunay_mesh` tool.
//
// Reading goes through a polygon soup so that nothing is repaired behind the user's back: polygon
// faces, out-of-range or repeated indices, non-manifold edges and vertices, non-orientable
// surfaces are reported, not triangulated or duplicated away. Nothing in the file is dropped
// either: ASCII OFF, OBJ and PLY are read by readers of their own (the same points, bit for bit,
// and polygons as CGAL 5.5.1's readers on valid files) that check every count against the header
// and the file size, refuse content after the declared elements and name the line of an error;
// binary OFF and STL by CGAL's readers, into containers that refuse counts the file cannot hold.
// A malformed file is always an input error (exit code 2). Writing is all or nothing
// (Output_files: temporary files renamed into place once every output is written), with 17
// significant digits (text formats) or raw doubles (PLY).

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
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <filesystem>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "io_common.h"
#include "ply_reader.h"

namespace dm_tool {
namespace internal {


// ASCII OFF, as CGAL 5.5.1 reads it (its header parser; each element a line, its comment from '#'
// removed; blank lines and lines that start with '#' skipped; coordinates read by CGAL's
// IO::iformat, so the points are the same bit for bit), but every count is checked: an element
// more or less than the header declares, content after the declared elements, an index out of
// range or a word that is not an index is an input error naming the line. Binary OFF is left to
// CGAL's reader (read_soup()).
namespace off {

// The position of the next element at or after `pos`: whitespace and comment lines skipped, as
// CGAL's skip_comment_OFF does.
inline std::size_t next_element(const std::string& data, std::size_t pos)
{
  while(pos < data.size()) {
    if(std::isspace(static_cast<unsigned char>(data[pos]))) {
      ++pos;
    } else if(data[pos] == '#') {
      pos = data.find('\n', pos);
      if(pos == std::string::npos)
        return data.size();
    } else {
      break;
    }
  }
  return pos;
}

// The element (a line without its comment) at `pos`; `next` is set to the start of the next line.
inline std::string element_at(const std::string& data, std::size_t pos, std::size_t& next)
{
  std::size_t eol = data.find('\n', pos);
  if(eol == std::string::npos)
    eol = data.size();
  next = (std::min)(eol + 1, data.size());
  std::string line = data.substr(pos, eol - pos);
  const std::size_t hash = line.find('#');
  if(hash != std::string::npos)
    line.erase(hash);
  return line;
}

// Whether `words` read as a face of at least 3 vertices: "n i_1 ... i_n [colour]", the colour a
// colour-map index or 3 or 4 components. Only to tell, when the counts do not match, whether a
// vertex or a face is more or less than the header says.
inline bool looks_like_face(const std::vector<std::string>& words)
{
  if(words.empty() || !is_index_word(words[0]))
    return false;
  const unsigned long long n = std::stoull(words[0]);
  if(n < 3 || words.size() < n + 1)
    return false;
  const std::size_t extra = words.size() - std::size_t(n) - 1;
  if(extra != 0 && extra != 1 && extra != 3 && extra != 4)
    return false;
  for(std::size_t k = 1; k < words.size(); ++k)
    if(!(k <= n ? is_index_word(words[k]) : is_number_word(words[k])))
      return false;
  return true;
}

// The start of every element from `pos` on.
inline std::vector<std::size_t> elements_from(const std::string& data, std::size_t pos)
{
  std::vector<std::size_t> starts;
  for(pos = next_element(data, pos); pos < data.size(); pos = next_element(data, pos)) {
    starts.push_back(pos);
    element_at(data, pos, pos);
  }
  return starts;
}

inline bool element_looks_like_face(const std::string& data, std::size_t pos)
{
  std::size_t next;
  return looks_like_face(split_words(element_at(data, pos, next)));
}

inline void read(const std::string& path, const std::string& data, std::size_t body, const CGAL::File_header_OFF& header,
                 std::vector<Double_point>& points, std::vector<std::vector<std::size_t> >& polygons)
{
  const std::size_t V = header.size_of_vertices(), F = header.size_of_facets();
  const std::size_t at_least = header.is_homogeneous() ? 4 : 3; // values of a vertex
  const std::size_t normal = header.has_normals() ? at_least : 0;
  const std::size_t offset = header.index_offset();
  // `path:line: `
  const auto where = [&](std::size_t pos) { return path + ":" + std::to_string(line_at(data, pos)) + ": "; };
  // The file ends before the declared elements: say which count is short, where the last one is.
  const auto ends_early = [&](std::size_t vertices_read, std::size_t faces_read, std::size_t last) -> Tool_error {
    const std::string at = last == std::string::npos ? path + ": " : where(last);
    if(vertices_read < V)
      return Tool_error(EXIT_INPUT, at + "the file ends after " + count_of(vertices_read, "vertex", "vertices") + ": " +
                                        count_of(V - vertices_read, "vertex", "vertices") + " fewer than the header's " +
                                        std::to_string(V) + " (and no face)");
    // Fewer vertices than declared, so that the first faces were read as vertices? Then the
    // elements end with exactly F faces, the first of them among the vertices.
    const std::vector<std::size_t> elements = elements_from(data, body);
    std::size_t first_face = elements.size();
    while(first_face > 0 && element_looks_like_face(data, elements[first_face - 1]))
      --first_face;
    if(first_face < V && elements.size() - first_face == F)
      return Tool_error(EXIT_INPUT, where(elements[first_face]) + count_of(V - first_face, "vertex", "vertices") +
                                        " fewer than the header's " + std::to_string(V) + " (this line is face #0, not vertex #" +
                                        std::to_string(first_face) + ")");
    return Tool_error(EXIT_INPUT, at + "the file ends after " + count_of(faces_read, "face", "faces") + ": " +
                                      count_of(F - faces_read, "face", "faces") + " fewer than the header's " + std::to_string(F));
  };

  points.reserve(V); // V is at most half the file size (read_soup())
  std::size_t pos = body, last = std::string::npos;
  for(std::size_t i = 0; i < V; ++i) {
    pos = next_element(data, pos);
    if(pos == data.size())
      throw ends_early(i, 0, last);
    last = pos;
    const std::string line = element_at(data, pos, pos);
    std::istringstream is(line);
    std::vector<double> values;
    double d;
    while(is >> CGAL::IO::iformat(d))
      values.push_back(d);
    if(values.size() < at_least + normal) {
      const std::string bad = find_non_finite_word(line);
      if(!bad.empty())
        throw Tool_error(EXIT_INPUT, where(last) + "non-finite coordinate (NaN or infinity) " + shown(bad) + " of vertex #" +
                                         std::to_string(i));
      throw Tool_error(EXIT_INPUT, where(last) + "vertex #" + std::to_string(i) + ": cannot read " +
                                       std::to_string(at_least + normal) + " numbers from " + shown(line));
    }
    Double_point p;
    CGAL::IO::internal::fill_point(values[0], values[1], values[2], header.is_homogeneous() ? values[3] : 1., p);
    points.push_back(p);
  }

  polygons.reserve(F);
  for(std::size_t f = 0; f < F; ++f) {
    pos = next_element(data, pos);
    if(pos == data.size())
      throw ends_early(V, f, last);
    const std::size_t start = pos;
    last = pos;
    const std::vector<std::string> words = split_words(element_at(data, pos, pos));
    const std::string face = "face #" + std::to_string(f);
    if(f == 0 && !looks_like_face(words)) {
      // more vertices than declared? Then there are more elements than declared, and the first
      // face is one of consecutive lines that are not faces.
      const std::vector<std::size_t> elements = elements_from(data, body);
      if(elements.size() > V + F) {
        std::size_t k = V;
        while(k < elements.size() && !element_looks_like_face(data, elements[k]))
          ++k;
        if(k - V == elements.size() - V - F)
          throw Tool_error(EXIT_INPUT, where(start) + count_of(k - V, "more vertex", "more vertices") +
                                           " than the header's " + std::to_string(V) + " (this line is not a face)");
      }
    }
    if(!is_index_word(words[0])) // (not empty: an element)
      throw Tool_error(EXIT_INPUT, where(start) + face + ": " + shown(words[0]) +
                                       " is not a number of vertices (a non-negative integer)");
    const unsigned long long n = std::stoull(words[0]);
    if(words.size() - 1 < n)
      throw Tool_error(EXIT_INPUT, where(start) + face + " declares " + std::to_string(n) + " vertices but lists " +
                                       std::to_string(words.size() - 1));
    polygons.emplace_back();
    std::vector<std::size_t>& polygon = polygons.back();
    polygon.reserve(std::size_t(n)); // n < words.size()
    for(std::size_t k = 1; k <= n; ++k) {
      if(!is_index_word(words[k]))
        throw Tool_error(EXIT_INPUT, where(start) + face + ": " + shown(words[k]) + " is not a vertex index");
      const unsigned long long index = std::stoull(words[k]);
      if(index < offset || index - offset >= V)
        throw Tool_error(EXIT_INPUT, where(start) + face + " uses vertex index " + words[k] + " but the file has " +
                                         count_of(V, "vertex", "vertices"));
      polygon.push_back(std::size_t(index - offset));
    }
    // then a colour: nothing, a colour-map index, or 3 or 4 components
    const std::size_t extra = words.size() - 1 - std::size_t(n);
    if(extra != 0 && extra != 1 && extra != 3 && extra != 4)
      throw Tool_error(EXIT_INPUT, where(start) + face + ": " + count_of(extra, "value", "values") + " after its " +
                                       std::to_string(n) + " vertex indices (a colour has 1, 3 or 4)");
    for(std::size_t k = std::size_t(n) + 1; k < words.size(); ++k)
      if(!is_number_word(words[k]))
        throw Tool_error(EXIT_INPUT, where(start) + face + ": " + shown(words[k]) + " after its vertex indices is not a colour");
  }

  // Nothing but comments and blank lines after the declared elements.
  pos = next_element(data, pos);
  if(pos < data.size()) {
    const std::vector<std::size_t> rest = elements_from(data, pos);
    std::size_t faces = 0;
    while(faces < rest.size() && element_looks_like_face(data, rest[faces]))
      ++faces;
    if(faces > 0)
      throw Tool_error(EXIT_INPUT, where(pos) + count_of(faces, "more face", "more faces") + " than the header's " +
                                       std::to_string(F));
    std::size_t next;
    throw Tool_error(EXIT_INPUT, where(pos) + "trailing content after the declared elements: " +
                                     shown(element_at(data, pos, next)));
  }
}

} // namespace off

// OBJ, read as CGAL 5.5.1 does (the statements it knows; "v" read by CGAL's Point_3 extraction, so
// the points are the same bit for bit; only the vertex of each "v/vt/vn" used), with indices
// checked: 1-based, negative ones relative to the vertices defined so far (OBJ specification);
// index 0, an index out of range, a word that is not an index, a vertex line with more than a
// point, a weight or a colour, and an unknown statement are input errors naming the line.
namespace obj {

inline void read(const std::string& path, const std::string& data, std::vector<Double_point>& points,
                 std::vector<std::vector<std::size_t> >& polygons)
{
  static const char* const ignored[] = {
      "vt", "vn", "vp", "bevel", "lod", "ctech", "c_interp", "usemap", "usemtl", "stech", "d_interp", "mtllib",
      "shadow_obj", "trace_obj", "o", "g", "s", "p", "cstype", "deg", "step", "bmat", "con", "curv", "curv2",
      "surf", "parm", "trim", "hole", "scrv", "sp", "end", "surf_1", "q0_1", "q1_1", "curv2d_1", "surf_2", "q0_2",
      "q1_2", "curv2d_2", "bsp", "bzp", "cdc", "cdp", "res"}; // as CGAL 5.5.1 ignores them
  // the line of each face: positive indices are checked once every vertex is read (they may
  // refer to a vertex defined later, as CGAL allows)
  std::vector<std::size_t> face_line;
  std::size_t number = 0;
  for(std::size_t pos = 0; pos < data.size();) {
    std::size_t eol = data.find('\n', pos);
    if(eol == std::string::npos)
      eol = data.size();
    const std::string line = data.substr(pos, eol - pos);
    pos = eol + 1;
    ++number;
    const std::string at = path + ":" + std::to_string(number) + ": ";
    std::istringstream is(line);
    std::string keyword;
    if(!(is >> keyword) || keyword[0] == '#')
      continue;
    if(keyword == "v") {
      Double_point p;
      if(!(is >> p)) {
        const std::string bad = find_non_finite_word(line);
        if(!bad.empty())
          throw Tool_error(EXIT_INPUT, at + "non-finite coordinate (NaN or infinity) " + shown(bad) + " of vertex #" +
                                           std::to_string(points.size()));
        throw Tool_error(EXIT_INPUT, at + "vertex #" + std::to_string(points.size()) + ": cannot read 3 coordinates from " +
                                         shown(line));
      }
      // then a weight, or a colour (r g b), as some writers add: numbers only
      std::string w;
      for(std::size_t k = 0; is >> w; ++k)
        if(k >= 4 || !is_number_word(w))
          throw Tool_error(EXIT_INPUT, at + "vertex #" + std::to_string(points.size()) + ": unexpected " + shown(w) +
                                           " after its coordinates");
      points.push_back(p);
    } else if(keyword == "f") {
      const std::string face = "face #" + std::to_string(polygons.size());
      std::vector<std::size_t> polygon;
      std::string w;
      while(is >> w) {
        const std::string v = w.substr(0, w.find('/')); // the vertex of v/vt/vn
        const bool negative = !v.empty() && v[0] == '-';
        const std::string digits = negative ? v.substr(1) : v;
        if(!is_index_word(digits)) {
          if(!digits.empty() && digits.find_first_not_of("0123456789") == std::string::npos)
            throw Tool_error(EXIT_INPUT, at + face + " uses vertex index " + v + " but the file has " +
                                             count_of(points.size(), "vertex", "vertices") + " so far"); // > 18 digits
          throw Tool_error(EXIT_INPUT, at + face + ": " + shown(w) + " is not a vertex index");
        }
        const unsigned long long i = std::stoull(digits);
        if(i == 0)
          throw Tool_error(EXIT_INPUT, at + face + " uses vertex index 0 (OBJ indices start at 1; negative ones count "
                                                   "back from the last vertex defined)");
        if(negative) {
          if(i > points.size())
            throw Tool_error(EXIT_INPUT, at + face + " uses vertex index " + v + " but only " +
                                             count_of(points.size(), "vertex precedes", "vertices precede") + " it");
          polygon.push_back(points.size() - std::size_t(i));
        } else {
          polygon.push_back(std::size_t(i - 1));
        }
      }
      polygons.push_back(std::move(polygon));
      face_line.push_back(number);
    } else if(keyword == "l") {
      throw Tool_error(EXIT_INPUT, at + "OBJ line elements ('l') are not supported: a triangle mesh is expected");
    } else if(std::find_if(std::begin(ignored), std::end(ignored), [&](const char* k) { return keyword == k; }) ==
              std::end(ignored)) {
      throw Tool_error(EXIT_INPUT, at + "unknown OBJ statement " + shown(keyword));
    }
  }
  for(std::size_t f = 0; f < polygons.size(); ++f)
    for(const std::size_t v : polygons[f])
      if(v >= points.size())
        throw Tool_error(EXIT_INPUT, path + ":" + std::to_string(face_line[f]) + ": face #" + std::to_string(f) +
                                         " uses vertex index " + std::to_string(v + 1) + " but the file has " +
                                         count_of(points.size(), "vertex", "vertices"));
}

} // namespace obj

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
  if(ext == "ply") { // not CGAL's reader: see ply::read()
    ply::read(path, points, polygons);
    if(polygons.empty())
      throw Tool_error(EXIT_INPUT, path + ": the file has no face");
    return;
  }
  if(ext == "obj" || ext == "off") { // not CGAL's readers, except for binary OFF: see off::read(), obj::read()
    const std::string data = file_contents(path);
    if(ext == "obj") {
      obj::read(path, data, points, polygons);
      if(polygons.empty())
        throw Tool_error(EXIT_INPUT, path + ": the file has no face");
      return;
    }
    CGAL::File_header_OFF header(false);
    std::ifstream in(path, std::ios::binary);
    in >> header; // CGAL's parser
    if(in.fail())
      throw Tool_error(EXIT_INPUT, path + ": cannot parse the OFF header (expected OFF, or a variant such as COFF or "
                                          "NOFF, then the numbers of vertices, faces and edges)");
    if(!header.binary()) {
      const std::size_t body = in.eof() ? data.size() : std::size_t(std::streamoff(in.tellg()));
      const std::uintmax_t bytes = data.size();
      const std::pair<std::size_t, const char*> counts[] = {{header.size_of_vertices(), "vertices"},
                                                            {header.size_of_facets(), "faces"}};
      for(const auto& c : counts) // each takes at least two bytes, as for Checked_vector
        if(c.first > bytes / 2 + 1)
          throw Tool_error(EXIT_INPUT, path + ": malformed file: it declares " +
                                           (c.first > (std::numeric_limits<std::size_t>::max)() / 2
                                                ? std::string("a negative or huge number of ")
                                                : std::to_string(c.first) + " ") +
                                           c.second + ", more than its " + std::to_string(bytes) + " bytes can hold");
      off::read(path, data, body, header, points, polygons);
      if(polygons.empty())
        throw Tool_error(EXIT_INPUT, path + ": the file has no face");
      return;
    }
  }
  // CGAL's readers (binary OFF, STL), into containers that refuse sizes the file cannot hold
  const std::uintmax_t bytes = file_size_of(path);
  Checked_vector<Double_point> checked_points;
  Checked_vector<Checked_polygon> checked_polygons;
  checked_points.file_bytes = checked_polygons.file_bytes = bytes;
  checked_points.what = "vertices";
  checked_polygons.what = "faces";
  checked_points.path = checked_polygons.path = &path;
  Checked_polygon::file_bytes() = bytes;
  Checked_polygon::path() = &path;
  bool ok = false;
  try {
    if(ext == "off")
      ok = CGAL::IO::read_OFF(path, checked_points, checked_polygons);
    else if(ext == "obj")
      ok = CGAL::IO::read_OBJ(path, checked_points, checked_polygons);
    else
      ok = CGAL::IO::read_STL(path, checked_points, checked_polygons);
  } catch(const Tool_error&) {
    throw;
  } catch(const std::bad_alloc&) {
    throw Tool_error(EXIT_INPUT, path + ": malformed file: out of memory while reading it (a huge count?)");
  } catch(const std::exception& e) {
    throw Tool_error(EXIT_INPUT, path + ": malformed file: the " + ext + " reader failed: " + e.what());
  }
  points.swap(checked_points);
  polygons.resize(checked_polygons.size());
  for(std::size_t f = 0; f < polygons.size(); ++f)
    polygons[f].swap(checked_polygons[f]);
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

// Whether the triangles can be oriented consistently across every edge shared by exactly two of
// them (edges of more faces are cut, as CGAL's orient_polygon_soup() does). If not (a Möbius strip,
// a Klein bottle, a projective plane), sets `face`, `other`, `a`, `b`: walking from face `face`
// across shared edges reaches face `other` with both orientations, at its edge (a, b).
inline bool is_orientable(const Triangles& triangles, std::size_t& face, std::size_t& other, std::size_t& a,
                          std::size_t& b)
{
  // the three edges of each face, sorted by their vertices: (smaller, larger, face, forward)
  struct Side
  {
    std::size_t u, v, f;
    bool forward; // the face goes from u to v
    bool operator<(const Side& s) const { return u != s.u ? u < s.u : v != s.v ? v < s.v : f < s.f; }
  };
  std::vector<Side> sides;
  sides.reserve(3 * triangles.size());
  for(std::size_t f = 0; f < triangles.size(); ++f)
    for(int k = 0; k < 3; ++k) {
      const std::size_t p = triangles[f][std::size_t(k)], q = triangles[f][std::size_t((k + 1) % 3)];
      sides.push_back({(std::min)(p, q), (std::max)(p, q), f, p < q});
    }
  std::sort(sides.begin(), sides.end());
  // neighbours across edges of exactly two faces: (other face, whether one must be flipped)
  struct Link
  {
    std::size_t f;
    bool flip;
    std::size_t u, v;
  };
  std::vector<std::vector<Link> > links(triangles.size());
  for(std::size_t i = 0; i < sides.size();) {
    std::size_t j = i;
    while(j < sides.size() && sides[j].u == sides[i].u && sides[j].v == sides[i].v)
      ++j;
    if(j - i == 2 && sides[i].f != sides[i + 1].f) {
      const bool flip = sides[i].forward == sides[i + 1].forward; // both faces run the edge the same way
      links[sides[i].f].push_back({sides[i + 1].f, flip, sides[i].u, sides[i].v});
      links[sides[i + 1].f].push_back({sides[i].f, flip, sides[i].u, sides[i].v});
    }
    i = j;
  }
  // breadth-first: the orientation of each face relative to the first of its component
  std::vector<signed char> flipped(triangles.size(), -1);
  std::vector<std::size_t> queue;
  for(std::size_t start = 0; start < triangles.size(); ++start) {
    if(flipped[start] != -1)
      continue;
    flipped[start] = 0;
    queue.assign(1, start);
    for(std::size_t q = 0; q < queue.size(); ++q) {
      const std::size_t f = queue[q];
      for(const Link& l : links[f]) {
        const signed char want = static_cast<signed char>(flipped[f] ^ (l.flip ? 1 : 0));
        if(flipped[l.f] == -1) {
          flipped[l.f] = want;
          queue.push_back(l.f);
        } else if(flipped[l.f] != want) {
          face = start;
          other = l.f;
          a = l.u;
          b = l.v;
          return false;
        }
      }
    }
  }
  return true;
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
        throw Tool_error(EXIT_INPUT, path + ": face #" + std::to_string(f) + " uses vertex index " +
                                         std::to_string(v) + " but the file has " + std::to_string(points.size()) +
                                         " vertices");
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
    // A surface that has no consistent orientation (CGAL cuts it along an edge, which makes the
    // vertices of that edge look non-manifold): say so first.
    std::size_t face = 0, other = 0, a = 0, b = 0;
    if(!internal::is_orientable(triangles, face, other, a, b))
      throw Tool_error(EXIT_INPUT, path + ": non-orientable surface (e.g. a Möbius strip): its faces cannot be "
                                          "oriented consistently (walking from face #" + std::to_string(face) +
                                          " across shared edges reaches face #" + std::to_string(other) +
                                          " with both orientations, at its edge of vertices #" + std::to_string(a) +
                                          " and #" + std::to_string(b) + ")");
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
/// point read from the file. Vertices the refinement removed again (an undone run; a `Surface_mesh`
/// keeps them as removed elements, which `num_vertices()` counts) are not written.
template <class Mesh>
void to_double_soup(const Mesh& mesh, const Read_report& report, std::vector<Double_point>& points,
                    Triangles& triangles)
{
  const std::size_t input = report.file_index.size();
  points.assign(report.file_vertices + (std::size_t(vertices(mesh).size()) - input), Double_point(0, 0, 0));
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

/// The output files of one run, written all or nothing. `write()` writes each to a temporary file
/// in the directory of its destination (`DEST.partial-PID`); `commit()` renames them all into place
/// once every one is written. If one cannot be written, or a rename fails, every temporary file is
/// removed and every destination renamed so far is put back as it was (an existing file restored
/// from a hard link kept until the end, a new one removed), and `Tool_error(EXIT_OUTPUT)` names the
/// file. The destructor removes the temporary files of an uncommitted set, so an error thrown
/// between the writes and the commit leaves no file created or changed.
class Output_files
{
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  ~Output_files() { discard(); }

  /// Throws `Tool_error(EXIT_OUTPUT)` unless `path` can be created or replaced: its directory
  /// exists and is writable, and `path` is not a directory nor another file that is not a regular
  /// one (a device or a FIFO is never replaced by a rename). Cheap: for a check before long work.
  static void check_writable(const std::string& path)
  {
    const std::string target = resolved(path);
    struct stat st;
    if(::stat(target.c_str(), &st) == 0) {
      if(S_ISDIR(st.st_mode))
        throw Tool_error(EXIT_OUTPUT, path + ": cannot write: it is a directory");
      if(!S_ISREG(st.st_mode))
        throw Tool_error(EXIT_OUTPUT, path + ": cannot write: not a regular file (outputs are written to a "
                                             "temporary file renamed over it)");
    } else if(errno != ENOENT) {
      throw Tool_error(EXIT_OUTPUT, path + ": cannot write: " + std::strerror(errno));
    }
    const std::string dir = directory_of(target);
    if(::stat(dir.c_str(), &st) != 0)
      throw Tool_error(EXIT_OUTPUT, path + ": cannot write: the directory " + dir +
                                        (errno == ENOENT ? std::string(" does not exist") : ": " + std::string(std::strerror(errno))));
    if(!S_ISDIR(st.st_mode))
      throw Tool_error(EXIT_OUTPUT, path + ": cannot write: " + dir + " is not a directory");
    if(::access(dir.c_str(), W_OK | X_OK) != 0)
      throw Tool_error(EXIT_OUTPUT, path + ": cannot write in the directory " + dir + ": " + std::strerror(errno));
  }

  /// Whether `a` and `b` name the same file (after `.`, `..` and symbolic links, or the same inode).
  static bool same_file(const std::string& a, const std::string& b)
  {
    std::error_code ea, eb;
    const std::filesystem::path ca = std::filesystem::weakly_canonical(std::filesystem::absolute(a, ea), ea);
    const std::filesystem::path cb = std::filesystem::weakly_canonical(std::filesystem::absolute(b, eb), eb);
    if(!ea && !eb && ca == cb)
      return true;
    if((ea || eb) && a == b)
      return true;
    struct stat sa, sb;
    return ::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  }

  /// Calls `writer(std::ofstream&)` (which returns false on failure) on a temporary file next to
  /// `path`. On failure, removes it and every other temporary file of the set, and throws.
  template <class Writer>
  void write(const std::string& path, Writer writer)
  {
    File f;
    f.path = path;
    f.target = resolved(path);
    f.temporary = f.target + ".partial-" + std::to_string(::getpid()) +
                  (files_.empty() ? std::string() : "-" + std::to_string(files_.size()));
    errno = 0;
    bool ok = false;
    {
      std::ofstream os(f.temporary, std::ios::binary);
      if(os) {
        ok = writer(os);
        os.close();
        ok = ok && !os.fail();
      }
    }
    if(!ok) {
      const std::string reason = errno != 0 ? std::strerror(errno) : "write error";
      std::remove(f.temporary.c_str());
      discard();
      throw Tool_error(EXIT_OUTPUT, path + ": cannot write: " + reason + "; no output file written");
    }
    struct stat st; // a file replaced keeps its permissions
    if(::stat(f.target.c_str(), &st) == 0 && S_ISREG(st.st_mode))
      ::chmod(f.temporary.c_str(), st.st_mode & 07777);
    files_.push_back(f);
  }

  /// Renames every temporary file into place, all or nothing (see the class).
  void commit()
  {
    struct Renamed
    {
      std::string target, backup; // backup empty: there was no file
    };
    std::vector<Renamed> renamed;
    auto undo = [&]() {
      for(std::size_t k = renamed.size(); k-- > 0;) {
        if(renamed[k].backup.empty())
          std::remove(renamed[k].target.c_str());
        else
          std::rename(renamed[k].backup.c_str(), renamed[k].target.c_str());
      }
    };
    for(File& f : files_) {
      struct stat st;
      std::string backup;
      bool moved_aside = false;
      if(::lstat(f.target.c_str(), &st) == 0) {
        if(!S_ISREG(st.st_mode)) {
          undo();
          const std::string path = f.path;
          discard();
          throw Tool_error(EXIT_OUTPUT, path + ": cannot write: " + (S_ISDIR(st.st_mode) ? "it is a directory" : "not a regular file") +
                                            "; no output file written");
        }
        // keep the existing file under a second name until every rename is done (a hard link,
        // else the file itself moved aside)
        backup = f.target + ".backup-" + std::to_string(::getpid());
        std::remove(backup.c_str());
        if(::link(f.target.c_str(), backup.c_str()) != 0) {
          moved_aside = std::rename(f.target.c_str(), backup.c_str()) == 0;
          if(!moved_aside) {
            const std::string reason = std::strerror(errno), path = f.path;
            undo();
            discard();
            throw Tool_error(EXIT_OUTPUT, path + ": cannot replace it: " + reason + "; no output file written");
          }
        }
      }
      if(std::rename(f.temporary.c_str(), f.target.c_str()) != 0) {
        const std::string reason = std::strerror(errno), path = f.path;
        if(moved_aside)
          std::rename(backup.c_str(), f.target.c_str());
        else if(!backup.empty())
          std::remove(backup.c_str());
        undo();
        discard();
        throw Tool_error(EXIT_OUTPUT, path + ": cannot write: " + reason + "; no output file written");
      }
      f.temporary.clear();
      renamed.push_back({f.target, backup});
    }
    for(const Renamed& r : renamed)
      if(!r.backup.empty())
        std::remove(r.backup.c_str());
    files_.clear();
  }

  /// Removes the temporary files not renamed yet.
  void discard()
  {
    for(const File& f : files_)
      if(!f.temporary.empty())
        std::remove(f.temporary.c_str());
    files_.clear();
  }

private:
  struct File
  {
    std::string path;      // as given
    std::string target;    // what gets replaced: `path`, or the file a symbolic link `path` points to
    std::string temporary; // empty once renamed
  };
  std::vector<File> files_;

  static std::string resolved(const std::string& path)
  {
    struct stat st;
    if(::lstat(path.c_str(), &st) == 0 && S_ISLNK(st.st_mode)) {
      char* real = ::realpath(path.c_str(), nullptr);
      if(real != nullptr) {
        const std::string target = real;
        std::free(real);
        return target;
      }
    }
    return path;
  }

  static std::string directory_of(const std::string& path)
  {
    const std::size_t slash = path.find_last_of('/');
    if(slash == std::string::npos)
      return ".";
    return slash == 0 ? "/" : path.substr(0, slash);
  }
};

/// Writes one file all or nothing (an `Output_files` of one file, committed).
template <class Writer>
void write_atomically(const std::string& path, Writer write)
{
  Output_files files;
  files.write(path, write);
  files.commit();
}

/// Writes the soup of a mesh to `path` (in the set `files`) in the format of its extension (OFF,
/// PLY or OBJ), so that every coordinate reads back bit for bit: 17 significant digits in OFF and
/// OBJ, raw little-endian doubles in (binary) PLY.
inline void write_triangle_soup(Output_files& files, const std::string& path, const std::vector<Double_point>& points,
                                const Triangles& triangles)
{
  const std::string ext = extension(path);
  if(!is_writable_format(ext))
    throw Tool_error(EXIT_USAGE, path + ": cannot write format '" + ext + "' (use .off, .ply or .obj)");
  files.write(path, [&](std::ofstream& os) {
    const auto np = CGAL::parameters::stream_precision(17);
    if(ext == "off")
      return CGAL::IO::write_OFF(os, points, triangles, np);
    if(ext == "obj")
      return CGAL::IO::write_OBJ(os, points, triangles, np);
    CGAL::IO::set_binary_mode(os);
    return CGAL::IO::write_PLY(os, points, triangles, np);
  });
}

inline void write_triangle_soup(const std::string& path, const std::vector<Double_point>& points,
                                const Triangles& triangles)
{
  Output_files files;
  write_triangle_soup(files, path, points, triangles);
  files.commit();
}

/// An RGB colour.
typedef std::array<unsigned char, 3> Rgb;

/// Writes a binary little-endian PLY for viewing (e.g. with f3d or ParaView): float coordinates,
/// per-vertex and per-face `red green blue` colours (VTK reads both as an array named "RGB").
/// Written to `files`, like every output of the tool.
inline void write_colored_ply(Output_files& files, const std::string& path, const std::vector<Double_point>& points,
                              const std::vector<Rgb>& vertex_colors, const Triangles& triangles,
                              const std::vector<Rgb>& face_colors, const std::string& comment)
{
  files.write(path, [&](std::ofstream& os) {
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
