# Installs the fapgen build into a scratch prefix, then configures, builds and runs the consumer
# project against it. Inputs: BUILD, SOURCE, WORK, GENERATOR, VIDEO (ON when the video
# component is built).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  set(output "${out}" PARENT_SCOPE)
endfunction()
run(${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix)
run(${CMAKE_COMMAND} -S ${SOURCE} -B ${WORK}/build -G ${GENERATOR}
    -DCMAKE_PREFIX_PATH=${WORK}/prefix)
run(${CMAKE_COMMAND} --build ${WORK}/build)
run(${WORK}/build/consumer)
if(NOT output MATCHES "3 frames, head_pitch sum 3000")
  message(FATAL_ERROR "unexpected consumer output: ${output}")
endif()
if(VIDEO AND NOT output MATCHES "video: read-error")
  message(FATAL_ERROR "the consumer did not use the video component: ${output}")
endif()
message(STATUS "consumer: ${output}")
