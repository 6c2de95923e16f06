// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Issue 10: near-degenerate and near-planar inputs (test/near_planar_inputs.h), each under several
// random rotations (CGAL::Random, fixed seeds):
//  - a cap and a needle triangle finish: with exact constructions in one split (the exact foot of
//    the apex); with doubles, either a Delaunay mesh or a documented exception, the input restored;
//  - with parameters::cosine_of_maximum_angle(), the rotated fan, strip and cylinder refine with
//    the splits of their unrotated versions and about their flips; the output is exactly Delaunay,
//    keeps the input vertices bit for bit, puts every new vertex on an input edge, and lies within
//    the reported largest_surface_deviation of the input (measured independently: distances of
//    points of every output edge and face to the input triangles);
//  - on exactly planar inputs the parameter changes nothing; a bad cosine is rejected before any
//    change.

#ifndef DELAUNAY_MESH_TEST_NEAR_PLANAR_CHECKS_H
#define DELAUNAY_MESH_TEST_NEAR_PLANAR_CHECKS_H

#include "near_planar_inputs.h"
#include "refine_checks.h"

#include <CGAL/AABB_segment_primitive.h>
#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>

#include <cmath>
#include <map>
#include <string>
#include <vector>

namespace dmt {
namespace near_planar_tests {

inline Soup to_soup(const near_planar::Triangles& t)
{
  Soup s;
  for(const auto& p : t.points)
    s.add(p[0], p[1], p[2]);
  for(const auto& f : t.faces)
    s.tri(f[0], f[1], f[2]);
  return s;
}

/// cos(0.01 degree)
inline double cosine_001() { return std::cos(0.01 * near_planar::pi / 180.); }

/// The largest distance from points of the output (9 on every edge, the centroid of every face) to
/// the input triangles, in double; the distance to the input edges too, the smaller kept (the
/// point-triangle distance in double is unreliable on needles).
template <class Mesh>
double measured_deviation(const Mesh& tm, const near_planar::Triangles& input)
{
  typedef CGAL::Epick K;
  typedef std::vector<K::Triangle_3>::const_iterator TI;
  typedef std::vector<K::Segment_3>::const_iterator SI;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_triangle_primitive<K, TI> > > TTree;
  typedef CGAL::AABB_tree<CGAL::AABB_traits<K, CGAL::AABB_segment_primitive<K, SI> > > STree;
  std::vector<K::Triangle_3> triangles;
  std::vector<K::Segment_3> segments;
  auto P = [&input](std::size_t i) { return K::Point_3(input.points[i][0], input.points[i][1], input.points[i][2]); };
  for(const auto& f : input.faces) {
    triangles.emplace_back(P(f[0]), P(f[1]), P(f[2]));
    for(int i = 0; i < 3; ++i)
      segments.emplace_back(P(f[std::size_t(i)]), P(f[std::size_t((i + 1) % 3)]));
  }
  TTree tt(triangles.begin(), triangles.end());
  STree st(segments.begin(), segments.end());
  tt.accelerate_distance_queries();
  st.accelerate_distance_queries();
  const auto vpm = default_vpm(tm);
  auto D = [&](typename boost::graph_traits<Mesh>::vertex_descriptor v) {
    const auto& p = get(vpm, v);
    return K::Point_3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
  };
  double scale = 0.;
  for(const auto& p : input.points)
    for(double x : p)
      scale = (std::max)(scale, std::abs(x));
  const double suspicious = 1e-18 * scale * scale; // (1e-9 scale)^2: worth a second opinion
  double worst = 0.;
  auto query = [&](const K::Point_3& x) {
    double d2 = tt.squared_distance(x);
    if(d2 > suspicious)
      d2 = (std::min)(d2, st.squared_distance(x));
    worst = (std::max)(worst, d2);
  };
  for(const auto e : edges(tm)) {
    const K::Point_3 a = D(source(halfedge(e, tm), tm)), b = D(target(halfedge(e, tm), tm));
    for(int k = 1; k < 10; ++k)
      query(a + (double(k) / 10.) * (b - a));
  }
  for(const auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    query(CGAL::centroid(D(source(h, tm)), D(target(h, tm)), D(target(next(h, tm), tm))));
  }
  return std::sqrt(worst);
}

/// Refines a copy of `input` with `np` (plus a vertex origin map) and checks the output: exactly
/// Delaunay, the input vertices bit for bit, every new vertex on its input edge (exactly with
/// exact constructions), the deviation statistics consistent with an independent measure.
template <class Mesh, class NP>
DM::Refinement_statistics refine_checked(const near_planar::Triangles& input, const NP& np, const std::string& what,
                                         bool measure = true)
{
  typedef Mesh_types<Mesh> MT;
  typedef typename MT::VD VD;
  typedef typename MT::Origin Origin;
  INFO(what);
  Mesh tm = build_mesh<Mesh>(to_soup(input));
  const auto vpm = default_vpm(tm);
  std::map<VD, typename MT::Point> before;
  for(const VD v : vertices(tm))
    before.emplace(v, get(vpm, v));
  auto origins = get(CGAL::dynamic_vertex_property_t<Origin>(), tm);
  const DM::Refinement_statistics st = DM::refine_to_delaunay_mesh(tm, DMP::vertex_origin_map(origins, np));
  INFO("splits " << st.splits << ", flips " << st.flips << ", largest flip deviation " << st.largest_flip_deviation
                 << ", largest surface deviation " << st.largest_surface_deviation);
  const Exact_report rep = exact_delaunay_report(tm);
  CHECK(rep.nld() == 0);
  CHECK(rep.degenerate_faces == 0);
  CHECK(st.nld_after == 0);
  CHECK(CGAL::is_valid_polygon_mesh(tm));
  std::size_t moved = 0, off_edge = 0, new_vertices = 0;
  for(const VD v : vertices(tm)) {
    const auto it = before.find(v);
    if(it != before.end()) {
      if(!identical_points(it->second, get(vpm, v)))
        ++moved;
      continue;
    }
    ++new_vertices;
    const Origin o = get(origins, v);
    REQUIRE(before.count(o.source));
    REQUIRE(before.count(o.target));
    const auto &a = before.at(o.source), &b = before.at(o.target), &p = get(vpm, v);
    if constexpr(is_exact_construction_point<typename MT::Point>()) {
      if(!CGAL::collinear(to_exact(a), to_exact(p), to_exact(b)) ||
         !CGAL::collinear_are_strictly_ordered_along_line(to_exact(a), to_exact(p), to_exact(b)))
        ++off_edge;
    } else {
      for(int c = 0; c < 3; ++c)
        if(p[c] < (std::min)(a[c], b[c]) || p[c] > (std::max)(a[c], b[c]))
          ++off_edge;
    }
  }
  CHECK(moved == 0);
  CHECK(off_edge == 0);
  CHECK(new_vertices == st.splits);
  CHECK(st.largest_flip_deviation <= st.largest_surface_deviation);
  // the bound holds, up to the rounding of split points (a few ulps of the coordinates) and of
  // the measurement
  double scale = 0.;
  for(const auto& p : input.points)
    for(double x : p)
      scale = (std::max)(scale, std::abs(x));
  if(!measure) // caps and needles: a double distance to a triangle 1e-10 high measures nothing
    return st;
  const double measured = measured_deviation(tm, input);
  INFO("measured deviation " << measured);
  CHECK(measured <= st.largest_surface_deviation + 64 * scale * std::ldexp(1., -52));
  return st;
}

/// Counts the splits (a visitor also makes the default rule a single run).
struct Split_counter : DM::Default_refinement_visitor
{
  std::size_t* n = nullptr;
  template <class V>
  void on_split(V, const DM::Split_vertex_origin<V>&) { ++*n; }
};

/// Refines `t` with `np`: either a Delaunay mesh, or Precision_limit_reached with the input restored
/// and the sizes in ulps in the message.
template <class Mesh, class NP>
void delaunay_or_precision_limit(const near_planar::Triangles& t, const NP& np, const std::string& what)
{
  Mesh tm = build_mesh<Mesh>(to_soup(t));
  const Surface_state<Mesh> state(tm);
  try {
    DM::refine_to_delaunay_mesh(tm, np);
    INFO(what);
    CHECK(exact_delaunay_report(tm).nld() == 0);
  } catch(const DM::Precision_limit_reached& e) {
    INFO(what << ": " << e.what());
    CHECK(Surface_state<Mesh>(tm) == state);
    CHECK(std::string(e.what()).find("ulps of its coordinates") != std::string::npos);
  }
}

/// Cap and needle: with exact constructions, one split each (the exact foot), rotated or not;
/// with doubles, the unrotated needle in one split, and the rotated ones end with a Delaunay mesh
/// or a documented exception, the input restored. `with_rounded_points`: also the default rule on
/// the rotated cap and needle with rounded split points, which stops at their sharp corners after
/// a few splits (Precision_limit_reached, see below).
template <class Mesh>
void cap_and_needle(const std::string& tag, bool with_rounded_points)
{
  constexpr bool exact = is_exact_construction_point<typename Mesh_types<Mesh>::Point>();
  {
    const auto st = refine_checked<Mesh>(near_planar::needle(), DMP::default_values(), tag + " needle", false);
    CHECK(st.splits == 1);
  }
  for(unsigned seed : {1u, 2u, 3u}) {
    const std::string s = " (seed " + std::to_string(seed) + ")";
    for(const bool is_cap : {true, false}) {
      const near_planar::Triangles t = near_planar::rotated(is_cap ? near_planar::cap() : near_planar::needle(), seed);
      const std::string what = tag + (is_cap ? " rotated cap" : " rotated needle") + s;
      if constexpr(exact) {
        for(const DM::Split_rule rule : {DM::Split_rule::ADAPTIVE, DM::Split_rule::GEOMETRY_AWARE}) {
          const auto st = refine_checked<Mesh>(t, DMP::split_rule(rule), what, false);
          CHECK(st.splits == 1);
          CHECK(st.largest_split_point_deviation == 0.);
        }
      } else // the paper's rule stops at the rounding at once (or succeeds)
        delaunay_or_precision_limit<Mesh>(t, DMP::split_rule(DM::Split_rule::GEOMETRY_AWARE), what);
    }
  }
  // Rounded split points on the rotated cap and needle with the default rule (and the stored
  // points rounded with exact constructions too): their corners (angles 2.7e-10 and 3.3e-15 rad)
  // need neighbours at distances equal within r theta^2, far below the rounding of a split point,
  // so the refinement stops with Precision_limit_reached after a few splits (before: the cap
  // cascaded for 490,000 splits to the safety net), names the corner and points to exact points;
  // the input is restored.
  if(with_rounded_points)
    for(const bool is_cap : {true, false}) {
      Mesh tm = build_mesh<Mesh>(to_soup(near_planar::rotated(is_cap ? near_planar::cap() : near_planar::needle(), 1)));
      const Surface_state<Mesh> state(tm);
      const std::string what = tag + (is_cap ? " rotated cap" : " rotated needle") + ", rounded points";
      bool stopped = false;
      std::size_t splits = 0;
      Split_counter counter;
      counter.n = &splits;
      try {
        DM::refine_to_delaunay_mesh(tm, DMP::round_split_points(true).visitor(counter));
      } catch(const DM::Precision_limit_reached& e) {
        stopped = true;
        INFO(what << ": " << e.what());
        const std::string m = e.what();
        CHECK(m.find("boundary corner") != std::string::npos);
        CHECK(m.find("ulps of its coordinates") != std::string::npos);
        CHECK(m.find(exact ? "Without round_split_points" : "An exact-constructions kernel") != std::string::npos);
      }
      INFO(what << ": " << splits << " splits");
      CHECK(stopped);
      CHECK(splits <= 8);
      CHECK(Surface_state<Mesh>(tm) == state);
      if(!exact) { // the default portfolio too (the visitor above makes it a single run)
        CHECK_THROWS_AS(DM::refine_to_delaunay_mesh(tm), DM::Precision_limit_reached);
        CHECK(Surface_state<Mesh>(tm) == state);
      }
    }
}

/// A cap below the rounding next to a proper triangle (near_planar::sub_ulp_cap_butterfly(), seeds
/// 1-8). The cap's two wings are boundary edges, LD only on opposite sides of the foot of its apex,
/// so a single split of the shared edge works only at that exact foot, which no double parameter
/// gives.
/// - Exact constructions: a Delaunay mesh in at most 2 splits (the foot, then the boundary edge of
///   the other triangle that the foot may leave NLD), with the default rule and the paper's (before,
///   Epeck stopped with "no double parameter is left" or ran to its safety net; Dyer's and the
///   midpoint rule still do on some seeds: the second split needs a point of a window on the other
///   triangle's boundary edge that they do not look for).
/// - Rounded points: a Delaunay mesh or Precision_limit_reached, the input restored. With Dyer's
///   rule and the cap's apex at the very point Dyer's rule stores on the shared edge (taken from a
///   first refinement with a proper apex), the message says that the rounded split point is
///   collinear with the apex (a zero-area triangle).
template <class Mesh>
void sub_ulp_cap_butterfly(const std::string& tag)
{
  typedef Mesh_types<Mesh> MT;
  constexpr bool exact = is_exact_construction_point<typename MT::Point>();
  int caps = 0;
  for(unsigned seed = 1; seed <= 8; ++seed) {
    near_planar::Triangles t = near_planar::sub_ulp_cap_butterfly(seed);
    const auto E = [&t](std::size_t i) { return EPoint(t.points[i][0], t.points[i][1], t.points[i][2]); };
    if(CGAL::collinear(E(0), E(1), E(2)))
      continue; // the rounding kept the midpoint on the line: no cap
    ++caps;
    const std::string what = tag + " sub-ulp cap butterfly (seed " + std::to_string(seed) + ")";
    if constexpr(exact) {
      for(const DM::Split_rule rule : {DM::Split_rule::ADAPTIVE, DM::Split_rule::GEOMETRY_AWARE}) {
        const auto st = refine_checked<Mesh>(t, DMP::split_rule(rule), what, false);
        CHECK(st.splits >= 1);
        CHECK(st.splits <= 2);
      }
    } else {
      delaunay_or_precision_limit<Mesh>(t, DMP::default_values(), what);
      // Dyer's point on ab depends only on ab: found with a proper apex, then made the apex.
      near_planar::Triangles proper = t;
      proper.points[2][1] += 0.05;
      Mesh first = build_mesh<Mesh>(to_soup(proper));
      typename One_run_recording_visitor<typename MT::VD>::Log log;
      DM::refine_to_delaunay_mesh(first, DMP::split_rule(DM::Split_rule::DYER)
                                             .visitor(One_run_recording_visitor<typename MT::VD>(&log)));
      REQUIRE(!log.split_log.empty());
      const auto& p = get(default_vpm(first), log.split_log.front().first);
      t.points[2] = {{CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())}};
      if(CGAL::collinear(E(0), E(1), E(2)))
        continue;
      Mesh tm = build_mesh<Mesh>(to_soup(t));
      const Surface_state<Mesh> state(tm);
      std::string message;
      try {
        DM::refine_to_delaunay_mesh(tm, DMP::split_rule(DM::Split_rule::DYER));
        FAIL_CHECK(what << ", Dyer's point as the apex: no exception");
      } catch(const DM::Precision_limit_reached& e) {
        message = e.what();
      }
      INFO(what << ", Dyer's point as the apex: " << message);
      CHECK(Surface_state<Mesh>(tm) == state);
      CHECK(message.find("is collinear with the apex of a triangle") != std::string::npos);
      CHECK(message.find("zero-area triangle") != std::string::npos);
    }
  }
  INFO(tag);
  CHECK(caps >= 6);
}

/// The rotated flat strip without the tolerance: its 500 diagonals are NLD and no longer flippable,
/// so each is split. The end triangles have two boundary wings; where the rule's point leaves one
/// NLD, the exact foot of the apex would leave none of that triangle's wings NLD, but from near an
/// end of the diagonal it makes an angle near pi across, at the interior edge shared with the next
/// pair, and the split runs on along the strip (before the exact foot was refused there: 9,318,
/// 6,076 and 6,315 splits with Epeck on seeds 1, 3 and 4, against 2,787, 2,697 and 2,790 with
/// Epick, for 451, 430 and 458 NLD edges). On both kernels: at most 8 splits per NLD edge of the
/// input.
template <class Mesh>
void rotated_strip_without_tolerance(const std::string& tag)
{
  for(unsigned seed : {1u, 2u, 3u, 4u}) {
    const std::string what = tag + " strip of 1000, rotated (seed " + std::to_string(seed) + ")";
    const auto st = refine_checked<Mesh>(near_planar::rotated(near_planar::strip(1000), seed), DMP::default_values(),
                                         what, false);
    const std::size_t nld = st.nld_before.non_flippable + st.nld_before.boundary;
    INFO(what << ": " << st.splits << " splits for " << nld << " NLD edges");
    CHECK(nld >= 400);
    CHECK(st.splits <= 8 * nld);
  }
}

/// The planar inputs with and without the tolerance: unrotated, the tolerance changes nothing;
/// rotated (three seeds), it gives the splits of the unrotated input and about its flips.
template <class Mesh>
void planar_inputs_with_tolerance(const std::string& tag)
{
  const double c = cosine_001();
  const std::pair<std::string, near_planar::Triangles> inputs[] = {
      {"fan of 1200", near_planar::fan(1200)},
      {"strip of 1000", near_planar::strip(1000)},
      {"cylinder of 200 quads", near_planar::cylinder(200)}};
  for(const auto& in : inputs) {
    const auto plain = refine_checked<Mesh>(in.second, DMP::default_values(), tag + " " + in.first);
    const auto same = refine_checked<Mesh>(in.second, DMP::cosine_of_maximum_angle(c), tag + " " + in.first + ", tolerance");
    CHECK(same.splits == plain.splits);
    CHECK(same.flips == plain.flips);
    CHECK(same.largest_surface_deviation == 0.);
    CHECK(same.largest_flip_deviation == 0.);
    for(unsigned seed : {1u, 2u, 3u}) {
      const std::string what = tag + " " + in.first + ", rotated (seed " + std::to_string(seed) + "), tolerance";
      const auto st = refine_checked<Mesh>(near_planar::rotated(in.second, seed), DMP::cosine_of_maximum_angle(c), what);
      INFO(what << ": unrotated " << plain.splits << " splits, " << plain.flips << " flips");
      CHECK(st.splits <= plain.splits);
      CHECK(st.flips <= 2 * plain.flips + 16);
      CHECK(st.largest_surface_deviation < 1e-9);
    }
  }
}

/// A curved input: the tolerance merges only faces within the angle; on the cone (side faces
/// 0.0024 degree apart) it flips within the reported deviation, on a cylinder of 1.8 degree
/// sectors it merges nothing there.
template <class Mesh>
void curved_inputs_with_tolerance(const std::string& tag)
{
  const double c = cosine_001();
  const auto st = refine_checked<Mesh>(near_planar::rotated(near_planar::cone(1500), 5), DMP::cosine_of_maximum_angle(c),
                                       tag + " rotated cone, tolerance");
  CHECK(st.largest_surface_deviation > 0.);
  // 0.01 degree over a radius of 1: no region is thicker than sin(0.02 degree)
  CHECK(st.largest_surface_deviation < 4e-4);
}

/// A cosine outside (0, 1] (NaN, above 1) is rejected before the mesh is touched; 0 and below
/// mean "off".
template <class Mesh>
void bad_cosine(const std::string& tag)
{
  INFO(tag);
  Mesh tm = build_mesh<Mesh>(to_soup(near_planar::strip(20)));
  const Surface_state<Mesh> state(tm);
  CHECK_THROWS_AS(DM::refine_to_delaunay_mesh(tm, DMP::cosine_of_maximum_angle(1.5)), std::invalid_argument);
  CHECK_THROWS_AS(DM::refine_to_delaunay_mesh(tm, DMP::cosine_of_maximum_angle(std::nan(""))), std::invalid_argument);
  CHECK(Surface_state<Mesh>(tm) == state);
  const auto st = DM::refine_to_delaunay_mesh(tm, DMP::cosine_of_maximum_angle(0.));
  CHECK(st.flips == 10);
  CHECK(st.splits == 0);
}

/// Normals_within_angle_3 decides at the ulp of the cosine: normals (0, 0, 1) and (0, 4, 3) make
/// an angle of cosine exactly 3/5; the double nearest to 0.6 is below 3/5 and its successor above.
template <class K>
void normals_within_angle_is_exact(const std::string& tag)
{
  INFO(tag);
  typedef typename K::Point_3 P;
  const DM::Delaunay_mesh_traits_3<K> traits;
  const P o(0, 0, 0), x(1, 0, 0), y(0, 1, 0), w(0, 3, -4);
  const double below = 0.6, above = std::nextafter(0.6, 1.);
  CHECK(traits.normals_within_angle_3_object(below)(o, x, y, o, x, w));
  CHECK(!traits.normals_within_angle_3_object(above)(o, x, y, o, x, w));
  CHECK(traits.normals_within_angle_3_object(1.)(o, x, y, o, y, P(-1, 0, 0))); // same normal
  CHECK(!traits.normals_within_angle_3_object(0.1)(o, x, y, o, y, x));         // opposite normals
  CHECK(!traits.normals_within_angle_3_object(0.1)(o, x, P(2, 0, 0), o, x, y)); // a zero normal
}

} // namespace near_planar_tests
} // namespace dmt

#endif // DELAUNAY_MESH_TEST_NEAR_PLANAR_CHECKS_H
