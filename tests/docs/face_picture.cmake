# The picture of docs/face.md: `fapgen plot` of the bundled example synthesized with --living.
#   cmake -DFAPGEN=... -DSOURCE=<repo> -DWORK=<dir> -P tests/docs/face_picture.cmake
# The committed docs/images/face-victoria-peak.svg is what the commands of docs/face.md, "The
# picture", make, and the PNG beside it is a PNG.
set(examples ${SOURCE}/examples)
set(picture ${SOURCE}/docs/images/face-victoria-peak)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${rc}\n${out}${err}")
  endif()
endfunction()

run(${FAPGEN} synth --pw ${examples}/victoria-peak.pw --timing ${examples}/victoria-peak.txt
    --living --seed 5 --name victoria-peak.fap -q -o ${WORK}/living.fap)
run(${FAPGEN} plot ${WORK}/living.fap --pw ${examples}/victoria-peak.pw
    --timing ${examples}/victoria-peak.txt --faps 48,19,31,3
    --title "victoria-peak: the living face (fapgen synth --living)" -o ${WORK}/current.svg)
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK}/current.svg ${picture}.svg
                RESULT_VARIABLE differ)
if(differ)
  message(FATAL_ERROR "docs/images/face-victoria-peak.svg is not what fapgen plot makes of the "
                      "example with --living; redraw it with the commands in docs/face.md, "
                      "\"The picture\" (new: ${WORK}/current.svg)")
endif()
file(READ ${picture}.png signature LIMIT 8 HEX)
if(NOT signature STREQUAL "89504e470d0a1a0a")
  message(FATAL_ERROR "docs/images/face-victoria-peak.png is not a PNG (starts ${signature})")
endif()
