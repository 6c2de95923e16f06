// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What the readers and writers of the `delaunay_mesh` tool share: exit codes, `Tool_error`, the
// double point type, file extensions, and the text helpers whose messages name the line.

#ifndef DELAUNAY_MESH_TOOLS_IO_COMMON_H
#define DELAUNAY_MESH_TOOLS_IO_COMMON_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

#include <sys/stat.h>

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

// The first word of `line` that is "nan" or "inf" (any case, signed), or "".
inline std::string find_non_finite_word(const std::string& line)
{
  std::istringstream is(line);
  std::string token;
  while(is >> token) {
    std::string word;
    for(const char c : token)
      word += char(std::tolower(static_cast<unsigned char>(c)));
    if(word[0] == '-' || word[0] == '+')
      word.erase(0, 1);
    if(word == "nan" || word.compare(0, 4, "nan(") == 0 || word == "inf" || word == "infinity")
      return token;
  }
  return std::string();
}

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

// --- text helpers of the readers (OFF, OBJ, ASCII PLY), whose messages name the line ----------

// The whole file (Tool_error if it cannot be read).
inline std::string file_contents(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if(in.bad())
    throw Tool_error(EXIT_INPUT, path + ": cannot read: " + std::strerror(errno));
  return data;
}

// The number (from 1) of the line of `data` that holds the byte at `pos`.
inline std::size_t line_at(const std::string& data, std::size_t pos)
{
  return 1 + std::size_t(std::count(data.begin(), data.begin() + std::ptrdiff_t((std::min)(pos, data.size())), '\n'));
}

inline std::vector<std::string> split_words(const std::string& line)
{
  std::vector<std::string> words;
  std::istringstream is(line);
  std::string w;
  while(is >> w)
    words.push_back(w);
  return words;
}

// `text` shortened for a message.
inline std::string shown(const std::string& text)
{
  std::string t = text;
  const std::size_t b = t.find_first_not_of(" \t\r\n"), e = t.find_last_not_of(" \t\r\n");
  t = b == std::string::npos ? std::string() : t.substr(b, e - b + 1);
  if(t.size() > 40)
    t = t.substr(0, 37) + "...";
  return "'" + t + "'";
}

// A decimal integer without sign of at most 18 digits (so that it fits in any index type).
inline bool is_index_word(const std::string& w)
{
  return !w.empty() && w.size() <= 18 && w.find_first_not_of("0123456789") == std::string::npos;
}

// A number as std::strtod reads it, the whole word.
inline bool is_number_word(const std::string& w)
{
  char* end = nullptr;
  std::strtod(w.c_str(), &end);
  return !w.empty() && end == w.c_str() + w.size();
}

inline std::string count_of(std::size_t n, const char* one, const char* many)
{
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

} // namespace internal
} // namespace dm_tool

#endif // DELAUNAY_MESH_TOOLS_IO_COMMON_H
