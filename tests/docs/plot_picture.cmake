# The plot picture of README.md and docs/plot.md: `fapgen plot` of the reference stream.
#   cmake -DFAPGEN=... -DPYTHON=... -DSOURCE=<repo> -DWORK=<dir> -P tests/docs/plot_picture.cmake
# The committed docs/images/plot-victoria-peak.svg is what fapgen plot makes from
# conformance/synth/victoria-peak.fap and the example's annotation and timing (the command of
# docs/plot.md, "The picture of the README"), it passes the plot's checks, and the PNG beside it
# is a PNG.
set(examples ${SOURCE}/examples)
set(stream ${SOURCE}/conformance/synth/victoria-peak.fap)
set(picture ${SOURCE}/docs/images/plot-victoria-peak)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${rc}\n${out}${err}")
  endif()
endfunction()

run(${FAPGEN} plot ${stream} --pw ${examples}/victoria-peak.pw
    --timing ${examples}/victoria-peak.txt
    --title "victoria-peak: head nods and lips (fapgen synth)" -o ${WORK}/current.svg)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/current.svg ${picture}.svg
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "docs/images/plot-victoria-peak.svg is not what fapgen plot makes from "
                      "conformance/synth/victoria-peak.fap; redraw it with the commands in "
                      "docs/plot.md, \"The picture of the README\" (new: ${WORK}/current.svg)")
endif()
run(${PYTHON} ${SOURCE}/tests/plot/check_plot_svg.py ${picture}.svg ${stream}
    --pw ${examples}/victoria-peak.pw --timing ${examples}/victoria-peak.txt
    --panels 48,3,closure,1)
file(READ ${picture}.png signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "docs/images/plot-victoria-peak.png is not a PNG (starts ${signature})")
endif()
