// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The PLY reader of the `delaunay_mesh` tool (ASCII and binary, little- and big-endian), tested
// by test/test_ply_reader.cpp.
//
// Why it exists: CGAL 5.5.1's `CGAL::IO::read_PLY()` segfaults on a `property` line before any
// `element` and on integer vertex coordinates, runs out of memory on a huge declared vertex count,
// and sizes lists from untrusted counts (fuzz/regressions/*ply*, fuzz/README.md). When can it go:
// once the oldest CGAL the package supports reads the three files `fuzz/regressions/*-cgal-ply-*`
// without crashing or exhausting memory (the fuzz target's `cgal_ply_header_crashes()` screens
// exactly these cases) and refuses element counts that the file cannot hold; then `read_soup()`
// of mesh_io.h can call CGAL's reader for PLY as it does for binary OFF and STL, and this header
// and its test are removed.

#ifndef DELAUNAY_MESH_TOOLS_PLY_READER_H
#define DELAUNAY_MESH_TOOLS_PLY_READER_H

#include "io_common.h"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace dm_tool {
namespace internal {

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
  std::uintmax_t vertex_count = 0; // declared: the faces may come first
  for(const Element& e : elements)
    if(e.name == "vertex" || e.name == "vertices")
      vertex_count += e.count;
  Cursor in{data, pos, format};
  // `path:line: ` of the last value read (ASCII), `path: ` (binary)
  const auto at = [&] {
    return format == ASCII ? path + ":" + std::to_string(line_at(data, in.pos == 0 ? 0 : in.pos - 1)) + ": " : path + ": ";
  };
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
              throw Tool_error(EXIT_INPUT, at() + "PLY face #" + std::to_string(polygons.size()) +
                                               " has a negative vertex index (" + std::to_string(i) + ")");
            if(std::uintmax_t(i) >= vertex_count)
              throw Tool_error(EXIT_INPUT, at() + "face #" + std::to_string(polygons.size()) + " uses vertex index " +
                                               std::to_string(i) + " but the file has " + std::to_string(vertex_count) +
                                               " vertices");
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
  // Nothing after the declared elements but whitespace (e.g. a face more than the header counts).
  const std::size_t rest = data.find_first_not_of(" \t\r\n", in.pos);
  if(rest != std::string::npos) {
    if(format == ASCII) {
      const std::size_t eol = data.find('\n', rest);
      throw Tool_error(EXIT_INPUT, path + ":" + std::to_string(line_at(data, rest)) +
                                       ": trailing content after the declared elements: " +
                                       shown(data.substr(rest, eol == std::string::npos ? std::string::npos : eol - rest)));
    }
    throw Tool_error(EXIT_INPUT, path + ": trailing data after the declared elements (" +
                                     std::to_string(data.size() - in.pos) + " bytes)");
  }
}

} // namespace ply

} // namespace internal
} // namespace dm_tool

#endif // DELAUNAY_MESH_TOOLS_PLY_READER_H
