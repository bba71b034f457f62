# fapgen-speak's tests, added by tests/CMakeLists.txt when FAPGEN_BUILD_SPEAK is ON.

# Unit tests: syllables and phones timed from espeak-ng's events, and the timing printed.
add_executable(speak_tests timing_test.cpp)
target_link_libraries(speak_tests PRIVATE fapgen_speak_parts GTest::gtest_main)
fapgen_target_defaults(speak_tests)
gtest_discover_tests(speak_tests TEST_PREFIX speak. DISCOVERY_TIMEOUT 30)

# fapgen-speak piped into fapgen synth, for real, with espeak-ng (cli/speak/). sox reads the WAV
# it writes.
find_program(FAPGEN_SOX sox)
if(NOT FAPGEN_SOX)
  message(FATAL_ERROR
    "fapgen: fapgen-speak's tests need sox to read the speech it writes (apt-get install sox); "
    "or configure with -DFAPGEN_BUILD_SPEAK=OFF or -DFAPGEN_BUILD_TESTS=OFF.")
endif()

set(example "${PROJECT_SOURCE_DIR}/examples/victoria-peak.pw")
set(text_only "${PROJECT_SOURCE_DIR}/tests/readings/victoria-peak-text.pw")
# Cantonese on the example as written; Mandarin on its text, read through Unihan's kMandarin.
foreach(case "yue;${example};audacity" "yue;${example};textgrid" "cmn;${text_only};audacity"
             "cmn;${text_only};textgrid")
  list(GET case 0 lang)
  list(GET case 1 pw)
  list(GET case 2 format)
  add_test(NAME speak.pipe_${lang}_${format}
           COMMAND ${CMAKE_COMMAND} -DSPEAK=$<TARGET_FILE:fapgen-speak>
                   -DFAPGEN=$<TARGET_FILE:fapgen> -DSOX=${FAPGEN_SOX} -DLANG=${lang}
                   -DPW=${pw} -DFORMAT=${format}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/pipe_${lang}_${format}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/speak_pipe.cmake)
endforeach()

# Plain text to a stream: fapgen-speak --text --pw-out, then fapgen synth on its annotation and
# timing; and the usage errors of --rate and --pw-out.
add_test(NAME speak.text_pipeline
         COMMAND ${CMAKE_COMMAND} -DSPEAK=$<TARGET_FILE:fapgen-speak>
                 -DFAPGEN=$<TARGET_FILE:fapgen> -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/text_pipeline
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/speak_text.cmake)
