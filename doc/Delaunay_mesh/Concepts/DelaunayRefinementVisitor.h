/*!
\ingroup PkgDelaunayMeshConcepts
\cgalConcept

The callbacks of `CGAL::Delaunay_mesh::refine_to_delaunay_mesh()`. The visitor is copied: keep any
state behind a pointer or a reference.

\cgalHasModel `CGAL::Delaunay_mesh::Default_refinement_visitor`
*/
class DelaunayRefinementVisitor
{
public:
  /// called after an edge flip; `h` is a halfedge of the new edge
  void on_flip(halfedge_descriptor h);
  /// called after the vertex `v` was inserted on the input edge of `origin`
  void on_split(vertex_descriptor v, const CGAL::Delaunay_mesh::Split_vertex_origin<vertex_descriptor>& origin);
  /// called from time to time with the number of splits so far and the size of the work list
  void on_progress(std::size_t splits, std::size_t pending);
};
