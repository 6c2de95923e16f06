cmake_minimum_required(VERSION 3.16)
project(Delaunay_mesh VERSION 0.1.0 LANGUAGES CXX)

# Release unless told otherwise: an empty build type means no optimisation.
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Built on its own, the package builds everything; added to another project with
# add_subdirectory(), it builds only the header-only target CGAL::Delaunay_mesh unless told
# otherwise, and leaves that project's output directories and C++ standard alone.
if(CMAKE_SOURCE_DIR STREQUAL CMAKE_CURRENT_SOURCE_DIR)
  set(DELAUNAY_MESH_TOP_LEVEL ON)
else()
  set(DELAUNAY_MESH_TOP_LEVEL OFF)
endif()

if(DELAUNAY_MESH_TOP_LEVEL)
  set(CMAKE_CXX_STANDARD 17)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
endif()

option(DELAUNAY_MESH_BUILD_EXAMPLES "Build the examples" ${DELAUNAY_MESH_TOP_LEVEL})
option(DELAUNAY_MESH_BUILD_TOOLS "Build (and install) the command-line tool delaunay_mesh" ${DELAUNAY_MESH_TOP_LEVEL})
option(DELAUNAY_MESH_BUILD_TESTS "Build the tests" ${DELAUNAY_MESH_TOP_LEVEL})
option(DELAUNAY_MESH_BUILD_BENCHMARKS "Build the benchmarks" ${DELAUNAY_MESH_TOP_LEVEL})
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

# --- test meshes: CGAL's data/meshes folder -----------------------------------
# Either a folder that holds them already (DELAUNAY_MESH_DATA_DIR, e.g. the data/meshes of a CGAL
# source tree or release), or, by default, the archive of Debian's libcgal-demo, extracted at
# configure time into the build tree (never into the sources).
set(DELAUNAY_MESH_DATA_ARCHIVE "/usr/share/doc/libcgal-demo/data.tar.gz"
    CACHE FILEPATH "An archive holding data/meshes/ (CGAL's demo data), extracted into the build tree")
set(DELAUNAY_MESH_DATA_DIR "${CMAKE_CURRENT_BINARY_DIR}/data/meshes"
    CACHE PATH "The folder of the test meshes (CGAL's data/meshes); filled from DELAUNAY_MESH_DATA_ARCHIVE if empty")
if(DELAUNAY_MESH_BUILD_TESTS OR DELAUNAY_MESH_BUILD_BENCHMARKS OR DELAUNAY_MESH_BUILD_EXAMPLES)
  if(NOT EXISTS "${DELAUNAY_MESH_DATA_DIR}/elephant.off")
    if(EXISTS "${DELAUNAY_MESH_DATA_ARCHIVE}")
      message(STATUS "Extracting test meshes from ${DELAUNAY_MESH_DATA_ARCHIVE} into ${DELAUNAY_MESH_DATA_DIR}")
      set(extract_dir "${CMAKE_CURRENT_BINARY_DIR}/data-archive")
      file(MAKE_DIRECTORY "${extract_dir}")
      execute_process(COMMAND ${CMAKE_COMMAND} -E tar xzf "${DELAUNAY_MESH_DATA_ARCHIVE}" data/meshes
                      WORKING_DIRECTORY "${extract_dir}")
      file(MAKE_DIRECTORY "${DELAUNAY_MESH_DATA_DIR}")
      file(GLOB extracted "${extract_dir}/data/meshes/*")
      file(COPY ${extracted} DESTINATION "${DELAUNAY_MESH_DATA_DIR}")
      file(REMOVE_RECURSE "${extract_dir}")
    else()
      message(WARNING "No test meshes: ${DELAUNAY_MESH_DATA_DIR} has no elephant.off and "
                      "DELAUNAY_MESH_DATA_ARCHIVE (${DELAUNAY_MESH_DATA_ARCHIVE}) does not exist; install "
                      "Debian's libcgal-demo or set DELAUNAY_MESH_DATA_DIR to CGAL's data/meshes folder")
    endif()
  endif()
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
if(DOXYGEN_FOUND AND DELAUNAY_MESH_TOP_LEVEL)
  set(doc_default ON)
else()
  set(doc_default OFF)
endif()
option(DELAUNAY_MESH_BUILD_DOC "Add the `doc` target (the Doxygen manual, into build/doc/html)" ${doc_default})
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
