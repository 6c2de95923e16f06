/*
 * Copyright (c) 2026 The Delaunay_mesh developers.
 * SPDX-License-Identifier: LGPL-3.0-or-later
 *
 * Type-I removable vertices (Liu et al. 2015, Definition 5, Figure 9): v is removable through the
 * half-edge collapse v -> w if, after the collapse, every edge is still locally Delaunay. Only the
 * triangles of the new star of w change, so it suffices to test
 *   - its spokes (w, x): the two angles facing them in the new star (gamma_j1 + gamma_j2 <= pi),
 *   - the link edges (x, y) of the triangles that come from the star of v: the new angle at w and
 *     the unchanged angle across (alpha_i + beta_i <= pi),
 * with the boundary variants (one angle, <= pi/2). The collapse must also keep the surface a
 * 2-manifold of the same topology (link condition, boundary vertices only along the boundary),
 * leave no triangle degenerate, and not fold the surface onto itself (see "Fold-overs" below).
 * Every test is an exact predicate on existing points: a collapse moves no point, so exact kernels
 * work unchanged.
 *
 * Fold-overs (on thin parts, a collapse can put a new triangle back to back with a neighbour: the
 * result is still Delaunay but no longer an embedded surface). A removal replaces the triangles of
 * the star of v by new triangles filling the same hole, the polygon of v's ring. It is accepted
 * only if
 *   (a) each new triangle agrees with every old triangle (v, x, y) with which it shares a side
 *       (x, y) of the hole: their normals have a positive dot product (`Normal_agreement_3`). In
 *       the plane, these are the old triangles a new one is sure to overlap, near that side: for a
 *       collapse v -> w, the triangle (v, x, y) it comes from, and for the two new triangles at
 *       the merged edges (w, a) and (w, b), also the vanishing triangle (v, w, a) or (w, v, b);
 *   (b) it makes no new folded edge: an edge is folded when the dihedral angle between its two
 *       triangles is below 30 degrees (they lie nearly back to back, their normals more than
 *       150 degrees apart; decided exactly by `Is_folded_3`). Every edge whose triangles change
 *       is tested (the sides of the hole against the triangles outside, and the edges inside
 *       it); one that is folded is accepted only if an edge it replaces (the same side before,
 *       the spoke (v, x) for (w, x), either of the two edges merged into one) was folded
 *       already; a diagonal flipped inside the hole is new and never may be. So the number of
 *       folded edges never grows: a mesh without one keeps none, and right angles (90 degrees,
 *       rounded either way by a rotation) stay far from the threshold.
 *
 *          x ----- y                 x ----- y
 *         / \     / \               / \     / \
 *        /   \   /   \      =>     /   \   /   \
 *       a --- v ---> w            a --------- w
 *        \   / \     /             \         /
 *         \ /   \   /               \       /
 *          b ----- .                 b ----- .
 */

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_REMOVABILITY_H
#define CGAL_DELAUNAY_MESH_INTERNAL_REMOVABILITY_H

#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>
#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <CGAL/Simple_cartesian.h>
#include <CGAL/centroid.h>
#include <CGAL/squared_distance_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The conditions shared by both types of removal: v is not fixed; a vertex on the boundary or on
/// feature edges lies on exactly two of them and is removed along one; the collapse does not merge
/// two line edges into one (at an apex of the edge whose both edges to v and w are on lines). (The link condition, which
/// keeps a 2-manifold of the same topology, is tested last by the callers: it is the dearest test.)
template <class TriangleMesh, class IsFixed, class IsFeature>
bool collapse_is_allowed(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g,
                         const TriangleMesh& tm, const IsFixed& is_fixed, const IsFeature& is_feature)
{
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  const auto v = source(g, tm);
  if(is_fixed(v))
    return false;
  std::size_t n_lines = 0;
  bool g_on_line = false;
  for(const halfedge_descriptor h : CGAL::halfedges_around_target(v, tm)) {
    if(is_border_edge(h, tm) || is_feature(edge(h, tm))) {
      ++n_lines;
      if(edge(h, tm) == edge(g, tm))
        g_on_line = true;
    }
  }
  if(!(n_lines == 0 || (n_lines == 2 && g_on_line)))
    return false;
  // The collapse merges (v, a) and (w, a) at the apex a of each triangle of (v, w): if both are
  // on lines, a would lose one of its line edges (and a corner could become removable).
  const auto on_line = [&](halfedge_descriptor h) { return is_border_edge(h, tm) || is_feature(edge(h, tm)); };
  for(const halfedge_descriptor h : {g, opposite(g, tm)})
    if(!is_border(h, tm) && on_line(next(h, tm)) && on_line(prev(h, tm)))
      return false;
  return true;
}

/// Whether the collapse of the edge of `g` (source v removed, target w kept) may move w
/// (`Placement::OPTIMAL`), and where: `false` if w is fixed, or lies on a boundary or feature line
/// other than along the edge (it then keeps its point: a half-edge collapse). Otherwise
/// `*anywhere` tells whether w may go anywhere (v and w on no line) or only on the segment
/// [v, w] (both on the same line, which the edge follows).
template <class TriangleMesh, class IsFixed, class IsFeature>
bool may_move(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g, const TriangleMesh& tm,
              const IsFixed& is_fixed, const IsFeature& is_feature, bool* anywhere)
{
  const auto go = opposite(g, tm);
  if(!collapse_is_allowed(go, tm, is_fixed, is_feature))
    return false; // w fixed, a corner of lines, or on a line the edge does not follow
  const bool on_line = is_border_edge(g, tm) || is_feature(edge(g, tm));
  *anywhere = !on_line;
  if(!on_line) // then w is on no line; v must be on none either
    for(const auto h : CGAL::halfedges_around_target(source(g, tm), tm))
      if(is_border_edge(h, tm) || is_feature(edge(h, tm)))
        return false;
  return true;
}

/// Whether the triangles (p, q, r) and (q, p, s), sharing the edge pq, are folded: their dihedral
/// angle at pq is below 30 degrees (`Is_folded_3`, exact).
template <class Traits, class Point>
bool is_folded(const Point& p, const Point& q, const Point& r, const Point& s, const Traits& traits)
{
  return traits.is_folded_3_object()(p, q, r, s);
}

/// Whether the edge of `h` is folded in `tm` (false for a boundary edge).
template <class TriangleMesh, class VertexPointMap, class Traits>
bool is_folded_edge(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor h, const TriangleMesh& tm,
                    const VertexPointMap& vpm, const Traits& traits)
{
  const auto o = opposite(h, tm);
  if(is_border(h, tm) || is_border(o, tm))
    return false;
  return is_folded(get(vpm, source(h, tm)), get(vpm, target(h, tm)), get(vpm, target(next(h, tm), tm)),
                   get(vpm, target(next(o, tm), tm)), traits);
}

/// Whether the edge (a, b) exists in `tm` and is folded.
template <class TriangleMesh, class VertexPointMap, class Traits>
bool is_folded_edge(typename boost::graph_traits<TriangleMesh>::vertex_descriptor a,
                    typename boost::graph_traits<TriangleMesh>::vertex_descriptor b, const TriangleMesh& tm,
                    const VertexPointMap& vpm, const Traits& traits)
{
  const auto h = halfedge(a, b, tm);
  return h.second && is_folded_edge(h.first, tm, vpm, traits);
}

/// Which exact test of the new star decided that is_type_I_collapse() fails, when it was one on a
/// side of the hole or on a spoke: the vertices it was made on, so that the same collapse (of the
/// same edge to the same point) can later be shown to fail again by that one test, as long as the
/// two triangles it involves are still there (type_I_collapse_fails_again()).
///   SIDE:  the new triangle (w, b, a) from the face (a, center, b) is degenerate or turned against
///          it (condition (a));
///   SPOKE: the new spoke (w, a) between the new triangles (w, a, b), from the face (b, center, a),
///          and (w, c, a), from the face (a, other_center, c), is not locally Delaunay.
/// `center_is_v` and `other_center_is_v` tell which of v and w each face is around.
template <class VertexDescriptor>
struct Type_I_failure
{
  enum Kind { NONE, SIDE, SPOKE } kind = NONE;
  VertexDescriptor a, b, c;
  bool center_is_v = false, other_center_is_v = false;
};

/// Condition (a) on a side (y, x) of the hole: the new triangle (w, y, x), w at `pw`, is
/// degenerate or not turned as the old triangle (center, y, x) it comes from.
template <class Traits, class Point>
bool side_turns_over(const Point& pw, const Point& py, const Point& px, const Point& pcenter, const Traits& traits)
{
  return traits.collinear_3_object()(pw, py, px) ||
         traits.normal_agreement_3_object()(pcenter, pw, py, px) != CGAL::POSITIVE;
}

/// The new spoke (w, x), w at `pw`, between the new triangles (w, x, r) and (w, s, x): not locally
/// Delaunay.
template <class Traits, class Point>
bool spoke_is_not_delaunay(const Point& pw, const Point& px, const Point& pr, const Point& ps, const Traits& traits)
{
  return traits.cotangent_sum_sign_3_object()(pw, px, pr, ps) == CGAL::NEGATIVE;
}

/// Whether the face (a, center, b) exists, as the triangle of the half-edge a -> center.
template <class TriangleMesh>
bool has_face(typename boost::graph_traits<TriangleMesh>::vertex_descriptor a,
              typename boost::graph_traits<TriangleMesh>::vertex_descriptor center,
              typename boost::graph_traits<TriangleMesh>::vertex_descriptor b, const TriangleMesh& tm)
{
  const auto h = halfedge(a, center, tm);
  return h.second && !is_border(h.first, tm) && target(next(h.first, tm), tm) == b;
}

/// Whether the collapse of the edge of `g` (to `*new_point`, or a half-edge collapse) fails for the
/// reason `why` recorded by an earlier is_type_I_collapse() of the same edge and point, in the mesh
/// as it is now: its faces are still there (so the new star still has the triangles that test is
/// made on, and makes it) and the exact test, made again on the current points, fails again. Then
/// is_type_I_collapse() would return false; when this returns false, nothing is known.
template <class TriangleMesh, class VertexPointMap, class Traits>
bool type_I_collapse_fails_again(
    typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g, const TriangleMesh& tm,
    const VertexPointMap& vpm, const Traits& traits,
    const Type_I_failure<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>& why,
    const typename boost::property_traits<VertexPointMap>::value_type* new_point = nullptr)
{
  typedef Type_I_failure<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> Failure;
  const auto v = source(g, tm), w = target(g, tm);
  const bool moved = (new_point != nullptr);
  const auto in_ring = [&](typename boost::graph_traits<TriangleMesh>::vertex_descriptor x) { return x != v && x != w; };
  if(!in_ring(why.a) || !in_ring(why.b) || (why.kind == Failure::SPOKE && !in_ring(why.c)))
    return false; // not a vertex of the new star's ring any more
  const auto& pw = moved ? *new_point : get(vpm, w);
  const auto center = why.center_is_v ? v : w;
  if(why.kind == Failure::SIDE) {
    if(!(moved || why.center_is_v) || !has_face(why.a, center, why.b, tm))
      return false;
    return side_turns_over(pw, get(vpm, why.b), get(vpm, why.a), get(vpm, center), traits);
  }
  if(why.kind == Failure::SPOKE) {
    const auto other_center = why.other_center_is_v ? v : w;
    if(!has_face(why.b, center, why.a, tm) || !has_face(why.a, other_center, why.c, tm))
      return false;
    // the spoke is tested when its triangles change: w moves, one of them comes from v's star, or
    // it is the spoke to an apex of the collapsed edge
    const bool apex = (!is_border(g, tm) && target(next(g, tm), tm) == why.a) ||
                      (!is_border(opposite(g, tm), tm) && target(next(opposite(g, tm), tm), tm) == why.a);
    if(!(moved || why.center_is_v || why.other_center_is_v || apex))
      return false;
    return spoke_is_not_delaunay(pw, get(vpm, why.a), get(vpm, why.b), get(vpm, why.c), traits);
  }
  return false;
}

/// Whether the half-edge collapse of `g` (its source v removed, its target w kept where it is) keeps
/// the mesh a Delaunay mesh, manifold, of the same topology, without degenerate triangles and
/// without a new fold-over (conditions (a) and (b) at the top of this file).
/// `is_fixed(v)` forbids removing v; `is_feature(e)` marks constrained edges, along which alone a
/// vertex with exactly two of them may be removed (like a boundary vertex along the boundary).
///
/// With `new_point`, the collapse of the edge of `g` to that point instead (the placement
/// `Placement::OPTIMAL`: w is kept and moved there; the caller checks that w may move, see
/// `may_move()`). The hole is then the union of the stars of v and w, fanned from the new point, and
/// every test above is made on all of its triangles, with the stored coordinates of `*new_point`:
/// each new triangle is proper and agrees with the old one it comes from (that of v or of w), every
/// link edge and every spoke is locally Delaunay and no more folded than the edge it replaces, and
/// the new triangles at the two merged spokes agree with the two vanishing triangles of (v, w)
/// (`Orientation_along_normal_3`, as they share only one vertex).
template <class TriangleMesh, class VertexPointMap, class Traits, class IsFixed, class IsFeature>
bool is_type_I_collapse(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g,
                        const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                        const IsFixed& is_fixed, const IsFeature& is_feature,
                        const typename boost::property_traits<VertexPointMap>::value_type* new_point = nullptr,
                        Type_I_failure<typename boost::graph_traits<TriangleMesh>::vertex_descriptor>* why = nullptr)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef Type_I_failure<vertex_descriptor> Failure;
  if(why != nullptr)
    why->kind = Failure::NONE;

  if(!collapse_is_allowed(g, tm, is_fixed, is_feature))
    return false;
  const vertex_descriptor v = source(g, tm), w = target(g, tm);

  const auto agree = traits.normal_agreement_3_object();
  const auto cot_sum = traits.cotangent_sum_sign_3_object();
  const auto cot = traits.cotangent_sign_3_object();
  const auto along = traits.orientation_along_normal_3_object();
  const bool moved = (new_point != nullptr);

  // The test is a conjunction of exact predicates, made in the order in which they most often fail
  // (measured: a new spoke that is not locally Delaunay, then a new triangle turned the wrong way),
  // so that a doomed collapse costs little; the order changes no decision.

  // The new star of w as CCW triangles (w, p, q), each with the old center it comes from (v or w)
  // and the outer apex across (p, q) (null when (p, q) is a boundary edge). Only those from v (or,
  // when w moves, all of them) change.
  struct Star_triangle
  {
    vertex_descriptor p, q;
    vertex_descriptor center;
    bool from_v;
    bool outer_border;
    vertex_descriptor outer;
  };
  static thread_local std::vector<Star_triangle> star; // reused: this test runs very often
  star.clear();
  const auto& pv = get(vpm, v);
  const auto& pw = moved ? *new_point : get(vpm, w); // where the kept vertex will be
  for(const vertex_descriptor center : {v, w}) {
    for(const halfedge_descriptor h : CGAL::halfedges_around_target(center, tm)) {
      if(is_border(h, tm))
        continue;
      // Triangle (source(h), center, y) in CCW order; the link edge runs y -> source(h).
      const halfedge_descriptor hn = next(h, tm), hnn = next(hn, tm);
      const vertex_descriptor x = source(h, tm), y = target(hn, tm);
      if(x == v || y == v || x == w || y == w)
        continue; // the two triangles of the collapsed edge disappear
      Star_triangle t;
      t.p = y;
      t.q = x;
      t.center = center;
      t.from_v = (center == v);
      t.outer_border = is_border(opposite(hnn, tm), tm);
      t.outer = t.outer_border ? vertex_descriptor() : target(next(opposite(hnn, tm), tm), tm);
      star.push_back(t);
    }
  }
  const auto changes = [moved](const Star_triangle& t) { return t.from_v || moved; };

  // (a) for each side (y, x) of the hole: the new triangle is proper, and turned as the triangle
  // (center, y, x) it comes from
  for(const Star_triangle& t : star) {
    if(!changes(t))
      continue;
    const auto& py = get(vpm, t.p);
    const auto& px = get(vpm, t.q);
    if(side_turns_over(pw, py, px, get(vpm, t.center), traits)) {
      if(why != nullptr) { // the face (x, center, y)
        why->kind = Failure::SIDE;
        why->a = t.q;
        why->b = t.p;
        why->center_is_v = t.from_v;
      }
      return false;
    }
  }

  // The apices of the two triangles of (v, w): their spokes lose that triangle (and become boundary
  // edges when v's other triangle there is gone too, e.g. for an ear).
  const halfedge_descriptor go = opposite(g, tm);
  const bool left = !is_border(g, tm), right = !is_border(go, tm);
  const vertex_descriptor apex_left = left ? target(next(g, tm), tm) : vertex_descriptor();
  const vertex_descriptor apex_right = right ? target(next(go, tm), tm) : vertex_descriptor();

  // Spokes (w, x), each once: the new triangles (w, x, r) and (x, w, s) around it (one of them for
  // a boundary spoke); the new star must be a manifold fan and every changed spoke locally Delaunay.
  struct Spoke
  {
    vertex_descriptor x, r, s;
  };
  static thread_local std::vector<Spoke> spokes; // the interior changed spokes, for (b) below
  spokes.clear();
  for(std::size_t i = 0; i < star.size(); ++i) {
    for(const vertex_descriptor x : {star[i].p, star[i].q}) {
      int n = 0;
      std::size_t first = star.size();
      const Star_triangle *tr = nullptr, *ts = nullptr; // with w -> x, with x -> w
      bool changed = moved || (left && x == apex_left) || (right && x == apex_right);
      for(std::size_t j = 0; j < star.size(); ++j) {
        const Star_triangle& t = star[j];
        if(t.p == x || t.q == x) {
          if(n == 2)
            return false; // would not be a manifold fan
          ++n;
          if(t.p == x)
            tr = &t;
          else
            ts = &t;
          first = (std::min)(first, j);
          changed = changed || t.from_v;
        }
      }
      if(first != i || !changed)
        continue; // tested from an earlier triangle, or unchanged
      const auto& px = get(vpm, x);
      if(n == 1) {
        const Star_triangle& t = tr ? *tr : *ts;
        if(cot(pw, px, get(vpm, tr ? t.q : t.p)) == CGAL::NEGATIVE)
          return false;
        continue;
      }
      if(tr == nullptr || ts == nullptr)
        return false; // two triangles turned the same way at x: not a manifold fan
      if(spoke_is_not_delaunay(pw, px, get(vpm, tr->q), get(vpm, ts->p), traits)) {
        if(why != nullptr) { // the faces (r, center, x) and (x, other center, s)
          why->kind = Failure::SPOKE;
          why->a = x;
          why->b = tr->q;
          why->c = ts->p;
          why->center_is_v = tr->from_v;
          why->other_center_is_v = ts->from_v;
        }
        return false;
      }
      spokes.push_back(Spoke{x, tr->q, ts->p});
    }
  }

  // The sides (y, x) of the hole: the new angle at w and the unchanged one across
  for(const Star_triangle& t : star) {
    if(!changes(t))
      continue;
    const auto& py = get(vpm, t.p);
    const auto& px = get(vpm, t.q);
    const CGAL::Sign sg = t.outer_border ? cot(py, px, pw) : cot_sum(py, px, pw, get(vpm, t.outer));
    if(sg == CGAL::NEGATIVE)
      return false;
  }

  // (b) each side (y, x) against the triangle outside, folded only if it was before; a folded
  // spoke only where an edge it replaces, (v, x) or (w, x), was folded
  for(const Star_triangle& t : star) {
    if(!changes(t) || t.outer_border)
      continue;
    const auto& py = get(vpm, t.p);
    const auto& px = get(vpm, t.q);
    const auto& po = get(vpm, t.outer);
    if(is_folded(py, px, pw, po, traits) && !is_folded(py, px, get(vpm, t.center), po, traits))
      return false;
  }
  for(const Spoke& sp : spokes)
    if(is_folded(pw, get(vpm, sp.x), get(vpm, sp.r), get(vpm, sp.s), traits) &&
       !is_folded_edge(v, sp.x, tm, vpm, traits) && !is_folded_edge(w, sp.x, tm, vpm, traits))
      return false;

  // (a) for the sides (w, a) and (b, w) of the hole: the new triangle there from v's star, (w, a, y)
  // or (w, y, b), also agrees with the vanishing triangle (v, w, a) or (w, v, b).
  for(const Star_triangle& t : star) {
    if(!t.from_v) {
      if(!moved)
        continue; // unchanged
      // (w, y, a) across (w, a) from (v, w, a), and (w, b, y) across (w, b) from (w, v, b)
      const auto& pw0 = get(vpm, w);
      if(left && t.q == apex_left &&
         along(pw, get(vpm, t.p), get(vpm, apex_left), pv, pw0, get(vpm, apex_left)) != CGAL::POSITIVE)
        return false;
      if(right && t.p == apex_right &&
         along(pw, get(vpm, apex_right), get(vpm, t.q), pw0, pv, get(vpm, apex_right)) != CGAL::POSITIVE)
        return false;
      continue;
    }
    if(!moved) {
      if(left && t.p == apex_left && agree(pv, get(vpm, t.q), pw, get(vpm, apex_left)) != CGAL::POSITIVE)
        return false;
      if(right && t.q == apex_right && agree(pv, get(vpm, t.p), get(vpm, apex_right), pw) != CGAL::POSITIVE)
        return false;
    } else {
      const auto& pw0 = get(vpm, w);
      if(left && t.p == apex_left &&
         along(pw, get(vpm, apex_left), get(vpm, t.q), pv, pw0, get(vpm, apex_left)) != CGAL::POSITIVE)
        return false;
      if(right && t.q == apex_right &&
         along(pw, get(vpm, t.p), get(vpm, apex_right), pw0, pv, get(vpm, apex_right)) != CGAL::POSITIVE)
        return false;
    }
  }
  return CGAL::Euler::does_satisfy_link_condition(edge(g, tm), tm);
}

/// A triangulation of the hole of a removed vertex at `c` with the ring `ring` (counter-clockwise
/// seen from the normal of its star), for where no fan from a ring vertex is proper: the ring is
/// projected onto the plane orthogonal to the star's summed normal, and ears are cut there, each
/// time the convex ear with no other ring point in it of largest smallest angle. This is only a
/// proposal, in doubles: is_type_II_collapse() then decides everything by exact predicates.
/// Returns false where the projected ring is not a simple polygon turning counter-clockwise, or
/// where no ear is left.
inline bool ear_clipped_hole(const std::array<double, 3>& c, const std::vector<std::array<double, 3> >& ring,
                             std::vector<std::array<int, 3> >& tris)
{
  tris.clear();
  const int k = int(ring.size());
  typedef CGAL::Simple_cartesian<double> DK;
  const auto point = [](const std::array<double, 3>& a) { return DK::Point_3(a[0], a[1], a[2]); };
  const DK::Point_3 pc = point(c);
  DK::Vector_3 n = CGAL::NULL_VECTOR;
  for(int i = 0; i < k; ++i)
    n = n + CGAL::cross_product(point(ring[i]) - pc, point(ring[(i + 1) % k]) - pc);
  if(!(n.squared_length() > 0.))
    return false;
  // an orthonormal basis (e1, e2) of the plane orthogonal to n
  n = n / std::sqrt(n.squared_length());
  DK::Vector_3 e1 = CGAL::cross_product(n, std::abs(n.x()) > 0.6 ? DK::Vector_3(0., 1., 0.) : DK::Vector_3(1., 0., 0.));
  e1 = e1 / std::sqrt(e1.squared_length());
  const DK::Vector_3 e2 = CGAL::cross_product(n, e1);
  std::vector<std::array<double, 2> > q(k);
  for(int i = 0; i < k; ++i) {
    const DK::Vector_3 d = point(ring[i]) - pc;
    q[i] = {{d * e1, d * e2}};
  }
  const auto orient = [&q](int i, int j, int l) {
    return (q[j][0] - q[i][0]) * (q[l][1] - q[i][1]) - (q[j][1] - q[i][1]) * (q[l][0] - q[i][0]);
  };
  // a simple polygon turning counter-clockwise: positive area, and no two sides crossing
  double area = 0.;
  for(int i = 0; i < k; ++i)
    area += q[i][0] * q[(i + 1) % k][1] - q[(i + 1) % k][0] * q[i][1];
  if(!(area > 0.))
    return false;
  for(int i = 0; i < k; ++i)
    for(int j = i + 2; j < k; ++j) {
      const int i2 = (i + 1) % k, j2 = (j + 1) % k;
      if(j2 == i)
        continue;
      const double o1 = orient(i, i2, j), o2 = orient(i, i2, j2), o3 = orient(j, j2, i), o4 = orient(j, j2, i2);
      if(((o1 > 0.) != (o2 > 0.)) && ((o3 > 0.) != (o4 > 0.)))
        return false;
    }
  const auto smallest_angle = [&q](int i, int j, int l) {
    const int v[3] = {i, j, l};
    double best = 4.;
    for(int m = 0; m < 3; ++m) {
      const auto& p0 = q[v[m]];
      const auto& p1 = q[v[(m + 1) % 3]];
      const auto& p2 = q[v[(m + 2) % 3]];
      const double ux = p1[0] - p0[0], uy = p1[1] - p0[1], wx = p2[0] - p0[0], wy = p2[1] - p0[1];
      best = (std::min)(best, std::atan2(std::abs(ux * wy - uy * wx), ux * wx + uy * wy));
    }
    return best;
  };
  std::vector<int> left(k);
  for(int i = 0; i < k; ++i)
    left[i] = i;
  while(left.size() > 3) {
    const int m = int(left.size());
    int best = -1;
    double best_angle = -1.;
    for(int p = 0; p < m; ++p) {
      const int i = left[(p + m - 1) % m], j = left[p], l = left[(p + 1) % m];
      if(!(orient(i, j, l) > 0.))
        continue;
      bool empty = true;
      for(int r = 0; r < m && empty; ++r) {
        const int x = left[r];
        if(x == i || x == j || x == l)
          continue;
        empty = !(orient(i, j, x) >= 0. && orient(j, l, x) >= 0. && orient(l, i, x) >= 0.);
      }
      if(!empty)
        continue;
      const double angle = smallest_angle(i, j, l);
      if(angle > best_angle) {
        best_angle = angle;
        best = p;
      }
    }
    if(best < 0)
      return false;
    tris.push_back({{left[(best + m - 1) % m], left[best], left[(best + 1) % m]}});
    left.erase(left.begin() + best);
  }
  if(!(orient(left[0], left[1], left[2]) > 0.))
    return false;
  tris.push_back({{left[0], left[1], left[2]}});
  return true;
}

/// The `max_absorbed` of is_type_II_collapse() once the simplification is stuck without it.
constexpr int stuck_max_absorbed_triangles = 16;

/// Type-II removable vertices (Liu et al. 2015, Definition 6, Figures 10-11): the collapse of `g`
/// (v -> w, v interior and on no feature edge) leaves a hole, the polygon of v's ring, fanned from
/// w; Lawson flips of the diagonals inside the hole (never of its sides, the edges opposite to v)
/// make it Delaunay. The flips are simulated on the ring's points with the exact predicates; a flip
/// is taken only if its two new triangles are proper and turn the same way as the two it replaces,
/// and its new edge does not exist elsewhere. On success `flips` holds the diagonals to flip after
/// the collapse, in order (w stands for the kept vertex), and `squared_hausdorff` the squared
/// distance d_H^2 of eq. (3) between the centroids of the old triangles and the flipped ones.
///
/// With `max_absorbed` > 0, the flips may go beyond the hole (an extension of the paper's type II,
/// for where the simplification is stuck without it): when the hole is Delaunay inside but a side
/// of it is not, the triangle outside that side joins the region (if its third vertex is not in the
/// region already and the side is neither a boundary nor a feature edge), the side becomes a
/// diagonal, and the flips go on; at most `max_absorbed` triangles join. Every test below then
/// applies to the whole region: its old triangles are the fan and the triangles that joined.
///
/// With `along_line`, v may lie on exactly two feature edges, g being one (a split vertex of the
/// refinement on its input edge, split_vertex_removal.h): the diagonal from w to the other end of
/// that line is never flipped, nothing joins and nothing is re-triangulated, so every flip is
/// between two triangles on the same side of the line.
///
/// With `retriangulate`, where the fan of w is not proper, the flips start from the triangulation
/// of ear_clipped_hole() instead (then no triangle joins): `flips` then holds the combinatorial
/// flips from the fan to the final triangulation (through improper intermediate triangles; every
/// edge they make must be new), and d_H^2 compares the centroids of v's star with it.
template <class TriangleMesh, class VertexPointMap, class Traits, class IsFixed, class IsFeature>
bool is_type_II_collapse(
    typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g, const TriangleMesh& tm,
    const VertexPointMap& vpm, const Traits& traits, const IsFixed& is_fixed, const IsFeature& is_feature,
    std::vector<std::array<typename boost::graph_traits<TriangleMesh>::vertex_descriptor, 2> >& flips,
    double& squared_hausdorff, int max_absorbed = 0, bool retriangulate = false, bool along_line = false)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef std::array<int, 3> Tri;

  flips.clear();
  const vertex_descriptor v = source(g, tm);
  vertex_descriptor line_end = GT::null_vertex(); // with `along_line`: the other end of v's line
  for(const halfedge_descriptor h : CGAL::halfedges_around_target(v, tm)) {
    if(is_border_edge(h, tm))
      return false; // boundary vertices: type I only
    if(is_feature(edge(h, tm))) {
      if(!along_line)
        return false; // feature vertices: type I only, unless `along_line`
      if(edge(h, tm) != edge(g, tm))
        line_end = source(h, tm); // collapse_is_allowed() below: v has two line edges, g on one
    }
  }
  if(!collapse_is_allowed(g, tm, is_fixed, is_feature) || !CGAL::Euler::does_satisfy_link_condition(edge(g, tm), tm))
    return false;

  // The region's vertices: first the ring of v, counter-clockwise from w = pts[0], then the third
  // vertices of the triangles that join. Its sides (a, b), directed as the region's triangle on
  // them turns, each with the halfedge a -> b inside the region (its opposite lies outside) and
  // the old triangle on that side, (a, b, old): v for the sides of the hole.
  // (the buffers are reused: this test runs very often)
  static thread_local std::vector<vertex_descriptor> pts;
  pts.clear();
  struct Side
  {
    int a, b;
    halfedge_descriptor h;
    vertex_descriptor old;
  };
  static thread_local std::vector<Side> sides;
  sides.clear();
  halfedge_descriptor h = g;
  do {
    pts.push_back(target(h, tm));
    h = opposite(prev(h, tm), tm);
  } while(h != g && pts.size() <= 64);
  if(h != g)
    return false; // degree too high for a local re-triangulation
  const int k = int(pts.size());
  if(k < 4)
    return false; // nothing to flip: type I or nothing
  // With `along_line`, the diagonal from w to the other end of the line is the merged line edge:
  // never flipped (its two triangles lie on either side of the line).
  int line_diagonal = -1;
  if(along_line) {
    for(int i = 0; i < k; ++i)
      if(pts[i] == line_end)
        line_diagonal = i;
    if(line_diagonal < 0)
      return false;
    max_absorbed = 0;
    retriangulate = false;
  }
  const auto is_line_diagonal = [line_diagonal](int i, int j) {
    return line_diagonal >= 0 && ((i == 0 && j == line_diagonal) || (j == 0 && i == line_diagonal));
  };
  h = g;
  for(int i = 0; i < k; ++i, h = opposite(prev(h, tm), tm))
    sides.push_back(Side{i, (i + 1) % k, next(h, tm), v});

  const auto P = [&](int i) -> decltype(get(vpm, v)) { return get(vpm, pts[i]); };
  const auto collinear = traits.collinear_3_object();
  const auto agree = traits.normal_agreement_3_object();
  const auto cot_sum = traits.cotangent_sum_sign_3_object();
  const auto cot = traits.cotangent_sign_3_object();

  // The fan from w after the collapse must itself be proper and unfolded; with `retriangulate`,
  // where it is not, the flips start from a triangulation of the hole proposed by
  // ear_clipped_hole() instead (a vertex removal: the flips recorded then lead from the fan to the
  // final triangulation combinatorially, through improper intermediate triangles, and only the
  // final one counts), and no triangle outside joins.
  typedef CGAL::Simple_cartesian<double> DK;
  const auto dp = [&](const vertex_descriptor x) {
    const auto& p = get(vpm, x);
    return DK::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  static thread_local std::vector<Tri> tris;
  tris.clear();
  bool fan_is_proper = true;
  for(int i = 1; i + 1 < k && fan_is_proper; ++i) {
    if(collinear(P(0), P(i), P(i + 1)) || agree(get(vpm, v), P(0), P(i), P(i + 1)) != CGAL::POSITIVE)
      fan_is_proper = false;
    tris.push_back(Tri{{0, i, i + 1}});
  }
  // The old triangles, for d_H at the end: the fan, then the triangles that join (or v's star;
  // index -1 stands for v).
  static thread_local std::vector<Tri> old_tris;
  old_tris.clear();
  if(fan_is_proper) {
    old_tris = tris;
  } else {
    if(!retriangulate)
      return false;
    std::vector<std::array<double, 3> > ring_xyz;
    for(const vertex_descriptor x : pts)
      ring_xyz.push_back(double_coordinates(get(vpm, x)));
    if(!ear_clipped_hole(double_coordinates(get(vpm, v)), ring_xyz, tris))
      return false;
    for(int i = 0; i < k; ++i)
      old_tris.push_back(Tri{{-1, i, (i + 1) % k}});
    max_absorbed = 0;
  }

  // The triangle of `tris` with the directed side (a, b), and its third corner.
  const auto find = [](int a, int b, int& third) -> int {
    for(std::size_t t = 0; t < tris.size(); ++t)
      for(int c = 0; c < 3; ++c)
        if(tris[t][c] == a && tris[t][(c + 1) % 3] == b) {
          third = tris[t][(c + 2) % 3];
          return int(t);
        }
    return -1;
  };
  int absorbed = 0; // triangles outside the hole that joined the region
  const auto side_of = [&absorbed, k](int a, int b) -> int {
    if(absorbed == 0) // the sides of the hole, sides[i] = (i, i + 1)
      return (a < k && b < k && (a + 1) % k == b) ? a : -1;
    for(std::size_t i = 0; i < sides.size(); ++i)
      if(sides[i].a == a && sides[i].b == b)
        return int(i);
    return -1;
  };
  const auto is_side = [&](int a, int b) { return side_of(a, b) >= 0 || side_of(b, a) >= 0; };
  // The side as the region's triangle (a, b, r) meets it: locally Delaunay against the outside?
  const auto side_is_delaunay = [&](const Side& sd, int r) {
    const halfedge_descriptor out = opposite(sd.h, tm);
    return (is_border(out, tm) ? cot(P(sd.a), P(sd.b), P(r))
                               : cot_sum(P(sd.a), P(sd.b), P(r), get(vpm, target(next(out, tm), tm)))) !=
           CGAL::NEGATIVE;
  };

  // cot_sum() of the diagonal (i, j) with apexes r and s, remembered: the flip loop below scans
  // every diagonal again after each flip, and most of them are unchanged (an exact predicate: its
  // sign depends only on the four points, in whichever order of the two pairs)
  struct Known_sign
  {
    int i, j, r, s;
    CGAL::Sign sign;
  };
  static thread_local std::vector<Known_sign> known;
  known.clear();
  const auto diagonal_sign = [&](int i, int j, int r, int s) {
    if(j < i)
      std::swap(i, j);
    if(s < r)
      std::swap(r, s);
    for(const Known_sign& e : known)
      if(e.i == i && e.j == j && e.r == r && e.s == s)
        return e.sign;
    const CGAL::Sign sg = cot_sum(P(i), P(j), P(r), P(s));
    known.push_back(Known_sign{i, j, r, s, sg});
    return sg;
  };

  const int max_flips = 4 * k * k + 16 + 8 * max_absorbed * (k + max_absorbed);
  for(int n_flips = 0;; ++n_flips) {
    bool flipped = false;
    for(std::size_t t = 0; t < tris.size() && !flipped; ++t) {
      for(int c = 0; c < 3 && !flipped; ++c) {
        const int i = tris[t][c], j = tris[t][(c + 1) % 3], r = tris[t][(c + 2) % 3];
        if(is_side(i, j) || is_line_diagonal(i, j))
          continue;
        int s_ = -1;
        const int u = find(j, i, s_);
        if(u < 0 || diagonal_sign(i, j, r, s_) != CGAL::NEGATIVE)
          continue;
        // Flip (i, j) to (r, s): triangles (i, s, r) and (s, j, r) replace (i, j, r) and (j, i, s).
        int dummy;
        if(find(r, s_, dummy) >= 0 || find(s_, r, dummy) >= 0 || halfedge(pts[r], pts[s_], tm).second)
          continue;
        if(!is_flip_valid(P(i), P(j), P(r), P(s_), traits))
          continue;
        if(n_flips >= max_flips)
          return false;
        flips.push_back({{pts[i], pts[j]}});
        tris[t] = Tri{{i, s_, r}};
        tris[u] = Tri{{s_, j, r}};
        flipped = true;
      }
    }
    if(flipped)
      continue;
    if(absorbed >= max_absorbed)
      break;
    // Delaunay inside: the triangle outside the first side that is not locally Delaunay joins.
    bool grown = false;
    for(std::size_t t = 0; t < tris.size() && !grown; ++t) {
      for(int c = 0; c < 3 && !grown; ++c) {
        const int i = tris[t][c], j = tris[t][(c + 1) % 3], r = tris[t][(c + 2) % 3];
        const int si = side_of(i, j);
        if(si < 0 || side_is_delaunay(sides[si], r))
          continue;
        const halfedge_descriptor in = sides[si].h, out = opposite(in, tm);
        if(is_border(out, tm) || is_feature(edge(in, tm)))
          return false; // a side that cannot be flipped stays not locally Delaunay
        const vertex_descriptor o = target(next(out, tm), tm); // the triangle (j, i, o) outside
        if(std::find(pts.begin(), pts.end(), o) != pts.end())
          return false; // the region would not stay a disk
        pts.push_back(o);
        const int io = int(pts.size()) - 1;
        tris.push_back(Tri{{j, i, io}});
        old_tris.push_back(Tri{{j, i, io}});
        const halfedge_descriptor io_h = next(out, tm), oj_h = next(io_h, tm); // i -> o, o -> j
        sides.erase(sides.begin() + si);
        sides.push_back(Side{i, io, io_h, pts[j]});
        sides.push_back(Side{io, j, oj_h, pts[i]});
        ++absorbed;
        grown = true;
      }
    }
    if(!grown)
      break;
  }
  if(fan_is_proper && flips.empty())
    return false; // no flip needed or possible: then it is type I or not removable

  // Every diagonal and every side of the region must now be locally Delaunay, and the region must
  // not fold the surface (conditions (a) and (b) at the top of this file).
  for(const Tri& t : tris) {
    for(int c = 0; c < 3; ++c) {
      const int i = t[c], j = t[(c + 1) % 3], r = t[(c + 2) % 3];
      const int si = side_of(i, j);
      if(si >= 0) {
        const Side& sd = sides[si];
        if(!side_is_delaunay(sd, r))
          return false;
        // (a) the new triangle agrees with the old one (i, j, old) on this side
        const auto& p_old = get(vpm, sd.old);
        if(agree(p_old, P(r), P(i), P(j)) != CGAL::POSITIVE)
          return false;
        // (b) the side against the triangle outside: folded only if it was before
        const halfedge_descriptor out = opposite(sd.h, tm);
        if(!is_border(out, tm)) {
          const auto& po = get(vpm, target(next(out, tm), tm));
          if(is_folded(P(i), P(j), P(r), po, traits) && !is_folded(P(i), P(j), p_old, po, traits))
            return false;
        }
      } else {
        int s_ = -1;
        if(side_of(j, i) >= 0 || find(j, i, s_) < 0 || diagonal_sign(i, j, r, s_) == CGAL::NEGATIVE)
          return false;
        // (b) a diagonal is a new edge: never folded (tested from one of its two triangles)
        if(i < j && is_folded(P(i), P(j), P(r), P(s_), traits))
          return false;
      }
    }
  }

  if(!fan_is_proper) {
    // The flips from the fan of w to `tris`: the reverse of those from `tris` to the fan, each of
    // which flips the far side (a, b) of a triangle (0, a, b) to (0, x). Every edge they make
    // must be new.
    const std::vector<Tri> final_tris = tris;
    std::vector<std::array<int, 3> > to_fan; // (x, a, b): (a, b) flipped to (0, x)
    for(bool done = false; !done;) {
      done = true;
      for(std::size_t t = 0; t < tris.size() && done; ++t) {
        for(int c = 0; c < 3 && done; ++c) {
          if(tris[t][c] != 0)
            continue;
          const int a = tris[t][(c + 1) % 3], b = tris[t][(c + 2) % 3];
          int x = -1;
          const int u = is_side(a, b) ? -1 : find(b, a, x);
          if(u < 0)
            continue;
          tris[t] = Tri{{0, a, x}};
          tris[u] = Tri{{0, x, b}};
          to_fan.push_back({{x, a, b}});
          done = false;
        }
      }
    }
    flips.clear();
    for(auto it = to_fan.rbegin(); it != to_fan.rend(); ++it) {
      if(halfedge(pts[(*it)[1]], pts[(*it)[2]], tm).second)
        return false;
      flips.push_back({{pts[0], pts[(*it)[0]]}});
    }
    tris = final_tris; // `tris` became the fan on the way
  }

  // d_H^2 (eq. 3): the centroids of the old triangles against the flipped triangles.
  squared_hausdorff = 0.;
  const auto dq = [&](int i) { return dp(i < 0 ? v : pts[i]); };
  for(const Tri& f : old_tris) {
    const DK::Point_3 b = CGAL::centroid(dq(f[0]), dq(f[1]), dq(f[2]));
    double best = std::numeric_limits<double>::infinity();
    for(const Tri& t : tris)
      best = (std::min)(best, CGAL::squared_distance(b, DK::Triangle_3(dp(pts[t[0]]), dp(pts[t[1]]), dp(pts[t[2]]))));
    squared_hausdorff = (std::max)(squared_hausdorff, best);
  }
  return true;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_REMOVABILITY_H
