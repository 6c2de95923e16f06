// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The default model of the `DelaunayMeshTraits_3` concept.

#ifndef CGAL_DELAUNAY_MESH_DELAUNAY_MESH_TRAITS_3_H
#define CGAL_DELAUNAY_MESH_DELAUNAY_MESH_TRAITS_3_H

#include <CGAL/Delaunay_mesh/internal/predicates.h>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// The default model of `DelaunayMeshTraits_3`, built on a CGAL kernel `K`.
///
/// The two Delaunay predicates are exact: they are filtered (interval arithmetic, then an exact
/// fallback) on kernels that have filtered predicates, such as
/// `Exact_predicates_inexact_constructions_kernel` and `Exact_predicates_exact_constructions_kernel`,
/// and evaluated with `K`'s own number type otherwise. They use no square root.
///
/// \cgalModels `DelaunayMeshTraits_3`
template <class K>
class Delaunay_mesh_traits_3
{
public:
  typedef K Kernel;
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;
  typedef typename K::Vector_3 Vector_3;

  /// `CGAL::Sign operator()(p, q, r)`: the sign of the cotangent of the angle at `r` in the
  /// triangle (p, q, r); a boundary edge pq with apex r is locally Delaunay iff it is not NEGATIVE.
  typedef internal::Filtered_if_possible<K, internal::Cotangent_sign_3_impl> Cotangent_sign_3;
  /// `CGAL::Sign operator()(p, q, r, s)`: the sign of cot(alpha) + cot(beta) where alpha is the
  /// angle at `r` in (p, q, r) and beta the angle at `s` in (q, p, s); an interior edge pq is
  /// locally Delaunay iff it is not NEGATIVE (cocircular, ZERO, counts as Delaunay).
  typedef internal::Cotangent_sum_sign_3<K> Cotangent_sum_sign_3;
  /// `CGAL::Sign operator()(a, b, c, q0, q1, q2)`: the orientation of the triangle (a, b, c) seen
  /// along the normal of the triangle (q0, q1, q2), i.e. the sign of
  /// det(b - a, c - a, (q1 - q0) x (q2 - q0)).
  typedef internal::Filtered_if_possible<K, internal::Orientation_along_normal_3_impl> Orientation_along_normal_3;
  /// `CGAL::Sign operator()(v, w, x, y)`: the sign of ((x - v) x (y - v)) . ((x - w) x (y - w)),
  /// POSITIVE iff moving the corner v of the triangle (v, x, y) to w keeps it oriented the same way.
  typedef internal::Normal_agreement_3<K> Normal_agreement_3;
  typedef typename K::Coplanar_3 Coplanar_3;
  typedef typename K::Coplanar_orientation_3 Coplanar_orientation_3;
  typedef typename K::Collinear_3 Collinear_3;

  /// `Point_3 operator()(a, b, t)`: the point `a + t (b - a)`. The result depends only on `a`, `b`
  /// and `t`, so a split point is always constructed from its input edge's end points (no chain of
  /// constructions: with a lazy exact kernel the expression DAG stays of constant depth).
  struct Construct_point_on_segment_3
  {
    Point_3 operator()(const Point_3& a, const Point_3& b, double t) const
    {
      const K k;
      const Vector_3 ab = k.construct_vector_3_object()(a, b);
      return k.construct_translated_point_3_object()(a, k.construct_scaled_vector_3_object()(ab, FT(t)));
    }
  };

  Delaunay_mesh_traits_3() = default;
  explicit Delaunay_mesh_traits_3(const K& k) : kernel_(k) {}

  Cotangent_sign_3 cotangent_sign_3_object() const { return Cotangent_sign_3(); }
  Cotangent_sum_sign_3 cotangent_sum_sign_3_object() const { return Cotangent_sum_sign_3(); }
  Orientation_along_normal_3 orientation_along_normal_3_object() const { return Orientation_along_normal_3(); }
  Normal_agreement_3 normal_agreement_3_object() const { return Normal_agreement_3(); }
  Coplanar_3 coplanar_3_object() const { return kernel_.coplanar_3_object(); }
  Coplanar_orientation_3 coplanar_orientation_3_object() const { return kernel_.coplanar_orientation_3_object(); }
  Collinear_3 collinear_3_object() const { return kernel_.collinear_3_object(); }
  Construct_point_on_segment_3 construct_point_on_segment_3_object() const { return Construct_point_on_segment_3(); }

  const K& kernel() const { return kernel_; }

private:
  K kernel_;
};

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_DELAUNAY_MESH_TRAITS_3_H
