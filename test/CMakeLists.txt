# Tests of the Delaunay_mesh package (Catch2 v2 under CTest).
#
# One kernel x mesh-type combination per translation unit (a CGAL TU costs 10-20 s and ~1.3 GB);
# the shared code is in test_utils.h (independent exact checker, meshes, invariants) and
# refine_checks.h (post-conditions of refine_to_delaunay_mesh()). The Catch2 main is compiled once.

find_package(Catch2 2 REQUIRED)

if(NOT DEFINED DELAUNAY_MESH_DATA_DIR)
  set(DELAUNAY_MESH_DATA_DIR "${CMAKE_BINARY_DIR}/data/meshes")
endif()
if(NOT EXISTS "${DELAUNAY_MESH_DATA_DIR}/elephant.off")
  message(WARNING "Test meshes not found in ${DELAUNAY_MESH_DATA_DIR}: the tests on real meshes will fail")
endif()

add_library(delaunay_mesh_catch_main STATIC catch_main.cpp)
target_link_libraries(delaunay_mesh_catch_main PUBLIC Catch2::Catch2)
target_compile_features(delaunay_mesh_catch_main PUBLIC cxx_std_17)

# Register each test case separately when Catch's CMake helper is available (better balance
# under ctest -j), otherwise one CTest test per executable.
include(Catch OPTIONAL RESULT_VARIABLE DELAUNAY_MESH_CATCH_CMAKE)

function(delaunay_mesh_add_test name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Delaunay_mesh delaunay_mesh_catch_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DELAUNAY_MESH_TEST_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}")
  if(DELAUNAY_MESH_CATCH_CMAKE)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 900)
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900)
  endif()
endfunction()

delaunay_mesh_add_test(test_predicates)
delaunay_mesh_add_test(test_queries_sm_epick)
delaunay_mesh_add_test(test_validation_sm_epick)
delaunay_mesh_add_test(test_refine_sm_epick)
delaunay_mesh_add_test(test_refine_sm_epeck)
delaunay_mesh_add_test(test_refine_poly_epick)
delaunay_mesh_add_test(test_refine_poly_epeck)
delaunay_mesh_add_test(test_simplify_sm_epick)
delaunay_mesh_add_test(test_simplify_sm_epeck)
delaunay_mesh_add_test(test_simplify_poly_epick)
delaunay_mesh_add_test(test_simplify_poly_epeck)
delaunay_mesh_add_test(test_progressive_sm_epick)
