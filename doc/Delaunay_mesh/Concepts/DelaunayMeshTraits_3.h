/*!
\ingroup PkgDelaunayMeshConcepts
\cgalConcept

The geometric traits of the Delaunay_mesh package. All predicates must be exact on the coordinates
they are given: the package's guarantee ("the output passes an exact Delaunay check") rests on them.
None of them needs a square root.

\cgalHasModel `CGAL::Delaunay_mesh::Delaunay_mesh_traits_3<K>`
*/
class DelaunayMeshTraits_3
{
public:
  /// The number type.
  typedef unspecified_type FT;
  /// The point type; the value type of the vertex point map.
  typedef unspecified_type Point_3;

  /// A functor `CGAL::Sign operator()(const Point_3& p, const Point_3& q, const Point_3& r)`
  /// returning the sign of the cotangent of the angle at `r` in the triangle (p, q, r).
  typedef unspecified_type Cotangent_sign_3;
  /// A functor `CGAL::Sign operator()(p, q, r, s)` returning the sign of cot(alpha) + cot(beta),
  /// alpha the angle at `r` in (p, q, r) and beta the angle at `s` in (q, p, s).
  typedef unspecified_type Cotangent_sum_sign_3;
  /// A functor `CGAL::Sign operator()(a, b, c, q0, q1, q2)` returning the sign of
  /// det(b - a, c - a, (q1 - q0) x (q2 - q0)).
  typedef unspecified_type Orientation_along_normal_3;
  /// A model of `Kernel::Coplanar_3`.
  typedef unspecified_type Coplanar_3;
  /// A model of `Kernel::Coplanar_orientation_3`.
  typedef unspecified_type Coplanar_orientation_3;
  /// A model of `Kernel::Collinear_3`.
  typedef unspecified_type Collinear_3;
  /// A functor `Point_3 operator()(const Point_3& a, const Point_3& b, double t)` returning
  /// a + t (b - a), computed from `a`, `b` and `t` only.
  typedef unspecified_type Construct_point_on_segment_3;

  Cotangent_sign_3 cotangent_sign_3_object() const;
  Cotangent_sum_sign_3 cotangent_sum_sign_3_object() const;
  Orientation_along_normal_3 orientation_along_normal_3_object() const;
  Coplanar_3 coplanar_3_object() const;
  Coplanar_orientation_3 coplanar_orientation_3_object() const;
  Collinear_3 collinear_3_object() const;
  Construct_point_on_segment_3 construct_point_on_segment_3_object() const;
};
