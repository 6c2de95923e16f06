// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Split rules: where on the input edge e a non-flippable NLD sub-edge (a, b) is split, as the
// parameter t of the new vertex on e. `t_a`, `t_b` are the parameters of a and b on e.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_RULES_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_RULES_H

#include <CGAL/Delaunay_mesh/internal/butterfly.h>
#include <CGAL/Delaunay_mesh/internal/candidate_samples.h>
#include <CGAL/Delaunay_mesh/internal/split_intervals.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

struct Split_decision
{
  double t = 0.5;
  bool in_interval = true; // false: no candidate of C_e fell inside I_s
};

/// The parameter in (min(t_a, t_b), max(t_a, t_b)) of the point at fraction `f` of the way from a to b,
/// or the sub-edge's middle if rounding pushed it onto an end.
inline double parameter_between(double t_a, double t_b, double f)
{
  const double t = t_a + (t_b - t_a) * f;
  const double t_min = (std::min)(t_a, t_b), t_max = (std::max)(t_a, t_b);
  if(t > t_min && t < t_max)
    return t;
  return 0.5 * (t_a + t_b);
}

/// Liu et al. 2015, Algorithm 2, with a sharper choice of the point inside I_s:
///  1. a ring distance inside I_s (see `Butterfly::ring`): the triangle at that vertex becomes
///     isosceles, which stops cascades of splits around small angles;
///  2. otherwise the point of I_s nearest to the middle of I_0, kept 10 % of the width of I_s
///     away from its ends (the middle of I_0 balances the two new halves; measured on the
///     libcgal-demo meshes it needs fewer splits than the middle of I_s).
/// The split point is the candidate of C_e nearest to that target if one lies inside I_s (the
/// paper's "take a sample in C_e ∩ I_s"); when C_e has none there, the target itself: the paper's
/// "nearest sample" can land far outside I_s on coarse pools and start long cascades (one obtuse
/// boundary triangle of height 0.01 took 9,718 splits that way, 2 this way).
struct Geometry_aware_split_rule
{
  Split_decision operator()(const Butterfly& w, double t_a, double t_b,
                            const Candidate_samples::Edge_pool& pool) const
  {
    const Split_interval I = best_split_interval(w);
    const double f_lo = I.lo / w.L, f_hi = I.hi / w.L;
    double f_target = 0.5 * (f_lo + f_hi);
    if(I.feasible) {
      bool on_ring = false;
      double best = std::numeric_limits<double>::infinity();
      const double ring_margin = 0.05 * (f_hi - f_lo);
      for(const double x : w.ring) {
        const double f = x / w.L;
        if(!(f > f_lo + ring_margin && f < f_hi - ring_margin))
          continue;
        if(std::abs(f - f_target) < best) {
          best = std::abs(f - f_target);
          f_target = f;
          on_ring = true;
        }
      }
      if(!on_ring) {
        const double margin = 0.1 * (f_hi - f_lo);
        f_target = (std::max)(f_lo + margin, (std::min)(f_hi - margin, 0.5 * (I.lo0 + I.hi0) / w.L));
      }
    }
    const double t_target = parameter_between(t_a, t_b, f_target);
    const double t1 = t_a + (t_b - t_a) * f_lo, t2 = t_a + (t_b - t_a) * f_hi;
    Split_decision d;
    bool inside = false;
    if(I.feasible &&
       pool.nearest((std::min)(t_a, t_b), (std::max)(t_a, t_b), (std::min)(t1, t2), (std::max)(t1, t2),
                    t_target, d.t, inside) &&
       inside)
      return d;
    d.t = t_target;
    d.in_interval = false;
    return d;
  }
};

/// Dyer, Zhang, Möller 2007: split at distance 2^k (delta = 1; the power of two nearest half the
/// sub-edge's length) from an end point that is an input vertex (a first, else b); at the middle if
/// neither is.
struct Dyer_split_rule
{
  Split_decision operator()(double L, bool a_is_input, bool b_is_input, double t_a, double t_b) const
  {
    Split_decision d;
    if(!a_is_input && !b_is_input) {
      d.t = parameter_between(t_a, t_b, 0.5);
      return d;
    }
    const double distance = std::exp2(std::round(std::log2(0.5 * L)));
    const double f = distance / L;
    d.t = parameter_between(t_a, t_b, a_is_input ? f : 1. - f);
    return d;
  }
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_RULES_H
