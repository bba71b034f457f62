# fapgen plot: the geometry and the --faps list (GTest), and the command on the bundled example
# (plot_cli.cmake, checked by check_plot_svg.py; registered when python3 is found, the PNG case
# when rsvg-convert is).
add_executable(plot_tests plot_test.cpp)
target_link_libraries(plot_tests PRIVATE fapgen::synth GTest::gtest_main)
fapgen_target_defaults(plot_tests)
gtest_discover_tests(plot_tests TEST_PREFIX plot. DISCOVERY_TIMEOUT 60)

find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the plot command's tests are left out")
  return()
endif()
find_program(FAPGEN_RSVG_CONVERT rsvg-convert)
set(plot_cases example visemes no-renderer bad-faps bad-stream)
if(FAPGEN_RSVG_CONVERT)
  list(APPEND plot_cases png)
else()
  message(STATUS "rsvg-convert not found: plot.cli.png is left out")
endif()
foreach(case ${plot_cases})
  add_test(NAME plot.cli.${case}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DPYTHON=${Python3_EXECUTABLE}
                   -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                   -DCHECK=${CMAKE_CURRENT_SOURCE_DIR}/check_plot_svg.py
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli-work/${case} -DCASE=${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_cli.cmake)
endforeach()
