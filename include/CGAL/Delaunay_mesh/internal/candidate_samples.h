// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The candidate samples C_e of Liu et al. 2015, eq. (1)-(2) and Definition 4:
//
//   rho_v = min( l_min sin(theta_min) / (0.5 + sin(theta_min)), l_min / 2 ),
//   rho_e = 2 rho_v sin(theta_min),
//
// and on each input edge e of length l_e the n_e + 1 points at distance
// rho_v + k (l_e - 2 rho_v) / n_e from its source, k = 0 .. n_e, n_e = ceil((l_e - 2 rho_v) / rho_e):
// the first and last are rho_v from the end vertices and neighbours are at most rho_e apart.
//
// The pools are implicit (an index k, never a stored list) and need no bookkeeping: the vertices
// already inserted on e cut it into sub-edges, and a candidate strictly inside the sub-edge being
// split has, by construction, never been used. "Remove s from C_e" is thus automatic.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_CANDIDATE_SAMPLES_H
#define CGAL_DELAUNAY_MESH_INTERNAL_CANDIDATE_SAMPLES_H

#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>

#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

class Candidate_samples
{
public:
  Candidate_samples() = default;
  Candidate_samples(double l_min, double theta_min)
  {
    const double sin_theta = std::sin(theta_min);
    rho_v_ = (std::min)(l_min * sin_theta / (0.5 + sin_theta), 0.5 * l_min);
    rho_e_ = 2. * rho_v_ * sin_theta;
  }

  double rho_v() const { return rho_v_; }
  double rho_e() const { return rho_e_; }

  /// The candidates of one input edge of length `l_e`.
  struct Edge_pool
  {
    double l_e, first, step; // in units of length from the edge's source
    std::int64_t n;          // candidates are k = 0 .. n

    double parameter(std::int64_t k) const { return (first + double(k) * step) / l_e; }

    /// The candidate strictly inside the open parameter range (t_min, t_max) nearest to
    /// `t_target`, preferring one inside [t_lo, t_hi]; returns false if the range holds none.
    /// `inside` tells whether the chosen one lies in [t_lo, t_hi].
    bool nearest(double t_min, double t_max, double t_lo, double t_hi, double t_target, double& t,
                 bool& inside) const
    {
      const auto clamp_k = [this](double x) { // NaN -> 0; no out-of-range conversion
        return (x > 0.) ? (x < double(n) ? std::int64_t(x) : n) : std::int64_t(0);
      };
      if(step <= 0.) { // a single candidate, at the middle
        t = parameter(0);
        inside = (t >= t_lo && t <= t_hi);
        return t > t_min && t < t_max;
      }
      const double k_real = (t_target * l_e - first) / step;
      const std::int64_t k0 = clamp_k(std::floor(k_real));
      // Candidates strictly inside (t_min, t_max), found by index then checked on the parameter.
      std::int64_t k_min = clamp_k(std::floor((t_min * l_e - first) / step));
      std::int64_t k_max = clamp_k(std::ceil((t_max * l_e - first) / step));
      while(k_min <= k_max && !(parameter(k_min) > t_min)) ++k_min;
      while(k_max >= k_min && !(parameter(k_max) < t_max)) --k_max;
      if(k_min > k_max)
        return false;
      std::int64_t best = -1;
      double best_distance = 0.;
      for(std::int64_t k : {k0, k0 + 1}) {
        k = (std::max)(k_min, (std::min)(k_max, k));
        const double tk = parameter(k);
        const double d = std::abs(tk - t_target);
        if(best < 0 || d < best_distance) {
          best = k;
          best_distance = d;
        }
      }
      t = parameter(best);
      inside = (t >= t_lo && t <= t_hi);
      return true;
    }
  };

  Edge_pool pool(double l_e) const
  {
    Edge_pool p;
    p.l_e = l_e;
    const double inner = l_e - 2. * rho_v_;
    if(!(inner > 0.) || !(rho_e_ > 0.)) {
      p.first = 0.5 * l_e;
      p.step = 0.;
      p.n = 0;
      return p;
    }
    const double n = std::ceil(inner / rho_e_);
    // Past 2^52 candidates the grid is finer than the parameter's own precision.
    p.n = std::int64_t((std::min)(n, 4503599627370496.));
    p.first = rho_v_;
    p.step = inner / double(p.n);
    return p;
  }

private:
  double rho_v_ = 0.;
  double rho_e_ = 0.;
};

/// The candidate samples of the input edges of a mesh (Algorithm 2, line 1).
struct Edge_candidates
{
  Candidate_samples samples;                       ///< rho_v and rho_e
  std::vector<double> lengths;                     ///< l_e, in the order of `edges(tm)`
  std::vector<Candidate_samples::Edge_pool> pools; ///< C_e, in the order of `edges(tm)`
};

/// C_e for every edge e of `tm`, from l_min (its shortest edge) and theta_min (the smallest angle
/// of its triangles), all in the double coordinates `xyz(v)`.
template <class TriangleMesh, class Xyz>
Edge_candidates candidate_samples_of_edges(const TriangleMesh& tm, const Xyz& xyz)
{
  Edge_candidates out;
  double l_min = (std::numeric_limits<double>::max)();
  out.lengths.reserve(num_edges(tm));
  for(const auto e : edges(tm)) {
    const auto h = halfedge(e, tm);
    out.lengths.push_back(std::sqrt(squared_distance_3d(xyz(source(h, tm)), xyz(target(h, tm)))));
    l_min = (std::min)(l_min, out.lengths.back());
  }
  // A triangle's smallest angle (at most pi/3) faces its shortest side; its sine is
  // |u x v| / (|u| |v|) for the two longer sides u, v, so no trigonometry is needed per face.
  double sin_theta_min = 1.;
  for(const auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    const std::array<double, 3> p[3] = {xyz(source(h, tm)), xyz(target(h, tm)), xyz(target(next(h, tm), tm))};
    const double l2[3] = {squared_distance_3d(p[1], p[2]), squared_distance_3d(p[2], p[0]),
                          squared_distance_3d(p[0], p[1])}; // side i faces p[i]
    const int i = int(std::min_element(l2, l2 + 3) - l2);
    const auto& o = p[i];
    const auto& u = p[(i + 1) % 3];
    const auto& v = p[(i + 2) % 3];
    const double ux = u[0] - o[0], uy = u[1] - o[1], uz = u[2] - o[2];
    const double vx = v[0] - o[0], vy = v[1] - o[1], vz = v[2] - o[2];
    const double cx = uy * vz - uz * vy, cy = uz * vx - ux * vz, cz = ux * vy - uy * vx;
    sin_theta_min = (std::min)(sin_theta_min, std::sqrt((cx * cx + cy * cy + cz * cz) /
                                                        (l2[(i + 1) % 3] * l2[(i + 2) % 3])));
  }
  out.samples = Candidate_samples(l_min, std::asin(sin_theta_min));
  out.pools.reserve(out.lengths.size());
  for(const double l_e : out.lengths)
    out.pools.push_back(out.samples.pool(l_e));
  return out;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_CANDIDATE_SAMPLES_H
