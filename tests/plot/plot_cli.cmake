# fapgen plot on the bundled example.
#   cmake -DFAPGEN=... -DPYTHON=... -DRSVG=<rsvg-convert or empty> -DEXAMPLES=<dir>
#         -DCHECK=<check_plot_svg.py> -DWORK=<dir> -DCASE=<case> -P tests/plot/plot_cli.cmake
# Cases:
#   example     synthesise the example, draw it with --faps 48,3,closure,1, by default and
#               without the annotation; check each picture against the inputs; same bytes twice
#   visemes     a --lips viseme stream: the default panels are head pitch and the FAP 1 bands
#   png         --format png gives a PNG, to a file and to standard output
#   no-renderer --format png without rsvg-convert on PATH: a clear error, no output
#   bad-faps    a bad --faps list: a located error, exit 2, no output file
#   bad-stream  a malformed stream: a located error, exit 1, no output file
set(pw ${EXAMPLES}/victoria-peak.pw)
set(timing ${EXAMPLES}/victoria-peak.txt)
set(stream ${WORK}/vp.fap)
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})

function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: exit ${rc}\n${out}${err}")
  endif()
endfunction()

# Runs fapgen expecting exit `status` and stderr matching `pattern`, and no file `out`.
function(expect_failure status pattern out)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE stdout ERROR_VARIABLE err)
  if(NOT rc EQUAL status OR NOT err MATCHES "${pattern}")
    string(REPLACE ";" " " command "${ARGN}")
    message(FATAL_ERROR "${command}: expected exit ${status} and '${pattern}', found exit ${rc}: "
                        "${err}")
  endif()
  if(EXISTS ${out})
    message(FATAL_ERROR "${out} was written although the command failed")
  endif()
endfunction()

if(CASE STREQUAL "example")
  run(${FAPGEN} synth --pw ${pw} --timing ${timing} -o ${stream})
  run(${FAPGEN} plot ${stream} --pw ${pw} --timing ${timing} --faps 48,3,closure,1
      -o ${WORK}/asked.svg)
  run(${PYTHON} ${CHECK} ${WORK}/asked.svg ${stream} --pw ${pw} --timing ${timing}
      --panels 48,3,closure,1)
  run(${FAPGEN} plot ${stream} --pw ${pw} --timing ${timing} --faps 48,3,closure,1
      -o ${WORK}/again.svg)
  run(${CMAKE_COMMAND} -E compare_files ${WORK}/asked.svg ${WORK}/again.svg)
  # The defaults for a stream with head and lips, given its utterance, are those four panels.
  run(${FAPGEN} plot ${stream} --pw ${pw} --timing ${timing} -o ${WORK}/default.svg)
  run(${CMAKE_COMMAND} -E compare_files ${WORK}/asked.svg ${WORK}/default.svg)
  # Names, in another order.
  run(${FAPGEN} plot ${stream} --pw ${pw} --timing ${timing} --faps visemes,open_jaw,head_pitch
      -o ${WORK}/names.svg)
  run(${PYTHON} ${CHECK} ${WORK}/names.svg ${stream} --pw ${pw} --timing ${timing}
      --panels 1,3,48)
  # The tracks alone: no visemes panel (no FAP 1, no phones), no PW marks.
  run(${FAPGEN} plot ${stream} -o ${WORK}/tracks.svg)
  run(${PYTHON} ${CHECK} ${WORK}/tracks.svg ${stream} --panels 48,3,closure)
elseif(CASE STREQUAL "visemes")
  run(${FAPGEN} synth --pw ${pw} --timing ${timing} --lips viseme -o ${stream})
  run(${FAPGEN} plot ${stream} -o ${WORK}/visemes.svg)
  run(${PYTHON} ${CHECK} ${WORK}/visemes.svg ${stream} --panels 48,1)
  file(READ ${WORK}/visemes.svg svg)
  if(NOT svg MATCHES "class=\"viseme\" data-viseme=\"pbm\"" OR NOT svg MATCHES "FAP 1 of the stream")
    message(FATAL_ERROR "the viseme panel does not show the stream's FAP 1 bands")
  endif()
elseif(CASE STREQUAL "png")
  run(${FAPGEN} synth --pw ${pw} --timing ${timing} -o ${stream})
  run(${FAPGEN} plot ${stream} --pw ${pw} --timing ${timing} --format png -o ${WORK}/vp.png)
  execute_process(COMMAND ${FAPGEN} plot ${stream} --format png -o - OUTPUT_FILE ${WORK}/stdout.png
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "plot --format png -o -: exit ${rc}")
  endif()
  foreach(png vp.png stdout.png)
    file(READ ${WORK}/${png} signature LIMIT 8 HEX)
    if(NOT signature STREQUAL "89504e470d0a1a0a")
      message(FATAL_ERROR "${png} starts with ${signature}, not the PNG signature")
    endif()
  endforeach()
elseif(CASE STREQUAL "no-renderer")
  run(${FAPGEN} synth --pw ${pw} --timing ${timing} -o ${stream})
  file(MAKE_DIRECTORY ${WORK}/empty-path)
  expect_failure(2 "--format png needs rsvg-convert" ${WORK}/vp.png
                 ${CMAKE_COMMAND} -E env PATH=${WORK}/empty-path
                 ${FAPGEN} plot ${stream} --format png -o ${WORK}/vp.png)
elseif(CASE STREQUAL "bad-faps")
  run(${FAPGEN} synth --pw ${pw} --timing ${timing} -o ${stream})
  set(message "--faps:1:4: error: expected a panel: 48 \\(head_pitch\\), 1 \\(visemes\\), ")
  string(APPEND message "closure, or a FAP 3-68 by number or name, found 'jaw'\n    48,jaw,1\n")
  string(APPEND message "       \\^~~\n")
  expect_failure(2 "${message}" ${WORK}/bad.svg
                 ${FAPGEN} plot ${stream} --faps 48,jaw,1 -o ${WORK}/bad.svg)
  expect_failure(2 "--faps:1:4: error: expected each panel once, found 'head_pitch' again"
                 ${WORK}/bad.svg ${FAPGEN} plot ${stream} --faps 48,head_pitch -o ${WORK}/bad.svg)
  expect_failure(2 "--faps:1:4: error: expected a panel.*found the end of the list"
                 ${WORK}/bad.svg ${FAPGEN} plot ${stream} --faps 48, -o ${WORK}/bad.svg)
  expect_failure(2 "--faps:1:1: error: expected a panel.*found FAP 2"
                 ${WORK}/bad.svg ${FAPGEN} plot ${stream} --faps 2 -o ${WORK}/bad.svg)
elseif(CASE STREQUAL "bad-stream")
  run(${FAPGEN} synth --pw ${pw} --timing ${timing} -o ${stream})
  # Frame 1's data line (line 5) has x for its first value: the reader stops there.
  file(STRINGS ${stream} lines)
  list(GET lines 4 data)
  string(REGEX REPLACE "^([0-9]+) [^ ]+" "\\1 x" data "${data}")
  list(REMOVE_AT lines 4)
  list(INSERT lines 4 "${data}")
  string(REPLACE ";" "\n" text "${lines}")
  file(WRITE ${WORK}/bad.fap "${text}\n")
  expect_failure(1 "bad.fap:5:3: error: " ${WORK}/bad.svg
                 ${FAPGEN} plot ${WORK}/bad.fap -o ${WORK}/bad.svg)
  # An annotation that does not fit the timing: located at the annotation or timing.
  file(WRITE ${WORK}/short.pw "太平山頂 0 0.5 taai3 ping4 saan1 ding2\n")
  expect_failure(1 "error: " ${WORK}/bad.svg
                 ${FAPGEN} plot ${stream} --pw ${WORK}/short.pw --timing ${timing}
                 -o ${WORK}/bad.svg)
else()
  message(FATAL_ERROR "unknown CASE '${CASE}'")
endif()
