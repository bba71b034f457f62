# Command-line behaviour of validate, info, convert and diff, one CTest per case.
set(fap_cli_cases
    help unknown-command info-text info-json diff-equal diff-values diff-tolerance diff-masks
    diff-only
    diff-frame-count diff-frame-rate diff-trouble diff-json validate-exit-codes validate-target
    validate-json convert-stdout convert-keeps-old-output convert-targets output-special-files read-errors diff-stdin-twice
    version-2.0 player-limits synth-targets)
foreach(case ${fap_cli_cases})
  add_test(NAME cli.${case}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${case}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${case}
                   -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fap_cli.cmake)
endforeach()

# Work bounded by the input (bounded_input.sh): streams announcing far more frames than they
# hold, endless and binary input, standard input named twice; each under a memory limit.
foreach(case header-count endless-input stdin-twice)
  add_test(NAME cli.bounded.${case}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bounded_input.sh $<TARGET_FILE:fapgen>
                   ${PROJECT_SOURCE_DIR}/examples ${CMAKE_CURRENT_BINARY_DIR}/work/bounded-${case}
                   "${FAPGEN_SANITIZE}" ${case})
  set_tests_properties(cli.bounded.${case} PROPERTIES TIMEOUT 300)
endforeach()

# The progress line: its text for given figures and widths, and when it is drawn and erased
# (unit tests on a fake terminal and clock).
add_executable(cli_progress_tests progress_test.cpp ${PROJECT_SOURCE_DIR}/cli/progress.cpp)
target_include_directories(cli_progress_tests PRIVATE ${PROJECT_SOURCE_DIR}/cli)
target_link_libraries(cli_progress_tests PRIVATE fapgen::fap GTest::gtest_main)
fapgen_target_defaults(cli_progress_tests)
gtest_discover_tests(cli_progress_tests TEST_PREFIX "cli.progress." DISCOVERY_TIMEOUT 30)

# What synth and validate show on long runs: a progress line on a pseudo-terminal, in colour
# unless NO_COLOR is set, and nothing on a pipe or with --quiet.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the progress-line tests under a terminal are left out")
  return()
endif()
foreach(command synth validate)
  foreach(case terminal pipe quiet no-color)
    add_test(NAME cli.progress.${command}.${case}
             COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/progress_test.py
                     $<TARGET_FILE:fapgen> ${PROJECT_SOURCE_DIR}/examples
                     ${CMAKE_CURRENT_BINARY_DIR}/work/progress-${command}-${case} ${command} ${case})
    set_tests_properties(cli.progress.${command}.${case} PROPERTIES TIMEOUT 120)
  endforeach()
endforeach()

# What fapgen guarantees about its outputs (docs/output.md): signals and closed pipes leave
# nothing behind, links are written through, devices and descriptors written into, read-only
# files and folders refused, full disks reported, standard output without a TMPDIR.
set(output_cases head progress symlink dangling-symlink symlink-chain dev-stdout dev-full full-disk
    read-only-file read-only-dir directory no-tmpdir memory-spool)
foreach(command synth convert batch)
  foreach(sig int term hup)
    list(APPEND output_cases signal-${command}-${sig})
  endforeach()
endforeach()
foreach(case ${output_cases})
  add_test(NAME cli.output.${case}
           COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/output_test.py
                   $<TARGET_FILE:fapgen> ${PROJECT_SOURCE_DIR}/examples
                   ${CMAKE_CURRENT_BINARY_DIR}/work/output-${case} ${case})
  set_tests_properties(cli.output.${case} PROPERTIES TIMEOUT 120 SKIP_RETURN_CODE 77)
endforeach()
