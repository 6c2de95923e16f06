// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The Delaunay mesh condition of Liu et al. 2015, Theorem 1, as a query: given a mesh and a set of
// generators on its edges, which geodesic Voronoi cells leave the 1-ring of their generator.

#ifndef CGAL_DELAUNAY_MESH_GEODESIC_VORONOI_CONDITION_H
#define CGAL_DELAUNAY_MESH_GEODESIC_VORONOI_CONDITION_H

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/named_parameters.h>
#include <CGAL/Delaunay_mesh/internal/voronoi_sampling.h>
#include <CGAL/Delaunay_mesh/parameters.h>

#include <CGAL/Named_function_parameters.h>

#include <boost/graph/graph_traits.hpp>

#include <stdexcept>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// A generator whose geodesic Voronoi cell leaves its 1-ring (`voronoi_cells_outside_one_rings()`).
///
/// \tparam VertexDescriptor `boost::graph_traits<TriangleMesh>::%vertex_descriptor`
/// \cgalInclude{CGAL/Delaunay_mesh/geodesic_voronoi_condition.h}
template <typename VertexDescriptor>
struct Voronoi_cell_violation
{
  bool is_vertex = true;       ///< whether the generator is an input vertex (else a sample)
  VertexDescriptor vertex{};   ///< the generator, if it is a vertex
  Split_vertex_origin<VertexDescriptor> sample; ///< the generator, if it is a sample
  VertexDescriptor edge_source{}; ///< the edge of \f$ \partial N_1 \f$ crossed: its source ...
  VertexDescriptor edge_target{}; ///< ... and target (the direction of `halfedge(e, tm)`)
  /// the part of that edge inside the cell: the open interval of parameters (`low`, `high`) from
  /// `edge_source`, rounded to doubles
  double low = 0.;
  double high = 0.; ///< see `low`
};

/// \ingroup PkgDelaunayMeshRef
/// Theorem 1 of Liu et al. 2015 as a query: returns the generators of \f$ P = V \cup S \f$ whose
/// geodesic Voronoi cell \f$ C(p) \f$ is not inside the open 1-ring \f$ N_1(p) \setminus \partial N_1(p) \f$
/// of `p` in `tm`, with the first edge of \f$ \partial N_1(p) \f$ it crosses. \f$ V \f$ is the set of
/// vertices of `tm`, \f$ S \f$ the points `samples` on its edges. When the result is empty, the dual
/// of the geodesic Voronoi diagram of \f$ P \f$ is a Delaunay mesh (for a closed mesh: the theorem;
/// with boundary, each boundary edge is also required to be closer to its own generators than to
/// any other, see \ref Delaunay_mesh_voronoi).
///
/// Decided exactly, with no geodesic distance computed: on an edge \f$ e' \f$ of \f$ \partial N_1(p) \f$,
/// the generators of the two faces of \f$ e' \f$ (`p` among them) are at their Euclidean distance from
/// every point of \f$ e' \f$, so the part of \f$ e' \f$ strictly closer to `p` than to them is an
/// interval computed exactly from the input points and the exact sample points
/// `source + t (target - source)`. Farther generators can only cut a cell shorter: a listed cell may,
/// rarely, be cut before it reaches \f$ e' \f$ by a generator two faces away; an empty result is a
/// proof. Points of \f$ e' \f$ as close to `p` as to a competitor (a cocircular dual) do not count.
///
/// \tparam TriangleMesh a model of `FaceGraph`
/// \tparam SampleRange a range of `Split_vertex_origin<vertex_descriptor>`: `source` and `target`
///         adjacent vertices of `tm`, `0 < t < 1` (for instance what `refine_to_delaunay_mesh()` or
///         `refine_to_delaunay_mesh_by_voronoi()` wrote in their `vertex_origin_map`)
/// \tparam NamedParameters a sequence of named parameters
///
/// \param tm the input mesh (not modified), as validated by `validate_input_mesh()`
/// \param samples the generators on the edges; a sample given in the direction opposite to
///        `halfedge(e, tm)` is turned around as `1 - t` (rounded)
/// \param np optional named parameters among the ones listed below
///
/// \cgalNamedParamsBegin
///   \cgalParamNBegin{vertex_point_map}
///     \cgalParamDescription{a property map associating points to the vertices of `tm`}
///     \cgalParamDefault{`boost::get(CGAL::vertex_point, tm)`}
///   \cgalParamNEnd
/// \cgalNamedParamsEnd
///
/// \throws std::invalid_argument if a sample's ends are not an edge of `tm` or `t` is not in (0, 1)
///
/// <b>Complexity:</b> linear in the size of `tm` and `samples` for a bounded number of samples per edge.
///
/// \sa `refine_to_delaunay_mesh_by_voronoi()`
/// \cgalInclude{CGAL/Delaunay_mesh/geodesic_voronoi_condition.h}
template <class TriangleMesh, class SampleRange, class NamedParameters = parameters::Default_named_parameters>
std::vector<Voronoi_cell_violation<typename boost::graph_traits<TriangleMesh>::vertex_descriptor> >
voronoi_cells_outside_one_rings(const TriangleMesh& tm, const SampleRange& samples,
                                const NamedParameters& np = parameters::default_values())
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef internal::Mesh_geometry<TriangleMesh, NamedParameters> G;
  typedef typename G::Vertex_point_map Vertex_point_map;
  const Vertex_point_map vpm = G::vertex_point_map(tm, np);

  internal::Voronoi_sampling<TriangleMesh, Vertex_point_map> sampling(tm, vpm);
  for(const Split_vertex_origin<vertex_descriptor>& s : samples) {
    const auto h = halfedge(s.source, s.target, tm);
    if(!h.second || !(s.t > 0. && s.t < 1.))
      throw std::invalid_argument("voronoi_cells_outside_one_rings: a sample is not strictly inside an edge");
    const std::int32_t e = sampling.index(h.first);
    const bool along = sampling.input_edges()[std::size_t(e)].h == h.first;
    sampling.add_sample(e, along ? s.t : 1. - s.t);
  }
  std::vector<Voronoi_cell_violation<vertex_descriptor> > out;
  for(const internal::Local_violation& v : sampling.violations()) {
    Voronoi_cell_violation<vertex_descriptor> x;
    const auto& ies = sampling.input_edges();
    const auto& vs = sampling.input_vertices();
    x.is_vertex = v.generator.is_vertex();
    if(x.is_vertex) {
      x.vertex = vs[std::size_t(v.generator.vertex)];
    } else {
      x.sample.source = vs[std::size_t(ies[std::size_t(v.generator.edge)].source)];
      x.sample.target = vs[std::size_t(ies[std::size_t(v.generator.edge)].target)];
      x.sample.t = v.generator.t;
    }
    x.edge_source = vs[std::size_t(ies[std::size_t(v.edge)].source)];
    x.edge_target = vs[std::size_t(ies[std::size_t(v.edge)].target)];
    x.low = v.low;
    x.high = v.high;
    out.push_back(x);
  }
  return out;
}

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_GEODESIC_VORONOI_CONDITION_H
