/*!
\ingroup PkgDelaunayMeshConcepts
\cgalConcept

The callbacks of `CGAL::Delaunay_mesh::simplify_delaunay_mesh()`. The visitor is copied: keep any
state behind a pointer or a reference.

\cgalHasModel `CGAL::Delaunay_mesh::Default_simplification_visitor`
\cgalHasModel `CGAL::Delaunay_mesh::Simplification_recorder`
*/
class DelaunaySimplificationVisitor
{
public:
  /// called after each removal
  void on_removal(const CGAL::Delaunay_mesh::Removal& removal);
  /// called when the mesh reaches one of the vertex counts of `CGAL::Delaunay_mesh::parameters::levels()`
  template <class TriangleMesh>
  void on_level(std::size_t vertices, const TriangleMesh& tm);
};
