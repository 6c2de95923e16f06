// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// dm_surface_distance IN.off OUT.off [--ulps K]: a test helper of the command-line tool (not
// installed), independent of the package's code. For every vertex of OUT.off that is not a vertex
// of IN.off (bit for bit), the exact distance (rational arithmetic) to the nearest edge of IN.off;
// prints how many lie exactly on an input edge and the largest distance, absolute and relative to
// the shortest edge of OUT.off at that vertex. With --ulps K, exits 1 if a new vertex is farther
// from every input edge than K * |(ulp(m_0), ulp(m_1), ulp(m_2))|, m_i the largest magnitude of
// coordinate i among the vertex and the two ends of its nearest input edge.

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Cartesian_converter.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <limits>
#include <set>
#include <string>
#include <vector>

namespace {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Simple_cartesian<CGAL::Exact_rational> EK;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

Mesh read(const char* path)
{
  Mesh m;
  std::ifstream in(path);
  if(!in || !CGAL::IO::read_OFF(in, m) || is_empty(m)) {
    std::cerr << path << ": cannot read as an OFF mesh\n";
    std::exit(2);
  }
  return m;
}

double ulp(double x)
{
  const double a = std::abs(x);
  return std::nextafter(a, std::numeric_limits<double>::infinity()) - a;
}

// Approximate distance from p to segment ab in double (for the pre-selection only).
double approximate_distance(const K::Point_3& p, const K::Point_3& a, const K::Point_3& b)
{
  return std::sqrt(CGAL::to_double(CGAL::squared_distance(p, K::Segment_3(a, b))));
}

} // namespace

int main(int argc, char** argv)
{
  if(argc != 3 && !(argc == 5 && std::strcmp(argv[3], "--ulps") == 0)) {
    std::cerr << "usage: dm_surface_distance IN.off OUT.off [--ulps K]\n";
    return 2;
  }
  const double k_ulps = argc == 5 ? std::atof(argv[4]) : -1.;
  const Mesh in = read(argv[1]), out = read(argv[2]);
  std::set<std::array<double, 3> > input_points;
  for(const auto v : vertices(in)) {
    const auto& p = in.point(v);
    input_points.insert({{p.x(), p.y(), p.z()}});
  }
  std::vector<std::pair<K::Point_3, K::Point_3> > input_edges;
  for(const auto e : edges(in))
    input_edges.emplace_back(in.point(source(halfedge(e, in), in)), in.point(target(halfedge(e, in), in)));

  const CGAL::Cartesian_converter<K, EK> to_exact;
  std::size_t n_new = 0, n_on_edge = 0, n_over = 0;
  double largest = 0., largest_relative = 0.;
  for(const auto v : vertices(out)) {
    const K::Point_3& p = out.point(v);
    if(input_points.count({{p.x(), p.y(), p.z()}}))
      continue;
    ++n_new;
    // Candidates: the edges whose approximate distance is within the error of the approximation
    // of the smallest one; then exact distances among them.
    std::vector<double> approx(input_edges.size());
    double best = std::numeric_limits<double>::infinity();
    for(std::size_t i = 0; i < input_edges.size(); ++i) {
      approx[i] = approximate_distance(p, input_edges[i].first, input_edges[i].second);
      best = (std::min)(best, approx[i]);
    }
    EK::FT best_exact = -1;
    std::size_t best_edge = 0;
    for(std::size_t i = 0; i < input_edges.size(); ++i) {
      const auto& ab = input_edges[i];
      double scale = 0.;
      for(int c = 0; c < 3; ++c)
        scale = (std::max)({scale, std::abs(p[c]), std::abs(ab.first[c]), std::abs(ab.second[c])});
      if(approx[i] > best + 1e-12 * scale + 1e-300)
        continue;
      const EK::FT d2 = CGAL::squared_distance(to_exact(p), EK::Segment_3(to_exact(ab.first), to_exact(ab.second)));
      if(best_exact < 0 || d2 < best_exact) {
        best_exact = d2;
        best_edge = i;
      }
    }
    const double distance = std::sqrt(CGAL::to_double(best_exact));
    if(best_exact == 0)
      ++n_on_edge;
    double shortest = std::numeric_limits<double>::infinity();
    for(const auto h : CGAL::halfedges_around_target(v, out))
      shortest = (std::min)(shortest, std::sqrt(CGAL::to_double(CGAL::squared_distance(p, out.point(source(h, out))))));
    largest = (std::max)(largest, distance);
    largest_relative = (std::max)(largest_relative, distance / shortest);
    if(k_ulps >= 0.) {
      const auto& ab = input_edges[best_edge];
      double u[3];
      for(int c = 0; c < 3; ++c)
        u[c] = ulp((std::max)({std::abs(p[c]), std::abs(ab.first[c]), std::abs(ab.second[c])}));
      const EK::FT bound = EK::FT(k_ulps) * EK::FT(k_ulps) *
                           (EK::FT(u[0]) * EK::FT(u[0]) + EK::FT(u[1]) * EK::FT(u[1]) + EK::FT(u[2]) * EK::FT(u[2]));
      if(best_exact > bound) {
        if(n_over++ < 5)
          std::cerr << std::setprecision(17) << "vertex " << std::size_t(v) << " (" << p << ") is " << distance
                    << " from every input edge: more than " << k_ulps << " ulp\n";
      }
    }
  }
  std::cout << argv[2] << ": " << n_new << " new vertices, " << n_on_edge
            << " exactly on an input edge; largest distance " << largest << " (" << largest_relative
            << " of the shortest edge there)";
  if(k_ulps >= 0.)
    std::cout << "; " << n_over << " farther than " << k_ulps << " ulp";
  std::cout << "\n";
  return n_over == 0 ? 0 : 1;
}
