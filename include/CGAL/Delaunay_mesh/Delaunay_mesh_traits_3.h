// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The default model of the `DelaunayMeshTraits_3` concept.

#ifndef CGAL_DELAUNAY_MESH_DELAUNAY_MESH_TRAITS_3_H
#define CGAL_DELAUNAY_MESH_DELAUNAY_MESH_TRAITS_3_H

#include <CGAL/Delaunay_mesh/internal/kernel_requirements.h>
#include <CGAL/Delaunay_mesh/internal/predicates.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <type_traits>

namespace CGAL {
namespace Delaunay_mesh {

namespace internal {
/// `a + t (b - a)` with the kernel `K`'s own constructions, from the two end points only.
template <class K>
struct Point_on_segment_3
{
  typename K::Point_3 operator()(const typename K::Point_3& a, const typename K::Point_3& b, double t) const
  {
    const K k;
    const typename K::Vector_3 ab = k.construct_vector_3_object()(a, b);
    return k.construct_translated_point_3_object()(a, k.construct_scaled_vector_3_object()(ab, typename K::FT(t)));
  }
};

/// A predicate of a lazy exact kernel `K` (`Epeck`), decided by the `Epick` predicate `G` on the
/// doubles where every point's coordinates are doubles exactly (their intervals are single doubles:
/// input vertices, split points stored rounded, moved vertices of the simplification), else by the
/// kernel's own `F`. Both are exact, so the answer is the same; `Epick`'s static filter and its
/// exact fallback on floating-point expansions avoid the lazy kernel's interval arithmetic and
/// rational numbers, the costly part of `Epeck` on degenerate configurations (right angles,
/// cocircular and coplanar points).
template <class F, class G>
struct Double_points_first
{
  F f;
  G g;

  Double_points_first() = default;
  Double_points_first(const F& own) : f(own) {}
  Double_points_first(const F& own, const G& on_doubles) : f(own), g(on_doubles) {}

  template <class P>
  static CGAL::Epick::Point_3 doubles(const P& p)
  {
    const std::array<double, 3> x = internal::held_doubles(p);
    return CGAL::Epick::Point_3(x[0], x[1], x[2]);
  }
  template <class... P>
  auto operator()(const P&... p) const -> decltype(f(p...))
  {
    if((internal::holds_doubles(p) && ...))
      return g(doubles(p)...);
    return f(p...);
  }
};

/// `F` itself, or with a lazy exact kernel `K`, `F` behind `Double_points_first` with `G`.
template <class K, class F, class G>
using Double_points_first_if_lazy = std::conditional_t<Is_lazy_exact_kernel<K>::value, Double_points_first<F, G>, F>;

} // namespace internal

/// \ingroup PkgDelaunayMeshRef
/// The default model of `DelaunayMeshTraits_3`, built on a \cgal kernel `K`.
///
/// The two Delaunay predicates are exact: they are filtered (interval arithmetic, then an exact
/// fallback) on kernels that have filtered predicates, such as
/// `Exact_predicates_inexact_constructions_kernel` and `Exact_predicates_exact_constructions_kernel`,
/// and evaluated with `K`'s own number type otherwise. They use no square root.
///
/// It is the traits used when the named parameter `geom_traits` is not given: `K` is then the
/// kernel of the point type of the vertex point map. Pass another model of `DelaunayMeshTraits_3`
/// to change how the package decides "locally Delaunay", "coplanar" or where a split point lies.
///
/// With a lazy exact kernel (`Exact_predicates_exact_constructions_kernel`), each predicate first
/// checks whether all its points hold doubles exactly (the interval approximation of every
/// coordinate is a single double: input vertices, split points stored with
/// `round_split_points(true)`, the vertices of a simplification), and then decides with the
/// predicate of `Exact_predicates_inexact_constructions_kernel` on those doubles: the same exact
/// answer, without the lazy kernel's interval arithmetic and rational numbers. Predicates on
/// constructed points (exact split points) are the kernel's own.
///
/// With a kernel whose predicates round but whose coordinates are doubles or floats
/// (`Simple_cartesian<double>`, the point type of many \cgal examples and converters), every
/// predicate is evaluated exactly on those coordinates, by
/// `Exact_predicates_inexact_constructions_kernel` (the conversion of a double is exact); split
/// points are constructed with `K`, in double. Any other kernel whose predicates round is rejected
/// at compile time with a message.
///
/// \tparam K a \cgal kernel (a model of `Kernel`), e.g. `CGAL::Exact_predicates_inexact_constructions_kernel`
/// \tparam double_coordinates_only internal: selects the converting variant for
///         `Simple_cartesian<double>`-like kernels; leave it defaulted
///
/// \cgalModels `DelaunayMeshTraits_3`
///
/// \sa \ref Delaunay_mesh_kernels "Choosing a kernel" in the user manual
/// \cgalExample{examples/refine_polyhedron_epeck.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/Delaunay_mesh_traits_3.h}
template <class K, bool double_coordinates_only = internal::Has_double_coordinates_only<K>::value>
class Delaunay_mesh_traits_3
{
  static_assert(internal::Check_kernel_has_exact_predicates<K>::value, "");

public:
  /// The kernel.
  typedef K Kernel;
  /// The number type of the kernel.
  typedef typename K::FT FT;
  /// The point type of the kernel; the value type of the vertex point map.
  typedef typename K::Point_3 Point_3;
  /// The vector type of the kernel.
  typedef typename K::Vector_3 Vector_3;

  /// `CGAL::Sign operator()(p, q, r)`: the sign of the cotangent of the angle at `r` in the
  /// triangle (p, q, r); a boundary edge pq with apex r is locally Delaunay iff it is not NEGATIVE.
  typedef internal::Double_points_first_if_lazy<K, internal::Filtered_if_possible<K, internal::Cotangent_sign_3_impl>,
                                                internal::Filtered_if_possible<CGAL::Epick, internal::Cotangent_sign_3_impl> >
      Cotangent_sign_3;
  /// `CGAL::Sign operator()(p, q, r, s)`: the sign of cot(alpha) + cot(beta) where alpha is the
  /// angle at `r` in (p, q, r) and beta the angle at `s` in (q, p, s); an interior edge pq is
  /// locally Delaunay iff it is not NEGATIVE (cocircular, ZERO, counts as Delaunay).
  typedef internal::Double_points_first_if_lazy<K, internal::Cotangent_sum_sign_3<K>,
                                                internal::Cotangent_sum_sign_3<CGAL::Epick> >
      Cotangent_sum_sign_3;
  /// `CGAL::Sign operator()(a, b, c, q0, q1, q2)`: the orientation of the triangle (a, b, c) seen
  /// along the normal of the triangle (q0, q1, q2): the sign of
  /// det(b - a, c - a, (q1 - q0) x (q2 - q0)).
  typedef internal::Double_points_first_if_lazy<
      K, internal::Filtered_if_possible<K, internal::Orientation_along_normal_3_impl>,
      internal::Filtered_if_possible<CGAL::Epick, internal::Orientation_along_normal_3_impl> >
      Orientation_along_normal_3;
  /// `CGAL::Sign operator()(v, w, x, y)`: the sign of ((x - v) x (y - v)) . ((x - w) x (y - w)),
  /// POSITIVE iff moving the corner v of the triangle (v, x, y) to w keeps it oriented the same way.
  typedef internal::Double_points_first_if_lazy<K, internal::Normal_agreement_3<K>,
                                                internal::Normal_agreement_3<CGAL::Epick> >
      Normal_agreement_3;
  /// `bool operator()(p, q, r, s)`: whether the triangles (p, q, r) and (q, p, s) are folded at
  /// their common edge pq, i.e. their dihedral angle there is below 30 degrees: with
  /// n_r = (q - p) x (r - p) and n_s = (q - p) x (s - p), n_r . n_s > (sqrt(3) / 2) |n_r| |n_s|.
  typedef internal::Double_points_first_if_lazy<K, internal::Is_folded_3<K>, internal::Is_folded_3<CGAL::Epick> >
      Is_folded_3;
  /// `bool operator()(a, b, c, d, e, f)`: whether the normals n1 = (b - a) x (c - a) and
  /// n2 = (e - d) x (f - d) of two triangles make an angle of at most acos(`cosine`), where
  /// `cosine` in (0, 1] is given to `normals_within_angle_3_object(cosine)`: n1 . n2 >= 0 and
  /// (n1 . n2)^2 >= cosine^2 |n1|^2 |n2|^2, decided exactly (planar regions of
  /// `parameters::cosine_of_maximum_angle()`).
  typedef internal::Double_points_first_if_lazy<K, internal::Normals_within_angle_3<K>,
                                                internal::Normals_within_angle_3<CGAL::Epick> >
      Normals_within_angle_3;
  /// `K::Coplanar_3`: whether four points are coplanar (planar regions, flippable edges); with a
  /// lazy exact kernel, behind the shortcut through doubles described above (as every predicate here).
  typedef internal::Double_points_first_if_lazy<K, typename K::Coplanar_3, CGAL::Epick::Coplanar_3> Coplanar_3;
  /// `K::Coplanar_orientation_3` (with a lazy exact kernel, behind the same shortcut).
  typedef internal::Double_points_first_if_lazy<K, typename K::Coplanar_orientation_3,
                                                CGAL::Epick::Coplanar_orientation_3>
      Coplanar_orientation_3;
  /// `K::Collinear_3`: whether three points are collinear (zero-area faces; with a lazy exact
  /// kernel, behind the same shortcut).
  typedef internal::Double_points_first_if_lazy<K, typename K::Collinear_3, CGAL::Epick::Collinear_3> Collinear_3;

  /// `Point_3 operator()(a, b, t)`: the point `a + t (b - a)`. The result depends only on `a`, `b`
  /// and `t`, so a split point is always constructed from its input edge's end points (no chain of
  /// constructions: with a lazy exact kernel the expression DAG stays of constant depth).
  struct Construct_point_on_segment_3 : public internal::Point_on_segment_3<K>
  {
#ifdef DOXYGEN_RUNNING
    /// returns `a + t (b - a)`
    Point_3 operator()(const Point_3& a, const Point_3& b, double t) const;
#endif
  };

  /// A default-constructed kernel.
  Delaunay_mesh_traits_3() = default;
  /// Uses the kernel `k` for the kernel's functors (`Coplanar_3`, `Coplanar_orientation_3`, `Collinear_3`).
  explicit Delaunay_mesh_traits_3(const K& k) : kernel_(k) {}

  /// \name Function objects
  /// @{

  /// returns a `Cotangent_sign_3`
  Cotangent_sign_3 cotangent_sign_3_object() const { return Cotangent_sign_3(); }
  /// returns a `Cotangent_sum_sign_3`
  Cotangent_sum_sign_3 cotangent_sum_sign_3_object() const { return Cotangent_sum_sign_3(); }
  /// returns an `Orientation_along_normal_3`
  Orientation_along_normal_3 orientation_along_normal_3_object() const { return Orientation_along_normal_3(); }
  /// returns a `Normal_agreement_3`
  Normal_agreement_3 normal_agreement_3_object() const { return Normal_agreement_3(); }
  /// returns an `Is_folded_3`
  Is_folded_3 is_folded_3_object() const { return Is_folded_3(); }
  /// returns a `Normals_within_angle_3` for the angle of cosine `cosine`
  Normals_within_angle_3 normals_within_angle_3_object(double cosine) const
  {
    if constexpr(internal::Is_lazy_exact_kernel<K>::value)
      return Normals_within_angle_3(internal::Normals_within_angle_3<K>(cosine),
                                    internal::Normals_within_angle_3<CGAL::Epick>(cosine));
    else
      return Normals_within_angle_3(cosine);
  }
  /// returns the kernel's `Coplanar_3` (with a lazy exact kernel, wrapped as above)
  Coplanar_3 coplanar_3_object() const { return Coplanar_3(kernel_.coplanar_3_object()); }
  /// returns the kernel's `Coplanar_orientation_3` (with a lazy exact kernel, wrapped as above)
  Coplanar_orientation_3 coplanar_orientation_3_object() const
  {
    return Coplanar_orientation_3(kernel_.coplanar_orientation_3_object());
  }
  /// returns the kernel's `Collinear_3` (with a lazy exact kernel, wrapped as above)
  Collinear_3 collinear_3_object() const { return Collinear_3(kernel_.collinear_3_object()); }
  /// returns a `Construct_point_on_segment_3`
  Construct_point_on_segment_3 construct_point_on_segment_3_object() const { return Construct_point_on_segment_3(); }

  /// @}

  /// returns the kernel
  const K& kernel() const { return kernel_; }

private:
  K kernel_;
};

#ifndef DOXYGEN_RUNNING
namespace internal {

/// A functor of the Epick traits applied to points of a kernel with double (or float) coordinates,
/// converted exactly.
template <class F>
struct Epick_converting_functor
{
  F f;
  template <class P>
  static CGAL::Epick::Point_3 convert(const P& p)
  {
    return CGAL::Epick::Point_3(double(p.x()), double(p.y()), double(p.z()));
  }
  template <class... P>
  auto operator()(const P&... p) const -> decltype(f(convert(p)...))
  {
    return f(convert(p)...);
  }
};

} // namespace internal

/// The variant for kernels whose coordinates are doubles (or floats) and whose predicates round:
/// predicates by Epick on the converted points, constructions by `K`.
template <class K>
class Delaunay_mesh_traits_3<K, true>
{
  typedef Delaunay_mesh_traits_3<CGAL::Epick> Epick_traits;
  template <class F>
  using Converting = internal::Epick_converting_functor<F>;

public:
  typedef K Kernel;
  typedef typename K::FT FT;
  typedef typename K::Point_3 Point_3;
  typedef typename K::Vector_3 Vector_3;

  typedef Converting<typename Epick_traits::Cotangent_sign_3> Cotangent_sign_3;
  typedef Converting<typename Epick_traits::Cotangent_sum_sign_3> Cotangent_sum_sign_3;
  typedef Converting<typename Epick_traits::Orientation_along_normal_3> Orientation_along_normal_3;
  typedef Converting<typename Epick_traits::Normal_agreement_3> Normal_agreement_3;
  typedef Converting<typename Epick_traits::Is_folded_3> Is_folded_3;
  typedef Converting<typename Epick_traits::Normals_within_angle_3> Normals_within_angle_3;
  typedef Converting<typename Epick_traits::Coplanar_3> Coplanar_3;
  typedef Converting<typename Epick_traits::Coplanar_orientation_3> Coplanar_orientation_3;
  typedef Converting<typename Epick_traits::Collinear_3> Collinear_3;

  typedef internal::Point_on_segment_3<K> Construct_point_on_segment_3;

  Delaunay_mesh_traits_3() = default;
  explicit Delaunay_mesh_traits_3(const K& k) : kernel_(k) {}

  Cotangent_sign_3 cotangent_sign_3_object() const { return {epick_.cotangent_sign_3_object()}; }
  Cotangent_sum_sign_3 cotangent_sum_sign_3_object() const { return {epick_.cotangent_sum_sign_3_object()}; }
  Orientation_along_normal_3 orientation_along_normal_3_object() const
  {
    return {epick_.orientation_along_normal_3_object()};
  }
  Normal_agreement_3 normal_agreement_3_object() const { return {epick_.normal_agreement_3_object()}; }
  Is_folded_3 is_folded_3_object() const { return {epick_.is_folded_3_object()}; }
  Normals_within_angle_3 normals_within_angle_3_object(double cosine) const
  {
    return {epick_.normals_within_angle_3_object(cosine)};
  }
  Coplanar_3 coplanar_3_object() const { return {epick_.coplanar_3_object()}; }
  Coplanar_orientation_3 coplanar_orientation_3_object() const { return {epick_.coplanar_orientation_3_object()}; }
  Collinear_3 collinear_3_object() const { return {epick_.collinear_3_object()}; }
  Construct_point_on_segment_3 construct_point_on_segment_3_object() const { return Construct_point_on_segment_3(); }

  const K& kernel() const { return kernel_; }

private:
  K kernel_;
  Epick_traits epick_;
};
#endif // DOXYGEN_RUNNING

namespace internal {

/// The traits the package uses for what was given as `geom_traits`: a model of
/// `DelaunayMeshTraits_3` as it is, or a \cgal kernel, wrapped into `Delaunay_mesh_traits_3`.
template <class T, class = void>
struct Is_delaunay_mesh_traits : std::false_type
{};
template <class T>
struct Is_delaunay_mesh_traits<T, std::void_t<typename T::Cotangent_sum_sign_3, typename T::Construct_point_on_segment_3> >
  : std::true_type
{};
template <class T, class = void>
struct Is_kernel : std::false_type
{};
template <class T>
struct Is_kernel<T, std::void_t<typename T::Point_3, typename T::Construct_point_3, typename T::Coplanar_3> >
  : std::true_type
{};

template <class T, bool traits = Is_delaunay_mesh_traits<T>::value, bool kernel = Is_kernel<T>::value>
struct Traits_from_geom_traits
{
  static_assert(traits || kernel,
                "Delaunay_mesh: the named parameter geom_traits must be a model of DelaunayMeshTraits_3 (such as "
                "CGAL::Delaunay_mesh::Delaunay_mesh_traits_3<K>) or a CGAL kernel");
  typedef T type;
  static const T& make(const T& t) { return t; }
};
template <class T>
struct Traits_from_geom_traits<T, false, true>
{
  typedef Delaunay_mesh_traits_3<T> type;
  static type make(const T& k) { return type(k); }
};

} // namespace internal

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_DELAUNAY_MESH_TRAITS_3_H
