# fapgen preview: the generator's unit tests, the page's offline check (python3) and the page
# in headless Chromium (python3 and chromium; .ci/setup installs both).
add_executable(preview_tests preview_test.cpp)
target_link_libraries(preview_tests PRIVATE fapgen::synth GTest::gtest_main)
fapgen_target_defaults(preview_tests)
gtest_discover_tests(preview_tests TEST_PREFIX preview. DISCOVERY_TIMEOUT 60)

find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the preview page's tests are left out")
  return()
endif()

set(preview_common --fapgen $<TARGET_FILE:fapgen> --examples ${PROJECT_SOURCE_DIR}/examples)
if(FAPGEN_BUILD_SPEAK)
  list(APPEND preview_common --speak $<TARGET_FILE:fapgen-speak>)
endif()

# The page names no URL but data: ones; a non-WAV --wav is refused at its place, and no page
# is written.
add_test(NAME preview.offline
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/preview_page_test.py
                 ${preview_common} --case offline --work ${CMAKE_CURRENT_BINARY_DIR}/offline)
add_test(NAME preview.cli_errors
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/preview_page_test.py
                 ${preview_common} --case errors --work ${CMAKE_CURRENT_BINARY_DIR}/errors)

find_program(FAPGEN_CHROMIUM NAMES chromium chromium-browser google-chrome)
if(NOT FAPGEN_CHROMIUM)
  message(STATUS "chromium not found: the preview page's browser tests are left out")
  return()
endif()
# The example with its speech: the head and lip FAPs drawn, the audio clock, the plot's cursor,
# the screenshot; a FAP 1 stream drawn with the viseme shapes; yaw, roll, lids and brows; the
# example with --living, its blinks drawn closed.
foreach(case fap viseme face living)
  add_test(NAME preview.browser_${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/preview_page_test.py
                   ${preview_common} --chromium ${FAPGEN_CHROMIUM} --case ${case}
                   --work ${CMAKE_CURRENT_BINARY_DIR}/browser-${case})
  set_tests_properties(preview.browser_${case} PROPERTIES TIMEOUT 60)
endforeach()
