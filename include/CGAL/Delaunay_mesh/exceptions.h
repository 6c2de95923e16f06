// Copyright (c) 2026 The Delaunay_mesh developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The error types of the package.

#ifndef CGAL_DELAUNAY_MESH_EXCEPTIONS_H
#define CGAL_DELAUNAY_MESH_EXCEPTIONS_H

#include <cstddef>
#include <limits>
#include <stdexcept>
#include <string>

namespace CGAL {
namespace Delaunay_mesh {

/// \ingroup PkgDelaunayMeshRef
/// What is wrong with an input mesh (`Invalid_input::problem()`).
///
/// \sa `validate_input_mesh()`
/// \cgalInclude{CGAL/Delaunay_mesh/exceptions.h}
enum class Input_problem
{
  EMPTY_MESH,                 ///< the mesh has no face
  INVALID_HALFEDGE_GRAPH,     ///< `CGAL::is_valid_polygon_mesh()` fails
  NOT_TRIANGLE_MESH,          ///< a face is not a triangle (element: the face)
  NON_MANIFOLD_VERTEX,        ///< a vertex whose umbrella is not a single disk or half-disk (element: the vertex)
  NON_FINITE_COORDINATE,      ///< a point coordinate is NaN or infinite (element: the vertex)
  ZERO_AREA_FACE,             ///< the three points of a face are collinear, exactly (element: the face)
  NOT_A_DELAUNAY_MESH,        ///< a function that needs a Delaunay mesh got another one (element: the edge)
  MULTIPLE_EDGE,              ///< two edges join the same two vertices (element: one of the vertices)
  DUPLICATE_FACE              ///< two faces have the same three vertices, e.g. a doubled triangle (element: a face)
};

/// \ingroup PkgDelaunayMeshRef
/// Returns a short English name of `p` (for instance `"non-manifold vertex"`).
///
/// \sa `Invalid_input`
/// \cgalInclude{CGAL/Delaunay_mesh/exceptions.h}
inline const char* to_string(Input_problem p)
{
  switch(p) {
    case Input_problem::EMPTY_MESH: return "empty mesh";
    case Input_problem::INVALID_HALFEDGE_GRAPH: return "invalid halfedge structure";
    case Input_problem::NOT_TRIANGLE_MESH: return "face that is not a triangle";
    case Input_problem::NON_MANIFOLD_VERTEX: return "non-manifold vertex";
    case Input_problem::NON_FINITE_COORDINATE: return "non-finite coordinate";
    case Input_problem::ZERO_AREA_FACE: return "zero-area face";
    case Input_problem::NOT_A_DELAUNAY_MESH: return "not a Delaunay mesh";
    case Input_problem::MULTIPLE_EDGE: return "multiple edge";
    case Input_problem::DUPLICATE_FACE: return "duplicate face";
  }
  return "unknown problem";
}

/// \ingroup PkgDelaunayMeshRef
/// Thrown, before the mesh is modified, when an input mesh cannot be processed.
/// `element_index()` is the position of the offending vertex, face or edge in the order of
/// `vertices(tm)`, `faces(tm)` or `edges(tm)` (for `Surface_mesh`, the element's index),
/// or `no_element` when the problem concerns the whole mesh. `what()` says the same in English,
/// e.g. `Delaunay_mesh: invalid input: zero-area face (face #12): its three points are collinear`.
///
/// Thrown by `validate_input_mesh()`, `refine_to_delaunay_mesh()` and `simplify_delaunay_mesh()`.
///
/// \cgalExample{examples/check_delaunay.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/exceptions.h}
class Invalid_input : public std::invalid_argument
{
public:
  /// The `element_index()` of a problem of the whole mesh (`EMPTY_MESH`, `INVALID_HALFEDGE_GRAPH`).
  static constexpr std::size_t no_element = (std::numeric_limits<std::size_t>::max)();

  /// The problem `problem` of the element at position `element_index` (or `no_element`); `detail`
  /// is appended to the message.
  Invalid_input(Input_problem problem, std::size_t element_index, const std::string& detail = std::string())
    : std::invalid_argument(make_message(problem, element_index, detail)),
      problem_(problem), element_index_(element_index)
  {}

  /// what is wrong
  Input_problem problem() const { return problem_; }
  /// the position of the offending element (see above), or `no_element`
  std::size_t element_index() const { return element_index_; }

private:
  static std::string make_message(Input_problem problem, std::size_t index, const std::string& detail)
  {
    std::string msg = "Delaunay_mesh: invalid input: ";
    msg += to_string(problem);
    if(index != no_element) {
      const char* what = "element";
      switch(problem) {
        case Input_problem::NOT_TRIANGLE_MESH:
        case Input_problem::DUPLICATE_FACE:
        case Input_problem::ZERO_AREA_FACE: what = "face"; break;
        case Input_problem::MULTIPLE_EDGE:
        case Input_problem::NON_MANIFOLD_VERTEX:
        case Input_problem::NON_FINITE_COORDINATE: what = "vertex"; break;
        case Input_problem::NOT_A_DELAUNAY_MESH: what = "edge"; break;
        default: break;
      }
      msg += std::string(" (") + what + " #" + std::to_string(index) + ")";
    }
    if(!detail.empty())
      msg += ": " + detail;
    return msg;
  }

  Input_problem problem_;
  std::size_t element_index_;
};

/// \ingroup PkgDelaunayMeshRef
/// Thrown by `refine_to_delaunay_mesh()` when the cap set with
/// `parameters::maximum_number_of_splits()` is reached. The mesh is then a valid mesh with the
/// input's vertices and surface, but not yet a Delaunay mesh.
///
/// \cgalExample{examples/refine_with_named_parameters.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/exceptions.h}
class Split_limit_exceeded : public std::runtime_error
{
public:
  /// The cap `limit` was reached.
  explicit Split_limit_exceeded(std::size_t limit)
    : std::runtime_error("Delaunay_mesh: the cap of " + std::to_string(limit) +
                         " splits was reached before every edge was locally Delaunay"),
      limit_(limit)
  {}
  /// the cap that was reached
  std::size_t limit() const { return limit_; }

private:
  std::size_t limit_;
};

/// \ingroup PkgDelaunayMeshRef
/// Thrown by `refine_to_delaunay_mesh()` when the precision of the representation stops it: a
/// split point rounded to doubles (a kernel that constructs in double, or
/// `parameters::round_split_points()`) would make a zero-area triangle, an NLD edge inside a planar
/// region can be neither flipped (rounded points make its quadrilateral non-convex) nor split, the
/// flips inside a planar region do not end, no double parameter is left strictly inside a
/// sub-edge that has to be split, or a split next to a sharp boundary corner leaves an edge there
/// NLD while the corner needs its neighbours at distances equal within less than the rounding of
/// a split point (\ref Delaunay_mesh_termination "Termination": a cap or needle triangle in general
/// position; exact split points end there). `what()` says which, where (a point near the place), and the
/// sizes involved (lengths, and how many ulps of the coordinates they are). The mesh is given back
/// as it came in.
///
/// \cgalExample{examples/refine_with_named_parameters.cpp}
/// \cgalInclude{CGAL/Delaunay_mesh/exceptions.h}
class Precision_limit_reached : public std::runtime_error
{
public:
  /// `message` says what limits the refinement.
  explicit Precision_limit_reached(const std::string& message) : std::runtime_error(message) {}
};

/// \ingroup PkgDelaunayMeshRef
/// Thrown by `refine_to_delaunay_mesh()` when its safety net stops it: the work of the refinement
/// (edges examined, a bounded number of exact predicates each) exceeded
/// \f$ 2^{22} + 2^{11} E \f$, E the number of input edges, while no cap was set with
/// `parameters::maximum_number_of_splits()` (a cap given there replaces this bound). It happens
/// when the splits cascade without end, e.g. around the apex of a cap triangle whose split points
/// a double cannot express. `what()` gives the splits made, the largest valence reached and the
/// shortest edge (in ulps of its coordinates), and, when the input has nearly (not exactly)
/// coplanar neighbouring faces, how many (see `parameters::cosine_of_maximum_angle()`). The mesh
/// is given back as it came in.
///
/// \sa \ref Delaunay_mesh_termination "Termination"
/// \cgalInclude{CGAL/Delaunay_mesh/exceptions.h}
class Work_limit_reached : public std::runtime_error
{
public:
  /// `message` says what was done and what limits the refinement; `work` is the bound reached.
  Work_limit_reached(const std::string& message, std::size_t work) : std::runtime_error(message), work_(work) {}
  /// the bound that was reached (edges examined)
  std::size_t work() const { return work_; }

private:
  std::size_t work_;
};

} // namespace Delaunay_mesh
} // namespace CGAL

#endif // CGAL_DELAUNAY_MESH_EXCEPTIONS_H
