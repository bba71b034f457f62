# The lip picture of docs/lips.md: docs/tools/plot-lips.py on streams fapgen writes.
#   cmake -DFAPGEN=... -DPYTHON=... -DSOURCE=<repo> -DWORK=<dir> -DCASE=<case>
#         -P tests/docs/lips_picture.cmake
# Cases:
#   fresh    synthesise the example (each --lips that writes lip FAPs), draw it, check the SVG
#   current  the committed docs/images/lips-victoria-peak.svg is what the script makes from the
#            reference stream conformance/synth/victoria-peak.fap
#   bad      a malformed stream stops the script with FILE:LINE:COL
set(examples ${SOURCE}/examples)
set(plot ${SOURCE}/docs/tools/plot-lips.py)
set(check ${CMAKE_CURRENT_LIST_DIR}/check_lips_svg.py)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${rc}\n${out}${err}")
  endif()
endfunction()

if(CASE STREQUAL "fresh")
  foreach(lips fap both)
    set(stream ${WORK}/vp-${lips}.fap)
    run(${FAPGEN} synth --pw ${examples}/victoria-peak.pw --timing ${examples}/victoria-peak.txt
        --lips ${lips} -o ${stream})
    run(${PYTHON} ${plot} ${stream} --timing ${examples}/victoria-peak.txt -o ${WORK}/vp-${lips}.svg)
    run(${PYTHON} ${check} ${WORK}/vp-${lips}.svg ${stream} ${examples}/victoria-peak.txt)
    # Same input, same bytes out.
    run(${PYTHON} ${plot} ${stream} --timing ${examples}/victoria-peak.txt -o ${WORK}/again.svg)
    run(${CMAKE_COMMAND} -E compare_files ${WORK}/vp-${lips}.svg ${WORK}/again.svg)
  endforeach()
elseif(CASE STREQUAL "current")
  run(${PYTHON} ${plot} ${SOURCE}/conformance/synth/victoria-peak.fap
      --timing ${examples}/victoria-peak.txt
      --title "victoria-peak: lip tracks (fapgen synth, --lips fap)" -o ${WORK}/current.svg)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/current.svg
                          ${SOURCE}/docs/images/lips-victoria-peak.svg RESULT_VARIABLE differ)
  if(differ)
    message(FATAL_ERROR "docs/images/lips-victoria-peak.svg is not what docs/tools/plot-lips.py "
                        "makes from conformance/synth/victoria-peak.fap; redraw it with the "
                        "command in docs/lips.md, \"Drawing a stream's lips\" (new: ${WORK}/current.svg)")
  endif()
  run(${PYTHON} ${check} ${SOURCE}/docs/images/lips-victoria-peak.svg
      ${SOURCE}/conformance/synth/victoria-peak.fap ${examples}/victoria-peak.txt)
elseif(CASE STREQUAL "bad")
  # Frame 1's mask has a 2 in its fifth token (line 4, column 9).
  file(READ ${SOURCE}/conformance/synth/victoria-peak.fap text)
  string(REGEX MATCHALL "[^\n]*\n" lines "${text}")
  list(GET lines 3 mask)
  string(REGEX REPLACE "^([01] [01] [01] [01] )[01]" "\\12" mask "${mask}")
  list(REMOVE_AT lines 3)
  list(INSERT lines 3 "${mask}")
  string(REPLACE ";" "" text "${lines}")
  file(WRITE ${WORK}/bad.fap "${text}")
  execute_process(COMMAND ${PYTHON} ${plot} ${WORK}/bad.fap -o ${WORK}/bad.svg
                  RESULT_VARIABLE rc ERROR_VARIABLE err)
  if(rc EQUAL 0 OR NOT err MATCHES "bad.fap:4:9: error: expected a mask token 0 or 1, found '2'")
    message(FATAL_ERROR "expected exit 1 and bad.fap:4:9: error: ..., found exit ${rc}: ${err}")
  endif()
  if(EXISTS ${WORK}/bad.svg)
    message(FATAL_ERROR "a picture was written for a malformed stream")
  endif()
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
