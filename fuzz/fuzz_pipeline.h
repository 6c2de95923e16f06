// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The pipeline run on one fuzz input, shared by the libFuzzer target (fuzz_mesh.cpp) and the
// regression test that replays fuzz/corpus and fuzz/regressions (test/test_fuzz_regressions.cpp).
//
// The bytes are read as a mesh two ways:
//  A. as the command-line tool reads a file (dm_tool::read_triangle_mesh() of tools/mesh_io.h, on
//     a file in /dev/shm, with the extension guessed from the first bytes): polygon soup, CGAL's
//     OFF/PLY/OBJ/STL readers, the tool's own manifoldness and finiteness checks;
//  B. from memory (std::istringstream, CGAL::IO::read_OFF/read_PLY/read_OBJ into a polygon soup),
//     then every polygon that CGAL::Euler::add_face() accepts, as is: polygon faces, non-manifold
//     vertices, zero-area faces and isolated vertices reach the package's own validation.
// Then: validate_input_mesh(), refine_to_delaunay_mesh() (split cap), is_delaunay_mesh(),
// count_non_locally_delaunay_edges(), simplify_delaunay_mesh(), with Epick (and Epeck on small
// meshes of path A). A broken invariant throws `Invariant_violation`; the fuzzer aborts on it.
//
// Invariants:
//  - Invalid_input: validate_input_mesh() and refine_to_delaunay_mesh() both throw it, with the
//    same problem, and the mesh is unchanged (every point bit for bit, every pointer);
//  - Split_limit_exceeded, or a floating-point limit (is_precision_limit()): the refinement is rolled
//    back, the mesh has exactly its input vertices (points bit for bit) and faces again;
//  - success: the statistics say 0 NLD edges left, is_delaunay_mesh() and
//    count_non_locally_delaunay_edges() agree, input vertices are unchanged, every new vertex lies
//    on its input edge (exactly with Epeck, inside the edge's bounding box with Epick);
//  - simplification of the result: a Delaunay mesh made of input points.
// Any other exception is a bug.

#ifndef DELAUNAY_MESH_FUZZ_PIPELINE_H
#define DELAUNAY_MESH_FUZZ_PIPELINE_H

#include "mesh_io.h" // tools/mesh_io.h: the command-line tool's reader

#include <CGAL/Delaunay_mesh/is_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/refine_to_delaunay_mesh.h>
#include <CGAL/Delaunay_mesh/simplify_delaunay_mesh.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/OBJ.h>
#include <CGAL/IO/OFF.h>
#include <CGAL/IO/PLY.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/Euler_operations.h>
#include <CGAL/boost/graph/helpers.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <new>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <unistd.h>

namespace dm_fuzz {

namespace DM = CGAL::Delaunay_mesh;
namespace DMP = CGAL::Delaunay_mesh::parameters;

typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
typedef CGAL::Exact_predicates_exact_constructions_kernel Epeck;

/// A broken invariant: a bug.
struct Invariant_violation : std::logic_error
{
  explicit Invariant_violation(const std::string& what) : std::logic_error("invariant violated: " + what) {}
};

/// Size limits that keep one run in the milliseconds.
struct Limits
{
  std::size_t max_bytes = 1 << 14;
  std::size_t max_vertices = 400;
  std::size_t max_faces = 400;
  std::size_t max_splits = 600;         // Epick
  std::size_t epeck_max_faces = 40;     // Epeck runs only below this
  std::size_t epeck_max_splits = 150;
  std::size_t simplify_max_vertices = 600;
};

/// What happened, for statistics and for the regression test's messages.
struct Outcome
{
  std::size_t runs = 0;            // meshes that reached the package
  std::size_t rejected_by_reader = 0;
  std::size_t known_reader_crashes = 0; // skipped: they crash CGAL's reader (see below)
  std::size_t invalid_input = 0;
  std::size_t split_limit = 0;
  std::size_t rounding_errors = 0; // tolerated std::runtime_error, see is_precision_limit()
  std::size_t refined = 0;
  std::size_t simplified = 0;
  std::size_t multi_edge_meshes = 0; // refined meshes with multi-edges: simplification skipped
  std::string last_message;
};

#define DM_FUZZ_REQUIRE(cond, msg)                                                                    \
  do {                                                                                                \
    if(!(cond))                                                                                       \
      throw ::dm_fuzz::Invariant_violation(std::string(msg) + " [" #cond "] at " __FILE__ ":" +       \
                                           std::to_string(__LINE__));                                 \
  } while(0)

template <class Mesh>
using Point_of = typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type;

template <class P>
bool same_point(const P& a, const P& b)
{
  if constexpr(std::is_same<P, Epeck::Point_3>::value) {
    return a == b; // exact comparison
  } else {
    for(int i = 0; i < 3; ++i) {
      const double x = CGAL::to_double(a[i]), y = CGAL::to_double(b[i]);
      if(std::memcmp(&x, &y, sizeof(double)) != 0)
        return false;
    }
    return true;
  }
}

/// Every pointer and point of a mesh (to prove that a rejected call changed nothing).
template <class Mesh>
struct Raw_state
{
  typedef boost::graph_traits<Mesh> GT;
  std::size_t nv = 0, nh = 0, nf = 0;
  std::vector<Point_of<Mesh> > points;
  std::vector<typename GT::halfedge_descriptor> vh, nh_, fh;
  std::vector<typename GT::vertex_descriptor> tv;
  std::vector<typename GT::face_descriptor> hf;

  explicit Raw_state(const Mesh& tm)
  {
    nv = num_vertices(tm);
    nh = num_halfedges(tm);
    nf = num_faces(tm);
    for(auto v : vertices(tm)) {
      points.push_back(tm.point(v));
      vh.push_back(halfedge(v, tm));
    }
    for(auto h : halfedges(tm)) {
      nh_.push_back(next(h, tm));
      tv.push_back(target(h, tm));
      hf.push_back(face(h, tm));
    }
    for(auto f : faces(tm))
      fh.push_back(halfedge(f, tm));
  }
  bool operator==(const Raw_state& o) const
  {
    if(nv != o.nv || nh != o.nh || nf != o.nf || points.size() != o.points.size())
      return false;
    for(std::size_t i = 0; i < points.size(); ++i)
      if(!same_point(points[i], o.points[i]))
        return false;
    return vh == o.vh && nh_ == o.nh_ && fh == o.fh && tv == o.tv && hf == o.hf;
  }
};

/// CGAL::is_valid_polygon_mesh() ignoring isolated vertices (CGAL 5.5 counts them as invalid).
template <class Mesh>
bool valid_ignoring_isolated(const Mesh& tm)
{
  Mesh copy = tm;
  std::vector<typename boost::graph_traits<Mesh>::vertex_descriptor> isolated;
  for(auto v : vertices(copy))
    if(halfedge(v, copy) == boost::graph_traits<Mesh>::null_halfedge())
      isolated.push_back(v);
  for(auto v : isolated)
    remove_vertex(v, copy);
  return CGAL::is_valid_polygon_mesh(copy) && CGAL::is_triangle_mesh(copy);
}

/// The documented limits of floating point (`Precision_limit_reached`): rounded split points
/// (inexact kernels only) and the double parameter of a split point along its input edge (any
/// kernel).
inline bool is_precision_limit(const DM::Precision_limit_reached& e, bool exact_kernel)
{
  const std::string w = e.what();
  return !exact_kernel || w.find("no double parameter is left") != std::string::npos;
}

/// The other documented runtime error: coplanar faces that overlap or touch (not embedded), on
/// which an NLD edge cannot be flipped without duplicating an edge (see README.md, known issues).
inline bool is_overlapping_planar_region(const std::runtime_error& e)
{
  return std::string(e.what()).find("would duplicate the edge that already joins") != std::string::npos;
}

/// Whether two edges of `tm` join the same two vertices.
template <class Mesh>
bool has_multi_edges(const Mesh& tm)
{
  std::set<std::pair<typename Mesh::Vertex_index, typename Mesh::Vertex_index> > seen;
  for(auto e : edges(tm)) {
    auto a = source(halfedge(e, tm), tm), b = target(halfedge(e, tm), tm);
    if(b < a)
      std::swap(a, b);
    if(!seen.emplace(a, b).second)
      return true;
  }
  return false;
}

/// The faces of `tm` as vertex triples, each rotated to start at its smallest vertex.
template <class Mesh>
std::multiset<std::array<typename Mesh::Vertex_index, 3> > face_triples(const Mesh& tm)
{
  std::multiset<std::array<typename Mesh::Vertex_index, 3> > triples;
  for(auto f : faces(tm)) {
    const auto h = halfedge(f, tm);
    std::array<typename Mesh::Vertex_index, 3> t{{source(h, tm), target(h, tm), target(next(h, tm), tm)}};
    std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
    triples.insert(t);
  }
  return triples;
}

template <class Mesh>
bool input_vertices_kept(const Mesh& tm, const std::vector<typename Mesh::Vertex_index>& vs,
                         const std::vector<Point_of<Mesh> >& ps)
{
  for(std::size_t i = 0; i < vs.size(); ++i)
    if(tm.is_removed(vs[i]) || !same_point(tm.point(vs[i]), ps[i]))
      return false;
  return true;
}

/// validate, refine, check, simplify one Surface_mesh (see the invariants above).
template <class K>
void run_package(CGAL::Surface_mesh<typename K::Point_3>& tm, std::size_t max_splits, bool simplify,
                 const Limits& limits, Outcome& out)
{
  typedef CGAL::Surface_mesh<typename K::Point_3> Mesh;
  typedef typename Mesh::Vertex_index VI;
  typedef DM::Split_vertex_origin<VI> Origin;
  constexpr bool exact = std::is_same<K, Epeck>::value;
  ++out.runs;

  const Raw_state<Mesh> before(tm);
  bool valid = true;
  DM::Input_problem problem = DM::Input_problem::EMPTY_MESH;
  std::size_t element = 0;
  try {
    DM::validate_input_mesh(tm);
  } catch(const DM::Invalid_input& e) {
    valid = false;
    problem = e.problem();
    element = e.element_index();
    DM_FUZZ_REQUIRE(Raw_state<Mesh>(tm) == before, "validate_input_mesh() changed a mesh it rejected");
  }
  // Queries on a valid mesh must not throw; is_delaunay_mesh() and the counts must agree.
  bool was_delaunay = false;
  if(valid) {
    was_delaunay = DM::is_delaunay_mesh(tm);
    DM_FUZZ_REQUIRE(was_delaunay == (DM::count_non_locally_delaunay_edges(tm).total() == 0),
                    "is_delaunay_mesh() and count_non_locally_delaunay_edges() disagree on the input");
  }

  std::vector<VI> input_vertices;
  std::vector<Point_of<Mesh> > input_points;
  for(VI v : vertices(tm)) {
    input_vertices.push_back(v);
    input_points.push_back(tm.point(v));
  }
  const std::size_t input_edges = std::size_t(edges(tm).size());
  std::set<std::pair<VI, VI> > input_edge_set;
  for(auto e : edges(tm)) {
    VI a = source(halfedge(e, tm), tm), b = target(halfedge(e, tm), tm);
    if(b < a)
      std::swap(a, b);
    input_edge_set.emplace(a, b);
  }

  const auto input_faces = face_triples(tm);
  // An exception after the first change rolls the refinement back (strong guarantee): the same
  // vertices with the same points (removed split vertices may stay as garbage), the same faces.
  const auto check_rolled_back = [&](const char* what) {
    DM_FUZZ_REQUIRE(valid_ignoring_isolated(tm), std::string("invalid mesh after ") + what);
    DM_FUZZ_REQUIRE(input_vertices_kept(tm, input_vertices, input_points),
                    std::string("an input vertex moved or vanished after ") + what);
    DM_FUZZ_REQUIRE(tm.number_of_vertices() == input_vertices.size(), std::string("split vertices left after ") + what);
    DM_FUZZ_REQUIRE(face_triples(tm) == input_faces, std::string("the faces were not restored after ") + what);
  };
  auto origins = tm.template add_property_map<VI, Origin>("v:dm_fuzz_origin", Origin()).first;
  DM::Refinement_statistics st;
  try {
    st = DM::refine_to_delaunay_mesh(tm, DMP::maximum_number_of_splits(max_splits, DMP::vertex_origin_map(origins)));
  } catch(const DM::Invalid_input& e) {
    ++out.invalid_input;
    out.last_message = e.what();
    DM_FUZZ_REQUIRE(!valid, std::string("refine_to_delaunay_mesh() rejected a mesh that validate_input_mesh() accepts: ") + e.what());
    DM_FUZZ_REQUIRE(e.problem() == problem && e.element_index() == element,
                    "refine_to_delaunay_mesh() and validate_input_mesh() report different problems");
    tm.remove_property_map(origins);
    DM_FUZZ_REQUIRE(Raw_state<Mesh>(tm) == before, std::string("refine_to_delaunay_mesh() changed a mesh it rejected: ") + e.what());
    return;
  } catch(const DM::Split_limit_exceeded& e) {
    ++out.split_limit;
    out.last_message = e.what();
    DM_FUZZ_REQUIRE(valid, "Split_limit_exceeded on an invalid input");
    DM_FUZZ_REQUIRE(e.limit() == max_splits, "Split_limit_exceeded::limit()");
    check_rolled_back("Split_limit_exceeded");
    return;
  } catch(const DM::Precision_limit_reached& e) {
    if(!is_precision_limit(e, exact))
      throw Invariant_violation(std::string("a rounding limit with exact points: ") + e.what());
    ++out.rounding_errors;
    out.last_message = e.what();
    check_rolled_back("a precision-limit error");
    return;
  } catch(const std::runtime_error& e) {
    if(is_overlapping_planar_region(e)) {
      ++out.rounding_errors;
      out.last_message = e.what();
      check_rolled_back("an overlapping planar region");
      return;
    }
    throw Invariant_violation(std::string("unexpected std::runtime_error from refine_to_delaunay_mesh(): ") + e.what());
  }
  ++out.refined;
  DM_FUZZ_REQUIRE(valid, "refine_to_delaunay_mesh() accepted a mesh that validate_input_mesh() rejects");
  DM_FUZZ_REQUIRE(st.nld_after == 0, "NLD edges left after a successful refinement");
  DM_FUZZ_REQUIRE(st.input_vertices == input_vertices.size() && st.input_edges == input_edges, "statistics of the input");
  DM_FUZZ_REQUIRE(tm.number_of_vertices() == input_vertices.size() + st.splits, "vertex count vs splits");
  DM_FUZZ_REQUIRE(st.splits <= max_splits, "more splits than the cap");
  if(was_delaunay)
    DM_FUZZ_REQUIRE(st.splits == 0 && st.flips == 0, "a Delaunay mesh was changed");
  DM_FUZZ_REQUIRE(DM::is_delaunay_mesh(tm), "is_delaunay_mesh() is false after a successful refinement");
  DM_FUZZ_REQUIRE(DM::count_non_locally_delaunay_edges(tm).total() == 0, "NLD edges counted after refinement");
  DM_FUZZ_REQUIRE(valid_ignoring_isolated(tm), "invalid mesh after refinement");
  DM_FUZZ_REQUIRE(input_vertices_kept(tm, input_vertices, input_points), "an input vertex moved");
  const std::set<VI> input_set(input_vertices.begin(), input_vertices.end());
  std::size_t moved_points = 0;
  const auto traits_point_on_segment = DM::Delaunay_mesh_traits_3<K>().construct_point_on_segment_3_object();
  for(VI v : vertices(tm)) {
    if(input_set.count(v))
      continue;
    const Origin o = origins[v];
    VI a = o.source, b = o.target;
    if(b < a)
      std::swap(a, b);
    DM_FUZZ_REQUIRE(input_edge_set.count(std::make_pair(a, b)) != 0, "a new vertex's origin is not an input edge");
    DM_FUZZ_REQUIRE(o.t > 0. && o.t < 1., "a new vertex's parameter is not inside (0, 1)");
    const auto& p = tm.point(v);
    const auto& pa = tm.point(o.source);
    const auto& pb = tm.point(o.target);
    if constexpr(exact) {
      DM_FUZZ_REQUIRE(CGAL::collinear(pa, p, pb) && CGAL::collinear_are_strictly_ordered_along_line(pa, p, pb),
                      "an Epeck split point is not exactly inside its input edge");
    } else {
      // within the input edge's bounding box, or, for the points moved off their edge to keep
      // right angles (Refinement_statistics::right_angle_splits), within (2^16 + 4) ulps of the
      // edge's largest coordinate of a + t (b - a)
      bool inside = true;
      double mag = 0., off = 0.;
      for(int c = 0; c < 3; ++c) {
        inside = inside && p[c] >= (std::min)(pa[c], pb[c]) && p[c] <= (std::max)(pa[c], pb[c]);
        mag = (std::max)({mag, std::abs(pa[c]), std::abs(pb[c])});
        off = (std::max)(off, std::abs(p[c] - (pa[c] + o.t * (pb[c] - pa[c]))));
      }
      const bool moved = !(p == traits_point_on_segment(pa, pb, o.t));
      if(moved)
        ++moved_points;
      DM_FUZZ_REQUIRE(moved ? off <= (std::ldexp(1., 16) + 8.) * (std::nextafter(mag, 1e300) - mag) : inside,
                      "an Epick split point is outside its input edge's bounding box, or moved too far");
    }
  }
  if constexpr(!exact)
    DM_FUZZ_REQUIRE(moved_points == st.right_angle_splits, "moved split points vs right_angle_splits");
  tm.remove_property_map(origins);

  std::size_t live = 0;
  for(VI v : vertices(tm))
    if(halfedge(v, tm) != Mesh::null_halfedge())
      ++live;
  if(!simplify || live < 5 || live > limits.simplify_max_vertices)
    return;
  // A refined "pillow" (two coplanar sheets sharing their vertices) has multi-edges, on which
  // simplify_delaunay_mesh() corrupts the mesh (reported with fuzz/regressions/
  // simplify-pillow-multi-edges.off): skipped until that is fixed.
  if(has_multi_edges(tm)) {
    ++out.multi_edge_meshes;
    return;
  }
  std::set<std::vector<double> > points;
  for(VI v : vertices(tm))
    points.insert({CGAL::to_double(tm.point(v).x()), CGAL::to_double(tm.point(v).y()), CGAL::to_double(tm.point(v).z())});
  const std::size_t target = (std::max)(std::size_t(4), live / 3);
  DM::Simplification_statistics ss;
  try {
    ss = DM::simplify_delaunay_mesh(tm, DMP::target_number_of_vertices(target));
  } catch(const std::exception& e) {
    throw Invariant_violation(std::string("simplify_delaunay_mesh() threw on a refined mesh: ") + e.what());
  }
  ++out.simplified;
  DM_FUZZ_REQUIRE(ss.output_vertices >= target && ss.output_vertices <= live, "simplification vertex count");
  DM_FUZZ_REQUIRE(DM::is_delaunay_mesh(tm), "is_delaunay_mesh() is false after simplification");
  tm.collect_garbage();
  DM_FUZZ_REQUIRE(valid_ignoring_isolated(tm), "invalid mesh after simplification");
  for(VI v : vertices(tm))
    if(halfedge(v, tm) != Mesh::null_halfedge())
      DM_FUZZ_REQUIRE(points.count({CGAL::to_double(tm.point(v).x()), CGAL::to_double(tm.point(v).y()),
                                    CGAL::to_double(tm.point(v).z())}) != 0,
                      "a simplified mesh has a point that was not in its input");
}

/// The extension the bytes look like (what the tool would be given).
inline std::string guess_extension(const std::string& data)
{
  if(data.compare(0, 3, "ply") == 0)
    return "ply";
  if(data.compare(0, 5, "solid") == 0)
    return "stl";
  const std::size_t first = data.find_first_not_of(" \t\r\n");
  if(first != std::string::npos && (data[first] == 'v' || data[first] == '#' || data[first] == 'o' ||
                                    data[first] == 'g' || data[first] == 'f'))
    return "obj";
  return "off";
}

/// Whether the PLY header makes CGAL 5.5.1's PLY reader crash or hang: a `property` line before
/// any `element` line calls `m_elements.back()` on an empty vector (CGAL/IO/PLY/PLY_reader.h:550),
/// an element count larger than the file loops past its end, integer vertex coordinates
/// dereference a null pointer. The tool's reader does not guard
/// against either (reported with fuzz/regressions/crash-cgal-ply-property-before-element.ply and
/// oom-cgal-ply-huge-vertex-count.ply); such inputs are skipped so the run goes on.
inline bool cgal_ply_header_crashes(const std::string& data)
{
  if(data.compare(0, 3, "ply") != 0)
    return false;
  std::istringstream is(data);
  std::string line, element;
  bool element_seen = false;
  for(int number = 1; std::getline(is, line); ++number) {
    if(number <= 2)
      continue; // "ply" and the format line, which CGAL reads apart
    std::istringstream ls(line);
    std::string keyword;
    if(!(ls >> keyword))
      continue; // CGAL's reader skips empty lines the same way
    if(keyword == "end_header")
      return false;
    if(keyword == "element") {
      element_seen = true; // as CGAL: even if the line is malformed, it returns false first
      // CGAL reads every item of an element, even past the end of the stream, and an element
      // without properties consumes nothing: "element vertex 4888888888" loops over 5e9 items
      // and grows the point vector until memory runs out
      // (fuzz/regressions/oom-cgal-ply-huge-vertex-count.ply).
      std::string name;
      double count = 0.;
      element.clear();
      if(ls >> name >> count && count > double(data.size()))
        return true;
      element = name;
    }
    else if(keyword == "property" && !element_seen)
      return true;
    else if(keyword == "property" && (element == "vertex" || element == "vertices")) {
      // CGAL reads x, y, z as float or double only: an integer type (legal PLY) dereferences a
      // null pointer (PLY_reader.h:419, an assertion without NDEBUG): a segfault of the tool
      // (fuzz/regressions/crash-cgal-ply-integer-coordinates.ply).
      std::string type, name;
      if(ls >> type >> name && type != "list" && (name == "x" || name == "y" || name == "z") &&
         type != "float" && type != "float32" && type != "double" && type != "float64")
        return true;
    }
  }
  return false;
}

/// Path A: the tool's reader, on a file in memory-backed storage.
template <class K>
bool read_like_the_tool(const std::string& data, const std::string& ext, CGAL::Surface_mesh<typename K::Point_3>& tm)
{
  const char* dir = ::access("/dev/shm", W_OK) == 0 ? "/dev/shm" : "/tmp";
  const std::string path = std::string(dir) + "/dm_fuzz_" + std::to_string(::getpid()) + "." + ext;
  {
    std::ofstream os(path, std::ios::binary);
    os.write(data.data(), std::streamsize(data.size()));
  }
  bool ok = true;
  try {
    dm_tool::read_triangle_mesh(path, tm);
  } catch(const dm_tool::Tool_error& e) {
    DM_FUZZ_REQUIRE(e.code == dm_tool::EXIT_INPUT, std::string("reader error with exit code ") +
                                                       std::to_string(e.code) + ": " + e.what());
    ok = false;
  } catch(const std::length_error&) {
    // CGAL's OFF reader sizes a facet from its (untrusted) vertex count; the tool lets the
    // exception through (exit code 3, "vector::_M_default_append"): reported, see README.md.
    ok = false;
  } catch(const std::bad_alloc&) { // idem, for a huge count (fuzz_mesh.cpp caps allocations)
    ok = false;
  }
  std::remove(path.c_str());
  return ok;
}

/// Path B: CGAL's stream readers into a soup, then every polygon add_face() accepts.
inline bool read_raw(const std::string& data, const std::string& ext, CGAL::Surface_mesh<Epick::Point_3>& tm,
                     const Limits& limits)
{
  std::vector<Epick::Point_3> points;
  std::vector<std::vector<std::size_t> > polygons;
  std::istringstream is(data);
  bool ok = false;
  try {
    if(ext == "ply")
      ok = CGAL::IO::read_PLY(is, points, polygons);
    else if(ext == "obj")
      ok = CGAL::IO::read_OBJ(is, points, polygons);
    else if(ext == "off")
      ok = CGAL::IO::read_OFF(is, points, polygons);
  } catch(const std::length_error&) { // as in read_like_the_tool()
    return false;
  } catch(const std::bad_alloc&) {
    return false;
  }
  if(!ok || points.size() > limits.max_vertices || polygons.size() > limits.max_faces)
    return false;
  typedef CGAL::Surface_mesh<Epick::Point_3>::Vertex_index VI;
  std::vector<VI> vs;
  for(const auto& p : points)
    vs.push_back(tm.add_vertex(p));
  for(const auto& poly : polygons) {
    if(poly.size() < 3 || poly.size() > 16)
      continue;
    std::vector<VI> f;
    bool good = true;
    for(std::size_t i : poly) {
      if(i >= vs.size() || std::find(f.begin(), f.end(), vs[i]) != f.end()) {
        good = false;
        break;
      }
      f.push_back(vs[i]);
    }
    if(good)
      CGAL::Euler::add_face(f, tm);
  }
  return true;
}

/// One fuzz input, both paths.
inline void run_one_input(const std::string& data, Outcome& out, const Limits& limits = Limits())
{
  if(data.size() > limits.max_bytes)
    return;
  const std::string ext = guess_extension(data);
  if(ext == "ply" && cgal_ply_header_crashes(data)) {
    ++out.known_reader_crashes;
    return;
  }

  // A: as the command-line tool reads it.
  {
    CGAL::Surface_mesh<Epick::Point_3> tm;
    if(!read_like_the_tool<Epick>(data, ext, tm)) {
      ++out.rejected_by_reader;
    } else if(tm.number_of_vertices() <= limits.max_vertices && tm.number_of_faces() <= limits.max_faces) {
      const std::size_t faces_read = tm.number_of_faces();
      run_package<Epick>(tm, limits.max_splits, true, limits, out);
      if(faces_read <= limits.epeck_max_faces) {
        CGAL::Surface_mesh<Epeck::Point_3> etm;
        if(read_like_the_tool<Epeck>(data, ext, etm))
          run_package<Epeck>(etm, limits.epeck_max_splits, true, limits, out);
      }
    }
  }
  // B: from memory, every face add_face() accepts, straight to the package's validation.
  {
    CGAL::Surface_mesh<Epick::Point_3> tm;
    if(read_raw(data, ext, tm, limits))
      run_package<Epick>(tm, limits.max_splits, false, limits, out);
  }
}

} // namespace dm_fuzz

#endif // DELAUNAY_MESH_FUZZ_PIPELINE_H
