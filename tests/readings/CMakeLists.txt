add_executable(readings_tests readings_test.cpp utf8_test.cpp)
target_link_libraries(readings_tests PRIVATE fapgen::synth GTest::gtest_main)
fapgen_target_defaults(readings_tests)
gtest_discover_tests(readings_tests TEST_PREFIX "readings.")

# A .pw with the text only gives the same stream as one with the Unihan syllables written out.
set(example "${PROJECT_SOURCE_DIR}/examples/victoria-peak.pw")
set(text_only "${CMAKE_CURRENT_SOURCE_DIR}/victoria-peak-text.pw")
foreach(case "yue;${example}" "cmn;${CMAKE_CURRENT_SOURCE_DIR}/victoria-peak-cmn.pw")
  list(GET case 0 lang)
  list(GET case 1 written)
  add_test(NAME readings.text_only_matches_written_${lang}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DLANG=${lang}
                   -DPW_A=${text_only} -DPW_B=${written}
                   -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/same_stream_${lang}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/same_stream.cmake)
endforeach()
