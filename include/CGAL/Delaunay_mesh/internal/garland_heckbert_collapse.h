// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The collapse phase of simplify_to_delaunay_mesh(): CGAL's Garland-Heckbert edge collapse down to
// a number of vertices, on a copy of the mesh with double coordinates; and a vertex-based estimate
// of the symmetric distance between two surfaces, by which that function picks among its trials.
// Needs Eigen (CGAL_Eigen3_support), like the policies it uses.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_GARLAND_HECKBERT_COLLAPSE_H
#define CGAL_DELAUNAY_MESH_INTERNAL_GARLAND_HECKBERT_COLLAPSE_H

#include <CGAL/Delaunay_mesh/internal/mesh_operations.h>

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_simplification/Edge_collapse_visitor_base.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/Bounded_normal_change_placement.h>
#include <CGAL/Surface_mesh_simplification/Policies/Edge_collapse/GarlandHeckbert_plane_policies.h>
#include <CGAL/Surface_mesh_simplification/edge_collapse.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <memory>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// The mesh type of the collapse phase (and of the distance estimates): doubles, whatever the
/// caller's kernel.
typedef CGAL::Surface_mesh<CGAL::Epick::Point_3> Collapse_mesh;

/// Counts the collapses made (`edge_collapse()` calls `OnCollapsed()` after each one).
struct Collapse_counter : public CGAL::Surface_mesh_simplification::Edge_collapse_visitor_base<Collapse_mesh>
{
  std::size_t* collapses;
  explicit Collapse_counter(std::size_t* c) : collapses(c) {}
  template <class Profile, class Vertex>
  void OnCollapsed(const Profile&, const Vertex&)
  {
    ++*collapses;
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

/// Garland-Heckbert edge collapse of `m` (plane quadrics with CGAL's boundary planes, optimal
/// placement, refused where a triangle's normal would turn by more than 90 degrees) until it has
/// `target` vertices or no edge may collapse; the removed elements are collected. Returns the
/// number of collapses.
inline std::size_t garland_heckbert_collapse(Collapse_mesh& m, std::size_t target)
{
  namespace SMS = CGAL::Surface_mesh_simplification;
  typedef SMS::GarlandHeckbert_plane_policies<Collapse_mesh, CGAL::Epick> Policies;
  const std::size_t n = number_of_vertices_with_faces(m); // isolated vertices do not count
  if(n <= target)
    return 0;
  std::size_t collapses = 0;
  Policies policies(m);
  const SMS::Bounded_normal_change_placement<typename Policies::Get_placement> placement(policies.get_placement());
  SMS::edge_collapse(m, Vertex_count_stop{&collapses, n - target},
                     CGAL::parameters::get_cost(policies.get_cost())
                         .get_placement(placement)
                         .visitor(Collapse_counter(&collapses)));
  m.collect_garbage();
  return collapses;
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

  /// The largest distance to this surface of a vertex or a face centroid of `other`.
  double farthest_point_of(const Collapse_mesh& other) const
  {
    double d2 = 0.;
    for(const auto v : vertices(other))
      d2 = (std::max)(d2, tree_.squared_distance(other.point(v)));
    for(const auto f : faces(other)) {
      const auto h = halfedge(f, other);
      d2 = (std::max)(d2, tree_.squared_distance(CGAL::centroid(other.point(source(h, other)),
                                                                other.point(target(h, other)),
                                                                other.point(target(next(h, other), other)))));
    }
    return std::sqrt(d2);
  }

  /// An estimate of the symmetric Hausdorff distance between this surface and `other`'s: the
  /// largest distance of a vertex or a face centroid of either to the other surface.
  double estimate_to(const Surface_distance& other) const
  {
    return (std::max)(farthest_point_of(*other.mesh_), other.farthest_point_of(*mesh_));
  }

private:
  const Collapse_mesh* mesh_;
  Tree tree_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_GARLAND_HECKBERT_COLLAPSE_H
