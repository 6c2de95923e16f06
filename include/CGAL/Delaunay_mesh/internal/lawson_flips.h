// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Lawson's flips inside the planar regions, the loop shared by the two drivers that split and flip
// (refinement.h, Algorithm 2, line 6; sample_insertion.h): from a list of edges that may be NLD,
// each edge still NLD is flipped if its driver says it may be (same planar region, valid flip),
// and the four edges of its quadrilateral, whose opposite angles changed, are examined again. In a
// planar region each flip lowers the lifted surface, so the flips end (with exact points); the
// drivers keep their own cap against the cycles that rounded points can make.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_LAWSON_FLIPS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_LAWSON_FLIPS_H

#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/enum.h>

#include <boost/graph/graph_traits.hpp>

#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Takes the edges of `flips` from its back until it is empty (the callbacks may push more). An
/// edge that is a boundary edge or locally Delaunay is skipped; an NLD edge is handed to
/// `on_unflippable(e)` unless `is_flippable(h)` (h = `halfedge(e)`), else to `flip(h, e)`, which
/// flips it (with the driver's bookkeeping), and then each edge of its quadrilateral to `examine(a)`.
template <class TriangleMesh, class VertexPointMap, class Traits, class IsFlippable, class OnUnflippable, class Flip,
          class Examine>
void flip_until_locally_delaunay(std::vector<typename boost::graph_traits<TriangleMesh>::edge_descriptor>& flips,
                                 const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits,
                                 const IsFlippable& is_flippable, const OnUnflippable& on_unflippable,
                                 const Flip& flip, const Examine& examine)
{
  typedef typename boost::graph_traits<TriangleMesh>::edge_descriptor edge_descriptor;
  typedef typename boost::graph_traits<TriangleMesh>::halfedge_descriptor halfedge_descriptor;
  while(!flips.empty()) {
    const edge_descriptor e = flips.back();
    flips.pop_back();
    const halfedge_descriptor h = halfedge(e, tm);
    if(is_border_edge(h, tm) || delaunay_sign(h, tm, vpm, traits) != CGAL::NEGATIVE)
      continue;
    if(!is_flippable(h)) {
      on_unflippable(e);
      continue;
    }
    const halfedge_descriptor ho = opposite(h, tm);
    const edge_descriptor around[4] = {edge(next(h, tm), tm), edge(prev(h, tm), tm), edge(next(ho, tm), tm),
                                       edge(prev(ho, tm), tm)};
    flip(h, e);
    for(const edge_descriptor a : around)
      examine(a);
  }
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_LAWSON_FLIPS_H
