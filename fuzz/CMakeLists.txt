# libFuzzer target of the Delaunay_mesh package (off by default; needs clang). See fuzz/README.md.

option(DELAUNAY_MESH_BUILD_FUZZ "Build the libFuzzer target fuzz_mesh (requires clang)" OFF)
if(NOT DELAUNAY_MESH_BUILD_FUZZ)
  return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "DELAUNAY_MESH_BUILD_FUZZ needs clang (libFuzzer): configure with "
                      "-DCMAKE_CXX_COMPILER=clang++ (found ${CMAKE_CXX_COMPILER_ID})")
endif()

add_executable(fuzz_mesh fuzz_mesh.cpp)
target_link_libraries(fuzz_mesh PRIVATE CGAL::Delaunay_mesh)
target_include_directories(fuzz_mesh PRIVATE ${PROJECT_SOURCE_DIR}/tools ${CMAKE_CURRENT_SOURCE_DIR})
# -UNDEBUG: CGAL's own assertions stay on (they throw, and the target aborts on any unexpected exception).
# float-cast-overflow stays recoverable only so that fuzz/ubsan.supp can silence CGAL's OFF scanner;
# fuzz_mesh.cpp sets halt_on_error=1 (__ubsan_default_options), so any other report stops the run.
target_compile_options(fuzz_mesh PRIVATE -g -O1 -UNDEBUG -fsanitize=fuzzer,address,undefined
                                         -fno-omit-frame-pointer -fno-sanitize-recover=undefined
                                         -fsanitize-recover=float-cast-overflow)
target_link_options(fuzz_mesh PRIVATE -fsanitize=fuzzer,address,undefined)
target_compile_definitions(fuzz_mesh PRIVATE DELAUNAY_MESH_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
