// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The numerical payoff of a Delaunay mesh: the paper's Table 2 (heat-method geodesic distances)
// and Figure 19 (harmonic maps), measured with CGAL's own algorithms.
//
//   payoff_benchmark [--data DIR] [--out FILE.md] [--sources N] [--timeout SEC] [--no-fork]
//
// Table 2 analogue, for each mesh of `heat_meshes` and each of N fixed source vertices (indices
// 0, n/N, 2n/N, ... of the input's n vertices):
//   - exact distances d* from CGAL Surface_mesh_shortest_path on the input;
//   - CGAL Heat_method_3 (Surface_mesh_geodesic_distances_3) as shipped, on the input (Direct), on
//     the input in the Intrinsic_Delaunay mode (CGAL's IDT), and on our Delaunay mesh (DM =
//     refine_to_delaunay_mesh(input), Direct mode); each uses CGAL's time step t = h^2, h the mean
//     edge length of the mesh it runs on (for the IDT: of its intrinsic edges);
//   - the errors, at the input's vertices only (the DM keeps them, with the same descriptors):
//     mean relative error = mean over the input's vertices v with d*(v) > 0 (all but the source)
//     of |d(v) - d*(v)| / d*(v); also its max, and the L1 relative error sum|d - d*| / sum d*.
// Because h, hence t, differs between the three meshes (the DM has many short edges), the same
// comparison is repeated with a re-implementation of the same heat method (same discretisation as
// CGAL's: cotangent Laplacian from edge lengths, lumped mass, per-face gradient, cotangent
// divergence, the same 1e-8 regularisation), which takes t as a parameter; its IDT is our own
// Lawson flipping of an intrinsic copy (edge lengths). It is first checked against CGAL at CGAL's
// t (the distances must agree), then run at the same t = h_input^2 on all three meshes, and over
// a range of t = h_input^2 * 2^k (the best t of each mesh, for a "tuned" comparison).
//
// Figure 19 analogue, for each mesh of `disk_meshes` (one boundary cycle, genus 0): the harmonic
// map onto the unit disk (CGAL Discrete_conformal_map_parameterizer_3 = cotangent weights, with
// Circular_border_arc_length_parameterizer_3) of the input, of the DM and of the DM simplified
// back to the input's vertex count (simplify_delaunay_mesh); angle and area distortion (defined in
// the report) and flipped uv triangles.
//
// Each mesh runs in a forked child (a crash or a time-out is reported instead of ending the run).
// Not a test: no add_test.

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Heat_method_3/Surface_mesh_geodesic_distances_3.h>
#include <CGAL/Polygon_mesh_processing/border.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/Surface_mesh_parameterization/Circular_border_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/Discrete_conformal_map_parameterizer_3.h>
#include <CGAL/Surface_mesh_parameterization/parameterize.h>
#include <CGAL/Surface_mesh_shortest_path.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/IO/polygon_mesh_io.h>
#include <CGAL/version.h>

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <fstream>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include "benchmark_support.h"

namespace {

using namespace dm_bench;

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_2 Point_2;
typedef K::Point_3 Point_3;
typedef K::Vector_3 Vector_3;
typedef CGAL::Surface_mesh<Point_3> Mesh;
typedef Mesh::Vertex_index vertex_descriptor;
typedef Mesh::Halfedge_index halfedge_descriptor;
typedef Mesh::Edge_index edge_descriptor;
typedef Mesh::Face_index face_descriptor;

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;
namespace HM = CGAL::Heat_method_3;
namespace SMP = CGAL::Surface_mesh_parameterization;
namespace PMP = CGAL::Polygon_mesh_processing;

const char* const reproduce_command =
    "cmake -S . -B build -DCMAKE_BUILD_TYPE=Release && "
    "cmake --build build -j2 --target payoff_benchmark && "
    "./build/bin/payoff_benchmark --out build/payoff.md";

const char* const heat_meshes[] = {"armadillo", "camel", "man", "homer", "mech-holes-shark",
                                   "ChineseDragon-10kv", "fandisk"};
// "fandisk-half" (the paper's model, closed in libcgal-demo) is cut into a disk: see half_mesh().
const char* const disk_meshes[] = {"three_peaks", "mannequin-devil", "lion-head", "mushroom", "nefertiti",
                                   "fandisk-half"};

enum { NUM_METHODS = 3, MAX_SOURCES = 16, NUM_TIMES = 8, SAME_T = 4 };
enum Method { INPUT = 0, IDT = 1, DMESH = 2 };
const char* const method_names[NUM_METHODS] = {"input", "IDT", "DM"};
// The sweep: t = h_input^2 * 2^k, k = -4..3; time_factors[SAME_T] = 1
const double time_factors[NUM_TIMES] = {1. / 16., 1. / 8., 1. / 4., 1. / 2., 1., 2., 4., 8.};

using namespace dm_bench::child; // Status, set_message(), status_word(), run(): the forked child per mesh

// ------------------------------------------------------------------------------------------------
// Errors against the exact distances

struct Errors
{
  double mean = 0., max = 0., l1 = 0.; // mean and max of |d - d*| / d*, and sum |d - d*| / sum d*
};

// `d` and `exact` are indexed by the input's vertex index; vertices with exact <= 0 (the source,
// other components) are skipped.
Errors relative_errors(const std::vector<double>& d, const std::vector<double>& exact)
{
  Errors e;
  double sum = 0., sum_abs = 0., sum_exact = 0.;
  std::size_t count = 0;
  for(std::size_t i = 0; i < exact.size(); ++i) {
    if(!(exact[i] > 0.))
      continue;
    const double a = std::abs(d[i] - exact[i]);
    sum += a / exact[i];
    e.max = (std::max)(e.max, a / exact[i]);
    sum_abs += a;
    sum_exact += exact[i];
    ++count;
  }
  e.mean = count ? sum / double(count) : 0.;
  e.l1 = sum_exact > 0. ? sum_abs / sum_exact : 0.;
  return e;
}

// ------------------------------------------------------------------------------------------------
// A RE-IMPLEMENTATION OF CGAL's HEAT METHOD, for one reason: CGAL's Heat_method_3 fixes the time
// step t to the squared mean edge length of the mesh it runs on, and takes no parameter for it.
// The DM has many short edges, so CGAL's t differs between the input and the DM and the table
// above compares two effects at once. This copy of the same discretisation (cotangent Laplacian
// from edge lengths, lumped mass, per-face gradient, cotangent divergence, CGAL's 1e-8
// regularisation) takes t as a parameter; it is checked against CGAL at CGAL's own t on every
// mesh (the report's "agrees with CGAL" column) before its sweep over t is trusted. It works on an
// intrinsic triangle mesh (connectivity + one length per edge), so that the IDT column uses it
// too. It is benchmark code, not part of the package.

struct Intrinsic_mesh
{
  Mesh tm;                    // connectivity (and, unused here, points)
  std::vector<double> length; // by edge index

  explicit Intrinsic_mesh(const Mesh& m) : tm(m), length(m.number_of_edges())
  {
    for(edge_descriptor e : edges(tm))
      length[e] = std::sqrt(CGAL::squared_distance(tm.point(tm.vertex(e, 0)), tm.point(tm.vertex(e, 1))));
  }

  double mean_edge_length() const
  {
    double s = 0.;
    for(double l : length)
      s += l;
    return length.empty() ? 0. : s / double(length.size());
  }
};

// Area of a triangle of side lengths a, b, c (Kahan's stable form of Heron's formula).
double triangle_area(double a, double b, double c)
{
  if(a < b)
    std::swap(a, b);
  if(a < c)
    std::swap(a, c);
  if(b < c)
    std::swap(b, c); // a >= b >= c
  const double p = (a + (b + c)) * (c - (a - b)) * (c + (a - b)) * (a + (b - c));
  return p > 0. ? 0.25 * std::sqrt(p) : 0.;
}

// cot of the angle opposite to side `a` in the triangle (a, b, c) of area `area`
double cotangent(double a, double b, double c, double area) { return (b * b + c * c - a * a) / (4. * area); }

// Lawson flips of the intrinsic edges until every interior edge is intrinsically Delaunay
// (cot alpha + cot beta >= 0, as CGAL's Intrinsic_Delaunay_triangulation_3 decides); boundary
// edges are not flipped. Returns the number of flips.
std::size_t flip_to_intrinsic_delaunay(Intrinsic_mesh& im)
{
  Mesh& tm = im.tm;
  std::vector<edge_descriptor> stack(edges(tm).begin(), edges(tm).end());
  std::vector<char> in_stack(tm.number_of_edges(), 1);
  std::size_t flips = 0;
  auto len = [&](halfedge_descriptor h) { return im.length[tm.edge(h)]; };
  while(!stack.empty()) {
    const edge_descriptor e = stack.back();
    stack.pop_back();
    in_stack[e] = 0;
    if(tm.is_border(e))
      continue;
    const halfedge_descriptor h = tm.halfedge(e), o = tm.opposite(h);
    // h: a -> b, apex c in face(h); o: b -> a, apex d in face(o)
    if(tm.target(tm.next(h)) == tm.target(tm.next(o)))
      continue; // both apexes are one vertex: the flip would create a loop
    const double ab = len(h), bc = len(tm.next(h)), ca = len(tm.prev(h));
    const double ad = len(tm.next(o)), db = len(tm.prev(o));
    const double A1 = triangle_area(ab, bc, ca), A2 = triangle_area(ab, ad, db);
    if(!(A1 > 0.) || !(A2 > 0.))
      continue;
    const double w = cotangent(ab, bc, ca, A1) + cotangent(ab, ad, db, A2);
    if(w >= -1e-12 * (std::abs(cotangent(ab, bc, ca, A1)) + std::abs(cotangent(ab, ad, db, A2))))
      continue; // locally Delaunay (up to rounding: no cycling on cocircular quads)
    // The new diagonal c-d, in a layout of the two triangles: a = (0, 0), b = (ab, 0), c above, d below.
    const double xc = (ab * ab + ca * ca - bc * bc) / (2. * ab), yc = 2. * A1 / ab;
    const double xd = (ab * ab + ad * ad - db * db) / (2. * ab), yd = -2. * A2 / ab;
    const double cd = std::hypot(xc - xd, yc - yd);
    CGAL::Euler::flip_edge(h, tm); // the edge keeps its index
    im.length[e] = cd;
    ++flips;
    for(halfedge_descriptor g : {tm.next(h), tm.prev(h), tm.next(o), tm.prev(o)}) {
      const edge_descriptor f = tm.edge(g);
      if(!in_stack[f]) {
        in_stack[f] = 1;
        stack.push_back(f);
      }
    }
  }
  return flips;
}

class Heat_solver
{
  typedef Eigen::SparseMatrix<double> Matrix;
  typedef Eigen::SimplicialLDLT<Matrix> Solver;

  struct Face_data
  {
    int v[3];        // vertices i, j, k
    double xk, yk;   // layout: i = (0, 0), j = (lij, 0), k = (xk, yk)
    double lij;
    double cot[3];   // at i, j, k
  };

  std::size_t n_ = 0;
  std::vector<Face_data> faces_;
  Matrix L_, M_;
  Solver heat_, poisson_;
  bool ok_ = true;

public:
  explicit Heat_solver(const Intrinsic_mesh& im)
  {
    const Mesh& tm = im.tm;
    n_ = tm.number_of_vertices();
    std::vector<Eigen::Triplet<double> > l, m;
    for(face_descriptor f : faces(tm)) {
      const halfedge_descriptor h = tm.halfedge(f);
      Face_data d;
      d.v[0] = int(tm.source(h));
      d.v[1] = int(tm.target(h));
      d.v[2] = int(tm.target(tm.next(h)));
      const double lij = im.length[tm.edge(h)], ljk = im.length[tm.edge(tm.next(h))],
                   lki = im.length[tm.edge(tm.prev(h))];
      const double area = triangle_area(lij, ljk, lki);
      d.lij = lij;
      d.xk = (lij * lij + lki * lki - ljk * ljk) / (2. * lij);
      d.yk = 2. * area / lij;
      d.cot[0] = cotangent(ljk, lij, lki, area);
      d.cot[1] = cotangent(lki, lij, ljk, area);
      d.cot[2] = cotangent(lij, ljk, lki, area);
      for(int c = 0; c < 3; ++c) {
        const int a = d.v[(c + 1) % 3], b = d.v[(c + 2) % 3];
        const double w = 0.5 * d.cot[c];
        l.emplace_back(a, b, -w);
        l.emplace_back(b, a, -w);
        l.emplace_back(a, a, w);
        l.emplace_back(b, b, w);
        l.emplace_back(d.v[c], d.v[c], 1e-8); // CGAL's regularisation, per face corner
        m.emplace_back(d.v[c], d.v[c], area / 3.);
      }
      faces_.push_back(d);
    }
    L_.resize(int(n_), int(n_));
    L_.setFromTriplets(l.begin(), l.end());
    M_.resize(int(n_), int(n_));
    M_.setFromTriplets(m.begin(), m.end());
    poisson_.compute(L_);
    ok_ = poisson_.info() == Eigen::Success;
  }

  bool set_time(double t)
  {
    Matrix A = M_ + t * L_;
    heat_.compute(A);
    return ok_ && heat_.info() == Eigen::Success;
  }

  // Distances from `source` to every vertex (by vertex index).
  std::vector<double> distances(std::size_t source)
  {
    Eigen::VectorXd delta = Eigen::VectorXd::Zero(int(n_));
    delta[int(source)] = 1.;
    const Eigen::VectorXd u = heat_.solve(delta);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(int(n_));
    for(const Face_data& d : faces_) {
      const double ui = std::abs(u[d.v[0]]), uj = std::abs(u[d.v[1]]), uk = std::abs(u[d.v[2]]);
      // gradient of the linear interpolant in the face's layout (the scale of u does not matter)
      const double gx = (uj - ui) / d.lij;
      const double gy = (uk - ui - gx * d.xk) / d.yk;
      const double norm = std::hypot(gx, gy);
      const double X[2] = {gx / norm, gy / norm}; // CGAL's X = grad u / |grad u|
      const double P[3][2] = {{0., 0.}, {d.lij, 0.}, {d.xk, d.yk}};
      for(int c = 0; c < 3; ++c) {
        const int c1 = (c + 1) % 3, c2 = (c + 2) % 3;
        const double e1 = X[0] * (P[c1][0] - P[c][0]) + X[1] * (P[c1][1] - P[c][1]);
        const double e2 = X[0] * (P[c2][0] - P[c][0]) + X[1] * (P[c2][1] - P[c][1]);
        b[d.v[c]] += 0.5 * (d.cot[c2] * e1 + d.cot[c1] * e2);
      }
    }
    const Eigen::VectorXd phi = poisson_.solve(b);
    std::vector<double> r(n_);
    for(std::size_t i = 0; i < n_; ++i)
      r[i] = std::abs(phi[int(i)] - phi[int(source)]);
    return r;
  }
};

// ------------------------------------------------------------------------------------------------
// The heat-method experiment of one mesh

struct Heat_method_result
{
  Errors cgal;                   // CGAL Heat_method_3, averaged over the sources
  double preprocessing = 0.;     // s, construction of Surface_mesh_geodesic_distances_3 (once)
  double solve = 0.;             // s, mean over the sources
  double mean_edge_length = 0.;  // h: CGAL's t = h^2
  double own_vs_cgal = 0.;       // max over sources and vertices of |own - CGAL| / max CGAL distance
  Errors same_t;                 // own solver at t = h_input^2
  Errors sweep[NUM_TIMES];       // own solver at t = h_input^2 * time_factors[k]
};

struct Heat_mesh_result
{
  int status = NOT_RUN;
  char message[200] = {0};
  std::size_t V = 0, E = 0, border_edges = 0, V_dm = 0, splits = 0, flips = 0, nld = 0, idt_flips = 0;
  double refine_seconds = 0., exact_seconds = 0.;
  int sources = 0;
  std::size_t source_index[MAX_SOURCES] = {0};
  Heat_method_result m[NUM_METHODS];
  bool ok() const { return status == OK; }
};

template <class Mode>
void run_cgal_heat_method(const Mesh& mesh, const std::vector<std::size_t>& sources,
                          const std::vector<std::vector<double> >& exact, std::size_t n, Heat_method_result& r,
                          std::vector<std::vector<double> >& distances)
{
  double start = now_seconds();
  HM::Surface_mesh_geodesic_distances_3<Mesh, Mode> heat(mesh);
  r.preprocessing = now_seconds() - start;
  auto dmap = get(CGAL::dynamic_vertex_property_t<double>(), mesh);
  distances.assign(sources.size(), std::vector<double>(n));
  for(std::size_t s = 0; s < sources.size(); ++s) {
    start = now_seconds();
    heat.clear_sources();
    heat.add_source(vertex_descriptor(Mesh::size_type(sources[s])));
    heat.estimate_geodesic_distances(dmap);
    r.solve += (now_seconds() - start) / double(sources.size());
    for(std::size_t i = 0; i < n; ++i)
      distances[s][i] = get(dmap, vertex_descriptor(Mesh::size_type(i)));
    const Errors e = relative_errors(distances[s], exact[s]);
    r.cgal.mean += e.mean / double(sources.size());
    r.cgal.max = (std::max)(r.cgal.max, e.max);
    r.cgal.l1 += e.l1 / double(sources.size());
  }
}

void accumulate(Errors& into, const Errors& e, std::size_t count)
{
  into.mean += e.mean / double(count);
  into.max = (std::max)(into.max, e.max);
  into.l1 += e.l1 / double(count);
}

Heat_mesh_result run_heat_mesh(const Mesh& input, int n_sources)
{
  Heat_mesh_result r;
  try {
    const std::size_t n = input.number_of_vertices();
    r.V = n;
    r.E = input.number_of_edges();
    for(edge_descriptor e : edges(input))
      if(input.is_border(e))
        ++r.border_edges;
    r.nld = DM::count_non_locally_delaunay_edges(input).total();
    std::vector<std::size_t> sources;
    for(int s = 0; s < n_sources; ++s)
      sources.push_back(std::size_t(s) * n / std::size_t(n_sources));
    r.sources = n_sources;
    std::copy(sources.begin(), sources.end(), r.source_index);

    Mesh dm = input;
    double start = now_seconds();
    const DM::Refinement_statistics stats = DM::refine_to_delaunay_mesh(dm);
    r.refine_seconds = now_seconds() - start;
    r.V_dm = dm.number_of_vertices();
    r.splits = stats.splits;
    r.flips = stats.flips;
    if(!DM::is_delaunay_mesh(dm))
      throw std::runtime_error("the refined mesh is not a Delaunay mesh");

    // exact distances
    std::vector<std::vector<double> > exact(sources.size(), std::vector<double>(n));
    start = now_seconds();
    {
      typedef CGAL::Surface_mesh_shortest_path_traits<K, Mesh> Traits;
      CGAL::Surface_mesh_shortest_path<Traits> shortest_paths(input);
      for(std::size_t s = 0; s < sources.size(); ++s) {
        shortest_paths.remove_all_source_points();
        shortest_paths.add_source_point(vertex_descriptor(Mesh::size_type(sources[s])));
        shortest_paths.build_sequence_tree();
        for(std::size_t i = 0; i < n; ++i)
          exact[s][i] = shortest_paths.shortest_distance_to_source_points(vertex_descriptor(Mesh::size_type(i))).first;
      }
    }
    r.exact_seconds = now_seconds() - start;

    // CGAL's heat method, as shipped
    std::vector<std::vector<double> > cgal[NUM_METHODS];
    run_cgal_heat_method<HM::Direct>(input, sources, exact, n, r.m[INPUT], cgal[INPUT]);
    run_cgal_heat_method<HM::Intrinsic_Delaunay>(input, sources, exact, n, r.m[IDT], cgal[IDT]);
    run_cgal_heat_method<HM::Direct>(dm, sources, exact, n, r.m[DMESH], cgal[DMESH]);

    // the re-implementation, on the same three meshes
    Intrinsic_mesh own[NUM_METHODS] = {Intrinsic_mesh(input), Intrinsic_mesh(input), Intrinsic_mesh(dm)};
    r.idt_flips = flip_to_intrinsic_delaunay(own[IDT]);
    const double h_input = own[INPUT].mean_edge_length();
    for(int k = 0; k < NUM_METHODS; ++k) {
      Heat_method_result& m = r.m[k];
      m.mean_edge_length = own[k].mean_edge_length();
      Heat_solver solver(own[k]);
      // (1) at CGAL's t: must reproduce CGAL's distances
      if(!solver.set_time(m.mean_edge_length * m.mean_edge_length))
        throw std::runtime_error("own heat solver: factorisation failed");
      for(std::size_t s = 0; s < sources.size(); ++s) {
        const std::vector<double> d = solver.distances(sources[s]);
        double max_cgal = 0., max_diff = 0.;
        for(std::size_t i = 0; i < n; ++i) {
          max_cgal = (std::max)(max_cgal, cgal[k][s][i]);
          max_diff = (std::max)(max_diff, std::abs(d[i] - cgal[k][s][i]));
        }
        m.own_vs_cgal = (std::max)(m.own_vs_cgal, max_cgal > 0. ? max_diff / max_cgal : 0.);
      }
      // (2) the sweep, whose middle value is the same t = h_input^2 for all three meshes
      for(int j = 0; j < NUM_TIMES; ++j) {
        if(!solver.set_time(time_factors[j] * h_input * h_input))
          throw std::runtime_error("own heat solver: factorisation failed");
        for(std::size_t s = 0; s < sources.size(); ++s)
          accumulate(m.sweep[j], relative_errors(solver.distances(sources[s]), exact[s]), sources.size());
      }
      m.same_t = m.sweep[SAME_T];
    }
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  return r;
}

// ------------------------------------------------------------------------------------------------
// The harmonic-map experiment of one mesh

struct Distortion
{
  bool ok = false;
  double angle = 0., area = 0.;                   // means weighted by the 3D areas
  double angle_unweighted = 0., area_unweighted = 0.; // plain means over the triangles
  std::size_t flipped = 0, faces = 0;
  double seconds = 0.;                            // the parameterization
};

Distortion harmonic_map_distortion(Mesh& mesh)
{
  typedef SMP::Circular_border_arc_length_parameterizer_3<Mesh> Border;
  typedef SMP::Discrete_conformal_map_parameterizer_3<Mesh, Border> Harmonic_map;
  Distortion d;
  std::vector<halfedge_descriptor> cycles;
  PMP::extract_boundary_cycles(mesh, std::back_inserter(cycles));
  if(cycles.size() != 1)
    return d;
  auto uv = mesh.add_property_map<vertex_descriptor, Point_2>("v:uv").first;
  const double start = now_seconds();
  const SMP::Error_code status = SMP::parameterize(mesh, Harmonic_map(), cycles.front(), uv);
  d.seconds = now_seconds() - start;
  if(status != SMP::OK)
    return d;
  struct Triangle { double area_3d, det, s1, s2; };
  std::vector<Triangle> triangles;
  double total_3d = 0., total_uv = 0.;
  for(face_descriptor f : faces(mesh)) {
    const halfedge_descriptor h = mesh.halfedge(f);
    const vertex_descriptor v0 = mesh.source(h), v1 = mesh.target(h), v2 = mesh.target(mesh.next(h));
    const Vector_3 e1 = mesh.point(v1) - mesh.point(v0), e2 = mesh.point(v2) - mesh.point(v0);
    const double l1 = std::sqrt(e1.squared_length());
    const double x2 = (e1 * e2) / l1;
    const double y2 = std::sqrt(CGAL::cross_product(e1, e2).squared_length()) / l1;
    const double a1 = uv[v1].x() - uv[v0].x(), b1 = uv[v1].y() - uv[v0].y();
    const double a2 = uv[v2].x() - uv[v0].x(), b2 = uv[v2].y() - uv[v0].y();
    const double j00 = a1 / l1, j10 = b1 / l1;
    const double j01 = (a2 - j00 * x2) / y2, j11 = (b2 - j10 * x2) / y2;
    const double E = 0.5 * (j00 + j11), F = 0.5 * (j00 - j11), G = 0.5 * (j10 + j01), H = 0.5 * (j10 - j01);
    const double Q = std::hypot(E, H), R = std::hypot(F, G);
    const Triangle t{0.5 * l1 * y2, j00 * j11 - j01 * j10, Q + R, std::abs(Q - R)};
    total_3d += t.area_3d;
    total_uv += t.area_3d * std::abs(t.det);
    if(!(t.det > 0.))
      ++d.flipped;
    triangles.push_back(t);
  }
  const double scale = std::sqrt(total_3d / total_uv);
  for(const Triangle& t : triangles) {
    const double s1 = scale * t.s1, s2 = scale * t.s2;
    const double angle = s2 > 0. ? (std::min)(s1 / s2, 1e30) : 1e30;
    const double area = s1 * s2 > 0. ? (std::min)((std::max)(s1 * s2, 1. / (s1 * s2)), 1e30) : 1e30;
    d.angle += t.area_3d * angle;
    d.area += t.area_3d * area;
    d.angle_unweighted += angle;
    d.area_unweighted += area;
  }
  d.faces = triangles.size();
  d.angle /= total_3d;
  d.area /= total_3d;
  d.angle_unweighted /= double(d.faces);
  d.area_unweighted /= double(d.faces);
  d.ok = true;
  mesh.remove_property_map(uv);
  return d;
}

struct Disk_mesh_result
{
  int status = NOT_RUN;
  char message[200] = {0};
  std::size_t V = 0, nld = 0, V_dm = 0, V_simplified = 0;
  double refine_seconds = 0., simplify_seconds = 0.;
  bool target_reached = false, all_delaunay = false;
  Distortion d[NUM_METHODS]; // input, DM, simplified DM
  bool ok() const { return status == OK; }
};

Disk_mesh_result run_disk_mesh(const Mesh& input)
{
  Disk_mesh_result r;
  try {
    r.V = input.number_of_vertices();
    r.nld = DM::count_non_locally_delaunay_edges(input).total();
    Mesh dm = input;
    double start = now_seconds();
    DM::refine_to_delaunay_mesh(dm);
    r.refine_seconds = now_seconds() - start;
    r.V_dm = dm.number_of_vertices();
    Mesh simplified = dm;
    start = now_seconds();
    const DM::Simplification_statistics s =
        DM::simplify_delaunay_mesh(simplified, DMP::target_number_of_vertices(r.V));
    r.simplify_seconds = now_seconds() - start;
    simplified.collect_garbage();
    r.V_simplified = simplified.number_of_vertices();
    r.target_reached = s.stop == DM::Simplification_stop::TARGET_REACHED;
    r.all_delaunay = DM::is_delaunay_mesh(dm) && DM::is_delaunay_mesh(simplified);
    Mesh in = input;
    r.d[0] = harmonic_map_distortion(in);
    r.d[1] = harmonic_map_distortion(dm);
    r.d[2] = harmonic_map_distortion(simplified);
    r.status = OK;
  } catch(const std::exception& e) {
    r.status = EXCEPTION;
    set_message(r.message, e.what());
  }
  return r;
}

// ------------------------------------------------------------------------------------------------
// The report

std::string pct(double x) { return fmt(x >= 0.1 ? "%.2f" : "%.3f", 100. * x) + " %"; }
std::string sec(double x) { return fmt(x >= 1. ? "%.2f" : "%.3f", x); }
std::string pass(bool b) { return b ? "PASS" : "**MISS**"; }

struct Named_heat { std::string name, load_error; Heat_mesh_result r; };
struct Named_disk { std::string name, load_error; Disk_mesh_result r; };

void write_report(std::ostream& out, const std::vector<Named_heat>& heat, const std::vector<Named_disk>& disk,
                  const std::string& command_line, const std::string& date, const std::string& load_before,
                  const std::string& load_after, double wall_seconds, const std::string& data_dir, int n_sources)
{
  out << "## The numerical payoff: heat-method geodesics (Table 2) and harmonic maps (Figure 19)\n\n";
  out << "Reproduce (from the source directory):\n\n```sh\n" << reproduce_command << "\n```\n\n";
  out << "- Date: " << date << "; machine: CPU " << cpu_model() << ", memory " << memory_total() << ", load average "
      << load_before << " before, " << load_after << " after\n";
  out << "- Build: CGAL " << CGAL_VERSION_STR << ", "
#if defined(__clang__)
      << "clang " << __clang_version__
#elif defined(__GNUC__)
      << "GCC " << __VERSION__
#else
      << "unknown compiler"
#endif
      << ", CMAKE_BUILD_TYPE="
      << (std::strlen(DELAUNAY_MESH_BENCHMARK_BUILD_TYPE) ? DELAUNAY_MESH_BENCHMARK_BUILD_TYPE : "(empty)")
#ifdef NDEBUG
      << " (NDEBUG)"
#else
      << " (**assertions on: times are not representative**)"
#endif
      << "; package revision `" << DELAUNAY_MESH_BENCHMARK_REVISION << "` at configure time; source tree at run time: "
      << git_description() << "\n";
  out << "- This run: `" << command_line << "`, data from `" << data_dir << "`, " << fmt("%.0f", wall_seconds)
      << " s in all\n\n";

  // ---------------------------------------------------------------- Table 2
  out << "### Geodesic distances by the heat method (Table 2 analogue)\n\n";
  out << "For each mesh, " << n_sources << " fixed source vertices (input vertex indices 0, n/" << n_sources
      << ", …). Exact distances d* from CGAL `Surface_mesh_shortest_path` on the input. CGAL `Heat_method_3` "
         "(`Surface_mesh_geodesic_distances_3`, Eigen `SimplicialLDLT`) runs on the **input** (`Direct`), on "
         "the input in the `Intrinsic_Delaunay` mode (**IDT**: CGAL's intrinsic Delaunay flips of an abstract "
         "copy) and on **DM** = `refine_to_delaunay_mesh(input)` (`Direct`). Errors are measured at the "
         "input's vertices only (the DM keeps them with the same descriptors): **ε = mean over the input's "
         "vertices v other than the source of |d(v) − d*(v)| / d*(v)**, averaged over the sources; *max* is "
         "the largest such ratio over all sources; *L1* = Σ|d − d*| / Σd*. T_p = construction of the solver object (matrices, time "
         "step, both factorisations; IDT: plus the flips; DM: the refinement is the separate column), "
         "T_s = one `estimate_geodesic_distances()` for one source (mean), in seconds; the machine is shared "
         "(2 cores), so times can vary by up to 2× between runs.\n\n";
  {
    Table t;
    t.header = {"mesh", "V", "NLD edges", "V_D", "refine (s)", "exact (s)", "ε input", "ε IDT", "ε DM",
                "DM / input", "DM / IDT", "T_p input", "T_s input", "T_p IDT", "T_s IDT", "T_p DM", "T_s DM",
                "max input", "max IDT", "max DM", "L1 input", "L1 IDT", "L1 DM"};
    for(const Named_heat& nh : heat) {
      if(!nh.load_error.empty() || !nh.r.ok()) {
        std::vector<std::string> row(t.header.size(), "");
        row[0] = nh.name;
        row[1] = nh.load_error.empty() ? std::string(status_word(nh.r.status)) + ": " + nh.r.message : nh.load_error;
        t.rows.push_back(row);
        continue;
      }
      const Heat_mesh_result& r = nh.r;
      const Heat_method_result* m = r.m;
      t.rows.push_back({nh.name, count(r.V), count(r.nld), count(r.V_dm), sec(r.refine_seconds), sec(r.exact_seconds),
                        pct(m[INPUT].cgal.mean), pct(m[IDT].cgal.mean), pct(m[DMESH].cgal.mean),
                        ratio(safe_ratio(m[DMESH].cgal.mean, m[INPUT].cgal.mean)),
                        ratio(safe_ratio(m[DMESH].cgal.mean, m[IDT].cgal.mean)), sec(m[INPUT].preprocessing),
                        sec(m[INPUT].solve), sec(m[IDT].preprocessing), sec(m[IDT].solve), sec(m[DMESH].preprocessing),
                        sec(m[DMESH].solve), pct(m[INPUT].cgal.max), pct(m[IDT].cgal.max), pct(m[DMESH].cgal.max),
                        pct(m[INPUT].cgal.l1), pct(m[IDT].cgal.l1), pct(m[DMESH].cgal.l1)});
    }
    t.print(out);
  }

  // best t of the sweep, for one mesh and method
  auto best_index = [](const Heat_method_result& x) {
    int b = 0;
    for(int j = 1; j < NUM_TIMES; ++j)
      if(x.sweep[j].mean < x.sweep[b].mean)
        b = j;
    return b;
  };
  auto factor_name = [](double f) { return f < 1. ? "×1/" + fmt("%.0f", 1. / f) : "×" + fmt("%.0f", f); };

  // The two targets, for one way of choosing t; returns a one-line summary.
  auto targets = [&](const std::string& title, auto error_of) {
    out << title << "\n\n";
    Table t;
    t.header = {"mesh", "ε input", "ε IDT", "ε DM", "DM ≤ IDT", "DM ≤ 0.5 × input (where input > 2 %)"};
    int n1 = 0, p1 = 0, n2 = 0, p2 = 0;
    std::string missed1, missed2;
    for(const Named_heat& nh : heat) {
      if(!nh.load_error.empty() || !nh.r.ok())
        continue;
      const double in = error_of(nh.r.m[INPUT]), idt = error_of(nh.r.m[IDT]), dm = error_of(nh.r.m[DMESH]);
      const bool a = dm <= idt;
      ++n1;
      p1 += a;
      if(!a)
        missed1 += (missed1.empty() ? "" : ", ") + nh.name + " " + fmt("%.3f", dm / idt) + "×";
      std::string b = "– (input ≤ 2 %)";
      if(in > 0.02) {
        ++n2;
        p2 += dm <= 0.5 * in;
        b = pass(dm <= 0.5 * in) + " (" + fmt("%.3f", dm / in) + "×)";
        if(dm > 0.5 * in)
          missed2 += (missed2.empty() ? "" : ", ") + nh.name + " " + fmt("%.3f", dm / in) + "×";
      }
      t.rows.push_back({nh.name, pct(in), pct(idt), pct(dm), pass(a), b});
    }
    t.print(out);
    const std::string line = "DM ≤ IDT on " + std::to_string(p1) + " of " + std::to_string(n1) + " meshes" +
                             (missed1.empty() ? "" : " (missed: " + missed1 + ")") + "; DM ≤ 0.5 × input on " +
                             std::to_string(p2) + " of " + std::to_string(n2) + " meshes whose input error exceeds 2 %" +
                             (missed2.empty() ? "" : " (missed: " + missed2 + ")");
    out << line << ".\n\n";
    return line;
  };
  const std::string as_shipped =
      targets("#### Targets, CGAL `Heat_method_3` as shipped (each mesh at its own t = h², h = its mean edge length)",
              [](const Heat_method_result& m) { return m.cgal.mean; });

  // the time step
  double lo = 1e30, hi = 0.;
  std::string dm_better_small_t, dm_worse_small_t;
  for(const Named_heat& nh : heat) {
    if(!nh.load_error.empty() || !nh.r.ok())
      continue;
    const Heat_method_result* m = nh.r.m;
    const double q = CGAL::square(m[DMESH].mean_edge_length / m[INPUT].mean_edge_length);
    lo = (std::min)(lo, q);
    hi = (std::max)(hi, q);
    std::string& list = m[DMESH].cgal.mean < m[DMESH].same_t.mean ? dm_better_small_t : dm_worse_small_t;
    list += (list.empty() ? "" : ", ") + nh.name + " (" + pct(m[DMESH].cgal.mean) + " vs " +
            pct(m[DMESH].same_t.mean) + ")";
  }
  out << "#### Why: the time step\n\n";
  out << "CGAL's heat method sets t = h², h = the mean edge length of the mesh it runs on (IDT: of its intrinsic "
         "edges); there is no way to pass t. The DM splits edges, often into short pieces near the input's "
         "needles, so its h is smaller than the input's although most of its triangles are the input's: its t is "
      << fmt("%.2f", lo) << "–" << fmt("%.2f", hi)
      << "× the input's here. The error depends strongly on t (the sweep below), and the best t differs from mesh "
         "to mesh: a Delaunay triangulation (DM or IDT) tolerates a smaller t than a mesh with negative cotangent "
         "weights. So the three meshes, as shipped, do not solve the same problem: they smooth the source at "
         "different length scales √t. The experiment is therefore repeated with a re-implementation of the same "
         "heat method (the same discretisation as CGAL's — cotangent Laplacian from edge lengths, lumped mass, "
         "per-face gradient, cotangent divergence, the same 1e-8 diagonal — with t as a parameter; its IDT is our "
         "own Lawson flipping of the intrinsic edge lengths, as CGAL's). *own vs CGAL* = max |d_own − d_CGAL| / "
         "max d_CGAL at CGAL's own t: the re-implementation reproduces CGAL (to rounding; on fandisk's coplanar, "
         "cocircular regions the IDT is not unique and the flip orders differ). Then all three run (b) at the "
         "**same t = h_input²** (the same continuous problem), and (c) at the **best t** of each mesh over "
         "t = h_input² × 2^k, k = −4…3 (the factor in parentheses; an oracle choice, made with the exact distances, not available in practice: it shows what each triangulation can do at its best).\n\n";
  out << "At its own CGAL t, the DM's error is below its error at t = h_input² on: "
      << (dm_better_small_t.empty() ? std::string("none") : dm_better_small_t)
      << "; above it on: " << (dm_worse_small_t.empty() ? std::string("none") : dm_worse_small_t) << ".\n\n";
  {
    Table t;
    t.header = {"mesh", "h input", "h IDT", "h DM", "t_DM / t_in (CGAL)", "IDT flips (own)", "own vs CGAL input",
                "own vs CGAL IDT", "own vs CGAL DM", "ε input at t_in", "ε IDT at t_in", "ε DM at t_in",
                "best ε input", "best ε IDT", "best ε DM"};
    for(const Named_heat& nh : heat) {
      if(!nh.load_error.empty() || !nh.r.ok())
        continue;
      const Heat_method_result* m = nh.r.m;
      auto best = [&](const Heat_method_result& x) {
        const int b = best_index(x);
        return pct(x.sweep[b].mean) + " (" + factor_name(time_factors[b]) + ")";
      };
      t.rows.push_back({nh.name, fmt("%.4g", m[INPUT].mean_edge_length), fmt("%.4g", m[IDT].mean_edge_length),
                        fmt("%.4g", m[DMESH].mean_edge_length),
                        fmt("%.3f", CGAL::square(m[DMESH].mean_edge_length / m[INPUT].mean_edge_length)),
                        count(nh.r.idt_flips), fmt("%.1e", m[INPUT].own_vs_cgal), fmt("%.1e", m[IDT].own_vs_cgal),
                        fmt("%.1e", m[DMESH].own_vs_cgal), pct(m[INPUT].same_t.mean), pct(m[IDT].same_t.mean),
                        pct(m[DMESH].same_t.mean), best(m[INPUT]), best(m[IDT]), best(m[DMESH])});
    }
    t.print(out);
  }
  const std::string same_t = targets("#### Targets (b), the same t = h_input² for all three (re-implementation)",
                                     [](const Heat_method_result& m) { return m.same_t.mean; });
  const std::string best_t = targets("#### Targets (c), each mesh at its best t of the sweep (re-implementation)",
                                     [&](const Heat_method_result& m) { return m.sweep[best_index(m)].mean; });
  {
    out << "The whole sweep (ε, re-implementation; t = h_input² × factor):\n\n";
    Table t;
    t.header = {"mesh", "mesh used"};
    for(int j = 0; j < NUM_TIMES; ++j)
      t.header.push_back(factor_name(time_factors[j]));
    for(const Named_heat& nh : heat) {
      if(!nh.load_error.empty() || !nh.r.ok())
        continue;
      for(int k = 0; k < NUM_METHODS; ++k) {
        std::vector<std::string> row = {nh.name, method_names[k]};
        const int b = best_index(nh.r.m[k]);
        for(int j = 0; j < NUM_TIMES; ++j)
          row.push_back(j == b ? "**" + pct(nh.r.m[k].sweep[j].mean) + "**" : pct(nh.r.m[k].sweep[j].mean));
        t.rows.push_back(row);
      }
    }
    t.print(out);
  }
  out << "#### Summary of the heat-method targets\n\n"
      << "- (a) CGAL as shipped: " << as_shipped << ".\n"
      << "- (b) same t = h_input²: " << same_t << ".\n"
      << "- (c) best t of each mesh: " << best_t << ".\n\n";
  out << "Per mesh, where a target of (a) is missed — the DM's error at CGAL's t, at t_in and at its best t, "
         "against the IDT and the input:\n\n";
  for(const Named_heat& nh : heat) {
    if(!nh.load_error.empty() || !nh.r.ok())
      continue;
    const Heat_method_result* m = nh.r.m;
    const bool miss1 = m[DMESH].cgal.mean > m[IDT].cgal.mean;
    const bool miss2 = m[INPUT].cgal.mean > 0.02 && m[DMESH].cgal.mean > 0.5 * m[INPUT].cgal.mean;
    if(!miss1 && !miss2)
      continue;
    const int bd = best_index(m[DMESH]), bi = best_index(m[IDT]), bn = best_index(m[INPUT]);
    out << "- " << nh.name << " (missed: " << (miss1 ? "DM ≤ IDT" : "") << (miss1 && miss2 ? ", " : "")
        << (miss2 ? "DM ≤ 0.5 × input" : "") << "): the DM runs at t = "
        << fmt("%.2f", CGAL::square(m[DMESH].mean_edge_length / m[INPUT].mean_edge_length)) << " t_in, ε "
        << pct(m[DMESH].cgal.mean) << "; at t_in " << pct(m[DMESH].same_t.mean) << " (IDT " << pct(m[IDT].same_t.mean)
        << ", input " << pct(m[INPUT].same_t.mean) << "); at its best t (" << factor_name(time_factors[bd]) << ") "
        << pct(m[DMESH].sweep[bd].mean) << " (IDT best " << pct(m[IDT].sweep[bi].mean) << " at "
        << factor_name(time_factors[bi]) << ", input best " << pct(m[INPUT].sweep[bn].mean) << " at "
        << factor_name(time_factors[bn]) << ").\n";
  }
  out << "\n";

  // ---------------------------------------------------------------- Figure 19
  out << "### Harmonic maps onto the unit disk (Figure 19 analogue)\n\n";
  out << "Meshes of libcgal-demo with one boundary cycle and genus 0, and *fandisk-half* (the paper's model; "
         "closed in libcgal-demo): the faces of fandisk whose centroid lies below the middle x of its bounding box, "
         "a disk. CGAL "
         "`Discrete_conformal_map_parameterizer_3` (cotangent weights: the discrete harmonic map) with "
         "`Circular_border_arc_length_parameterizer_3`, on the **input**, on **DM** = "
         "`refine_to_delaunay_mesh(input)` and on **sDM** = `simplify_delaunay_mesh(DM, "
         "target_number_of_vertices(V))` (the input's vertex count; every vertex of sDM is a vertex of DM). "
         "Per triangle, J = the Jacobian of the affine map from the 3D triangle to its uv triangle, the uv "
         "coordinates being scaled so that the total uv area equals the 3D area; s1 ≥ s2 its singular values. "
         "**angle distortion** = s1/s2, **area distortion** = max(s1·s2, 1/(s1·s2)); both are 1 at best. "
         "The paper does not define them precisely; these are the usual conformal and area ratios. Means are "
         "weighted by the 3D areas (surfaces are compared, not triangle counts; the unweighted means are given "
         "too). *flipped* = uv triangles with det J ≤ 0 (a fold-over: the map is not one-to-one).\n\n";
  {
    Table t;
    t.header = {"mesh", "V", "NLD edges", "V DM", "V sDM", "angle input", "angle DM", "angle sDM", "area input",
                "area DM", "area sDM", "flipped input", "flipped DM", "flipped sDM", "unweighted angle in / DM / sDM",
                "unweighted area in / DM / sDM"};
    for(const Named_disk& nd : disk) {
      if(!nd.load_error.empty() || !nd.r.ok()) {
        std::vector<std::string> row(t.header.size(), "");
        row[0] = nd.name;
        row[1] = nd.load_error.empty() ? std::string(status_word(nd.r.status)) + ": " + nd.r.message : nd.load_error;
        t.rows.push_back(row);
        continue;
      }
      const Disk_mesh_result& r = nd.r;
      auto a = [](const Distortion& d) { return d.ok ? fmt("%.4f", d.angle) : std::string("failed"); };
      auto ar = [](const Distortion& d) { return d.ok ? fmt("%.4g", d.area) : std::string("failed"); };
      auto fl = [](const Distortion& d) { return d.ok ? count(d.flipped) + " / " + count(d.faces) : std::string("–"); };
      t.rows.push_back({nd.name, count(r.V), count(r.nld), count(r.V_dm),
                        count(r.V_simplified) + (r.target_reached ? "" : " (stopped)"), a(r.d[0]), a(r.d[1]), a(r.d[2]),
                        ar(r.d[0]), ar(r.d[1]), ar(r.d[2]), fl(r.d[0]), fl(r.d[1]), fl(r.d[2]),
                        fmt("%.4f", r.d[0].angle_unweighted) + " / " + fmt("%.4f", r.d[1].angle_unweighted) + " / " +
                            fmt("%.4f", r.d[2].angle_unweighted),
                        fmt("%.4g", r.d[0].area_unweighted) + " / " + fmt("%.4g", r.d[1].area_unweighted) + " / " +
                            fmt("%.4g", r.d[2].area_unweighted)});
    }
    t.print(out);
  }
  {
    int n = 0, angle_dm = 0, angle_s = 0, area_dm = 0, area_s = 0;
    std::size_t flipped[NUM_METHODS] = {0, 0, 0};
    bool all_delaunay = true, all_reached = true;
    for(const Named_disk& nd : disk) {
      const Disk_mesh_result& r = nd.r;
      if(!nd.load_error.empty() || !r.ok() || !r.d[0].ok || !r.d[1].ok || !r.d[2].ok)
        continue;
      ++n;
      angle_dm += r.d[1].angle <= r.d[0].angle;
      angle_s += r.d[2].angle <= r.d[0].angle;
      area_dm += r.d[1].area <= r.d[0].area;
      area_s += r.d[2].area <= r.d[0].area;
      for(int k = 0; k < NUM_METHODS; ++k)
        flipped[k] += r.d[k].flipped;
      all_delaunay = all_delaunay && r.all_delaunay;
      all_reached = all_reached && r.target_reached;
    }
    out << "Angle distortion ≤ the input's: DM on " << angle_dm << " of " << n << " meshes, sDM on " << angle_s
        << " of " << n << "; area distortion ≤ the input's: DM on " << area_dm << " of " << n << ", sDM on " << area_s
        << " of " << n << ". Flipped uv triangles over all meshes: input " << flipped[0] << ", DM " << flipped[1]
        << ", sDM " << flipped[2] << ". Every DM and sDM passed `is_delaunay_mesh`: "
        << (all_delaunay ? "yes" : "**no**") << "; every simplification reached the input's vertex count: "
        << (all_reached ? "yes" : "**no**") << ".\n";
  }
}

bool load(const std::string& path, Mesh& mesh, std::string& error)
{
  if(!CGAL::IO::read_polygon_mesh(path, mesh))
    error = "cannot read " + path;
  else if(!CGAL::is_triangle_mesh(mesh) || mesh.is_empty())
    error = "not a triangle mesh";
  return error.empty();
}

// The faces of `m` whose centroid has an x below the middle of the bounding box, as a new mesh (on
// fandisk: one disk, 2862 vertices).
Mesh half_mesh(const Mesh& m)
{
  double lo = std::numeric_limits<double>::max(), hi = -lo;
  for(vertex_descriptor v : vertices(m)) {
    lo = (std::min)(lo, m.point(v).x());
    hi = (std::max)(hi, m.point(v).x());
  }
  const double cut = 0.5 * (lo + hi);
  std::vector<std::vector<std::size_t> > polygons;
  std::vector<Point_3> points;
  std::vector<std::size_t> index(m.number_of_vertices(), std::size_t(-1));
  for(face_descriptor f : faces(m)) {
    const halfedge_descriptor h = m.halfedge(f);
    const vertex_descriptor t[3] = {m.source(h), m.target(h), m.target(m.next(h))};
    if((m.point(t[0]).x() + m.point(t[1]).x() + m.point(t[2]).x()) / 3. >= cut)
      continue;
    std::vector<std::size_t> polygon;
    for(vertex_descriptor v : t) {
      if(index[v] == std::size_t(-1)) {
        index[v] = points.size();
        points.push_back(m.point(v));
      }
      polygon.push_back(index[v]);
    }
    polygons.push_back(polygon);
  }
  Mesh half;
  PMP::polygon_soup_to_polygon_mesh(points, polygons, half);
  return half;
}

} // namespace

int main(int argc, char** argv)
{
  Command_line command("payoff_benchmark", DELAUNAY_MESH_DATA_DIR, 300);
  int n_sources = 10;
  command.own()("sources", boost::program_options::value<int>(&n_sources)->value_name("N"),
                "source vertices per mesh for the heat method (default 10, at most 16)");
  command.parse(argc, argv);
  const std::string &data_dir = command.data_dir, &out_path = command.out_path, &command_line = command.text;
  const int timeout = command.timeout;
  const bool use_fork = command.use_fork;
  if(n_sources < 1 || n_sources > MAX_SOURCES) {
    std::cerr << "--sources must be between 1 and " << MAX_SOURCES << "\n";
    return 1;
  }

  const std::string date = utc_date(), load_before = load_average();
  const double wall_start = now_seconds();
  bool all_ok = true;

  std::vector<Named_heat> heat;
  for(const char* name : heat_meshes) {
    Named_heat nh;
    nh.name = name;
    Mesh mesh;
    if(load(data_dir + "/" + name + ".off", mesh, nh.load_error)) {
      std::cerr << "heat method: " << name << " (" << mesh.number_of_vertices() << " V) ..." << std::flush;
      const double start = now_seconds();
      nh.r = run<Heat_mesh_result>([&]() { return run_heat_mesh(mesh, n_sources); }, use_fork, timeout);
      std::cerr << " " << (nh.r.ok() ? "" : std::string(status_word(nh.r.status)) + " " + nh.r.message + " ")
                << fmt("%.1f", now_seconds() - start) << " s\n";
    } else
      std::cerr << name << ": " << nh.load_error << "\n";
    all_ok = all_ok && nh.load_error.empty() && nh.r.ok();
    heat.push_back(nh);
  }
  std::vector<Named_disk> disk;
  for(const char* name : disk_meshes) {
    Named_disk nd;
    nd.name = name;
    Mesh mesh;
    const std::string file = std::strcmp(name, "fandisk-half") == 0 ? "fandisk" : name;
    if(load(data_dir + "/" + file + ".off", mesh, nd.load_error)) {
      if(file != name)
        mesh = half_mesh(mesh);
      std::cerr << "harmonic map: " << name << " (" << mesh.number_of_vertices() << " V) ..." << std::flush;
      const double start = now_seconds();
      nd.r = run<Disk_mesh_result>([&]() { return run_disk_mesh(mesh); }, use_fork, timeout);
      std::cerr << " " << (nd.r.ok() ? "" : std::string(status_word(nd.r.status)) + " " + nd.r.message + " ")
                << fmt("%.1f", now_seconds() - start) << " s\n";
    } else
      std::cerr << name << ": " << nd.load_error << "\n";
    all_ok = all_ok && nd.load_error.empty() && nd.r.ok();
    disk.push_back(nd);
  }

  std::ostringstream report;
  write_report(report, heat, disk, command_line, date, load_before, load_average(), now_seconds() - wall_start,
               data_dir, n_sources);
  std::cout << report.str();
  if(!out_path.empty()) {
    std::ofstream out(out_path);
    out << report.str();
    if(!out) {
      std::cerr << "cannot write " << out_path << "\n";
      return 1;
    }
    std::cerr << "fragment written to " << out_path << "\n";
  }
  return all_ok ? 0 : 2;
}
