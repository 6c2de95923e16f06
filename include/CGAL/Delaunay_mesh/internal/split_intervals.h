// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The intervals of Liu et al. 2015, Figure 7b-g, on the unfolded butterfly, as distances x from a
// along e = (a, b), 0 < x < L:
//
//  I_0  = e ∩ D_acd ∩ D_bcd       both halves (a, s), (s, b) locally Delaunay. D_acd meets the
//                                 axis at a and at X_acd, so I_0 = [X_bcd, X_acd].
//  I_i  = e \ D_i                 wing w_i stays locally Delaunay, D_i the circumdisk of t_i. For
//                                 a wing at a, D_i meets the axis at a and X_i: I_i = [X_i, L];
//                                 for a wing at b, I_i = [0, X_i].
//
// For a boundary edge (no d) both halves keep an opposite angle <= pi/2 iff
// (a - c).(s - c) >= 0 and (b - c).(s - c) >= 0, which gives I_0 = [c_x - c_y^2/(L - c_x),
// (c_x^2 + c_y^2)/c_x]. A boundary wing (a, c) keeps its opposite angle at s <= pi/2 iff s lies
// outside the disk of diameter ac (Thales), i.e. x >= c_x; likewise at b, x <= c_x.
//
// Beyond the paper, wings whose far triangle lies in the same planar region are not counted: if
// the split makes them NLD, a flip repairs them at no cost in vertices.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_INTERVALS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_INTERVALS_H

#include <CGAL/Delaunay_mesh/internal/butterfly.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

struct Split_interval
{
  double lo = 0., hi = 0.;  // the chosen interval I_s, in distance from a
  double lo0 = 0., hi0 = 0.; // I_0
  int wings_kept = 0;       // how many counted wings stay locally Delaunay inside it
  bool feasible = true;     // false if I_0 came out empty in floating point
};

/// The abscissa of the second intersection with the axis y = 0 of the circle through (px, 0), U, V;
/// NaN when the three points are (numerically) collinear.
inline double second_axis_intersection(double px, const Point_2d& U, const Point_2d& V)
{
  const double ux = U.x - px, uy = U.y, vx = V.x - px, vy = V.y;
  const double det = ux * vy - uy * vx;
  const double scale = (std::abs(ux) + std::abs(uy)) * (std::abs(vx) + std::abs(vy));
  if(!(std::abs(det) > 1e-14 * scale))
    return std::numeric_limits<double>::quiet_NaN();
  const double u2 = ux * ux + uy * uy, v2 = vx * vx + vy * vy;
  const double D = (-u2 * vy + v2 * uy) / det;
  return px - D;
}

/// I_s: the sub-interval of I_0 that keeps the most counted wings locally Delaunay (ties: the
/// widest one).
inline Split_interval best_split_interval(const Butterfly& w)
{
  const double inf = std::numeric_limits<double>::infinity();
  const double L = w.L;
  double lo0 = -inf, hi0 = inf;
  if(w.has_d) {
    lo0 = second_axis_intersection(L, w.c, w.d);
    hi0 = second_axis_intersection(0., w.c, w.d);
  } else {
    const double cx = w.c.x, cy = w.c.y;
    if(cx > 0.) hi0 = (cx * cx + cy * cy) / cx;
    if(L - cx > 0.) lo0 = cx - cy * cy / (L - cx);
  }
  if(std::isnan(lo0)) lo0 = -inf;
  if(std::isnan(hi0)) hi0 = inf;
  lo0 = (std::max)(lo0, 0.);
  hi0 = (std::min)(hi0, L);

  Split_interval best;
  best.lo0 = lo0;
  best.hi0 = hi0;
  if(!(lo0 < hi0)) {
    best.lo = best.hi = (std::min)(L, (std::max)(0., 0.5 * (lo0 + hi0)));
    best.feasible = false;
    return best;
  }

  // Wing constraints: lower bounds for the wings at a (w1, w4), upper bounds for those at b (w2, w3).
  double bound[4];
  bool counted[4];
  for(int i = 0; i < 4; ++i) {
    counted[i] = false;
    const Point_2d& apex = wings[std::size_t(i)].apex_is_c ? w.c : w.d;
    switch(w.wing[i]) {
      case Wing_kind::INTERIOR: bound[i] = second_axis_intersection(wings[std::size_t(i)].end_is_a ? 0. : L, apex, w.x[i]); break;
      case Wing_kind::BOUNDARY: bound[i] = apex.x; break;
      default: continue;
    }
    counted[i] = !std::isnan(bound[i]);
  }

  best.lo = lo0;
  best.hi = hi0;
  best.wings_kept = -1;
  for(int subset = 0; subset < 16; ++subset) {
    double lo = lo0, hi = hi0;
    int kept = 0;
    bool valid = true;
    for(int i = 0; i < 4 && valid; ++i) {
      if(!(subset & (1 << i)))
        continue;
      if(!counted[i]) { valid = false; break; }
      ++kept;
      if(wings[std::size_t(i)].end_is_a) lo = (std::max)(lo, bound[i]);
      else hi = (std::min)(hi, bound[i]);
    }
    if(!valid || !(lo < hi))
      continue;
    if(kept > best.wings_kept || (kept == best.wings_kept && hi - lo > best.hi - best.lo)) {
      best.lo = lo;
      best.hi = hi;
      best.wings_kept = kept;
    }
  }
  return best;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_INTERVALS_H
