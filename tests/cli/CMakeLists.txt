# Command-line behaviour of validate, info, convert and diff, one CTest per case.
set(fap_cli_cases
    help unknown-command info-text info-json diff-equal diff-values diff-tolerance diff-masks
    diff-only
    diff-frame-count diff-frame-rate diff-trouble diff-json validate-exit-codes validate-target
    validate-json convert-stdout convert-keeps-old-output convert-targets output-special-files read-errors)
foreach(case ${fap_cli_cases})
  add_test(NAME cli.${case}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${case}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/fap_cli.cmake)
endforeach()
