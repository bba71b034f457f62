# Installs the fapgen build into a scratch prefix and checks the licence notices are installed
# as they are in the sources. Inputs: BUILD, SOURCE, WORK, DOCDIR, BINDIR, SPEAK (ON/OFF).
cmake_minimum_required(VERSION 3.20)
file(REMOVE_RECURSE ${WORK})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${BUILD} --prefix ${WORK}/prefix
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "install failed (${status}):\n${out}\n${err}")
endif()

set(doc ${WORK}/prefix/${DOCDIR})
function(expect_installed installed source)
  if(NOT EXISTS ${doc}/${installed})
    message(FATAL_ERROR "${DOCDIR}/${installed} is not installed")
  endif()
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${doc}/${installed} ${source}
                  RESULT_VARIABLE differ)
  if(NOT differ EQUAL 0)
    message(FATAL_ERROR "${DOCDIR}/${installed} differs from ${source}")
  endif()
endfunction()

expect_installed(LICENSE ${SOURCE}/LICENSE)
expect_installed(UNICODE-NOTICE.md ${SOURCE}/lib/readings/UNICODE-NOTICE.md)
# The notice names the licence and where its full text is.
file(READ ${doc}/UNICODE-NOTICE.md notice)
foreach(needle "Unicode, Inc. License Agreement" "/usr/share/doc/unicode-data/copyright")
  string(FIND "${notice}" "${needle}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "UNICODE-NOTICE.md does not say '${needle}'")
  endif()
endforeach()

if(SPEAK)
  if(NOT EXISTS ${WORK}/prefix/${BINDIR}/fapgen-speak)
    message(FATAL_ERROR "fapgen-speak is not installed")
  endif()
  expect_installed(fapgen-speak-COPYING-NOTE.md ${SOURCE}/cli/speak/COPYING-NOTE.md)
elseif(EXISTS ${doc}/fapgen-speak-COPYING-NOTE.md OR EXISTS ${WORK}/prefix/${BINDIR}/fapgen-speak)
  message(FATAL_ERROR "fapgen-speak or its note is installed without FAPGEN_BUILD_SPEAK")
endif()
message(STATUS "notices installed in ${doc}")
