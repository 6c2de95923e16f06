// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// dm_same_vertices IN.off OUT.off: a test helper of the command-line tool (not installed).
// Exits 0 iff the first n vertices of OUT.off are the n vertices of IN.off, in the same order and
// with bit-identical coordinates (each parsed with strtod, compared as bit patterns, so that -0
// differs from 0 and "0.1" equals "0.10000000000000001"). Plain OFF only; no CGAL needed.
//
// dm_same_vertices --subset IN.off OUT.off: exits 0 iff every vertex of OUT.off is a vertex of
// IN.off, bit for bit, and they come in the order of IN.off (OUT's vertices are a subsequence of
// IN's), as `delaunay_mesh simplify` writes them.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// The next line with content, comments ("#...") removed; false at the end of the file.
bool next_line(std::istream& in, std::string& line)
{
  while(std::getline(in, line)) {
    const std::size_t hash = line.find('#');
    if(hash != std::string::npos)
      line.erase(hash);
    if(line.find_first_not_of(" \t\r") != std::string::npos)
      return true;
  }
  return false;
}

// Reads the vertex coordinates of an OFF file as bit patterns; exits with a message on error.
std::vector<std::uint64_t> read_vertices(const char* path)
{
  std::ifstream in(path);
  std::string line;
  if(!in || !next_line(in, line)) {
    std::cerr << path << ": cannot read\n";
    std::exit(2);
  }
  std::istringstream header(line);
  std::string keyword;
  header >> keyword;
  if(keyword != "OFF") {
    std::cerr << path << ": not a plain OFF file\n";
    std::exit(2);
  }
  std::size_t n = 0;
  if(!(header >> n)) { // the counts may be on the next line
    if(!next_line(in, line) || !(std::istringstream(line) >> n)) {
      std::cerr << path << ": no vertex count\n";
      std::exit(2);
    }
  }
  std::vector<std::uint64_t> bits;
  for(std::size_t v = 0; v < n; ++v) {
    if(!next_line(in, line)) {
      std::cerr << path << ": only " << v << " of " << n << " vertices\n";
      std::exit(2);
    }
    const char* p = line.c_str();
    for(int c = 0; c < 3; ++c) {
      char* end = nullptr;
      const double x = std::strtod(p, &end);
      if(end == p) {
        std::cerr << path << ": vertex " << v << ": cannot parse '" << line << "'\n";
        std::exit(2);
      }
      std::uint64_t b;
      std::memcpy(&b, &x, sizeof b);
      bits.push_back(b);
      p = end;
    }
  }
  return bits;
}

// OUT's vertices are a subsequence of IN's (greedy matching is exact for subsequences).
int subset(const char* in, const char* out)
{
  const std::vector<std::uint64_t> a = read_vertices(in);
  const std::vector<std::uint64_t> b = read_vertices(out);
  std::size_t i = 0;
  for(std::size_t j = 0; j < b.size(); j += 3) {
    while(i < a.size() && !(a[i] == b[j] && a[i + 1] == b[j + 1] && a[i + 2] == b[j + 2]))
      i += 3;
    if(i >= a.size()) {
      double x[3];
      std::memcpy(x, &b[j], sizeof x);
      std::fprintf(stderr, "vertex %zu of %s (%.17g %.17g %.17g) is not a vertex of %s after the previous ones\n",
                   j / 3, out, x[0], x[1], x[2], in);
      return 1;
    }
    i += 3;
  }
  std::cout << "all " << b.size() / 3 << " vertices of " << out << " are vertices of " << in << " (which has "
            << a.size() / 3 << "), bit-identical and in its order\n";
  return 0;
}

} // namespace

int main(int argc, char** argv)
{
  if(argc == 4 && std::strcmp(argv[1], "--subset") == 0)
    return subset(argv[2], argv[3]);
  if(argc != 3) {
    std::cerr << "usage: dm_same_vertices [--subset] IN.off OUT.off\n";
    return 1;
  }
  const std::vector<std::uint64_t> a = read_vertices(argv[1]);
  const std::vector<std::uint64_t> b = read_vertices(argv[2]);
  if(b.size() < a.size()) {
    std::cerr << argv[2] << " has fewer vertices than " << argv[1] << "\n";
    return 1;
  }
  for(std::size_t i = 0; i < a.size(); ++i) {
    if(a[i] != b[i]) {
      double x, y;
      std::memcpy(&x, &a[i], sizeof x);
      std::memcpy(&y, &b[i], sizeof y);
      std::fprintf(stderr, "vertex %zu, coordinate %zu: %.17g in %s but %.17g in %s\n", i / 3, i % 3, x,
                   argv[1], y, argv[2]);
      return 1;
    }
  }
  std::cout << "all " << a.size() / 3 << " vertices of " << argv[1] << " are bit-identical in " << argv[2]
            << " (which has " << b.size() / 3 << ")\n";
  return 0;
}
