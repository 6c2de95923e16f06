// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The last step of refine_to_delaunay_mesh() (parameters::remove_redundant_splits()): once the mesh
// is a Delaunay mesh, the split vertices it does not need are removed again.
//
// A split vertex s lies on an input edge e, between its two neighbours p and q along e (input
// vertices or split vertices of e). Every triangle around s lies in one of the two planar regions
// of e (one on the boundary), so collapsing s into p along e replaces, in each region, the fan of
// s by the fan of p over the same polygon (p, x_1, ..., x_k, q), whose points x_i all lie on one side
// of the line pq. Where every new triangle (p, x_i, x_i+1) turns as the triangle (s, x_i, x_i+1)
// it replaces, the directions from p to the x_i sweep less than pi monotonically, so the new
// triangles tile the same polygon: the surface is unchanged, and (p, q) lies on e. That test, the
// local Delaunay condition of every edge whose opposite angles change, no new degenerate triangle
// or folded edge and the link condition are exactly the type-I test of the simplification
// (removability.h, Liu et al. 2015, Definition 5), with the input vertices fixed and the sub-edges
// of input edges as its lines: a split vertex has exactly two of them, and goes only along them.
// Where that test fails, the type-II test follows (an interior split vertex only): the collapse,
// then Lawson flips of the diagonals of the hole, except the merged sub-edge pq, which separates
// the two planar regions; each flip replaces two triangles of a convex quadrilateral of one plane
// by the two others, so the surface is unchanged again (removability.h, `along_line`).
//
//        x_1 ---- x_2                x_1 ---- x_2
//        /  \      |  \              /   ---   |  \
//       /    \     |   \     =>     /  --     |    \
//      p ----- s ----- q           p ------------- q
//
// Before both tests, merged_sub_edge_may_be_delaunay() rules out most split vertices at the cost of
// a few angles and one exact predicate: either test ends with (p, q) facing, in each region, a
// corner of largest angle at it (see there), so both fail where those two angles sum above pi.
// The split vertices are taken from the last made to the first, and the split vertices around a
// removed one are taken again (their stars changed), until none can go. Every decision is an exact
// predicate on the stored points; the mesh is Delaunay after every removal.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_VERTEX_REMOVAL_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_VERTEX_REMOVAL_H

#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>
#include <CGAL/Delaunay_mesh/internal/removability.h>

#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The cosine of the angle p x q, in doubles (each side scaled first, so no square overflows), or
/// NaN where x coincides with p or q.
inline double cosine_of_angle_at(const std::array<double, 3>& p, const std::array<double, 3>& x,
                                 const std::array<double, 3>& q)
{
  std::array<double, 3> a, b;
  double ma = 0., mb = 0.;
  for(int i = 0; i < 3; ++i) {
    a[i] = p[i] - x[i];
    b[i] = q[i] - x[i];
    ma = (std::max)(ma, std::abs(a[i]));
    mb = (std::max)(mb, std::abs(b[i]));
  }
  if(!(ma > 0.) || !(mb > 0.) || !std::isfinite(ma) || !std::isfinite(mb))
    return std::numeric_limits<double>::quiet_NaN();
  double ab = 0., aa = 0., bb = 0.;
  for(int i = 0; i < 3; ++i) {
    a[i] /= ma;
    b[i] /= mb;
    ab += a[i] * b[i];
    aa += a[i] * a[i];
    bb += b[i] * b[i];
  }
  return ab / std::sqrt(aa * bb);
}

/// A filter before the type-I and type-II tests of the interior split vertex `s` between `p` and
/// `q` on its input edge: false where both must fail, either way, because the merged sub-edge
/// (p, q) cannot end locally Delaunay. On each side of the input edge, the ring of s from p to q
/// bounds a polygon of one plane, star-shaped from s. Either removal ends with every edge inside
/// it locally Delaunay, so with its constrained Delaunay triangulation, whose triangle on (p, q)
/// has for apex a vertex x of largest angle p x q: any other apex would have x inside its
/// circumcircle, and seen from s. So (p, q) ends with the largest angle of each side opposite it,
/// and the removal fails if those two sum above pi. The largest angles are found in doubles, every
/// vertex within 1e-9 of the smallest cosine kept; the decision is the exact `Cotangent_sum_sign_3`
/// of every such pair.
/// (Measured on camel: the type-II test is tried about 36,000 times and succeeds 131 times.)
template <class TriangleMesh, class VertexPointMap, class Traits>
bool merged_sub_edge_may_be_delaunay(typename boost::graph_traits<TriangleMesh>::vertex_descriptor s,
                                     typename boost::graph_traits<TriangleMesh>::vertex_descriptor p,
                                     typename boost::graph_traits<TriangleMesh>::vertex_descriptor q,
                                     const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits)
{
  typedef typename boost::graph_traits<TriangleMesh>::vertex_descriptor vertex_descriptor;
  static thread_local std::vector<vertex_descriptor> ring; // reused: this runs for most split vertices
  ring.clear();
  int ip = -1, iq = -1;
  for(const auto h : CGAL::halfedges_around_source(s, tm)) {
    if(is_border(h, tm) || is_border(opposite(h, tm), tm))
      return true; // a boundary vertex (one side only): not filtered
    const vertex_descriptor x = target(h, tm);
    if(x == p)
      ip = int(ring.size());
    else if(x == q)
      iq = int(ring.size());
    ring.push_back(x);
  }
  const int k = int(ring.size());
  if(ip < 0 || iq < 0)
    return true;
  const std::array<double, 3> dp = double_coordinates(get(vpm, p)), dq = double_coordinates(get(vpm, q));
  static thread_local std::vector<vertex_descriptor> apexes[2];
  for(int side = 0; side < 2; ++side) {
    const int from = side == 0 ? ip : iq, to = side == 0 ? iq : ip;
    std::vector<vertex_descriptor>& best = apexes[side];
    best.clear();
    double smallest = std::numeric_limits<double>::infinity();
    static thread_local std::vector<double> cosines;
    cosines.clear();
    for(int i = (from + 1) % k; i != to; i = (i + 1) % k) {
      const double c = cosine_of_angle_at(dp, double_coordinates(get(vpm, ring[std::size_t(i)])), dq);
      if(std::isnan(c))
        return true;
      cosines.push_back(c);
      smallest = (std::min)(smallest, c);
    }
    if(cosines.empty())
      return true;
    for(int i = (from + 1) % k, j = 0; i != to; i = (i + 1) % k, ++j)
      if(cosines[std::size_t(j)] <= smallest + 1e-9)
        best.push_back(ring[std::size_t(i)]);
  }
  const auto cot_sum = traits.cotangent_sum_sign_3_object();
  for(const vertex_descriptor a : apexes[0])
    for(const vertex_descriptor b : apexes[1])
      if(cot_sum(get(vpm, p), get(vpm, q), get(vpm, a), get(vpm, b)) != CGAL::NEGATIVE)
        return true;
  return false;
}

/// Removes the split vertices that the Delaunay mesh `tm` does not need (the steps at the top of
/// this file). `is_split(v)` tells the split vertices, `on_input_edge(e)` the edges that lie on an
/// input edge (the sub-edges of the split input edges among them; a flip never makes such an
/// edge). `on_removal(s, on_boundary)` is called before each removal of a split vertex `s`, and
/// `on_flip(h)` after each flip of a type-II removal (`h` a halfedge of the new edge). Returns how
/// many vertices were removed.
template <class TriangleMesh, class VertexPointMap, class Traits, class IsSplit, class OnInputEdge, class OnRemoval,
          class OnFlip>
std::size_t remove_redundant_split_vertices(TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                                            const IsSplit& is_split, const OnInputEdge& on_input_edge,
                                            const OnRemoval& on_removal, const OnFlip& on_flip)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;

  const auto is_input_vertex = [&](vertex_descriptor v) { return !is_split(v); };

  // The work list, a stack: vertices(tm) lists the split vertices as they were made, so the last
  // made is on top. `queued` tells which are in it.
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<bool> >::type Flags;
  Flags queued = get(CGAL::dynamic_vertex_property_t<bool>(), tm);
  std::vector<vertex_descriptor> work;
  for(const vertex_descriptor v : vertices(tm)) {
    put(queued, v, is_split(v));
    if(is_split(v))
      work.push_back(v);
  }

  std::size_t removed = 0;
  std::vector<vertex_descriptor> ring;
  std::vector<std::array<vertex_descriptor, 2> > flips;
  while(!work.empty()) {
    const vertex_descriptor s = work.back();
    work.pop_back();
    put(queued, s, false);
    // the two sub-edges at s, type I first
    halfedge_descriptor lines[2];
    int n_lines = 0;
    for(const halfedge_descriptor g : CGAL::halfedges_around_source(s, tm))
      if(on_input_edge(edge(g, tm))) {
        if(n_lines < 2)
          lines[n_lines] = g;
        ++n_lines;
      }
    if(n_lines != 2)
      continue; // not a vertex inside one input edge
    halfedge_descriptor chosen = lines[0];
    bool removable = false;
    flips.clear();
    Type_I_failure<vertex_descriptor> why[2];
    if(!merged_sub_edge_may_be_delaunay(s, target(lines[0], tm), target(lines[1], tm), tm, vpm, traits))
      continue; // neither type I (either way) nor type II
    for(int i = 0; i < 2 && !removable; ++i)
      if(is_type_I_collapse(lines[i], tm, vpm, traits, is_input_vertex, on_input_edge, nullptr, &why[i])) {
        chosen = lines[i];
        removable = true;
      }
    // Type II only where type I found a new spoke not locally Delaunay (SPOKE): its flips are of
    // such spokes (the diagonals of the hole), and every other failure of type I (a triangle turned
    // over, the link condition, a line) fails the type-II test as well. So this skips no removal.
    double unused = 0.;
    for(int i = 0; i < 2 && !removable; ++i)
      if(why[i].kind == Type_I_failure<vertex_descriptor>::SPOKE &&
         is_type_II_collapse(lines[i], tm, vpm, traits, is_input_vertex, on_input_edge, flips, unused, 0, false, true)) {
        chosen = lines[i];
        removable = true;
      }
    if(removable) {
      const halfedge_descriptor g = chosen;
      ring.clear();
      for(const halfedge_descriptor h : CGAL::halfedges_around_source(s, tm))
        ring.push_back(target(h, tm));
      on_removal(s, bool(is_border_edge(g, tm)));
      collapse_into_target(g, tm); // w keeps its descriptor: the flips name it
      for(const auto& f : flips) {
        const auto hf = halfedge(f[0], f[1], tm);
        CGAL_assertion(hf.second);
        CGAL::Euler::flip_edge(hf.first, tm);
        on_flip(hf.first); // between vertices of the ring
      }
      ++removed;
      // The test of a split vertex reads its star and the triangles across its link: the stars of
      // the ring of s changed, and so did the triangles across the links of their neighbours.
      for(const vertex_descriptor x : ring)
        for(const halfedge_descriptor h : CGAL::halfedges_around_target(x, tm))
          for(const vertex_descriptor y : {x, source(h, tm)})
            if(is_split(y) && !get(queued, y)) {
              put(queued, y, true);
              work.push_back(y);
            }
    }
  }
  return removed;
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SPLIT_VERTEX_REMOVAL_H
