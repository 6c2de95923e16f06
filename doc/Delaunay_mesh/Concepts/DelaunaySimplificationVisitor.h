/*!
\ingroup PkgDelaunayMeshConcepts
\cgalConcept

The callbacks of `CGAL::Delaunay_mesh::simplify_delaunay_mesh()` (named parameter `visitor`).

The visitor is copied: keep any state behind a pointer or a reference. A callback may read (or copy) the
mesh but must not modify it. Derive from `CGAL::Delaunay_mesh::Default_simplification_visitor` to
implement only some of the callbacks, or from `CGAL::Delaunay_mesh::Simplification_recorder` to
record the removals too.

\cgalHasModel `CGAL::Delaunay_mesh::Default_simplification_visitor`
\cgalHasModel `CGAL::Delaunay_mesh::Simplification_recorder`

\cgalExample{examples/simplify_progressive.cpp}
*/
class DelaunaySimplificationVisitor
{
public:
  /// called after each removal, once the mesh is a Delaunay mesh again (after the flips of a type-II removal)
  void on_removal(const CGAL::Delaunay_mesh::Removal& removal);
  /// called when the mesh reaches one of the vertex counts of
  /// `CGAL::Delaunay_mesh::parameters::levels()` (also before the first removal, if a level equals
  /// the input's vertex count); `tm` is then a Delaunay mesh with `vertices` live vertices (a
  /// `Surface_mesh` may still hold removed elements: copy it, or collect the garbage of a copy)
  template <class TriangleMesh>
  void on_level(std::size_t vertices, const TriangleMesh& tm);
};
