# The CTest test `downstream_project`: install the package from BUILD_DIR into WORK_DIR/prefix,
# configure and build test/downstream against that installation only, run its interface program
# on MESH. Usage:
#   cmake -DBUILD_DIR=... -DSOURCE_DIR=... -DWORK_DIR=... -DMESH=... -P run_downstream.cmake
file(REMOVE_RECURSE ${WORK_DIR})
file(MAKE_DIRECTORY ${WORK_DIR})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE _result)
  if(NOT _result EQUAL 0)
    string(REPLACE ";" " " _command "${ARGN}")
    message(FATAL_ERROR "failed (${_result}): ${_command}")
  endif()
endfunction()

run(${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${WORK_DIR}/prefix)
# CMAKE_FIND_USE_PACKAGE_REGISTRY OFF and only the prefix: the package is found where it was
# installed, not in the build tree.
run(${CMAKE_COMMAND} -S ${SOURCE_DIR}/test/downstream -B ${WORK_DIR}/build -DCMAKE_BUILD_TYPE=Release
    -DCMAKE_PREFIX_PATH=${WORK_DIR}/prefix -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
    -DDELAUNAY_MESH_SOURCE_DIR=${SOURCE_DIR})
run(${CMAKE_COMMAND} --build ${WORK_DIR}/build -j2)
run(${WORK_DIR}/build/interface ${MESH})
foreach(_tool delaunay_mesh)
  if(NOT EXISTS ${WORK_DIR}/prefix/bin/${_tool})
    message(FATAL_ERROR "the installation has no bin/${_tool}")
  endif()
endforeach()
message(STATUS "downstream project: built against ${WORK_DIR}/prefix and passed")
