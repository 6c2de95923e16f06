// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Input checks run before any modification: they throw `Invalid_input` naming the problem and the
// offending element.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_VALIDATION_H
#define CGAL_DELAUNAY_MESH_INTERNAL_VALIDATION_H

#include <CGAL/Delaunay_mesh/exceptions.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/properties.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <cmath>
#include <sstream>
#include <vector>
#include <cstddef>
#include <string>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The checks of `CGAL::is_valid_polygon_mesh()`, except that isolated vertices (without halfedge)
/// are allowed. Returns null if the structure is valid, what is wrong otherwise. Every walk is
/// bounded, so a corrupt structure cannot make it loop.
template <class TriangleMesh>
const char* halfedge_structure_problem(const TriangleMesh& tm)
{
  typedef boost::graph_traits<TriangleMesh> GT;
  const std::size_t n_h = num_halfedges(tm);
  for(typename GT::halfedge_descriptor h : halfedges(tm)) {
    const typename GT::halfedge_descriptor o = opposite(h, tm), n = next(h, tm);
    if(o == GT::null_halfedge() || n == GT::null_halfedge() || o == h || opposite(o, tm) != h)
      return "broken opposite or next pointer";
    if(prev(n, tm) != h || next(prev(h, tm), tm) != h)
      return "next and prev disagree";
    if(face(n, tm) != face(h, tm))
      return "a face cycle changes face";
    if(face(h, tm) == face(o, tm))
      return "both sides of an edge are the same face (or both are holes)";
    if(target(o, tm) != source(h, tm) || target(h, tm) == target(n, tm))
      return "inconsistent halfedge end vertices";
  }
  for(typename GT::face_descriptor f : faces(tm)) {
    const typename GT::halfedge_descriptor h = halfedge(f, tm);
    if(h == GT::null_halfedge() || face(h, tm) != f)
      return "a face does not point to one of its halfedges";
  }
  for(typename GT::vertex_descriptor v : vertices(tm)) {
    const typename GT::halfedge_descriptor h0 = halfedge(v, tm);
    if(h0 == GT::null_halfedge())
      continue; // isolated vertex
    if(target(h0, tm) != v)
      return "a vertex does not point to a halfedge ending at it";
    std::size_t n = 0;
    typename GT::halfedge_descriptor h = h0;
    do {
      if(target(h, tm) != v || ++n > n_h)
        return "the halfedges around a vertex do not form a cycle";
      h = opposite(next(h, tm), tm);
    } while(h != h0);
  }
  return nullptr;
}

template <class TriangleMesh, class VertexPointMap, class Traits>
void check_input_mesh(const TriangleMesh& tm, const VertexPointMap& vpm, const Traits& traits)
{
  typedef boost::graph_traits<TriangleMesh> GT;

  if(faces(tm).empty())
    throw Invalid_input(Input_problem::EMPTY_MESH, Invalid_input::no_element);

  if(const char* problem = halfedge_structure_problem(tm))
    throw Invalid_input(Input_problem::INVALID_HALFEDGE_GRAPH, Invalid_input::no_element, problem);

  std::size_t i = 0;
  for(typename GT::face_descriptor f : faces(tm)) {
    if(next(next(next(halfedge(f, tm), tm), tm), tm) != halfedge(f, tm))
      throw Invalid_input(Input_problem::NOT_TRIANGLE_MESH, i,
                          std::to_string(CGAL::halfedges_around_face(halfedge(f, tm), tm).size()) +
                              " vertices");
    ++i;
  }

  // A vertex is manifold iff walking around it from halfedge(v) meets every halfedge that ends at
  // it (one pass over the halfedges; PMP's per-vertex test is linear in the mesh size).
  auto incoming = get(CGAL::dynamic_vertex_property_t<std::size_t>(), tm);
  for(typename GT::vertex_descriptor v : vertices(tm))
    put(incoming, v, std::size_t(0));
  for(typename GT::halfedge_descriptor h : halfedges(tm))
    put(incoming, target(h, tm), get(incoming, target(h, tm)) + 1);

  i = 0;
  std::vector<typename GT::vertex_descriptor> neighbours;
  for(typename GT::vertex_descriptor v : vertices(tm)) {
    const auto& p = get(vpm, v);
    for(int c = 0; c < 3; ++c) {
      const double x = CGAL::to_double(p[c]);
      if(!std::isfinite(x))
        throw Invalid_input(Input_problem::NON_FINITE_COORDINATE, i);
    }
    // An isolated vertex is not part of the surface: it is left alone.
    if(halfedge(v, tm) != GT::null_halfedge()) {
      std::size_t borders = 0;
      neighbours.clear();
      for(typename GT::halfedge_descriptor h : CGAL::halfedges_around_target(halfedge(v, tm), tm)) {
        neighbours.push_back(source(h, tm));
        if(is_border(h, tm))
          ++borders;
      }
      if(neighbours.size() != get(incoming, v) || borders > 1)
        throw Invalid_input(Input_problem::NON_MANIFOLD_VERTEX, i, "its faces do not form one fan");
      // Two edges from v to the same neighbour: splits and flips assume an edge is determined by
      // its two ends.
      std::sort(neighbours.begin(), neighbours.end());
      if(std::adjacent_find(neighbours.begin(), neighbours.end()) != neighbours.end())
        throw Invalid_input(Input_problem::MULTIPLE_EDGE, i, "two of its edges have the same other end");
    }
    ++i;
  }

  const auto collinear = traits.collinear_3_object();
  i = 0;
  for(typename GT::face_descriptor f : faces(tm)) {
    const typename GT::halfedge_descriptor h = halfedge(f, tm);
    // The two faces of an edge with the same apex are the same triangle twice (a "pillow").
    for(typename GT::halfedge_descriptor g : CGAL::halfedges_around_face(h, tm))
      if(!is_border(opposite(g, tm), tm) && target(next(g, tm), tm) == target(next(opposite(g, tm), tm), tm))
        throw Invalid_input(Input_problem::DUPLICATE_FACE, i, "another face has the same three vertices");
    const auto& pa = get(vpm, source(h, tm));
    const auto& pb = get(vpm, target(h, tm));
    const auto& pc = get(vpm, target(next(h, tm), tm));
    if(collinear(pa, pb, pc)) {
      // Say which points, so that garbage (e.g. the default point map of vertices that were given
      // their points through another map) is recognisable.
      std::ostringstream os;
      os.precision(17);
      os << "its three points (" << CGAL::to_double(pa.x()) << " " << CGAL::to_double(pa.y()) << " "
         << CGAL::to_double(pa.z()) << "), (" << CGAL::to_double(pb.x()) << " " << CGAL::to_double(pb.y()) << " "
         << CGAL::to_double(pb.z()) << "), (" << CGAL::to_double(pc.x()) << " " << CGAL::to_double(pc.y()) << " "
         << CGAL::to_double(pc.z()) << ") are "
         << ((pa == pb || pb == pc || pc == pa) ? "degenerate: two of them are equal" : "collinear");
      throw Invalid_input(Input_problem::ZERO_AREA_FACE, i, os.str());
    }
    ++i;
  }
}

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_VALIDATION_H
