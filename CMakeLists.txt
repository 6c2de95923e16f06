cmake_minimum_required(VERSION 3.16)
project(Delaunay_mesh VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: an empty build type means no optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(DELAUNAY_MESH_BUILD_EXAMPLES "Build the examples" ON)
option(DELAUNAY_MESH_BUILD_TOOLS "Build (and install) the command-line tool delaunay_mesh" ON)
option(DELAUNAY_MESH_BUILD_TESTS "Build the tests" ON)
option(DELAUNAY_MESH_BUILD_BENCHMARKS "Build the benchmarks" ON)
# AddressSanitizer + UndefinedBehaviorSanitizer on everything built here (GCC or clang); the tests
# labelled `sanitize` are the subset meant to run in such a build (see test/CMakeLists.txt).
option(DELAUNAY_MESH_SANITIZE "Build with -fsanitize=address,undefined" OFF)
if(DELAUNAY_MESH_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# CTest before CGAL: CGAL's config sets BUILD_TESTING OFF.
if(DELAUNAY_MESH_BUILD_TESTS)
  include(CTest)
endif()

find_package(CGAL REQUIRED)
find_package(Boost REQUIRED)

# --- the header-only package --------------------------------------------------
add_library(Delaunay_mesh INTERFACE)
add_library(CGAL::Delaunay_mesh ALIAS Delaunay_mesh)
target_include_directories(Delaunay_mesh INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_compile_features(Delaunay_mesh INTERFACE cxx_std_17)
target_link_libraries(Delaunay_mesh INTERFACE CGAL::CGAL)

# --- test meshes from Debian's libcgal-demo, extracted at build time ------------
set(DELAUNAY_MESH_DATA_ARCHIVE "/usr/share/doc/libcgal-demo/data.tar.gz"
    CACHE FILEPATH "libcgal-demo data archive")
set(DELAUNAY_MESH_DATA_DIR "${CMAKE_BINARY_DIR}/data/meshes")
if(EXISTS "${DELAUNAY_MESH_DATA_ARCHIVE}" AND NOT EXISTS "${DELAUNAY_MESH_DATA_DIR}/elephant.off")
  message(STATUS "Extracting test meshes from ${DELAUNAY_MESH_DATA_ARCHIVE}")
  execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${DELAUNAY_MESH_DATA_ARCHIVE}" data/meshes
                  WORKING_DIRECTORY "${CMAKE_BINARY_DIR}")
endif()

if(DELAUNAY_MESH_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(DELAUNAY_MESH_BUILD_TOOLS)
  add_subdirectory(tools)
endif()
if(DELAUNAY_MESH_BUILD_TESTS AND BUILD_TESTING)
  add_subdirectory(test)
endif()
if(DELAUNAY_MESH_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
add_subdirectory(fuzz) # DELAUNAY_MESH_BUILD_FUZZ, off by default (clang only)

# --- documentation (Doxygen): `cmake --build build --target doc`, not part of `all` -------------
find_package(Doxygen QUIET)
option(DELAUNAY_MESH_BUILD_DOC "Add the `doc` target (the Doxygen manual, into build/doc/html)" ${DOXYGEN_FOUND})
if(DELAUNAY_MESH_BUILD_DOC)
  add_subdirectory(doc)
endif()

# --- installation: headers + an exported CMake package ------------------------
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS Delaunay_mesh EXPORT Delaunay_meshTargets)
install(EXPORT Delaunay_meshTargets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Delaunay_mesh)
configure_package_config_file(cmake/Delaunay_meshConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/Delaunay_meshConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Delaunay_mesh)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/Delaunay_meshConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
# The HTML manual, if it was built (`cmake --build build --target doc`): component doc.
install(DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/doc/html/ DESTINATION ${CMAKE_INSTALL_DOCDIR}/html
        COMPONENT doc OPTIONAL)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/Delaunay_meshConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/Delaunay_meshConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/Delaunay_mesh)
