# The examples of the package. Each reads a mesh path from its first argument (default: a mesh of
# the libcgal-demo data extracted into ${DELAUNAY_MESH_DATA_DIR}) and is also a CTest test.

set(DELAUNAY_MESH_EXAMPLES
    refine_surface_mesh
    refine_polyhedron_epeck
    refine_with_named_parameters
    check_delaunay
    simplify_progressive
    simplify_with_constraints
    correspondence_map
    voronoi_construction)

foreach(name IN LISTS DELAUNAY_MESH_EXAMPLES)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Delaunay_mesh)
  target_compile_definitions(${name} PRIVATE DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}")
  if(BUILD_TESTING)
    add_test(NAME example_${name} COMMAND ${name})
  endif()
endforeach()

if(BUILD_TESTING)
  # A mesh with boundary, and an example writing its result.
  add_test(NAME example_refine_surface_mesh_with_holes
           COMMAND refine_surface_mesh ${DELAUNAY_MESH_DATA_DIR}/elephant-with-holes.off
                   ${CMAKE_CURRENT_BINARY_DIR}/elephant-with-holes_dm.off)
  add_test(NAME example_check_delaunay_with_holes
           COMMAND check_delaunay ${DELAUNAY_MESH_DATA_DIR}/elephant-with-holes.off)
  # Attributes carried to a refined mesh with boundary, written as a coloured PLY.
  add_test(NAME example_correspondence_map_with_holes
           COMMAND correspondence_map ${DELAUNAY_MESH_DATA_DIR}/elephant-with-holes.off
                   ${CMAKE_CURRENT_BINARY_DIR}/elephant-with-holes_colored_dm.ply)
  # The pictures of the geodesic Voronoi cells before and after Algorithm 1 (Figure 6).
  add_test(NAME example_voronoi_construction_ply
           COMMAND voronoi_construction ${DELAUNAY_MESH_DATA_DIR}/patch-23.off
                   --ply ${CMAKE_CURRENT_BINARY_DIR}/patch-23_voronoi)
endif()

# The numerical payoff of a Delaunay mesh: the heat method's geodesic distances and harmonic maps
# (CGAL's Heat_method_3 and Surface_mesh_parameterization solve sparse systems with Eigen); and
# simplify_to_delaunay_mesh(), whose Garland-Heckbert collapse needs Eigen too.
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
if(TARGET CGAL::Eigen3_support)
  foreach(name IN ITEMS heat_geodesics harmonic_map simplify_to_delaunay_mesh)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support)
    target_compile_definitions(${name} PRIVATE DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}")
    if(BUILD_TESTING)
      add_test(NAME example_${name} COMMAND ${name})
    endif()
  endforeach()
else()
  message(STATUS "examples heat_geodesics, harmonic_map and simplify_to_delaunay_mesh skipped: they need Eigen 3.3")
endif()
