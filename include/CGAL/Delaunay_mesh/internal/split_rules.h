// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Split rules: where on the input edge e a non-flippable NLD sub-edge (a, b) is split, as the
// parameter t of the new vertex on e.
//
// Every rule is a policy with one signature,
//
//     Split_decision operator()(const Split_profile& p) const;
//
// over a split profile: the unfolded butterfly of (a, b) (butterfly.h), the parameters t_a, t_b of
// a and b on e, which of a, b are input vertices, the length of e and its candidate pool C_e
// (candidate_samples.h). Rules only propose a parameter, computed in double precision; the driver
// (refinement.h) checks that it lies strictly inside the sub-edge, constructs the point from e's
// input end points, and lets the exact predicates decide everything afterwards.
//
// The built-in models, named by `Split_rule`:
//   Adaptive_split_rule        the default: a few candidate points scored by a look-ahead
//   Geometry_aware_split_rule  Liu et al. 2015, Algorithm 2 (with a ring target)
//   Dyer_split_rule            Dyer, Zhang, Möller 2007 (power-of-two distances)
//   Midpoint_split_rule        the sub-edge's middle, clamped into I_s

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_RULES_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_RULES_H

#include <CGAL/Delaunay_mesh/internal/butterfly.h>
#include <CGAL/Delaunay_mesh/internal/candidate_samples.h>
#include <CGAL/Delaunay_mesh/internal/split_intervals.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <limits>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// What a split rule sees of the sub-edge (a, b) to split, a part of input edge e.
struct Split_profile
{
  const Butterfly& butterfly;               ///< (a, b) unfolded: a = (0, 0), b = (L, 0)
  double t_a, t_b;                          ///< parameters of a and b on e
  bool a_is_input, b_is_input;              ///< whether a, b are input vertices (ends of e)
  double l_e;                               ///< length of e, in the butterfly's units
  const Candidate_samples::Edge_pool& pool; ///< C_e
  int off_pool_splits;                      ///< splits made so far on e at points not in C_e
  /// If the driver stores rounded points: for a parameter t on e, whether the point stored for t
  /// would be collinear with a, c or with b, d (a zero-area triangle), by the traits' exact
  /// predicates on that point. Null when points are stored exactly (never degenerate then).
  const std::function<bool(double)>* makes_degenerate_triangle = nullptr;
  /// The exact look-ahead, if the driver offers one: for a parameter t on e and a limit k in
  /// [1, 6], how many of the six edges a split at the point stored for t would make or change are
  /// NLD, by the traits' exact predicates on the points that would be stored, the count stopped
  /// once it reaches k (a number >= k then; a large number if that point would make a degenerate
  /// triangle).
  const std::function<int(double, int)>* exact_look_ahead = nullptr;

  double L() const { return butterfly.L; }
  /// The parameter on e of the point at distance x from a.
  double parameter_at(double x) const { return t_a + (t_b - t_a) * (x / butterfly.L); }
};

struct Split_decision
{
  double t = 0.5;
  bool in_interval = true; // false: the point lies outside I_s (a "candidate miss")
  bool on_pool = false;    // true: t is a candidate of C_e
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

/// The candidate of C_e strictly inside the sub-edge nearest to `t_target`, preferring one inside
/// the parameter range [t1, t2] (either order); false if the sub-edge holds none.
inline bool nearest_candidate(const Split_profile& p, double t_target, double t1, double t2, double& t, bool& inside)
{
  return p.pool.nearest((std::min)(p.t_a, p.t_b), (std::max)(p.t_a, p.t_b), (std::min)(t1, t2), (std::max)(t1, t2),
                        t_target, t, inside);
}

/// Liu et al. 2015, Algorithm 2, with a sharper choice of the point inside I_s:
///  1. a ring distance inside I_s (see `Butterfly::ring`): the triangle at that vertex becomes
///     isosceles, which stops cascades of splits around small angles;
///  2. otherwise the point of I_s nearest to the middle of I_0, kept 10 % of the width of I_s
///     away from its ends (the middle of I_0 balances the two new halves).
/// The split point is the candidate of C_e nearest to that target if one lies inside I_s (the
/// paper's "take a sample in C_e ∩ I_s"); when C_e has none there, the target itself: the paper's
/// "nearest sample" can land far outside I_s on coarse pools and start long cascades. (The
/// measurements behind both choices: the user manual, section "Measurements behind the design
/// choices".)
struct Geometry_aware_split_rule
{
  Split_decision operator()(const Split_profile& p) const
  {
    const Butterfly& w = p.butterfly;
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
    const double t_target = parameter_between(p.t_a, p.t_b, f_target);
    Split_decision d;
    bool inside = false;
    if(I.feasible && nearest_candidate(p, t_target, p.parameter_at(I.lo), p.parameter_at(I.hi), d.t, inside) && inside) {
      d.on_pool = true;
      return d;
    }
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
  Split_decision operator()(const Split_profile& p) const
  {
    Split_decision d;
    d.in_interval = false;
    if(!p.a_is_input && !p.b_is_input) {
      d.t = parameter_between(p.t_a, p.t_b, 0.5);
      return d;
    }
    const double L = p.L();
    const double distance = std::exp2(std::round(std::log2(0.5 * L)));
    const double f = distance / L;
    d.t = parameter_between(p.t_a, p.t_b, p.a_is_input ? f : 1. - f);
    return d;
  }
};

/// The middle of the sub-edge if it lies in I_s, else the end of I_s nearest to it (kept 5 % of
/// the width of I_s inside); the middle when I_0 is empty in floating point.
struct Midpoint_split_rule
{
  Split_decision operator()(const Split_profile& p) const
  {
    const Butterfly& w = p.butterfly;
    const Split_interval I = best_split_interval(w);
    Split_decision d;
    double x = 0.5 * w.L;
    if(I.feasible) {
      const double margin = 0.05 * (I.hi - I.lo);
      x = (std::max)(I.lo + margin, (std::min)(I.hi - margin, x));
    } else
      d.in_interval = false;
    d.t = parameter_between(p.t_a, p.t_b, x / w.L);
    return d;
  }
};

// --- the look-ahead ----------------------------------------------------------------------------

/// cot of the angle at P of the triangle (P, U, V), in the plane; +inf if degenerate.
inline double cot_at(const Point_2d& P, const Point_2d& U, const Point_2d& V)
{
  const double ux = U.x - P.x, uy = U.y - P.y, vx = V.x - P.x, vy = V.y - P.y;
  const double cross = std::abs(ux * vy - uy * vx);
  const double dot = ux * vx + uy * vy;
  if(!(cross > 0.))
    return dot >= 0. ? std::numeric_limits<double>::infinity() : -std::numeric_limits<double>::infinity();
  return dot / cross;
}

/// How many of the six edges a split of the butterfly at distance x from a makes or changes — the
/// two halves (a, s), (s, b) and the four wings — would be non-locally Delaunay, judged in the
/// unfolded plane (interior: cot + cot < 0; boundary: the opposite angle is obtuse). The two
/// spokes (s, c), (s, d) are always locally Delaunay (their opposite angles are angles of the
/// triangles a b c and b a d at a and b).
inline int nld_edges_after_split(const Butterfly& w, double x)
{
  const Point_2d A{0., 0.}, B{w.L, 0.}, S{x, 0.};
  int n = 0;
  // halves
  for(int half = 0; half < 2; ++half) {
    const Point_2d& U = half == 0 ? A : S;
    const Point_2d& V = half == 0 ? S : B;
    double c = cot_at(w.c, U, V);
    if(w.has_d)
      c += cot_at(w.d, U, V);
    if(c < 0.)
      ++n;
  }
  // wings w1 = (a, c), w2 = (c, b), w3 = (b, d), w4 = (d, a)
  for(int i = 0; i < 4; ++i) {
    if(w.wing[i] == Wing_kind::ABSENT)
      continue;
    const Point_2d& end = wings[std::size_t(i)].end_is_a ? A : B;
    const Point_2d& apex = wings[std::size_t(i)].apex_is_c ? w.c : w.d;
    double c = cot_at(S, end, apex);
    if(w.wing[i] == Wing_kind::INTERIOR)
      c += cot_at(w.x[i], end, apex);
    if(c < 0.)
      ++n;
  }
  return n;
}

/// The default rule. Each split weighs a few candidate points x of the sub-edge (distance from a)
/// by a look-ahead and takes the best:
///  - the middle of the sub-edge, and the point of I_s nearest to it (kept 1 % of the width of
///    I_s inside: at an end of I_s an angle sum is exactly pi, and 5 %, the midpoint rule's margin,
///    took 3 % more splits on the 116 libcgal-demo meshes);
///  - isosceles distances: the ring distances of `Butterfly::ring`, and |ac|, |ad| from a, |bc|,
///    |bd| from b;
///  - "Dyer points": the two distances 2^k and 2^(k+1) from the end of the input edge the sub-edge
///    is closer to, 2^k <= the distance of its middle < 2^(k+1). Splits of different input edges at
///    a common input vertex then land on common circles around it, and the triangles between two
///    circles are isosceles trapezoids, cocircular, thus locally Delaunay.
/// The score of x is the number of the six edges the split makes or changes that would be NLD
/// afterwards — by the driver's exact look-ahead on the point that would be stored when the profile
/// offers one, else in the unfolded plane (`nld_edges_after_split()`) — plus
/// 0.4 (0.5 - min(x, L - x) / L): the fewest NLD edges first, then the most balanced halves. The
/// best-scored candidate whose stored point makes no zero-area triangle is taken (the profile's
/// exact test, with rounded points). Candidates closer than 2 % of L to an end are not considered.
/// (Scoring in the unfolded plane only is cheaper but cascaded on the needle pair of
/// fuzz/regressions with Epeck.) With `protect_angle` > 0 (the
/// driver's last resort, never the first run), the Dyer points of a sub-edge at an input vertex
/// whose angle is smaller get 3 off their score.
///
/// Preferring the ring and Dyer points over the look-ahead everywhere, or protecting small angles
/// in the first run, wins on some CAD meshes and loses on the organic ones; hence the last resort
/// instead. (The measurements behind these choices: the user manual, section "Measurements behind
/// the design choices".)
struct Adaptive_split_rule
{
  /// Protection of small angles: when an end of the sub-edge is an input vertex whose angle in the
  /// butterfly is below `protect_angle` (radians), the Dyer points get `protect_bonus` off their
  /// score. 0: no protection (the default rule).
  double protect_angle = 0.;
  double protect_bonus = 3.;

  Split_decision operator()(const Split_profile& p) const
  {
    const Butterfly& w = p.butterfly;
    const double L = w.L;
    const Split_interval I = best_split_interval(w);

    std::array<double, 16> c{};
    std::array<double, 16> bonus{};
    int n = 0;
    const auto add = [&](double x, double b) {
      if(n < int(c.size()) && x > 0.02 * L && x < 0.98 * L) {
        bonus[std::size_t(n)] = b;
        c[std::size_t(n++)] = x;
      }
    };
    add(0.5 * L, 0.);
    if(I.feasible) {
      const double margin = 0.01 * (I.hi - I.lo);
      add((std::max)(I.lo + margin, (std::min)(I.hi - margin, 0.5 * L)), 0.);
    }
    for(const double x : w.ring)
      if(std::isfinite(x))
        add(x, 0.);
    // Isosceles distances: |ac|, |ad| from a and |bc|, |bd| from b.
    for(int side = 0; side < (w.has_d ? 2 : 1); ++side) {
      const Point_2d& q = side == 0 ? w.c : w.d;
      add(std::hypot(q.x, q.y), 0.);
      add(L - std::hypot(L - q.x, q.y), 0.);
    }
    // Distances 2^k from the end of e the sub-edge is closer to (in the butterfly's units, which
    // differ from the mesh's by a power of two: powers of two stay powers of two).
    const bool from_source = 0.5 * (p.t_a + p.t_b) <= 0.5;
    const double d_a = (from_source ? p.t_a : 1. - p.t_a) * p.l_e; // distance of a from that end
    const double d_b = (from_source ? p.t_b : 1. - p.t_b) * p.l_e;
    const double d_mid = 0.5 * (d_a + d_b);
    double dyer_bonus = 0.;
    if(protect_angle > 0.) {
      const bool near_is_a = from_source ? p.t_a < p.t_b : p.t_a > p.t_b;
      if(near_is_a ? p.a_is_input : p.b_is_input) {
        const auto angle_at = [&](const Point_2d& q) {
          return near_is_a ? std::atan2(std::abs(q.y), q.x) : std::atan2(std::abs(q.y), L - q.x);
        };
        double angle = angle_at(w.c);
        if(w.has_d)
          angle = (std::min)(angle, angle_at(w.d));
        if(angle < protect_angle)
          dyer_bonus = protect_bonus;
      }
    }
    if(d_mid > 0. && d_a != d_b) {
      const double k = std::floor(std::log2(d_mid));
      for(const double kk : {k, k + 1.})
        add((std::exp2(kk) - d_a) / (d_b - d_a) * L, dyer_bonus); // d_a -> 0, d_b -> L
    }

    // The score of candidate i is (nld_i + unbalance_i) - bonus_i, unbalance_i = 0.4 (0.5 -
    // balance_i), and nld_i >= 0, so penalty_i = unbalance_i - bonus_i bounds it from below (also
    // in floating point: rounding is monotonic). The look-ahead, the expensive part, is made in the
    // order of the penalties, and stops once no candidate left can beat the best so far (ties go
    // to the earlier candidate, as in a stable sort of the scores): the same choice as scoring
    // every candidate. The exact look-ahead of a candidate also stops counting at the first count
    // with which it could not beat the best so far (its score is then not known, only that it
    // loses).
    std::array<double, 16> unbalance{}, penalty{};
    const auto score_with = [&](int i, int nld) {
      return double(nld) + unbalance[std::size_t(i)] - bonus[std::size_t(i)];
    };
    const auto score_of = [&](int i, int limit) {
      const double x = c[std::size_t(i)];
      const int nld = p.exact_look_ahead ? (*p.exact_look_ahead)(parameter_between(p.t_a, p.t_b, x / L), limit)
                                         : nld_edges_after_split(w, x);
      return score_with(i, nld);
    };
    std::array<int, 16> order{};
    for(int i = 0; i < n; ++i) {
      const double x = c[std::size_t(i)];
      const double balance = (std::min)(x, L - x) / L; // (0, 0.5]
      unbalance[std::size_t(i)] = 0.4 * (0.5 - balance);
      penalty[std::size_t(i)] = unbalance[std::size_t(i)] - bonus[std::size_t(i)];
      order[std::size_t(i)] = i;
    }
    std::stable_sort(order.begin(), order.begin() + n,
                     [&penalty](int i, int j) { return penalty[std::size_t(i)] < penalty[std::size_t(j)]; });
    std::array<double, 16> score{};
    std::array<bool, 16> scored{};
    int best = -1;
    const auto beats_best = [&](int i, double s_i) {
      return best < 0 || s_i < score[std::size_t(best)] || (s_i == score[std::size_t(best)] && i < best);
    };
    constexpr int full_count = 6; // the two halves and the four wings
    for(int k = 0; k < n; ++k) {
      const int i = order[std::size_t(k)];
      if(best >= 0 && (penalty[std::size_t(i)] > score[std::size_t(best)] ||
                       (penalty[std::size_t(i)] == score[std::size_t(best)] && i > best)))
        break; // i and every candidate after it score at least as much, and come later on ties
      int limit = 1; // the smallest count with which i would not beat the best (full_count: any)
      while(limit < full_count && beats_best(i, score_with(i, limit)))
        ++limit;
      score[std::size_t(i)] = score_of(i, limit);
      // a count that reached the limit (below the full count) is only a bound: i loses
      scored[std::size_t(i)] = limit == full_count || score[std::size_t(i)] < score_with(i, limit);
      if(beats_best(i, score[std::size_t(i)]))
        best = i;
    }
    double best_x = n > 0 ? c[std::size_t(best)] : 0.5 * L;
    if(p.makes_degenerate_triangle && n > 0 &&
       (*p.makes_degenerate_triangle)(parameter_between(p.t_a, p.t_b, best_x / L))) {
      // The best makes a zero-area triangle (rounded points): the next best, over all candidates.
      std::array<int, 16> rank{};
      for(int i = 0; i < n; ++i) {
        if(!scored[std::size_t(i)])
          score[std::size_t(i)] = score_of(i, full_count);
        rank[std::size_t(i)] = i;
      }
      std::stable_sort(rank.begin(), rank.begin() + n,
                       [&score](int i, int j) { return score[std::size_t(i)] < score[std::size_t(j)]; });
      for(int k = 1; k < n; ++k) {
        const double x = c[std::size_t(rank[std::size_t(k)])];
        if(!(*p.makes_degenerate_triangle)(parameter_between(p.t_a, p.t_b, x / L))) {
          best_x = x;
          break;
        }
      }
    }
    Split_decision d;
    d.t = parameter_between(p.t_a, p.t_b, best_x / L);
    d.in_interval = I.feasible && best_x >= I.lo && best_x <= I.hi;
    return d;
  }
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_RULES_H
