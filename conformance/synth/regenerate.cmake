# Regenerates the example's streams and compares them with the references beside this file.
#   cmake -DFAPGEN=path/to/fapgen [-DHEAD=prosodic|random|none] [-DUPDATE=ON] [-DWORK=dir]
#         -P conformance/synth/regenerate.cmake
# Without HEAD, all three conditions; with UPDATE=ON, the references are rewritten.
get_filename_component(here ${CMAKE_CURRENT_LIST_FILE} DIRECTORY)
set(examples ${here}/../../examples)
if(NOT WORK) # run by hand: a scratch folder outside the source tree
  if(DEFINED ENV{TMPDIR})
    set(WORK $ENV{TMPDIR}/fapgen-synth-conformance)
  else()
    set(WORK /tmp/fapgen-synth-conformance)
  endif()
endif()
if(NOT HEAD)
  set(HEAD prosodic random none)
endif()

foreach(head ${HEAD})
  if(head STREQUAL "prosodic")
    set(name victoria-peak.fap)
  else()
    set(name victoria-peak-${head}.fap)
  endif()
  # Written under the reference's own file name, since the name is part of the header.
  set(dir ${WORK}/${head})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  execute_process(COMMAND ${FAPGEN} synth --pw ${examples}/victoria-peak.pw
                          --timing ${examples}/victoria-peak.txt --head ${head} -o ${dir}/${name}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fapgen synth --head ${head} failed (${rc}):\n${err}")
  endif()
  execute_process(COMMAND ${FAPGEN} validate --strict --target all ${dir}/${name}
                  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0 OR out MATCHES "warning" OR err MATCHES "warning")
    message(FATAL_ERROR "the regenerated ${name} does not validate strictly:\n${out}${err}")
  endif()
  if(UPDATE)
    file(COPY_FILE ${dir}/${name} ${here}/${name})
    message(STATUS "updated ${here}/${name}")
    continue()
  endif()
  file(SHA256 ${dir}/${name} regenerated)
  file(SHA256 ${here}/${name} reference)
  if(NOT regenerated STREQUAL reference)
    execute_process(COMMAND ${FAPGEN} diff ${here}/${name} ${dir}/${name} OUTPUT_VARIABLE diff
                    ERROR_VARIABLE diff)
    message(FATAL_ERROR "${name} differs from its reference (if the model changed on purpose, "
                        "rerun with -DUPDATE=ON and review the diff):\n${diff}")
  endif()
endforeach()
