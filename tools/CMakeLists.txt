# The command-line tool `delaunay_mesh` and its tests.

include(GNUInstallDirs)

# The tool's own dependencies (the library needs neither): Boost.Program_options parses the
# command line, nlohmann/json writes the --stats reports (Debian: libboost-program-options-dev,
# nlohmann-json3-dev).
find_package(Boost REQUIRED COMPONENTS program_options)
find_package(nlohmann_json 3.2 REQUIRED)

# simplify --route collapse-refine runs CGAL's Garland-Heckbert edge collapse, which needs Eigen
# (Debian: libeigen3-dev).
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)

add_executable(delaunay_mesh delaunay_mesh.cpp)
target_link_libraries(delaunay_mesh PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support Boost::program_options
                                            nlohmann_json::nlohmann_json)
install(TARGETS delaunay_mesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

if(BUILD_TESTING)
  # A CGAL-free helper: are the input's vertices bit-identical at the start of the output?
  add_executable(dm_same_vertices same_vertices.cpp)
  add_test(NAME cli
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli.sh
                   $<TARGET_FILE:delaunay_mesh> $<TARGET_FILE:dm_same_vertices>
                   ${DELAUNAY_MESH_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_test)
  # Exact distances of the written vertices to the input edges (issue 15, item 1).
  add_executable(dm_surface_distance surface_distance.cpp)
  target_link_libraries(dm_surface_distance PRIVATE CGAL::CGAL)
  add_test(NAME cli_rounding
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/test_cli_rounding.sh
                   $<TARGET_FILE:delaunay_mesh> $<TARGET_FILE:dm_surface_distance>
                   ${DELAUNAY_MESH_DATA_DIR} ${CMAKE_CURRENT_BINARY_DIR}/cli_rounding_test)
endif()
