// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Type-I removable vertices (Liu et al. 2015, Definition 5, Figure 9): v is removable through the
// half-edge collapse v -> w if, after the collapse, every edge is still locally Delaunay. Only the
// triangles of the new star of w change, so it suffices to test
//   - its spokes (w, x): the two angles facing them in the new star (gamma_j1 + gamma_j2 <= pi),
//   - the link edges (x, y) of the triangles that come from the star of v: the new angle at w and
//     the unchanged angle across (alpha_i + beta_i <= pi),
// with the boundary variants (one angle, <= pi/2). The collapse must also keep the surface a
// 2-manifold of the same topology (link condition, boundary vertices only along the boundary) and
// leave no triangle degenerate or folded over. Every test is an exact predicate on existing points:
// a collapse moves no point, so exact kernels work unchanged.
//
//          x ----- y                 x ----- y
//         / \     / \               / \     / \
//        /   \   /   \      =>     /   \   /   \
//       a --- v ---> w            a --------- w
//        \   / \     /             \         /
//         \ /   \   /               \       /
//          b ----- .                 b ----- .

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_REMOVABILITY_H
#define CGAL_DELAUNAY_MESH_INTERNAL_REMOVABILITY_H

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Whether the half-edge collapse of `g` (its source v removed, its target w kept where it is) keeps
/// the mesh a Delaunay mesh, manifold, of the same topology and without degenerate or folded faces.
/// `is_fixed(v)` forbids removing v; `is_feature(e)` marks constrained edges, along which alone a
/// vertex with exactly two of them may be removed (like a boundary vertex along the boundary).
template <class TriangleMesh, class VertexPointMap, class Traits, class IsFixed, class IsFeature>
bool is_type_I_collapse(typename boost::graph_traits<TriangleMesh>::halfedge_descriptor g,
                        const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                        const IsFixed& is_fixed, const IsFeature& is_feature)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  const vertex_descriptor v = source(g, tm), w = target(g, tm);
  if(is_fixed(v))
    return false;

  // Boundary and feature lines: a vertex on one is removed only along it.
  std::size_t n_lines = 0;
  bool g_on_line = false;
  for(const halfedge_descriptor h : CGAL::halfedges_around_target(v, tm)) {
    if(is_border_edge(h, tm) || is_feature(edge(h, tm))) {
      ++n_lines;
      if(edge(h, tm) == edge(g, tm))
        g_on_line = true;
    }
  }
  if(n_lines != 0 && (n_lines != 2 || !g_on_line))
    return false;

  if(!CGAL::Euler::does_satisfy_link_condition(edge(g, tm), tm))
    return false;

  const auto collinear = traits.collinear_3_object();
  const auto agree = traits.normal_agreement_3_object();
  const auto cot_sum = traits.cotangent_sum_sign_3_object();
  const auto cot = traits.cotangent_sign_3_object();

  // The new star of w as CCW triangles (w, p, q), and for those coming from v the outer apex
  // across (p, q) (null when (p, q) is a boundary edge).
  struct Star_triangle
  {
    vertex_descriptor p, q;
    bool from_v;
    bool outer_border;
    vertex_descriptor outer;
  };
  std::vector<Star_triangle> star;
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
      t.from_v = (center == v);
      t.outer_border = is_border(opposite(hnn, tm), tm);
      t.outer = t.outer_border ? vertex_descriptor() : target(next(opposite(hnn, tm), tm), tm);
      if(t.from_v) {
        const auto& pv = get(vpm, v);
        const auto& pw = get(vpm, w);
        const auto& py = get(vpm, y);
        const auto& px = get(vpm, x);
        if(collinear(pw, py, px) || agree(pv, pw, py, px) != CGAL::POSITIVE)
          return false;
      }
      star.push_back(t);
    }
  }

  // The apices of the two triangles of (v, w): their spokes lose that triangle (and become boundary
  // edges when v's other triangle there is gone too, e.g. for an ear).
  const halfedge_descriptor go = opposite(g, tm);
  const vertex_descriptor apex_left = is_border(g, tm) ? vertex_descriptor() : target(next(g, tm), tm);
  const vertex_descriptor apex_right = is_border(go, tm) ? vertex_descriptor() : target(next(go, tm), tm);

  const auto& pw = get(vpm, w);
  // Link edges of the triangles that change: new angle at w, unchanged one across.
  for(const Star_triangle& t : star) {
    if(!t.from_v)
      continue;
    const auto& pp = get(vpm, t.p);
    const auto& pq = get(vpm, t.q);
    const CGAL::Sign s = t.outer_border ? cot(pp, pq, pw) : cot_sum(pp, pq, pw, get(vpm, t.outer));
    if(s == CGAL::NEGATIVE)
      return false;
  }
  // Spokes (w, x): the apices of the (one or two) new triangles around them.
  for(std::size_t i = 0; i < star.size(); ++i) {
    for(const vertex_descriptor x : {star[i].p, star[i].q}) {
      std::array<vertex_descriptor, 2> apex;
      int n = 0;
      bool changed = (!is_border(g, tm) && x == apex_left) || (!is_border(go, tm) && x == apex_right);
      for(const Star_triangle& t : star) {
        if(t.p == x || t.q == x) {
          if(n == 2)
            return false; // would not be a manifold fan
          apex[n++] = (t.p == x) ? t.q : t.p;
          changed = changed || t.from_v;
        }
      }
      if(!changed)
        continue;
      const auto& px = get(vpm, x);
      const CGAL::Sign s = (n == 2) ? cot_sum(pw, px, get(vpm, apex[0]), get(vpm, apex[1]))
                                    : cot(pw, px, get(vpm, apex[0]));
      if(s == CGAL::NEGATIVE)
        return false;
    }
  }
  return true;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_REMOVABILITY_H
