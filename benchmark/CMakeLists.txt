# Benchmarks of the package. They are not tests: nothing here is registered with add_test.
#
#   cmake --build <build> --target refine_benchmark
#   <build>/bin/refine_benchmark --out <build>/refine.md   (a section of benchmark/RESULTS.md;
#   benchmark/make_report.sh rebuilds the whole report)
#
# One translation unit (Surface_mesh<Epick>, Surface_mesh<Epeck>, Polyhedron_3<Epick>).

# Every benchmark parses its command line with Boost.Program_options (benchmark_support.h).
find_package(Boost REQUIRED COMPONENTS program_options)
link_libraries(Boost::program_options)

add_executable(refine_benchmark refine_benchmark.cpp)
target_link_libraries(refine_benchmark PRIVATE CGAL::Delaunay_mesh)
target_compile_definitions(refine_benchmark PRIVATE
  DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}"
  DELAUNAY_MESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DELAUNAY_MESH_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

# The package revision named in the report: git at configure time, unless given.
set(DELAUNAY_MESH_BENCHMARK_REVISION "" CACHE STRING
    "Package revision written in the benchmark report (default: from git, at configure time)")
set(_dm_revision "${DELAUNAY_MESH_BENCHMARK_REVISION}")
if(NOT _dm_revision)
  set(_dm_revision "unknown")
  find_package(Git QUIET)
  if(GIT_FOUND)
    execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} log -1 --format=%h
                    OUTPUT_VARIABLE _dm_head OUTPUT_STRIP_TRAILING_WHITESPACE
                    RESULT_VARIABLE _dm_rc ERROR_QUIET)
    if(_dm_rc EQUAL 0 AND _dm_head)
      set(_dm_revision "${_dm_head}")
      execute_process(COMMAND ${GIT_EXECUTABLE} -C ${PROJECT_SOURCE_DIR} status --porcelain -- include
                      OUTPUT_VARIABLE _dm_dirty OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(_dm_dirty)
        string(APPEND _dm_revision " + uncommitted changes in include/")
      endif()
    endif()
  endif()
endif()
target_compile_definitions(refine_benchmark PRIVATE DELAUNAY_MESH_BENCHMARK_REVISION="${_dm_revision}")

# The report's other programs (benchmark/make_report.sh runs them all; none needs Eigen except
# scale_benchmark's optional CGAL Heat_method_3 row):
#   split_ratio_benchmark  split-vertex ratio vs NLD-edge ratio over all demo meshes (Figure 12a)
#   anisotropy_benchmark   the same shape tessellated with growing anisotropy (Figure 18)
#   scale_benchmark        time and peak memory of refine and simplify on 0.1 M to 2 M vertices
foreach(_dm_bench split_ratio_benchmark anisotropy_benchmark scale_benchmark)
  add_executable(${_dm_bench} ${_dm_bench}.cpp)
  target_link_libraries(${_dm_bench} PRIVATE CGAL::Delaunay_mesh)
  target_compile_definitions(${_dm_bench} PRIVATE
    DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}"
    DELAUNAY_MESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    DELAUNAY_MESH_BENCHMARK_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    DELAUNAY_MESH_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
    DELAUNAY_MESH_BENCHMARK_REVISION="${_dm_revision}")
endforeach()
# Issue 10: near-degenerate and near-planar inputs with and without cosine_of_maximum_angle (the
# generated inputs are those of the tests, test/near_planar_inputs.h):
#   <build>/bin/near_planar_benchmark --out <build>/near_planar.md
add_executable(near_planar_benchmark near_planar_benchmark.cpp)
target_include_directories(near_planar_benchmark PRIVATE ${PROJECT_SOURCE_DIR}/test)
target_link_libraries(near_planar_benchmark PRIVATE CGAL::Delaunay_mesh)
target_compile_definitions(near_planar_benchmark PRIVATE
  DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}"
  DELAUNAY_MESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DELAUNAY_MESH_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DELAUNAY_MESH_BENCHMARK_REVISION="${_dm_revision}")

# scale_benchmark's reference row (CGAL Heat_method_3 in Intrinsic_Delaunay mode) needs Eigen;
# without it the program runs without that row.
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
if(TARGET CGAL::Eigen3_support)
  target_link_libraries(scale_benchmark PRIVATE CGAL::Eigen3_support)
  target_compile_definitions(scale_benchmark PRIVATE DELAUNAY_MESH_WITH_EIGEN)
endif()

# simplify_delaunay_mesh() vs CGAL's Garland-Heckbert edge collapse (one translation unit,
# Surface_mesh<Epick>); with --png it draws the error curves with gnuplot.
#
#   cmake --build <build> --target simplify_benchmark
#   <build>/bin/simplify_benchmark --out <build>/simplify.md --png benchmark/fig/simplify_error.png
# CGAL's Garland-Heckbert policies need Eigen; without it the target is skipped.
find_package(Eigen3 3.3 QUIET)
include(CGAL_Eigen3_support)
if(NOT TARGET CGAL::Eigen3_support)
  message(STATUS "simplify_benchmark skipped: it needs Eigen 3.3 (CGAL's Garland-Heckbert policies)")
  return()
endif()
add_executable(simplify_benchmark simplify_benchmark.cpp)
target_link_libraries(simplify_benchmark PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support)
target_compile_definitions(simplify_benchmark PRIVATE
  DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}"
  DELAUNAY_MESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DELAUNAY_MESH_BENCHMARK_BINARY_DIR="${CMAKE_CURRENT_BINARY_DIR}"
  DELAUNAY_MESH_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DELAUNAY_MESH_BENCHMARK_REVISION="${_dm_revision}")

# The numerical payoff (the paper's Table 2 and Figure 19): CGAL's heat method and harmonic maps
# on the input, CGAL's intrinsic Delaunay mode and our Delaunay meshes (one translation unit,
# Surface_mesh<Epick>; Eigen, found above). Writes a markdown fragment:
#
#   cmake --build <build> --target payoff_benchmark
#   <build>/bin/payoff_benchmark --out <build>/payoff.md
add_executable(payoff_benchmark payoff_benchmark.cpp)
target_link_libraries(payoff_benchmark PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support)
target_compile_definitions(payoff_benchmark PRIVATE
  DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}"
  DELAUNAY_MESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DELAUNAY_MESH_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DELAUNAY_MESH_BENCHMARK_REVISION="${_dm_revision}")

# The three constructions of Section 4 side by side (Theorem 2, Algorithm 1, Algorithm 2):
#   <build>/bin/voronoi_benchmark --out <build>/voronoi.md
add_executable(voronoi_benchmark voronoi_benchmark.cpp)
target_link_libraries(voronoi_benchmark PRIVATE CGAL::Delaunay_mesh)
target_compile_definitions(voronoi_benchmark PRIVATE
  DELAUNAY_MESH_DATA_DIR="${DELAUNAY_MESH_DATA_DIR}"
  DELAUNAY_MESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DELAUNAY_MESH_BENCHMARK_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  DELAUNAY_MESH_BENCHMARK_REVISION="${_dm_revision}")

