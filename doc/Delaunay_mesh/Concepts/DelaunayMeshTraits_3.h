/*!
\ingroup PkgDelaunayMeshConcepts
\cgalConcept

The geometric traits of the %Delaunay_mesh package: the predicates that decide whether an edge is
locally Delaunay, whether two triangles are coplanar and a flip valid, whether a collapse keeps a
triangle's orientation or folds the surface, and the construction of a split point.

All predicates must be exact on the coordinates they are given: the package's guarantee ("the
output passes an exact Delaunay check") rests on them. None of them needs a square root, so a
filtered kernel evaluates them exactly at the cost of a few floating-point operations in almost all
cases. `refine_to_delaunay_mesh()` uses every member; `simplify_delaunay_mesh()`, the queries of
`is_delaunay_mesh.h` and `validate_input_mesh()` use the predicates only (no construction).

\cgalHasModel `CGAL::Delaunay_mesh::Delaunay_mesh_traits_3<K>`

\sa \ref Delaunay_mesh_kernels "Choosing a kernel" in the user manual
*/
class DelaunayMeshTraits_3
{
public:
  /// \name Types
  /// @{

  /// The number type.
  typedef unspecified_type FT;
  /// The point type; the value type of the vertex point map.
  typedef unspecified_type Point_3;

  /// @}

  /// \name Predicates and constructions
  /// @{

  /// A functor `CGAL::Sign operator()(const Point_3& p, const Point_3& q, const Point_3& r)`
  /// returning the sign of the cotangent of the angle at `r` in the triangle (p, q, r): `POSITIVE`
  /// iff the angle is acute, `ZERO` iff it is right. A boundary edge pq with apex r is locally
  /// Delaunay iff it is not `NEGATIVE`.
  typedef unspecified_type Cotangent_sign_3;
  /// A functor `CGAL::Sign operator()(p, q, r, s)` (four `Point_3`) returning the sign of
  /// cot(alpha) + cot(beta), alpha the angle at `r` in (p, q, r) and beta the angle at `s` in
  /// (q, p, s): `NEGATIVE` iff alpha + beta > pi, that is iff the interior edge pq is not
  /// locally Delaunay. A degenerate triangle must give the sign its angle (0 or pi) implies.
  typedef unspecified_type Cotangent_sum_sign_3;
  /// A functor `CGAL::Sign operator()(a, b, c, q0, q1, q2)` (six `Point_3`) returning the sign of
  /// det(b - a, c - a, (q1 - q0) x (q2 - q0)): the orientation of the triangle (a, b, c) seen along
  /// the normal of the reference triangle (q0, q1, q2). Used to decide whether a flip inside a
  /// planar region is valid (the quadrilateral is strictly convex).
  typedef unspecified_type Orientation_along_normal_3;
  /// A functor `CGAL::Sign operator()(v, w, x, y)` (four `Point_3`) returning the sign of
  /// ((x - v) x (y - v)) . ((x - w) x (y - w)): `POSITIVE` iff moving the corner v of the triangle
  /// (v, x, y) to w keeps the triangle oriented the same way. Used by the simplification to reject
  /// collapses that fold or flatten a triangle.
  typedef unspecified_type Normal_agreement_3;
  /// A functor `bool operator()(p, q, r, s)` (four `Point_3`) returning whether the triangles
  /// (p, q, r) and (q, p, s) are *folded* at their common edge pq: their dihedral angle there is
  /// below 30 degrees (the normals of the two triangles are more than 150 degrees apart), that is,
  /// with n_r = (q - p) x (r - p) and n_s = (q - p) x (s - p), n_r . n_s > (sqrt(3) / 2) |n_r| |n_s|
  /// (decided without a square root: n_r . n_s > 0 and 4 (n_r . n_s)^2 > 3 |n_r|^2 |n_s|^2). Used by
  /// the simplification to create no fold-over.
  typedef unspecified_type Is_folded_3;
  /// A functor `bool operator()(a, b, c, d, e, f)` (six `Point_3`), constructed for a cosine
  /// `cosine` in (0, 1] by `normals_within_angle_3_object(cosine)`, returning whether the normals
  /// n1 = (b - a) x (c - a) and n2 = (e - d) x (f - d) of two triangles make an angle of at most
  /// acos(`cosine`): n1 . n2 >= 0 and (n1 . n2)^2 >= cosine^2 |n1|^2 |n2|^2, decided exactly (a
  /// zero normal never qualifies). Used by the refinement to build the near-planar regions of
  /// `CGAL::Delaunay_mesh::parameters::cosine_of_maximum_angle()`.
  typedef unspecified_type Normals_within_angle_3;
  /// A model of `Kernel::Coplanar_3`: whether four points are coplanar (the planar regions of the
  /// input, flippable edges).
  typedef unspecified_type Coplanar_3;
  /// A model of `Kernel::Coplanar_orientation_3`.
  typedef unspecified_type Coplanar_orientation_3;
  /// A model of `Kernel::Collinear_3`: whether three points are collinear (zero-area faces, and
  /// split points that would create one).
  typedef unspecified_type Collinear_3;
  /// A functor `Point_3 operator()(const Point_3& a, const Point_3& b, double t)` returning
  /// a + t (b - a), computed from `a`, `b` and `t` only (so that a split point is always
  /// constructed from its input edge's end points, and can be recomputed bit for bit from
  /// `CGAL::Delaunay_mesh::Split_vertex_origin`).
  typedef unspecified_type Construct_point_on_segment_3;

  /// @}

  /// \name Function objects
  /// @{

  /// returns a `Cotangent_sign_3`
  Cotangent_sign_3 cotangent_sign_3_object() const;
  /// returns a `Cotangent_sum_sign_3`
  Cotangent_sum_sign_3 cotangent_sum_sign_3_object() const;
  /// returns an `Orientation_along_normal_3`
  Orientation_along_normal_3 orientation_along_normal_3_object() const;
  /// returns a `Normal_agreement_3`
  Normal_agreement_3 normal_agreement_3_object() const;
  /// returns an `Is_folded_3`
  Is_folded_3 is_folded_3_object() const;
  /// returns a `Normals_within_angle_3` for the angle whose cosine is `cosine`
  Normals_within_angle_3 normals_within_angle_3_object(double cosine) const;
  /// returns a `Coplanar_3`
  Coplanar_3 coplanar_3_object() const;
  /// returns a `Coplanar_orientation_3`
  Coplanar_orientation_3 coplanar_orientation_3_object() const;
  /// returns a `Collinear_3`
  Collinear_3 collinear_3_object() const;
  /// returns a `Construct_point_on_segment_3`
  Construct_point_on_segment_3 construct_point_on_segment_3_object() const;

  /// @}
};
