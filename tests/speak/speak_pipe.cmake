# fapgen-speak --pw PW --wav W | tee TIMING | fapgen synth --pw PW --timing - -o OUT, then:
# the stream is valid for every player, and the last syllable ends within one frame (40 ms at
# 25 fps) of the speech's end in the WAV. The speech's end is where sox's trailing-silence trim
# stops: the last 5 ms louder than 0.5 % of full scale (-46 dBFS).
#   cmake -DSPEAK= -DFAPGEN= -DSOX= -DLANG= -DPW= -DFORMAT= -DWORK_DIR= -P speak_pipe.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(wav "${WORK_DIR}/vp.wav")
set(timing "${WORK_DIR}/vp.timing")
set(fap "${WORK_DIR}/vp.fap")

execute_process(
  COMMAND "${SPEAK}" --pw "${PW}" --lang ${LANG} --wav "${wav}" --timing-format ${FORMAT}
  COMMAND tee "${timing}"
  COMMAND "${FAPGEN}" synth --pw "${PW}" --lang ${LANG} --timing - -o "${fap}"
  RESULTS_VARIABLE statuses ERROR_VARIABLE errors)
foreach(status IN LISTS statuses)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "pipe failed (statuses ${statuses}):\n${errors}")
  endif()
endforeach()

execute_process(COMMAND "${FAPGEN}" validate --strict --target all "${fap}"
                RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE report)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "fapgen validate --strict --target all ${fap} failed:\n${report}")
endif()

# Where the speech ends in the WAV, by sox.
execute_process(COMMAND "${SOX}" "${wav}" -n reverse silence 1 0.005 0.5% reverse stat
                RESULT_VARIABLE status ERROR_VARIABLE stat OUTPUT_VARIABLE stat)
if(NOT status EQUAL 0 OR NOT stat MATCHES "Length \\(seconds\\): *([0-9.]+)")
  message(FATAL_ERROR "sox could not measure ${wav}:\n${stat}")
endif()
set(speech_end "${CMAKE_MATCH_1}")

# Where the last syllable ends, from the timing that went down the pipe.
file(READ "${timing}" text)
if(FORMAT STREQUAL "audacity")
  string(REGEX MATCHALL "[0-9.]+\t[0-9.]+\t[^\n]+" rows "${text}")
  set(end "")
  foreach(row IN LISTS rows)
    if(NOT row MATCHES "\tsil$" AND row MATCHES "^[0-9.]+\t([0-9.]+)\t")
      set(end "${CMAKE_MATCH_1}")
    endif()
  endforeach()
else()
  # The syllables tier comes first; its last non-silent interval's xmax.
  string(FIND "${text}" "name = \"phones\"" phones_at)
  string(SUBSTRING "${text}" 0 ${phones_at} syllable_tier)
  string(REGEX MATCHALL "xmax = [0-9.]+\n *text = \"[^\"]*\"" rows "${syllable_tier}")
  set(end "")
  foreach(row IN LISTS rows)
    if(NOT row MATCHES "\"sil\"$" AND row MATCHES "xmax = ([0-9.]+)")
      set(end "${CMAKE_MATCH_1}")
    endif()
  endforeach()
endif()
if(end STREQUAL "")
  message(FATAL_ERROR "no syllable found in the timing ${timing}")
endif()

# |end - speech_end| <= 0.040 s, in integer microseconds (CMake has no floating point).
foreach(v end speech_end)
  string(REGEX MATCH "^([0-9]+)\\.?([0-9]*)" _ "${${v}}")
  set(whole "${CMAKE_MATCH_1}")
  set(fraction "${CMAKE_MATCH_2}000000")
  string(SUBSTRING "${fraction}" 0 6 fraction)
  string(REGEX REPLACE "^0+([0-9])" "\\1" fraction "${fraction}")
  math(EXPR ${v}_us "${whole} * 1000000 + ${fraction}")
endforeach()
math(EXPR error_us "${end_us} - ${speech_end_us}")
if(error_us LESS 0)
  math(EXPR error_us "-${error_us}")
endif()
message(STATUS "${LANG} ${FORMAT}: last syllable ends at ${end} s, speech at ${speech_end} s "
               "(sox), error ${error_us} us")
if(error_us GREATER 40000)
  message(FATAL_ERROR "the last syllable ends ${error_us} us from the speech's end; expected "
                      "at most one frame, 40000 us")
endif()
