# Installs the build into PREFIX, then configures, builds and runs tests/consumer against it
# with find_package(grasp). -DBUILD_DIR=... -DPREFIX=... -DSOURCE_DIR=... -DWORK_DIR=...
file(REMOVE_RECURSE ${PREFIX} ${WORK_DIR})
foreach(step
    "${CMAKE_COMMAND};--install;${BUILD_DIR};--prefix;${PREFIX}"
    "${CMAKE_COMMAND};-S;${SOURCE_DIR}/tests/consumer;-B;${WORK_DIR};-DCMAKE_BUILD_TYPE=Release;-DCMAKE_PREFIX_PATH=${PREFIX}"
    "${CMAKE_COMMAND};--build;${WORK_DIR}"
    "${WORK_DIR}/consumer;${SOURCE_DIR}/data/box_2x2x5.obj;${SOURCE_DIR}/data/can.obj")
  execute_process(COMMAND ${step} RESULT_VARIABLE code OUTPUT_VARIABLE out ERROR_VARIABLE err)
  message("${out}")
  if(NOT code EQUAL 0)
    message(FATAL_ERROR "failed (${code}): ${step}\n${err}")
  endif()
endforeach()
message(STATUS "install_consumer: ok")
