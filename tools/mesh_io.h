// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Reading and writing of triangle meshes for the `delaunay_mesh` tool.
//
// Reading goes through a polygon soup so that nothing is repaired behind the user's back: polygon
// faces, out-of-range or repeated indices, non-manifold edges and vertices are reported, not
// triangulated or duplicated away. OFF, OBJ and STL are read by CGAL's readers, with every count
// checked against the file size; PLY by a reader of its own (CGAL 5.5.1's crashes on some legal
// and malformed headers). A malformed file is always an input error (exit code 2). Writing goes to a temporary file renamed over the output only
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

// --- guards against CGAL 5.5.1 reader failures (see fuzz/README.md) --------------------------------

// The size of the file at `path` in bytes (0 if unknown).
inline std::uintmax_t file_size_of(const std::string& path)
{
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  const std::streamoff size = in ? std::streamoff(in.tellg()) : std::streamoff(0);
  return size > 0 ? std::uintmax_t(size) : 0;
}

// A vector whose resize() refuses a size that the file cannot hold: CGAL's OFF reader sizes the
// points, the faces and each face from counts in the file, which can be huge or negative (a
// 40-byte file declaring a facet of 3e9 vertices allocated 24 GB). Every vertex, face or index
// takes at least two bytes (a digit and a separator), so a count above half the file size is
// malformed.
template <class T>
struct Checked_vector : std::vector<T>
{
  std::uintmax_t file_bytes = 0;
  const char* what = "";
  const std::string* path = nullptr;

  void resize(std::size_t n)
  {
    if(n > file_bytes / 2 + 1)
      throw Tool_error(EXIT_INPUT, *path + ": malformed file: it declares " +
                                       (n > (std::numeric_limits<std::size_t>::max)() / 2
                                            ? std::string("a negative or huge number of ")
                                            : std::to_string(n) + " ") +
                                       what + ", more than its " + std::to_string(file_bytes) +
                                       " bytes can hold");
    std::vector<T>::resize(n);
  }
};

// A polygon of a Checked_vector, with the same limit. CGAL value-initialises the polygons, so the
// file size and path are per-thread state, set by read_soup() before each read.
struct Checked_polygon : std::vector<std::size_t>
{
  static std::uintmax_t& file_bytes()
  {
    static thread_local std::uintmax_t value = 0;
    return value;
  }
  static const std::string*& path()
  {
    static thread_local const std::string* value = nullptr;
    return value;
  }
  void resize(std::size_t n)
  {
    if(n > file_bytes() / 2 + 1)
      throw Tool_error(EXIT_INPUT, *path() + ": malformed file: a face declares " +
                                       (n > (std::numeric_limits<std::size_t>::max)() / 2
                                            ? std::string("a negative or huge number of")
                                            : std::to_string(n)) +
                                       " vertices, more than the " + std::to_string(file_bytes()) +
                                       " bytes of the file can hold");
    std::vector<std::size_t>::resize(n);
  }
};

// PLY, read here rather than by CGAL 5.5.1, whose reader segfaults on a `property` line before any
// `element` and on integer vertex coordinates, loops over a huge element count that has no
// properties, and sizes lists from untrusted counts. This one reads what CGAL reads (x, y, z of the
// `vertex` elements; the `vertex_indices` or `vertex_index` list of the `face` elements; other
// elements and properties skipped) with the same conversions (ASCII: strtod or strtof as
// `std::istream` does; binary: the raw bytes), and also integer coordinates (exact in a double)
// and index lists of any integer type. Every count is checked against the bytes left.
namespace ply {

enum Type { INT8, UINT8, INT16, UINT16, INT32, UINT32, FLOAT32, FLOAT64, UNKNOWN };

inline Type type_of(const std::string& name)
{
  static const char* const names[][2] = {{"char", "int8"},   {"uchar", "uint8"}, {"short", "int16"},
                                         {"ushort", "uint16"}, {"int", "int32"},  {"uint", "uint32"},
                                         {"float", "float32"}, {"double", "float64"}};
  for(int t = 0; t < 8; ++t)
    if(name == names[t][0] || name == names[t][1])
      return Type(t);
  return UNKNOWN;
}

inline std::size_t size_of(Type t)
{
  static const std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[t];
}

inline bool is_integer(Type t) { return t < FLOAT32; }

struct Property
{
  std::string name;
  bool list = false;
  Type count_type = UINT8; // lists
  Type type = FLOAT64;     // of the value, or of the list's items
};

struct Element
{
  std::string name;
  std::uintmax_t count = 0;
  std::size_t header_line = 0;
  std::vector<Property> properties;
};

// The index of the first property of `e` called `name` (e.properties.size() if none).
inline std::size_t find(const Element& e, const std::string& name)
{
  std::size_t k = 0;
  while(k < e.properties.size() && e.properties[k].name != name)
    ++k;
  return k;
}

// The face's index list: "vertex_indices", else "vertex_index" (as CGAL).
inline std::size_t face_indices(const Element& e)
{
  const std::size_t k = find(e, "vertex_indices");
  return k < e.properties.size() ? k : find(e, "vertex_index");
}

enum Format { ASCII, BINARY_LE, BINARY_BE };

struct Cursor
{
  const std::string& data;
  std::size_t pos;
  Format format;

  std::size_t left() const { return data.size() - pos; }

  bool token(const char*& begin, const char*& end)
  {
    while(pos < data.size() && std::isspace(static_cast<unsigned char>(data[pos])))
      ++pos;
    const std::size_t start = pos;
    while(pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos])))
      ++pos;
    begin = data.data() + start;
    end = data.data() + pos;
    return pos > start;
  }

  // Reads a value of type `t`: an integer in `i`, or a floating-point value in `d` (also set for
  // an integer). False on a missing or malformed value.
  bool read(Type t, long long& i, double& d)
  {
    if(format == ASCII) {
      const char *b, *e;
      if(!token(b, e))
        return false;
      // a null-terminated copy for strtoll/strtod (on the stack unless the token is long)
      const std::size_t length = std::size_t(e - b);
      char small[64];
      std::string large;
      const char* str = small;
      if(length < sizeof small) {
        std::memcpy(small, b, length);
        small[length] = '\0';
      } else {
        large.assign(b, e);
        str = large.c_str();
      }
      if(is_integer(t)) {
        std::size_t k = (str[0] == '-' || str[0] == '+') ? 1 : 0;
        if(k == length || length > 20)
          return false;
        for(std::size_t j = k; j < length; ++j)
          if(!std::isdigit(static_cast<unsigned char>(str[j])))
            return false;
        errno = 0;
        char* stop = nullptr;
        i = std::strtoll(str, &stop, 10);
        if(errno == ERANGE)
          return false;
        static const long long lo[] = {-128, 0, -32768, 0, -2147483648LL, 0};
        static const long long hi[] = {127, 255, 32767, 65535, 2147483647LL, 4294967295LL};
        if(i < lo[t] || i > hi[t])
          return false;
        d = double(i);
        return true;
      }
      // the characters std::istream accepts in a number (no "inf", "nan" or hexadecimal)
      for(const char* c = str; *c != '\0'; ++c)
        if(!std::isdigit(static_cast<unsigned char>(*c)) && *c != '.' && *c != 'e' && *c != 'E' && *c != '+' && *c != '-')
          return false;
      char* stop = nullptr;
      if(t == FLOAT32) {
        const float f = std::strtof(str, &stop);
        if(std::isinf(f))
          return false; // std::istream fails on an overflow too
        d = double(f);
      } else {
        d = std::strtod(str, &stop);
        if(std::isinf(d))
          return false;
      }
      return stop == str + length;
    }
    const std::size_t n = size_of(t);
    if(left() < n)
      return false;
    unsigned char bytes[8];
    std::memcpy(bytes, data.data() + pos, n);
    pos += n;
    const std::uint16_t one = 1;
    unsigned char first;
    std::memcpy(&first, &one, 1);
    const bool host_little = first == 1;
    if(host_little != (format == BINARY_LE))
      std::reverse(bytes, bytes + n);
    switch(t) {
      case INT8: { std::int8_t v; std::memcpy(&v, bytes, 1); i = v; break; }
      case UINT8: { std::uint8_t v; std::memcpy(&v, bytes, 1); i = v; break; }
      case INT16: { std::int16_t v; std::memcpy(&v, bytes, 2); i = v; break; }
      case UINT16: { std::uint16_t v; std::memcpy(&v, bytes, 2); i = v; break; }
      case INT32: { std::int32_t v; std::memcpy(&v, bytes, 4); i = v; break; }
      case UINT32: { std::uint32_t v; std::memcpy(&v, bytes, 4); i = v; break; }
      case FLOAT32: { float v; std::memcpy(&v, bytes, 4); d = v; return true; }
      default: { double v; std::memcpy(&v, bytes, 8); d = v; return true; }
    }
    d = double(i);
    return true;
  }
};

inline void read(const std::string& path, std::vector<Double_point>& points,
                 std::vector<std::vector<std::size_t> >& polygons)
{
  std::string data;
  {
    std::ifstream in(path, std::ios::binary);
    data.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    if(in.bad())
      throw Tool_error(EXIT_INPUT, path + ": cannot read: " + std::strerror(errno));
  }
  const std::string where = path + ": malformed PLY header: ";
  Format format = ASCII;
  std::vector<Element> elements;
  std::size_t pos = 0, number = 0;
  bool end_header = false;
  while(pos < data.size() && !end_header) {
    std::size_t eol = data.find('\n', pos);
    if(eol == std::string::npos)
      eol = data.size();
    std::istringstream line(data.substr(pos, eol - pos));
    pos = (std::min)(eol + 1, data.size());
    const std::string at = " (line " + std::to_string(++number) + ")";
    std::string keyword;
    line >> keyword;
    if(number == 1) {
      if(keyword != "ply")
        throw Tool_error(EXIT_INPUT, where + "the first line is not 'ply'");
      continue;
    }
    if(number == 2) {
      std::string name, version;
      line >> name >> version;
      if(keyword != "format" || version.empty())
        throw Tool_error(EXIT_INPUT, where + "the second line is not 'format FORMAT VERSION'");
      if(name == "ascii")
        format = ASCII;
      else if(name == "binary_little_endian")
        format = BINARY_LE;
      else if(name == "binary_big_endian")
        format = BINARY_BE;
      else
        throw Tool_error(EXIT_INPUT, where + "unknown format '" + name + "'" + at);
      continue;
    }
    if(keyword.empty())
      throw Tool_error(EXIT_INPUT, where + "empty line" + at);
    if(keyword == "end_header") {
      end_header = true;
    } else if(keyword == "element") {
      Element e;
      std::string count;
      line >> e.name >> count;
      if(e.name.empty() || count.empty() || count.size() > 19 ||
         count.find_first_not_of("0123456789") != std::string::npos)
        throw Tool_error(EXIT_INPUT, where + "'element' needs a name and a non-negative count" + at);
      e.count = std::stoull(count);
      e.header_line = number;
      elements.push_back(e);
    } else if(keyword == "property") {
      if(elements.empty())
        throw Tool_error(EXIT_INPUT, where + "'property' before any 'element'" + at);
      Property p;
      std::string type;
      line >> type;
      if(type == "list") {
        std::string count_type, item_type;
        line >> count_type >> item_type >> p.name;
        p.list = true;
        p.count_type = type_of(count_type);
        p.type = type_of(item_type);
        if(p.name.empty() || p.count_type == UNKNOWN || p.type == UNKNOWN || !is_integer(p.count_type))
          throw Tool_error(EXIT_INPUT, where + "expected 'property list COUNT_TYPE TYPE NAME' with an integer COUNT_TYPE" + at);
      } else {
        line >> p.name;
        p.type = type_of(type);
        if(p.name.empty() || p.type == UNKNOWN)
          throw Tool_error(EXIT_INPUT, where + "expected 'property TYPE NAME' with TYPE one of char, uchar, short, "
                                               "ushort, int, uint, float, double (or int8 ... float64)" + at);
      }
      elements.back().properties.push_back(p);
    }
    // "comment", "obj_info" and other lines are skipped, as CGAL does
  }
  if(!end_header)
    throw Tool_error(EXIT_INPUT, where + "no 'end_header' line");

  // What each element needs, and whether its counts fit in the bytes after the header.
  std::uintmax_t left = data.size() - pos;
  if(format == ASCII)
    ++left; // the last value may end the file without a separator
  for(const Element& e : elements) {
    const bool vertex = e.name == "vertex" || e.name == "vertices";
    const bool face = e.name == "face" || e.name == "faces";
    const std::string what = "PLY element '" + e.name + "' (line " + std::to_string(e.header_line) + ")";
    if(vertex)
      for(const char* c : {"x", "y", "z"}) {
        const std::size_t k = find(e, c);
        if(k == e.properties.size())
          throw Tool_error(EXIT_INPUT, path + ": " + what + " has no property " + c);
        if(e.properties[k].list)
          throw Tool_error(EXIT_INPUT, path + ": " + what + ": property " + c + " is a list, not a number");
      }
    if(face) {
      const std::size_t k = face_indices(e);
      if(k == e.properties.size() || !e.properties[k].list || !is_integer(e.properties[k].type))
        throw Tool_error(EXIT_INPUT, path + ": " + what + " has no integer list 'vertex_indices' (or 'vertex_index')");
    }
    std::uintmax_t item = 0; // the fewest bytes an item takes
    for(const Property& p : e.properties)
      item += format == ASCII ? 2 : size_of(p.list ? p.count_type : p.type);
    if(item > 0 && e.count > left / item)
      throw Tool_error(EXIT_INPUT, path + ": malformed PLY file: " + what + " declares " + std::to_string(e.count) +
                                       " items, more than the " + std::to_string(data.size() - pos) +
                                       " bytes after the header can hold");
    left -= e.count * item;
  }

  // The body.
  Cursor in{data, pos, format};
  for(const Element& e : elements) {
    if(e.properties.empty())
      continue; // its items take no byte
    const bool vertex = e.name == "vertex" || e.name == "vertices";
    const bool face = e.name == "face" || e.name == "faces";
    // the first property of each name is the one used, as in CGAL
    std::size_t xyz[3];
    for(int c = 0; c < 3; ++c)
      xyz[c] = find(e, std::string(1, char('x' + c)));
    const std::size_t indices = face_indices(e);
    std::vector<double> values(e.properties.size());
    for(std::uintmax_t j = 0; j < e.count; ++j) {
      std::vector<std::size_t> polygon;
      for(std::size_t k = 0; k < e.properties.size(); ++k) {
        const Property& p = e.properties[k];
        const auto item = [&] { return "PLY " + e.name + " #" + std::to_string(j) + ": "; };
        long long i = 0;
        double d = 0;
        if(!p.list) {
          if(!in.read(p.type, i, d))
            throw Tool_error(EXIT_INPUT, path + ": " + item() + "cannot read property " + p.name + " (missing, malformed or out of range)");
          values[k] = d;
          continue;
        }
        if(!in.read(p.count_type, i, d) || i < 0)
          throw Tool_error(EXIT_INPUT, path + ": " + item() + "cannot read the size of list " + p.name);
        const std::uintmax_t per = format == ASCII ? 2 : size_of(p.type);
        if(std::uintmax_t(i) > (in.left() + 1) / per)
          throw Tool_error(EXIT_INPUT, path + ": " + item() + "list " + p.name + " declares " + std::to_string(i) +
                                           " values, more than the rest of the file can hold");
        const bool keep = face && k == indices;
        if(keep)
          polygon.reserve(std::size_t(i));
        for(long long m = 0, size = i; m < size; ++m) {
          if(!in.read(p.type, i, d))
            throw Tool_error(EXIT_INPUT, path + ": " + item() + "cannot read value #" + std::to_string(m) + " of list " + p.name);
          if(keep) {
            if(i < 0)
              throw Tool_error(EXIT_INPUT, path + ": PLY face #" + std::to_string(polygons.size()) +
                                               " has a negative vertex index (" + std::to_string(i) + ")");
            polygon.push_back(std::size_t(i));
          }
        }
      }
      if(vertex)
        points.emplace_back(values[xyz[0]], values[xyz[1]], values[xyz[2]]);
      else if(face)
        polygons.push_back(std::move(polygon));
    }
  }
}

} // namespace ply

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
  // CGAL's readers, into containers that refuse sizes the file cannot hold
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
