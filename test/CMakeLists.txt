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

# delaunay_mesh_add_test(name [LABEL label]): LABEL sanitize marks the subset run in a
# -DDELAUNAY_MESH_SANITIZE=ON build (ASan + UBSan; `ctest -L sanitize`).
function(delaunay_mesh_add_test name)
  cmake_parse_arguments(ARG "" "LABEL" "" ${ARGN})
  set(label_properties)
  if(ARG_LABEL)
    set(label_properties LABELS ${ARG_LABEL})
  endif()
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Delaunay_mesh delaunay_mesh_catch_main)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${name} PRIVATE DELAUNAY_MESH_TEST_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}")
  if(DELAUNAY_MESH_CATCH_CMAKE)
    catch_discover_tests(${name} TEST_PREFIX "${name}: " PROPERTIES TIMEOUT 900 ${label_properties})
  else()
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 ${label_properties})
  endif()
endfunction()

delaunay_mesh_add_test(test_predicates)
delaunay_mesh_add_test(test_queries_sm_epick)
delaunay_mesh_add_test(test_validation_sm_epick LABEL sanitize)
delaunay_mesh_add_test(test_refine_sm_epick)
delaunay_mesh_add_test(test_refine_sm_epeck)
delaunay_mesh_add_test(test_refine_poly_epick)
delaunay_mesh_add_test(test_refine_poly_epeck)
delaunay_mesh_add_test(test_voronoi_sm_epick)
delaunay_mesh_add_test(test_voronoi_poly_epeck)
delaunay_mesh_add_test(test_refine_sm_sc_double)
delaunay_mesh_add_test(test_rounding_sm_epeck)
delaunay_mesh_add_test(test_rounding_poly_epick)
delaunay_mesh_add_test(test_messages_sm_epick)
delaunay_mesh_add_test(test_messages_poly_epeck)
# issue 10: near-degenerate and near-planar inputs, cosine_of_maximum_angle
delaunay_mesh_add_test(test_near_planar_sm_epick)
delaunay_mesh_add_test(test_near_planar_sm_epeck)
delaunay_mesh_add_test(test_near_planar_poly_epick)
delaunay_mesh_add_test(test_near_planar_poly_epeck)
delaunay_mesh_add_test(test_simplify_sm_epick)
delaunay_mesh_add_test(test_simplify_sm_epeck)
delaunay_mesh_add_test(test_simplify_poly_epick)
delaunay_mesh_add_test(test_simplify_poly_epeck)
# simplify_to_delaunay_mesh() runs CGAL's Garland-Heckbert edge collapse, which needs Eigen
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
foreach(name IN ITEMS test_simplify_sm_epick test_simplify_sm_epeck test_simplify_poly_epick test_simplify_poly_epeck)
  target_link_libraries(${name} PRIVATE CGAL::Eigen3_support)
endforeach()
delaunay_mesh_add_test(test_simplify_folds_sm_epick)
delaunay_mesh_add_test(test_simplify_folds_poly_epeck)
delaunay_mesh_add_test(test_progressive_sm_epick)

# Hardening: adversarial geometry on both kernels, the fuzz regressions (fuzz/), and the
# compile-time rejection of kernels whose predicates round.
delaunay_mesh_add_test(test_adversarial_sm_epick LABEL sanitize)
delaunay_mesh_add_test(test_adversarial_sm_epeck)
delaunay_mesh_add_test(test_fuzz_regressions LABEL sanitize)
target_include_directories(test_fuzz_regressions PRIVATE ${PROJECT_SOURCE_DIR}/tools ${PROJECT_SOURCE_DIR}/fuzz)
target_compile_definitions(test_fuzz_regressions PRIVATE DELAUNAY_MESH_FUZZ_DIR="${PROJECT_SOURCE_DIR}/fuzz")
# Not a test: the independent exact check of meshes a benchmark or the tool wrote (see its header).
add_executable(verify_outputs EXCLUDE_FROM_ALL verify_outputs.cpp) # cmake --build build --target verify_outputs
target_link_libraries(verify_outputs PRIVATE CGAL::Delaunay_mesh delaunay_mesh_catch_main)
target_include_directories(verify_outputs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(verify_outputs PRIVATE DELAUNAY_MESH_TEST_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}")

# The command-line tool's PLY reader (tools/ply_reader.h), which replaces CGAL 5.5.1's.
delaunay_mesh_add_test(test_ply_reader LABEL sanitize)
target_include_directories(test_ply_reader PRIVATE ${PROJECT_SOURCE_DIR}/tools)

# Delaunay_mesh_traits_3<Simple_cartesian<long double>> must not compile (static_assert of
# internal/kernel_requirements.h), nor geom_traits(42); Simple_cartesian<Exact_rational> must.
# Syntax check only.
set(delaunay_mesh_syntax_check ${CMAKE_CXX_COMPILER} -std=c++17 -fsyntax-only -I${PROJECT_SOURCE_DIR}/include)
foreach(dir ${CGAL_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS}) # none on Debian: CGAL and Boost are in /usr/include
  if(NOT dir STREQUAL "/usr/include")
    list(APPEND delaunay_mesh_syntax_check -isystem ${dir})
  endif()
endforeach()
add_test(NAME compile_fail_simple_cartesian_long_double
         COMMAND ${delaunay_mesh_syntax_check} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/simple_cartesian_long_double.cpp)
set_tests_properties(compile_fail_simple_cartesian_long_double PROPERTIES
  PASS_REGULAR_EXPRESSION "neither filtered predicates nor an exact number type" LABELS compile TIMEOUT 300)
add_test(NAME compile_fail_geom_traits_not_a_kernel
         COMMAND ${delaunay_mesh_syntax_check} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/geom_traits_not_a_kernel.cpp)
set_tests_properties(compile_fail_geom_traits_not_a_kernel PROPERTIES
  PASS_REGULAR_EXPRESSION "must be a model of DelaunayMeshTraits_3" LABELS compile TIMEOUT 300)
add_test(NAME compile_simple_cartesian_exact_rational
         COMMAND ${delaunay_mesh_syntax_check} ${CMAKE_CURRENT_SOURCE_DIR}/compile_fail/simple_cartesian_exact_rational.cpp)
set_tests_properties(compile_simple_cartesian_exact_rational PROPERTIES LABELS compile TIMEOUT 300)

# A downstream CMake project against the *installed* package (find_package(Delaunay_mesh)): the
# interface a CGAL user writes (chains of named parameters, geom_traits(kernel), levels({...}),
# Simple_cartesian<double> meshes) and every code snippet of the README and the manual.
add_test(NAME downstream_project
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
                 -DMESH=${DELAUNAY_MESH_DATA_DIR}/elephant.off
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/downstream/run_downstream.cmake)
set_tests_properties(downstream_project PROPERTIES TIMEOUT 900 LABELS downstream)
