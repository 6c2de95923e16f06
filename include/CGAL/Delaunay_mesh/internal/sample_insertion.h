// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The dual of the geodesic Voronoi diagram GVD(V u S), in practice (Liu et al. 2015, Section 4.1):
//
//   1  insert every sample of S as a split of its input edge (in the order of the parameter)
//   2  Lawson-flip the NLD edges inside the planar regions of the input
//   3  repair: split every NLD edge left (a sub-edge of an input edge) at the candidate of its
//      pool nearest the middle of the sub-edge, else at the middle, and flip again, until no NLD
//      edge is left. When Theorem 1's condition holds for the exact sample points this pass has
//      nothing to do on closed meshes; it catches the boundary cases the theorem does not cover and
//      the rounding of the stored points (a kernel that constructs in double). Its splits are
//      counted apart (`Voronoi_refinement_statistics::repair_splits`).
//
// Every change is journaled and undone, last first, if an exception leaves the function, so the
// caller's mesh is never half-changed. All decisions are exact predicates on the stored points.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_SAMPLE_INSERTION_H
#define CGAL_DELAUNAY_MESH_INTERNAL_SAMPLE_INSERTION_H

#include <CGAL/Delaunay_mesh/exceptions.h>
#include <CGAL/Delaunay_mesh/internal/candidate_samples.h>
#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>
#include <CGAL/Delaunay_mesh/internal/lawson_flips.h>
#include <CGAL/Delaunay_mesh/internal/local_delaunay.h>
#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>
#include <CGAL/Delaunay_mesh/internal/planar_regions.h>
#include <CGAL/Delaunay_mesh/internal/rounding.h>
#include <CGAL/Delaunay_mesh/internal/split_vertex.h>
#include <CGAL/Delaunay_mesh/internal/undo_journal.h>
#include <CGAL/Delaunay_mesh/internal/voronoi_sampling.h>
#include <CGAL/Delaunay_mesh/parameters.h>
#include <CGAL/Delaunay_mesh/refinement_visitor.h>

#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/properties.h>
#include <CGAL/Algebraic_structure_traits.h>
#include <CGAL/Kernel_traits.h>

#include <boost/graph/graph_traits.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

struct Sample_insertion_result
{
  std::size_t sample_splits = 0, repair_splits = 0, boundary_splits = 0, flips = 0;
  double largest_deviation = 0., largest_relative_deviation = 0.;
};

template <class TriangleMesh, class VertexPointMap, class Traits, class Visitor, class OriginMap>
class Sample_insertion
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename Traits::Point_3 Point_3;
  typedef Voronoi_sampling<TriangleMesh, VertexPointMap> Sampling;
  static constexpr bool exact_constructions =
      CGAL::Algebraic_structure_traits<typename CGAL::Kernel_traits<Point_3>::Kernel::FT>::Is_exact::value;

  typedef Split_vertex_data Vertex_data;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_vertex_property_t<Vertex_data> >::type Vertex_data_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_edge_property_t<std::int32_t> >::type Edge_int_map;
  typedef typename boost::property_map<TriangleMesh, CGAL::dynamic_face_property_t<std::int32_t> >::type Face_int_map;

public:
  Sample_insertion(TriangleMesh& tm, VertexPointMap vpm, const Traits& traits, Visitor& visitor,
                   OriginMap origin_map, std::size_t maximum_number_of_splits, bool round_split_points)
    : tm_(tm), vpm_(vpm), traits_(traits), visitor_(visitor), origin_map_(origin_map),
      cap_(maximum_number_of_splits), round_(round_split_points),
      vertex_data_(get(CGAL::dynamic_vertex_property_t<Vertex_data>(), tm)),
      edge_input_(get(CGAL::dynamic_edge_property_t<std::int32_t>(), tm)),
      region_(get(CGAL::dynamic_face_property_t<std::int32_t>(), tm))
  {}

  /// Inserts the samples of `sampling` (built on this same, unmodified mesh), flips, repairs.
  Sample_insertion_result run(const Sampling& sampling)
  {
    set_up(sampling);
    try {
      for(std::size_t k = 0; k < edges_.size(); ++k) {
        // Along a halfedge with a face, nearest its source first; h stays the far part.
        const std::vector<double>& ts = sampling.samples()[k];
        const halfedge_descriptor h = edges_[k].h;
        if(!is_border(h, tm_)) {
          for(auto it = ts.begin(); it != ts.end(); ++it)
            insert_vertex(h, std::int32_t(k), *it);
        } else {
          for(auto it = ts.rbegin(); it != ts.rend(); ++it)
            insert_vertex(opposite(h, tm_), std::int32_t(k), *it);
        }
        result_.sample_splits += ts.size();
      }
      for(const edge_descriptor e : edges(tm_))
        examine(e);
      flip_region();
      repair();
      measure_deviations();
    } catch(...) {
      journal_.roll_back(tm_);
      throw;
    }
    journal_.release();
    return result_;
  }

private:
  void set_up(const Sampling& sampling)
  {
    for(const auto& ie : sampling.input_edges()) {
      Input_edge x;
      x.h = ie.h;
      x.source = source(ie.h, tm_);
      x.target = target(ie.h, tm_);
      x.pool = ie.pool;
      edges_.push_back(x);
    }
    for(const vertex_descriptor v : vertices(tm_))
      put(vertex_data_, v, Vertex_data());
    for(const edge_descriptor e : edges(tm_))
      put(edge_input_, e, std::int32_t(sampling.index(halfedge(e, tm_))));
    const std::size_t n_regions = compute_planar_regions(tm_, vpm_, traits_, region_);
    region_reference_.assign(n_regions, std::array<vertex_descriptor, 3>());
    std::vector<bool> seen(n_regions, false);
    for(const face_descriptor f : faces(tm_)) {
      const std::int32_t r = get(region_, f);
      if(seen[std::size_t(r)])
        continue;
      seen[std::size_t(r)] = true;
      const halfedge_descriptor h = halfedge(f, tm_);
      region_reference_[std::size_t(r)] = {{source(h, tm_), target(h, tm_), target(next(h, tm_), tm_)}};
    }
    // Lawson's flips in a planar triangulation of n points are O(n^2): with m samples on an input
    // edge, O(m^2) in each face, O(m E) in all once the E edges are split. A cap well above that
    // only guards against cycles that rounded points (off the region's plane) can make.
    std::size_t m = 0;
    for(const auto& ts : sampling.samples())
      m = (std::max)(m, ts.size());
    flip_cap_ = (16 + 8 * m) * (std::size_t(num_edges(tm_)) + 3 * sampling.number_of_samples()) + 1024;
  }

  struct Input_edge
  {
    halfedge_descriptor h;
    vertex_descriptor source, target;
    Candidate_samples::Edge_pool pool;
  };

  std::array<double, 3> xyz(vertex_descriptor v) const { return double_coordinates(get(vpm_, v)); }

  Point_3 split_point(const Input_edge& ie, double t) const
  {
    const Point_3 a = get(vpm_, ie.source), b = get(vpm_, ie.target);
    if(!round_)
      return traits_.construct_point_on_segment_3_object()(a, b, t);
    if constexpr(exact_constructions) {
      const Point_3 x = traits_.construct_point_on_segment_3_object()(a, b, t);
      return Point_3(nearest_double(x.x()), nearest_double(x.y()), nearest_double(x.z()));
    } else {
      const std::array<double, 3> x = nearest_double_point_on_segment(xyz(ie.source), xyz(ie.target), t);
      return Point_3(x[0], x[1], x[2]);
    }
  }

  bool stores_rounded_points() const { return !exact_constructions || round_; }

  double parameter_on(vertex_descriptor v, std::int32_t e) const
  {
    const Input_edge& ie = edges_[std::size_t(e)];
    if(v == ie.source) return 0.;
    if(v == ie.target) return 1.;
    return get(vertex_data_, v).t;
  }

  // --- flips ----------------------------------------------------------------------------------

  bool is_flippable(halfedge_descriptor h) const
  {
    const std::int32_t r = get(region_, face(h, tm_));
    if(r != get(region_, face(opposite(h, tm_), tm_)))
      return false;
    const auto& ref = region_reference_[std::size_t(r)];
    return is_flip_valid_in_plane(h, tm_, vpm_, traits_, get(vpm_, ref[0]), get(vpm_, ref[1]), get(vpm_, ref[2]));
  }

  void examine(edge_descriptor e)
  {
    const halfedge_descriptor h = face_halfedge(e, tm_);
    if(delaunay_sign(h, tm_, vpm_, traits_) != CGAL::NEGATIVE)
      return;
    if(!is_border_edge(h, tm_) && is_flippable(h))
      flips_.push_back(e);
    else
      work_.push_back(e);
  }

  /// Lawson's flips from the edges in `flips_` (lawson_flips.h); an NLD edge that cannot be
  /// flipped goes to the work list.
  void flip_region()
  {
    std::size_t n = 0;
    flip_until_locally_delaunay(
        flips_, tm_, vpm_, traits_, [this](halfedge_descriptor h) { return is_flippable(h); },
        [this](edge_descriptor e) { work_.push_back(e); },
        [this, &n](halfedge_descriptor h, edge_descriptor e) {
          CGAL::Euler::flip_edge(h, tm_);
          journal_.flipped(e);
          put(edge_input_, e, std::int32_t(-1)); // a diagonal of a planar region: on no input edge
          ++result_.flips;
          visitor_.on_flip(h);
          if(++n > flip_cap_) {
            if(!stores_rounded_points())
              CGAL_error_msg("flips inside a planar region with exact points do not end");
            throw Precision_limit_reached("Delaunay_mesh: the rounding of split points to doubles reached its limit: "
                                          "the edge flips inside a planar region do not end");
          }
        },
        [this](edge_descriptor a) { examine(a); });
  }

  // --- splits ---------------------------------------------------------------------------------

  void insert_vertex(halfedge_descriptor h, std::int32_t e_in, double t)
  {
    if(++splits_ > cap_)
      throw Split_limit_exceeded(cap_);
    const Input_edge& ie = edges_[std::size_t(e_in)];
    const Point_3 p = split_point(ie, t);
    const Point_3& pa = get(vpm_, source(h, tm_));
    const Point_3& pb = get(vpm_, target(h, tm_));
    const auto collinear = traits_.collinear_3_object();
    for(const halfedge_descriptor side : {h, opposite(h, tm_)}) {
      if(is_border(side, tm_))
        continue;
      const Point_3& apex = get(vpm_, target(next(side, tm_), tm_));
      if(collinear(pa, p, apex) || collinear(p, pb, apex) || p == pa || p == pb)
        throw Precision_limit_reached(
            "Delaunay_mesh: the rounding of split points to doubles reached its limit: a split point rounded to "
            "doubles coincides with an end of its sub-edge or is collinear with the apex of a triangle (it would "
            "make a zero-area triangle); an exact-constructions kernel stores the exact point instead");
    }
    const bool on_boundary = is_border_edge(h, tm_);
    const vertex_descriptor s = journal_.split_edge(
        h, p, tm_, vpm_,
        [this](face_descriptor f_new, face_descriptor f_old) { put(region_, f_new, get(region_, f_old)); },
        [this](edge_descriptor e_new, const edge_descriptor* e_old) {
          put(edge_input_, e_new, e_old ? get(edge_input_, *e_old) : std::int32_t(-1));
        });
    const Split_vertex_origin<vertex_descriptor> origin =
        record_split_vertex(s, e_in, ie.source, ie.target, t, vertex_data_, origin_map_);
    if(on_boundary)
      ++result_.boundary_splits;
    visitor_.on_split(s, origin);
  }

  /// Step 3: what the flips cannot fix, split (a small Algorithm 2 with a middle-of-the-pool rule).
  void repair()
  {
    while(!work_.empty()) {
      const edge_descriptor e = work_.back();
      work_.pop_back();
      const halfedge_descriptor h = face_halfedge(e, tm_);
      if(delaunay_sign(h, tm_, vpm_, traits_) != CGAL::NEGATIVE)
        continue;
      if(!is_border_edge(h, tm_) && is_flippable(h)) {
        flips_.push_back(e);
        flip_region();
        continue;
      }
      const std::int32_t e_in = get(edge_input_, e);
      if(e_in < 0) {
        if(stores_rounded_points())
          throw Precision_limit_reached("Delaunay_mesh: the rounding of split points to doubles reached its limit: "
                                        "an NLD edge inside a planar region can be neither flipped (rounded points "
                                        "bend the region) nor split (it lies on no input edge)");
        throw std::runtime_error("Delaunay_mesh: an NLD edge inside a planar region cannot be flipped: the coplanar "
                                 "faces there overlap or touch each other (the surface is not embedded)");
      }
      const double ta = parameter_on(source(h, tm_), e_in), tb = parameter_on(target(h, tm_), e_in);
      const double lo = (std::min)(ta, tb), hi = (std::max)(ta, tb), mid = 0.5 * (ta + tb);
      double t = mid;
      bool inside = false;
      if(!edges_[std::size_t(e_in)].pool.nearest(lo, hi, lo, hi, mid, t, inside) || !(t > lo && t < hi))
        t = mid;
      if(!(t > lo && t < hi))
        throw Precision_limit_reached("Delaunay_mesh: no double parameter is left strictly inside a sub-edge to split");
      insert_vertex(h, e_in, t);
      ++result_.repair_splits;
      // Every edge of the triangles around the new vertex has new opposite angles.
      const vertex_descriptor v = source(h, tm_); // h now runs from the new vertex
      for(const halfedge_descriptor g : CGAL::halfedges_around_target(v, tm_)) {
        examine(edge(g, tm_));
        if(!is_border(g, tm_))
          examine(edge(prev(g, tm_), tm_));
      }
      flip_region();
      if((result_.repair_splits & 255) == 0)
        visitor_.on_progress(result_.sample_splits + result_.repair_splits, work_.size());
    }
  }

  void measure_deviations()
  {
    if(!stores_rounded_points())
      return;
    for(const vertex_descriptor v : vertices(tm_)) {
      const Vertex_data& vd = get(vertex_data_, v);
      if(vd.input_edge < 0)
        continue;
      const Input_edge& ie = edges_[std::size_t(vd.input_edge)];
      const std::array<double, 3> p = xyz(v);
      const Split_point_deviation d(p, xyz(ie.source), xyz(ie.target), vd.t, round_);
      double shortest = (std::numeric_limits<double>::max)();
      for(const halfedge_descriptor g : CGAL::halfedges_around_target(v, tm_)) {
        const std::array<double, 3> q = xyz(source(g, tm_));
        shortest = (std::min)(shortest, std::hypot(q[0] - p[0], q[1] - p[1], q[2] - p[2]));
      }
      result_.largest_deviation = (std::max)(result_.largest_deviation, d.distance);
      result_.largest_relative_deviation = (std::max)(result_.largest_relative_deviation, d.distance / shortest);
    }
  }

  TriangleMesh& tm_;
  VertexPointMap vpm_;
  Traits traits_;
  Visitor& visitor_;
  OriginMap origin_map_;
  std::size_t cap_;
  bool round_;
  Vertex_data_map vertex_data_;
  Edge_int_map edge_input_;
  Face_int_map region_;
  std::vector<Input_edge> edges_;
  std::vector<std::array<vertex_descriptor, 3> > region_reference_;
  Undo_journal<TriangleMesh> journal_;
  std::vector<edge_descriptor> flips_, work_;
  std::size_t flip_cap_ = 0;
  std::size_t splits_ = 0;
  Sample_insertion_result result_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_SAMPLE_INSERTION_H
