// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The collapse phase of simplify_to_delaunay_mesh(): CGAL's Garland-Heckbert edge collapse of a
// copy of the mesh with double coordinates, copied as it passes given numbers of vertices; and a
// vertex-based estimate of the symmetric distance between two surfaces, by which that function
// picks among its trials.
// Needs Eigen (CGAL_Eigen3_support), like the policies it uses.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_GARLAND_HECKBERT_COLLAPSE_H
#define CGAL_DELAUNAY_MESH_INTERNAL_GARLAND_HECKBERT_COLLAPSE_H

#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/copy_face_graph.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The mesh type of the collapse phase (and of the distance estimates): doubles, whatever the
/// caller's kernel.
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Collapse_mesh;

/// The states of one collapse at given vertex counts, copied as the collapse passes them.
struct Collapse_snapshots
{
  std::vector<std::size_t> counts; // strictly decreasing
  std::vector<Collapse_mesh> meshes; // meshes[i] has counts[i] vertices with faces
};

/// Counts the collapses made (`edge_collapse()` calls `OnCollapsed()` after each one, once the
/// mesh and the kept vertex's point are updated) and copies the mesh at the counts of `snapshots`.
struct Collapse_counter : public CGAL::Surface_mesh_simplification::Edge_collapse_visitor_base<Collapse_mesh>
{
  std::size_t* collapses;
  std::size_t start;                 // vertices with faces before the first collapse
  Collapse_snapshots* snapshots;
  const Collapse_mesh* mesh;
  Collapse_counter(std::size_t* c, std::size_t n, Collapse_snapshots* s, const Collapse_mesh* m)
      : collapses(c), start(n), snapshots(s), mesh(m)
  {}
  template <class Profile, class Vertex>
  void OnCollapsed(const Profile&, const Vertex&)
  {
    ++*collapses;
    const std::size_t next = snapshots->meshes.size();
    if(next < snapshots->counts.size() && start - *collapses == snapshots->counts[next]) {
      snapshots->meshes.emplace_back();
      CGAL::copy_face_graph(*mesh, snapshots->meshes.back()); // skips the removed elements
    }
  }
};

/// Stops `edge_collapse()` once `to_remove` collapses are made (each removes one vertex).
struct Vertex_count_stop
{
  const std::size_t* collapses;
  std::size_t to_remove;
  template <class FT, class Profile>
  bool operator()(const FT&, const Profile&, std::size_t, std::size_t) const
  {
    return *collapses >= to_remove;
  }
};

/// One Garland-Heckbert edge collapse of a copy of `m` (plane quadrics with CGAL's boundary planes,
/// optimal placement, refused where a triangle's normal would turn by more than 90 degrees) down to
/// the last of `counts` (vertex counts, strictly decreasing, each below the vertices with faces of
/// `m`) or until no edge may collapse. Returns the copies of the mesh as the collapse passed each
/// count (fewer if it stopped early): each is what a collapse of `m` to that count alone gives,
/// the quadrics of the input accumulated all the way (a collapse started again from a collapsed
/// mesh starts from the quadrics of that mesh's faces instead, and goes elsewhere).
inline Collapse_snapshots garland_heckbert_collapse(const Collapse_mesh& m, std::vector<std::size_t> counts)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  typedef SMS::GarlandHeckbert_plane_policies<Collapse_mesh, CGAL::Epick> Policies;
  Collapse_snapshots snapshots;
  const std::size_t n = number_of_vertices_with_faces(m); // isolated vertices do not count
  CGAL_precondition(std::is_sorted(counts.rbegin(), counts.rend()));
  snapshots.counts = std::move(counts);
  if(snapshots.counts.empty() || snapshots.counts.front() >= n)
    return snapshots;
  Collapse_mesh c = m;
  std::size_t collapses = 0;
  Policies policies(c);
  const SMS::Bounded_normal_change_placement<typename Policies::Get_placement> placement(policies.get_placement());
  SMS::edge_collapse(c, Vertex_count_stop{&collapses, n - snapshots.counts.back()},
                     CGAL::parameters::get_cost(policies.get_cost())
                         .get_placement(placement)
                         .visitor(Collapse_counter(&collapses, n, &snapshots, &c)));
  return snapshots;
}

/// A surface with its AABB tree, for the distances of points to it.
class Surface_distance
{
  typedef CGAL::AABB_face_graph_triangle_primitive<Collapse_mesh> Primitive;
  typedef CGAL::AABB_traits<CGAL::Epick, Primitive> Tree_traits;
  typedef CGAL::AABB_tree<Tree_traits> Tree;

public:
  /// `m` must outlive this object and stay unchanged.
  explicit Surface_distance(const Collapse_mesh& m) : mesh_(&m), tree_(faces(m).first, faces(m).second, m)
  {
    tree_.accelerate_distance_queries();
  }

  /// The largest distance to this surface of a vertex or a face centroid of `other`; or, as soon
  /// as one of them is farther than `bound`, its distance (the caller only needs to know that the
  /// largest is above `bound`).
  double farthest_point_of(const Collapse_mesh& other,
                           double bound = std::numeric_limits<double>::infinity()) const
  {
    const double bound2 = bound * bound;
    double d2 = 0.;
    const auto beyond_bound = [&](const auto& point) { // takes in the distance of `point`
      d2 = (std::max)(d2, tree_.squared_distance(point));
      return d2 > bound2;
    };
    for(const auto v : vertices(other))
      if(beyond_bound(other.point(v)))
        return std::sqrt(d2);
    for(const auto f : faces(other)) {
      const auto h = halfedge(f, other);
      if(beyond_bound(CGAL::centroid(other.point(source(h, other)), other.point(target(h, other)),
                                     other.point(target(next(h, other), other)))))
        return std::sqrt(d2);
    }
    return std::sqrt(d2);
  }

  /// An estimate of the symmetric Hausdorff distance between this surface and `other`'s: the
  /// largest distance of a vertex or a face centroid of either to the other surface; or some
  /// distance above `bound` as soon as one is found (see farthest_point_of()). The points of
  /// `other` go first: when it is the coarser surface, they are fewer.
  double estimate_to(const Surface_distance& other, double bound = std::numeric_limits<double>::infinity()) const
  {
    const double d = farthest_point_of(*other.mesh_, bound);
    if(d > bound)
      return d;
    return (std::max)(d, other.farthest_point_of(*mesh_, bound));
  }

private:
  const Collapse_mesh* mesh_;
  Tree tree_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_GARLAND_HECKBERT_COLLAPSE_H
