// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The sample sets of Liu, Xu, Fan, He 2015, Section 4.1: Theorem 2 (every candidate of every
// edge) and Algorithm 1 (candidates added one by one where a geodesic Voronoi cell leaves the
// 1-ring of its generator), and the test of Theorem 1's condition they share.
//
// Generators are the input vertices V and samples s = (input edge e, parameter t) on the input
// edges. N1(s) is the union of the input faces containing s (Definition 3), and its boundary
// dN1(s), away from the mesh boundary, is made of input edges: the link edges of a vertex, the
// four wings of an edge. C(s) leaves N1(s) \ dN1(s) exactly when it meets one of them.
//
// Deciding "C(s) meets the edge e' of dN1(s)" without rounded geodesic distances
// -------------------------------------------------------------------------------------------
//
//             c                  e' = (u, w), q a point of e'; the butterfly of e' is its two
//            / \                 faces (u, w, c) and (w, u, d). Every generator g lying in the
//           /   \                closed butterfly shares a face with q, so the geodesic distance
//          u--e'--w              d(q, g) is the straight segment |q - g| (a segment inside a face
//           \   /                is a path on the surface, and no path is shorter than the
//            \ /                 Euclidean distance). The generator s of a cell whose boundary
//             d                  edge is e' lies in that butterfly (it is c, d, or a sample on a
//                                wing).
//
// So, on e', C(s) is contained in the *local* cell {q in e' : |q - s| < |q - g| for every other
// generator g of the closed butterfly}: farther generators can only cut it further. Each
// inequality is linear in the parameter of q on e' (2 q.(g - s) < |g|^2 - |s|^2), so the local cell
// on e' is an open interval, computed exactly (interval arithmetic, exact rationals when the
// intervals do not decide) from the input points and the exact sample points a + t (b - a).
// An empty local interval on every edge of every dN1(s) proves Theorem 1's condition for the
// exact sample points; a non-empty one may be a cell that a farther generator cuts before it
// reaches e' (then Algorithm 1 adds a sample that was not strictly needed, never the other way).
// Ties (a point of e' as far from s as from its nearest competitor) do not count as leaving: the
// dual edge is then cocircular, which is locally Delaunay.
//
// On a boundary edge of the mesh (supplementary boundary conditions, as implemented here): every
// point of it must be at least as close to a generator on it as to any other generator, so that
// each boundary sub-edge's opposite angle is at most pi/2; the same local test is applied to the
// boundary edges of dN1(s) with the generators of the edge's single face.

#ifndef CGAL_DELAUNAY_MESH_INTERNAL_VORONOI_SAMPLING_H
#define CGAL_DELAUNAY_MESH_INTERNAL_VORONOI_SAMPLING_H

#include <CGAL/Delaunay_mesh/internal/candidate_samples.h>
#include <CGAL/Delaunay_mesh/internal/double_coordinates.h>

#include <CGAL/boost/graph/helpers.h>
#include <CGAL/boost/graph/iterator.h>
#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Interval_nt.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/Uncertain.h>
#include <CGAL/number_utils.h>

#include <boost/graph/graph_traits.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <type_traits>
#include <vector>

namespace CGAL {
namespace Delaunay_mesh {
namespace internal {

/// A generator: an input vertex (`edge < 0`) or a sample at parameter `t` of input edge `edge`.
struct Generator
{
  std::int32_t vertex = -1; // index of the input vertex
  std::int32_t edge = -1;   // index of the input edge
  double t = 0.;            // parameter on the input edge, from its `source` to its `target`
  bool is_vertex() const { return edge < 0; }
  bool operator==(const Generator& o) const { return vertex == o.vertex && edge == o.edge && t == o.t; }
};

/// One generator whose cell leaves its 1-ring: on input edge `edge`, over the open parameter
/// interval (`low`, `high`) (rounded to doubles) of that edge.
struct Local_violation
{
  Generator generator;
  std::int32_t edge = -1;
  double low = 0., high = 0.;
};

template <class TriangleMesh, class VertexPointMap>
class Voronoi_sampling
{
  typedef boost::graph_traits<TriangleMesh> GT;
  typedef typename GT::vertex_descriptor vertex_descriptor;
  typedef typename GT::halfedge_descriptor halfedge_descriptor;
  typedef typename GT::edge_descriptor edge_descriptor;
  typedef typename GT::face_descriptor face_descriptor;
  typedef typename boost::property_traits<VertexPointMap>::value_type Point_3;
  typedef typename CGAL::Kernel_traits<Point_3>::Kernel::FT FT;
  typedef CGAL::Exact_rational ET;
  typedef CGAL::Interval_nt<false> IT;

public:
  struct Input_edge
  {
    halfedge_descriptor h; // halfedge(e): from `source` to `target` (possibly a border halfedge)
    std::int32_t source, target;
    bool border;
    Candidate_samples::Edge_pool pool;
  };

  Voronoi_sampling(const TriangleMesh& tm, const VertexPointMap& vpm)
    : tm_(tm), vpm_(vpm)
  {
    // Indices without the mesh's own index maps (a Polyhedron_3 need not have ids): sorted
    // descriptors for the vertices, sorted pairs of vertex indices for the edges.
    std::int32_t i = 0;
    for(const vertex_descriptor v : vertices(tm_)) {
      vertex_index_.push_back(std::make_pair(v, i++));
      vertices_.push_back(v);
    }
    std::sort(vertex_index_.begin(), vertex_index_.end(),
              [](const auto& a, const auto& b) { return a.first < b.first; });
    std::int32_t k = 0;
    for(const edge_descriptor e : edges(tm_)) {
      const halfedge_descriptor h = halfedge(e, tm_); // the direction of Split_vertex_origin
      Input_edge ie;
      ie.h = h;
      ie.source = index(source(h, tm_));
      ie.target = index(target(h, tm_));
      ie.border = is_border_edge(h, tm_);
      edges_.push_back(ie);
      edge_index_.push_back(std::make_pair(edge_key(ie.source, ie.target), k++));
    }
    std::sort(edge_index_.begin(), edge_index_.end());
    // C_e of eq. 1-2, from the same set-up as the refinement's (edges in the order of edges(tm))
    const Edge_candidates c = candidate_samples_of_edges(
      tm_, [this](vertex_descriptor v) { return double_coordinates(get(vpm_, v)); });
    candidates_ = c.samples;
    for(std::size_t j = 0; j < edges_.size(); ++j)
      edges_[j].pool = c.pools[j];
    samples_.assign(edges_.size(), std::vector<double>());
    exact_.resize(vertices_.size());
    has_exact_.assign(vertices_.size(), false);
  }

  const Candidate_samples& candidates() const { return candidates_; }
  const std::vector<Input_edge>& input_edges() const { return edges_; }
  const std::vector<vertex_descriptor>& input_vertices() const { return vertices_; }
  /// The samples of each input edge, by increasing parameter.
  const std::vector<std::vector<double> >& samples() const { return samples_; }

  std::int32_t index(vertex_descriptor v) const
  {
    const auto it = std::lower_bound(vertex_index_.begin(), vertex_index_.end(), std::make_pair(v, std::int32_t(0)),
                                     [](const auto& a, const auto& b) { return a.first < b.first; });
    return it->second;
  }
  std::int32_t index(halfedge_descriptor h) const
  {
    const std::uint64_t key = edge_key(index(source(h, tm_)), index(target(h, tm_)));
    const auto it = std::lower_bound(edge_index_.begin(), edge_index_.end(), std::make_pair(key, std::int32_t(-1)));
    return it->second;
  }

  /// The number of candidates of all pools: the sample set of Theorem 2.
  double pool_size() const
  {
    double n = 0.;
    for(const Input_edge& ie : edges_)
      n += double(ie.pool.n) + 1.;
    return n;
  }

  /// Adds a sample (no effect if it is there already); returns whether it was new.
  bool add_sample(std::int32_t e, double t)
  {
    std::vector<double>& s = samples_[std::size_t(e)];
    const auto it = std::lower_bound(s.begin(), s.end(), t);
    if(it != s.end() && *it == t)
      return false;
    s.insert(it, t);
    ++n_samples_;
    return true;
  }
  std::size_t number_of_samples() const { return n_samples_; }

  /// Theorem 2: every candidate of every pool.
  void add_all_candidates()
  {
    for(std::size_t e = 0; e < edges_.size(); ++e) {
      const Candidate_samples::Edge_pool& p = edges_[e].pool;
      std::vector<double>& s = samples_[e];
      for(std::int64_t k = 0; k <= p.n; ++k)
        s.push_back(p.parameter(k));
      std::sort(s.begin(), s.end());
      s.erase(std::unique(s.begin(), s.end()), s.end());
      s.erase(std::remove_if(s.begin(), s.end(), [](double t) { return !(t > 0. && t < 1.); }), s.end());
      n_samples_ += s.size();
    }
  }

  /// Calls `f(g)` for every generator: the vertices with faces, then the samples, edge by edge.
  template <class F>
  void for_each_generator(F f) const
  {
    for(std::int32_t v = 0; v < std::int32_t(vertices_.size()); ++v)
      if(halfedge(vertices_[std::size_t(v)], tm_) != GT::null_halfedge()) {
        Generator g;
        g.vertex = v;
        f(g);
      }
    for(std::int32_t e = 0; e < std::int32_t(edges_.size()); ++e)
      for(const double t : samples_[std::size_t(e)]) {
        Generator g;
        g.edge = e;
        g.t = t;
        f(g);
      }
  }

  /// Algorithm 1 from the generators V (and the samples already added): returns the number of
  /// cells examined; `unfixable` counts the cells left outside their 1-ring because the pool of
  /// the edge they cross has no candidate left. `cap` bounds the samples (`false` when reached).
  bool run_algorithm_1(std::size_t cap, std::size_t& examined, std::size_t& unfixable)
  {
    std::deque<Generator> queue;
    for_each_generator([&queue](const Generator& g) { queue.push_back(g); });
    examined = 0;
    unfixable = 0;
    while(!queue.empty()) {
      const Generator s = queue.front();
      queue.pop_front();
      ++examined;
      Local_violation violation;
      bool exhausted = false;
      if(!find_violation(s, violation, true, &exhausted)) {
        if(exhausted)
          ++unfixable;
        continue;
      }
      if(n_samples_ >= cap)
        return false;
      Generator c;
      c.edge = violation.edge;
      c.t = violation.low; // find_violation() put the chosen candidate there
      add_sample(c.edge, c.t);
      queue.push_back(s);
      queue.push_back(c);
    }
    return true;
  }

  /// Every generator whose (local) cell leaves its 1-ring, with the first edge it crosses.
  std::vector<Local_violation> violations()
  {
    std::vector<Local_violation> out;
    Local_violation v;
    for_each_generator([&](const Generator& g) {
      if(find_violation(g, v, false, nullptr))
        out.push_back(v);
    });
    return out;
  }

  /// Whether the cell of `s` leaves its 1-ring. With `choose`, the violation returned is the first
  /// edge crossed on which a candidate not yet sampled exists, and `violation.low` holds the
  /// parameter of the one nearest to `s`; `*exhausted` tells whether a crossing was found on
  /// edges whose pools are used up.
  bool find_violation(const Generator& s, Local_violation& violation, bool choose, bool* exhausted)
  {
    if(exhausted)
      *exhausted = false;
    // dN1(s): the edges opposite s in the faces that contain it.
    boundary_edges_.clear();
    if(s.is_vertex()) {
      for(const halfedge_descriptor h : CGAL::halfedges_around_target(vertices_[std::size_t(s.vertex)], tm_))
        if(!is_border(h, tm_))
          boundary_edges_.push_back(index(next(next(h, tm_), tm_)));
    } else {
      const halfedge_descriptor h0 = edges_[std::size_t(s.edge)].h;
      for(const halfedge_descriptor g : {h0, opposite(h0, tm_)})
        if(!is_border(g, tm_)) {
          boundary_edges_.push_back(index(next(g, tm_)));
          boundary_edges_.push_back(index(next(next(g, tm_), tm_)));
        }
    }
    for(const std::int32_t e : boundary_edges_) {
      double low = 0., high = 0.;
      if(!local_cell_meets_edge(s, e, low, high))
        continue;
      violation.generator = s;
      violation.edge = e;
      violation.low = low;
      violation.high = high;
      if(!choose)
        return true;
      double t = 0.;
      if(nearest_free_candidate(s, e, t)) {
        violation.low = t;
        return true;
      }
      if(exhausted)
        *exhausted = true;
    }
    return false;
  }

private:
  std::array<double, 3> xyz(std::int32_t v) const { return double_coordinates(get(vpm_, vertices_[std::size_t(v)])); }

  // --- points of generators, as intervals and exactly -------------------------------------------

  static ET to_et(const FT& x)
  {
    if constexpr(std::is_same<FT, double>::value)
      return ET(x);
    else if constexpr(std::is_same<typename CGAL::Algebraic_structure_traits<FT>::Is_exact, CGAL::Tag_true>::value &&
                      std::is_same<decltype(CGAL::exact(x)), const ET&>::value)
      return CGAL::exact(x);
    else
      return ET(CGAL::to_double(x));
  }
  const std::array<ET, 3>& exact_point(std::int32_t v)
  {
    if(!has_exact_[std::size_t(v)]) {
      const Point_3& p = get(vpm_, vertices_[std::size_t(v)]);
      exact_[std::size_t(v)] = {{to_et(p.x()), to_et(p.y()), to_et(p.z())}};
      has_exact_[std::size_t(v)] = true;
    }
    return exact_[std::size_t(v)];
  }
  std::array<IT, 3> interval_point(std::int32_t v) const
  {
    const Point_3& p = get(vpm_, vertices_[std::size_t(v)]);
    return {{IT(CGAL::to_interval(p.x())), IT(CGAL::to_interval(p.y())), IT(CGAL::to_interval(p.z()))}};
  }
  template <class NT>
  std::array<NT, 3> point_of(const Generator& g)
  {
    if constexpr(std::is_same<NT, IT>::value) {
      if(g.is_vertex())
        return interval_point(g.vertex);
      const Input_edge& ie = edges_[std::size_t(g.edge)];
      const std::array<IT, 3> a = interval_point(ie.source), b = interval_point(ie.target);
      const IT t(g.t);
      return {{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
    } else {
      if(g.is_vertex())
        return exact_point(g.vertex);
      const Input_edge& ie = edges_[std::size_t(g.edge)];
      const std::array<ET, 3> a = exact_point(ie.source), b = exact_point(ie.target);
      const ET t(g.t);
      return {{a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2])}};
    }
  }

  /// The generators of the closed faces of edge `e` (its ends, apices, and the samples of its
  /// edges), except `s`.
  void collect_competitors(const Generator& s, std::int32_t e)
  {
    competitors_.clear();
    const Input_edge& ie = edges_[std::size_t(e)];
    auto add_vertex = [&](std::int32_t v) {
      Generator g;
      g.vertex = v;
      if(!(g == s))
        competitors_.push_back(g);
    };
    auto add_samples = [&](std::int32_t f) {
      for(const double t : samples_[std::size_t(f)]) {
        Generator g;
        g.edge = f;
        g.t = t;
        if(!(g == s))
          competitors_.push_back(g);
      }
    };
    add_vertex(ie.source);
    add_vertex(ie.target);
    add_samples(e);
    for(const halfedge_descriptor g : {ie.h, opposite(ie.h, tm_)}) {
      if(is_border(g, tm_))
        continue;
      add_vertex(index(target(next(g, tm_), tm_)));
      add_samples(index(next(g, tm_)));
      add_samples(index(next(next(g, tm_), tm_)));
    }
  }

  /// The open interval of parameters on edge e (from its source) where `s` is strictly closer
  /// than every competitor, with the number type NT; false if empty.
  template <class NT>
  bool local_interval(const Generator& s, std::int32_t e, NT& lo, NT& hi)
  {
    const Input_edge& ie = edges_[std::size_t(e)];
    Generator gu, gw;
    gu.vertex = ie.source;
    gw.vertex = ie.target;
    const std::array<NT, 3> U = point_of<NT>(gu), W = point_of<NT>(gw), S = point_of<NT>(s);
    const NT D[3] = {W[0] - U[0], W[1] - U[1], W[2] - U[2]};
    const NT Sx[3] = {S[0] - U[0], S[1] - U[1], S[2] - U[2]};
    const NT s2 = Sx[0] * Sx[0] + Sx[1] * Sx[1] + Sx[2] * Sx[2];
    lo = NT(0);
    hi = NT(1);
    for(const Generator& g : competitors_) {
      const std::array<NT, 3> G = point_of<NT>(g);
      const NT Gx[3] = {G[0] - U[0], G[1] - U[1], G[2] - U[2]};
      // |q - s| < |q - g|, q = U + lambda D:  lambda A < B.
      const NT A = NT(2) * (D[0] * (Gx[0] - Sx[0]) + D[1] * (Gx[1] - Sx[1]) + D[2] * (Gx[2] - Sx[2]));
      const NT B = Gx[0] * Gx[0] + Gx[1] * Gx[1] + Gx[2] * Gx[2] - s2;
      if(CGAL::is_positive(A)) {
        const NT x = B / A;
        if(x < hi)
          hi = x;
      } else if(CGAL::is_negative(A)) {
        const NT x = B / A;
        if(x > lo)
          lo = x;
      } else if(!CGAL::is_positive(B)) {
        return false;
      }
      if(!(lo < hi))
        return false;
    }
    return true;
  }

  bool local_cell_meets_edge(const Generator& s, std::int32_t e, double& low, double& high)
  {
    collect_competitors(s, e);
    {
      CGAL::Protect_FPU_rounding<true> protection;
      try {
        IT lo, hi;
        const bool r = local_interval<IT>(s, e, lo, hi);
        low = CGAL::to_double(lo);
        high = CGAL::to_double(hi);
        return r;
      } catch(CGAL::Uncertain_conversion_exception&) {
      }
    }
    ET lo, hi;
    const bool r = local_interval<ET>(s, e, lo, hi);
    low = CGAL::to_double(lo);
    high = CGAL::to_double(hi);
    return r;
  }

  /// The candidate of edge e, not yet a sample, nearest to the generator s (Algorithm 1).
  bool nearest_free_candidate(const Generator& s, std::int32_t e, double& t) const
  {
    const Input_edge& ie = edges_[std::size_t(e)];
    const Candidate_samples::Edge_pool& p = ie.pool;
    const auto U = xyz(ie.source), W = xyz(ie.target);
    std::array<double, 3> S;
    if(s.is_vertex()) {
      S = xyz(s.vertex);
    } else {
      const Input_edge& is = edges_[std::size_t(s.edge)];
      const auto a = xyz(is.source), b = xyz(is.target);
      for(int i = 0; i < 3; ++i)
        S[std::size_t(i)] = a[std::size_t(i)] + s.t * (b[std::size_t(i)] - a[std::size_t(i)]);
    }
    double dd = 0., ds = 0.;
    for(int i = 0; i < 3; ++i) {
      dd += (W[std::size_t(i)] - U[std::size_t(i)]) * (W[std::size_t(i)] - U[std::size_t(i)]);
      ds += (W[std::size_t(i)] - U[std::size_t(i)]) * (S[std::size_t(i)] - U[std::size_t(i)]);
    }
    const double tau = ds / dd; // foot of s on the line of e
    const std::vector<double>& taken = samples_[std::size_t(e)];
    auto is_free = [&](std::int64_t k) {
      const double tk = p.parameter(k);
      return tk > 0. && tk < 1. && !std::binary_search(taken.begin(), taken.end(), tk);
    };
    std::int64_t k0 = 0;
    if(p.step > 0.) {
      const double x = std::round((tau * p.l_e - p.first) / p.step);
      k0 = x > 0. ? (x < double(p.n) ? std::int64_t(x) : p.n) : 0;
    }
    // Outwards from the nearest index: the first free one on each side, then the nearer.
    std::int64_t best = -1;
    for(std::int64_t k = k0; k >= 0; --k)
      if(is_free(k)) {
        best = k;
        break;
      }
    for(std::int64_t k = k0 + 1; k <= p.n; ++k)
      if(is_free(k)) {
        if(best < 0 || std::abs(p.parameter(k) - tau) < std::abs(p.parameter(best) - tau))
          best = k;
        break;
      }
    if(best < 0)
      return false;
    t = p.parameter(best);
    return true;
  }

  const TriangleMesh& tm_;
  VertexPointMap vpm_;
  std::vector<vertex_descriptor> vertices_;
  static std::uint64_t edge_key(std::int32_t a, std::int32_t b)
  {
    return (std::uint64_t(std::uint32_t((std::min)(a, b))) << 32) | std::uint64_t(std::uint32_t((std::max)(a, b)));
  }
  std::vector<std::pair<vertex_descriptor, std::int32_t> > vertex_index_;
  std::vector<std::pair<std::uint64_t, std::int32_t> > edge_index_;
  std::vector<Input_edge> edges_;
  Candidate_samples candidates_;
  std::vector<std::vector<double> > samples_;
  std::size_t n_samples_ = 0;
  std::vector<std::array<ET, 3> > exact_;
  std::vector<bool> has_exact_;
  std::vector<std::int32_t> boundary_edges_;
  std::vector<Generator> competitors_;
};

} // namespace internal
} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_INTERNAL_VORONOI_SAMPLING_H
