# Regenerates the example's streams and compares them with the references beside this file.
#   cmake -DFAPGEN=path/to/fapgen [-DHEAD=CASE] [-DUPDATE=ON] [-DWORK=dir]
#         -P conformance/synth/regenerate.cmake
# The cases: the paper's three conditions with the default lips (prosodic, random, none: --head),
# and the other ways to write the lips (lips-viseme, lips-both, lips-none: --lips). Without HEAD,
# every case; with UPDATE=ON, the references are rewritten.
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
  set(HEAD prosodic random none lips-viseme lips-both lips-none)
endif()

foreach(head ${HEAD})
  if(head STREQUAL "prosodic")
    set(name victoria-peak.fap)
  else()
    set(name victoria-peak-${head}.fap)
  endif()
  # Streams that write visemes are strictly valid for the players that read FAP 1 and keep
  # low-level FAPs beside it; Xface skips the head in those frames (docs/lips.md).
  set(targets all)
  if(head MATCHES "^lips-")
    string(REGEX REPLACE "^lips-" "" lips ${head})
    set(options --lips ${lips})
    if(NOT lips STREQUAL "none")
      set(targets greta visage)
    endif()
  else()
    set(options --head ${head})
  endif()
  # Written under the reference's own file name, since the name is part of the header.
  set(dir ${WORK}/${head})
  file(REMOVE_RECURSE ${dir})
  file(MAKE_DIRECTORY ${dir})
  execute_process(COMMAND ${FAPGEN} synth --pw ${examples}/victoria-peak.pw
                          --timing ${examples}/victoria-peak.txt ${options} -o ${dir}/${name}
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "fapgen synth ${options} failed (${rc}):\n${err}")
  endif()
  foreach(target ${targets})
    execute_process(COMMAND ${FAPGEN} validate --strict --target ${target} ${dir}/${name}
                    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0 OR out MATCHES "warning" OR err MATCHES "warning")
      message(FATAL_ERROR "the regenerated ${name} does not validate strictly for ${target}:\n"
                          "${out}${err}")
    endif()
  endforeach()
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
