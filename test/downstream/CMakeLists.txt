# A downstream project, as a CGAL user writes one: built by the CTest test `downstream_project`
# (test/CMakeLists.txt) against the *installed* package, with the interface program and every code
# snippet of the README, the manual and the headers' documentation (extract_snippets.cmake).
cmake_minimum_required(VERSION 3.16)
project(Delaunay_mesh_downstream LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(CGAL REQUIRED)
find_package(Delaunay_mesh REQUIRED)
# simplify_to_delaunay_mesh() runs CGAL's Garland-Heckbert edge collapse: Eigen, as for CGAL itself
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)

add_executable(interface interface.cpp)
target_link_libraries(interface PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support)

if(NOT DEFINED DELAUNAY_MESH_SOURCE_DIR)
  message(FATAL_ERROR "DELAUNAY_MESH_SOURCE_DIR: the package's source tree, whose README and manual hold the snippets")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${DELAUNAY_MESH_SOURCE_DIR}
                        -DOUTPUT_DIR=${CMAKE_BINARY_DIR}/snippets
                        -P ${CMAKE_CURRENT_SOURCE_DIR}/extract_snippets.cmake
                RESULT_VARIABLE _extracted)
if(NOT _extracted EQUAL 0)
  message(FATAL_ERROR "extract_snippets.cmake failed")
endif()
include(${CMAKE_BINARY_DIR}/snippets/snippets.cmake)
add_executable(snippet_fragments ${CMAKE_BINARY_DIR}/snippets/fragments.cpp)
target_link_libraries(snippet_fragments PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support)
foreach(_program IN LISTS SNIPPET_PROGRAMS)
  add_executable(snippet_${_program} ${CMAKE_BINARY_DIR}/snippets/${_program}.cpp)
  target_link_libraries(snippet_${_program} PRIVATE CGAL::Delaunay_mesh CGAL::Eigen3_support)
endforeach()
