// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// What `Delaunay_mesh_traits_3<K>` requires of its kernel: exact predicates. Every decision of the
// package (locally Delaunay or not, coplanar or not, zero area or not) is a sign of a polynomial in
// the stored coordinates; "is a Delaunay mesh" is a proven property only if those signs are exact.
// A kernel gives exact signs if it filters its predicates (interval arithmetic with an exact
// fallback: Epick, Epeck) or if its number type is exact (Simple_cartesian<Exact_rational>,
// Simple_cartesian<Lazy_exact_nt<...>>). Simple_cartesian<double> and Simple_cartesian<float>
// give rounded signs, but their coordinates are doubles: the traits then evaluate every predicate
// with Epick on those doubles (exactly). Any other kernel with rounding predicates (e.g.
// Simple_cartesian<long double>) is rejected at compile time.
// A lazy exact kernel (Epeck) is detected too: where all points of a predicate hold doubles
// exactly, the traits decide it with Epick on those doubles (Delaunay_mesh_traits_3.h).

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_KERNEL_REQUIREMENTS_H
#define CGAL_DELAUNAY_MESH_INTERNAL_KERNEL_REQUIREMENTS_H

#include <CGAL/Algebraic_structure_traits.h>

#include <array>
#include <type_traits>
#include <utility>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// Whether the predicates of the kernel `K` are exact: filtered, or on an exact number type.
template <class K>
struct Has_exact_predicates
  : std::integral_constant<bool, bool(K::Has_filtered_predicates) ||
                                     bool(CGAL::Algebraic_structure_traits<typename K::FT>::Is_exact::value)>
{};

/// Whether `K` rounds its predicates but stores coordinates that convert exactly to doubles
/// (`Simple_cartesian<double>`, `Simple_cartesian<float>`): the package then evaluates its
/// predicates exactly on those doubles, with `Exact_predicates_inexact_constructions_kernel`.
template <class K>
struct Has_double_coordinates_only
  : std::integral_constant<bool, !Has_exact_predicates<K>::value &&
                                     (std::is_same<typename K::FT, double>::value ||
                                      std::is_same<typename K::FT, float>::value)>
{};

/// Whether points of type `P` carry an interval approximation (`CGAL::approx()`, found by
/// argument-dependent lookup) next to an exact value computed on demand: the points of a lazy
/// exact kernel.
template <class P, class = void>
struct Has_interval_approximation : std::false_type
{};

template <class P>
struct Has_interval_approximation<P, std::void_t<decltype(approx(std::declval<const P&>()).x().inf())> >
  : std::true_type
{};

/// Whether `K` is a lazy exact kernel (`Exact_predicates_exact_constructions_kernel`). Where every
/// coordinate's interval is a single double, the exact value is that double (the interval
/// contains it), so a predicate on such points can be decided on the doubles.
template <class K>
struct Is_lazy_exact_kernel
  : std::integral_constant<bool, Has_interval_approximation<typename K::Point_3>::value &&
                                     bool(K::Has_filtered_predicates) && !Has_double_coordinates_only<K>::value>
{};

/// Whether every coordinate of the point `p` of a lazy exact kernel is a double exactly: its
/// interval approximation is a single double (input vertices, points stored rounded).
template <class P>
bool holds_doubles(const P& p)
{
  const auto& a = approx(p);
  return a.x().inf() == a.x().sup() && a.y().inf() == a.y().sup() && a.z().inf() == a.z().sup();
}

/// The coordinates of a point `p` for which holds_doubles(p).
template <class P>
std::array<double, 3> held_doubles(const P& p)
{
  const auto& a = approx(p);
  return {{a.x().inf(), a.y().inf(), a.z().inf()}};
}

/// Fails to compile, with the message below, for a kernel without exact predicates.
template <class K>
struct Check_kernel_has_exact_predicates
{
  static_assert(Has_exact_predicates<K>::value,
                "Delaunay_mesh_traits_3<K>: the kernel K has neither filtered predicates nor an exact number "
                "type, and its coordinates do not convert exactly to double (e.g. Simple_cartesian<long double>), "
                "so the Delaunay property could not be proven; use CGAL::Exact_predicates_inexact_constructions_kernel, "
                "CGAL::Exact_predicates_exact_constructions_kernel, a kernel on an exact number type, or "
                "Simple_cartesian<double>");
  static constexpr bool value = true;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_KERNEL_REQUIREMENTS_H
