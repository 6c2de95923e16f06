# The package's documentation (Doxygen, CGAL's layout): `cmake --build <build> --target doc`
# writes the HTML manual into <build>/doc/html. The target is not part of `all`, and it fails on
# any Doxygen warning (WARN_AS_ERROR = FAIL_ON_WARNINGS: all warnings are printed, then the
# target fails).

find_package(Doxygen REQUIRED)
if(DOXYGEN_VERSION VERSION_LESS 1.9.4)
  message(WARNING "Doxygen ${DOXYGEN_VERSION} found; the documentation is checked with 1.9.4 (Debian 12)")
endif()

set(DELAUNAY_MESH_DOC_SOURCE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
set(DELAUNAY_MESH_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR})

# Examples that other work may add or remove: the manual shows each one only if its file exists
# (a Doxygen section `EXAMPLE_<name>` per example present), so a missing file gives no warning.
file(GLOB _dm_examples CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}/examples
     ${PROJECT_SOURCE_DIR}/examples/*.cpp)
set(DELAUNAY_MESH_DOC_SECTIONS "")
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/Delaunay_mesh/examples.txt _dm_examples_page)
foreach(_example IN LISTS _dm_examples)
  get_filename_component(_name ${_example} NAME_WE)
  string(APPEND DELAUNAY_MESH_DOC_SECTIONS " EXAMPLE_${_name}")
  string(FIND "${_dm_examples_page}" "\\example examples/${_example}" _listed)
  if(_listed EQUAL -1)
    message(WARNING "examples/${_example} is not listed in doc/Delaunay_mesh/examples.txt")
  endif()
endforeach()

# The error plot of the simplification benchmark is shown if it is there.
if(EXISTS ${PROJECT_SOURCE_DIR}/benchmark/fig/simplify_error.png)
  string(APPEND DELAUNAY_MESH_DOC_SECTIONS " HAVE_SIMPLIFY_ERROR_PNG")
endif()

configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile @ONLY)
# The same configuration writing elsewhere, for the CTest test below (so that it can run while
# someone builds the `doc` target).
set(DELAUNAY_MESH_DOC_OUTPUT_DIR ${CMAKE_CURRENT_BINARY_DIR}/ctest)
file(MAKE_DIRECTORY ${DELAUNAY_MESH_DOC_OUTPUT_DIR})
configure_file(Doxyfile.in ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.ctest @ONLY)

file(GLOB_RECURSE _dm_doc_inputs CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/Delaunay_mesh/*
     ${CMAKE_CURRENT_SOURCE_DIR}/Doxyfile.in ${CMAKE_CURRENT_SOURCE_DIR}/Delaunay_mesh_doc.css
     ${PROJECT_SOURCE_DIR}/include/CGAL/Delaunay_mesh/*.h
     ${PROJECT_SOURCE_DIR}/examples/*.cpp)

# Always re-run (a stamp would hide the warnings of an unchanged tree from a CI re-run).
add_custom_target(doc
  COMMAND ${CMAKE_COMMAND} -E remove_directory ${CMAKE_CURRENT_BINARY_DIR}/html
  COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile
  COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${CMAKE_CURRENT_BINARY_DIR}/html -P ${CMAKE_CURRENT_SOURCE_DIR}/copy_mathjax.cmake
  COMMAND ${CMAKE_COMMAND} -E echo "Delaunay_mesh manual: ${CMAKE_CURRENT_BINARY_DIR}/html/index.html"
  WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DEPENDS ${_dm_doc_inputs}
  COMMENT "Generating the Delaunay_mesh documentation with Doxygen ${DOXYGEN_VERSION}"
  VERBATIM)

# `ctest -R doc_without_warnings`: the same Doxygen run, failing on any warning; then
# `doc_offline`: the local MathJax copy, and no page that loads anything from the network.
if(BUILD_TESTING)
  add_test(NAME doc_without_warnings COMMAND ${DOXYGEN_EXECUTABLE} ${CMAKE_CURRENT_BINARY_DIR}/Doxyfile.ctest
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(doc_without_warnings PROPERTIES FIXTURES_SETUP doc_html)
  add_test(NAME doc_offline
           COMMAND ${CMAKE_COMMAND} -DHTML_DIR=${CMAKE_CURRENT_BINARY_DIR}/ctest/html
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/copy_mathjax.cmake)
  set_tests_properties(doc_offline PROPERTIES FIXTURES_REQUIRED doc_html)
endif()
