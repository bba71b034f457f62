# Plain text to a stream in one documented pipeline:
#   fapgen-speak --lang cmn --text TEXT --pw-out S.pw --wav S.wav > S.TextGrid &&
#   fapgen synth --lang cmn --pw S.pw --timing S.TextGrid -o S.fap
# then: the stream validates strictly for every player, the annotation has one PW per stretch
# between punctuation, each (P,A) (0,0), and analyze finds one nod per PW. Also the usage
# errors of --rate and --pw-out.
#   cmake -DSPEAK= -DFAPGEN= -DWORK_DIR= -P speak_text.cmake
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(check_text name text expected_words)
  set(pw "${WORK_DIR}/${name}.pw")
  set(timing "${WORK_DIR}/${name}.TextGrid")
  set(fap "${WORK_DIR}/${name}.fap")
  execute_process(COMMAND "${SPEAK}" --lang cmn --text "${text}" --pw-out "${pw}"
                          --wav "${WORK_DIR}/${name}.wav"
                  OUTPUT_FILE "${timing}" RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: fapgen-speak failed (${status}):\n${errors}")
  endif()
  execute_process(COMMAND "${FAPGEN}" synth --lang cmn --pw "${pw}" --timing "${timing}"
                          -o "${fap}"
                  RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: fapgen synth failed (${status}):\n${errors}")
  endif()
  execute_process(COMMAND "${FAPGEN}" validate --strict --target all "${fap}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE report ERROR_VARIABLE report)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: fapgen validate --strict failed:\n${report}")
  endif()
  # The PWs as written: "TEXT 0 0 SYLLABLE..." per line after the comments.
  file(STRINGS "${pw}" lines REGEX "^[^#]" ENCODING UTF-8)
  set(words "")
  foreach(line IN LISTS lines)
    if(NOT line MATCHES "^([^ ]+) 0 0( [a-z]+[1-5])+$")
      message(FATAL_ERROR "${name}: expected 'TEXT 0 0 SYLLABLE...', found '${line}'")
    endif()
    list(APPEND words "${CMAKE_MATCH_1}")
  endforeach()
  if(NOT words STREQUAL expected_words)
    message(FATAL_ERROR "${name}: expected the PWs '${expected_words}', found '${words}'")
  endif()
  # One nod per PW in the stream.
  execute_process(COMMAND "${FAPGEN}" analyze "${fap}" --lang cmn --pw "${pw}"
                          --timing "${timing}" --format json
                  RESULT_VARIABLE status OUTPUT_VARIABLE json ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: fapgen analyze failed (${status}):\n${errors}")
  endif()
  list(LENGTH expected_words count)
  string(JSON measured LENGTH "${json}" words)
  if(NOT measured EQUAL count)
    message(FATAL_ERROR "${name}: expected ${count} PWs measured, found ${measured}")
  endif()
  math(EXPR last "${count} - 1")
  foreach(i RANGE ${last})
    string(JSON frames GET "${json}" words ${i} frames)
    if(frames LESS 1)
      message(FATAL_ERROR "${name}: PW ${i} has no head_pitch frames")
    endif()
  endforeach()
endfunction()

# No punctuation: one PW (the pipe that failed without an annotation).
check_text(plain "我们今天很高兴" "我们今天很高兴")
# A comma and a full stop: two PWs, the comma spoken as a pause.
check_text(punctuated "我们今天很高兴，大家都来了。" "我们今天很高兴;大家都来了")

function(expect_usage_error what pattern)
  execute_process(COMMAND "${SPEAK}" ${ARGN} RESULT_VARIABLE status ERROR_VARIABLE errors
                  OUTPUT_QUIET)
  if(NOT status EQUAL 2 OR NOT errors MATCHES "${pattern}")
    message(FATAL_ERROR "${what}: expected exit 2 and '${pattern}', found ${status}:\n${errors}")
  endif()
endfunction()
expect_usage_error("--rate 500" "--rate: expected 80 to 450 words per minute" --text 你好 --rate 500)
expect_usage_error("--rate 79" "--rate: expected 80 to 450" --text 你好 --rate 79)
expect_usage_error("--pw-out with --pw" "--pw-out: expected --text"
                   --pw "${WORK_DIR}/plain.pw" --pw-out "${WORK_DIR}/x.pw")
expect_usage_error("--pw-out -" "--pw-out: expected a file" --text 你好 --pw-out -)
