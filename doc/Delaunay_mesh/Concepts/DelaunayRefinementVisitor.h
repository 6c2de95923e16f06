/*!
\ingroup PkgDelaunayMeshConcepts
\cgalConcept

The callbacks of `CGAL::Delaunay_mesh::refine_to_delaunay_mesh()` (named parameter `visitor`).

The visitor is copied: keep any state behind a pointer or a reference. A callback may read the mesh but
must not modify it. Derive from `CGAL::Delaunay_mesh::Default_refinement_visitor` to implement only
some of the callbacks.

In the functions below, `vertex_descriptor` and `halfedge_descriptor` are those of
`boost::graph_traits<TriangleMesh>`, `TriangleMesh` the mesh type of the call.

\cgalHasModel `CGAL::Delaunay_mesh::Default_refinement_visitor`

\cgalExample{examples/refine_with_named_parameters.cpp}
*/
class DelaunayRefinementVisitor
{
public:
  /// called after an edge flip (inside a planar region); `h` is a halfedge of the new edge (also
  /// for the flips that complete a removal, after its `on_removal()`)
  void on_flip(halfedge_descriptor h);
  /// called after the vertex `v` was inserted on the input edge of `origin` (its point is already set)
  void on_split(vertex_descriptor v, const CGAL::Delaunay_mesh::Split_vertex_origin<vertex_descriptor>& origin);
  /// called every 256 splits and once at the end (with `pending` = 0), with the number of splits so
  /// far and the number of edges in the work list
  void on_progress(std::size_t splits, std::size_t pending);
  /// \em Optional. Called when the refinement has undone everything the other callbacks reported (the
  /// mesh and the `vertex_origin_map` are the input's again) and starts another run; the callbacks
  /// that follow describe that run. With `Split_rule::ADAPTIVE` a visitor that has it gets the last
  /// resort (a cascading run undone and other rules tried, the smallest result kept); without it,
  /// the visitor sees exactly one run of the local rule (no last resort). With
  /// `cosine_of_maximum_angle()` it is also called when a near-planar region is given back and the
  /// run restarts; a visitor without it then sees the undone operations as well, without notice.
  /// `Default_refinement_visitor` does not have it, so that visitors derived from it keep seeing one
  /// run unless they declare it.
  void on_restart();
  /// \em Optional. Called, after the last run, before the split vertex `v` (reported by `on_split()`)
  /// is removed again because the mesh stays Delaunay without it
  /// (`CGAL::Delaunay_mesh::parameters::remove_redundant_splits()`): `v` is then no longer a vertex
  /// of the mesh, and the two sub-edges of its input edge at `v` have become one edge. A visitor that
  /// does not have it (other than `Default_refinement_visitor`, which nobody can watch) turns that
  /// removal off, so that every vertex it was told of stays in the mesh. With a `Surface_mesh`, the
  /// removed vertices then stay as removed elements until `collect_garbage()` (so that the
  /// descriptors the visitor was given stay valid); with the default visitor they are collected.
  void on_removal(vertex_descriptor v);
};
