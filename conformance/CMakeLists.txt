# Conformance suite: hand-written streams with their expected outcome, one CTest per case.
#   fap/valid/NAME.fap    + NAME.expect: "valid", then one "SEVERITY CODE LINE:COL" per diagnostic
#   fap/invalid/NAME.fap  + NAME.expect: "error CODE LINE:COL"
# An expectation may start with "target PLAYER": the case is validated with --target PLAYER,
# where what that player cannot play at all is an error. A case of thousands of frames is kept
# as its recipe, NAME.gen (generate_fap_case.cpp), and written at test time.
# Every valid case is also converted, and the result must validate strictly for every player
# (but for what no conversion can change, such as a frame count VREng cannot store) and diff
# equal to the original.
add_executable(generate_fap_case generate_fap_case.cpp)
fapgen_target_defaults(generate_fap_case)
file(GLOB fap_cases CONFIGURE_DEPENDS
     ${CMAKE_CURRENT_SOURCE_DIR}/fap/valid/*.fap ${CMAKE_CURRENT_SOURCE_DIR}/fap/invalid/*.fap
     ${CMAKE_CURRENT_SOURCE_DIR}/fap/valid/*.gen ${CMAKE_CURRENT_SOURCE_DIR}/fap/invalid/*.gen)
foreach(case ${fap_cases})
  get_filename_component(name ${case} NAME_WE)
  get_filename_component(dir ${case} DIRECTORY)
  get_filename_component(kind ${dir} NAME)
  set(generate "")
  if(case MATCHES "\\.gen$")
    set(generate -DGENERATOR=$<TARGET_FILE:generate_fap_case>)
  endif()
  add_test(NAME conformance.fap.${kind}.${name}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${case} ${generate}
                   -DEXPECT=${dir}/${name}.expect -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${kind}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_fap_case.cmake)
endforeach()

# The same checks over the third-party corpus, when it is beside the repository. Each player
# has its own work folder: two players' corpora both hold a joy.fap, and the tests run in
# parallel.
if(EXISTS ${FAPGEN_CORPUS_DIR})
  file(GLOB corpus_files ${FAPGEN_CORPUS_DIR}/*/*.fap)
  foreach(file ${corpus_files})
    get_filename_component(name ${file} NAME_WE)
    get_filename_component(dir ${file} DIRECTORY)
    get_filename_component(player ${dir} NAME)
    add_test(NAME conformance.corpus.${player}.${name}
             COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${file}
                     -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${player} -P
                     ${CMAKE_CURRENT_SOURCE_DIR}/run_fap_case.cmake)
    # VREng's own version 2.0 files: the readings of their values (docs/fap-format.md,
    # "Player limits").
    file(STRINGS ${file} header LIMIT_COUNT 1)
    if(header MATCHES "^2\\.0[ \t]")
      add_test(NAME conformance.corpus.${player}-version-2.0.${name}
               COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DCASE=${file}
                       -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/${player}-version-2.0 -P
                       ${CMAKE_CURRENT_SOURCE_DIR}/check_version_2_0.cmake)
    endif()
  endforeach()
endif()

# The bad-input suite: malformed inputs of every other format (annotation, each timing format,
# model file, manifest, command lines), one CTest per case, each run through the program that
# reads it and checked for its exit status, location and message, and for no output written
# (run_input_case.cmake says how a case's NAME.expect reads). Files starting with '_' are the
# good inputs the cases need beside them; `cases.run` is a folder's default command line.
set(fapgen_speak_file "")
if(TARGET fapgen-speak)
  set(fapgen_speak_file $<TARGET_FILE:fapgen-speak>)
endif()
file(GLOB input_cases CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/inputs/*/*)
foreach(case ${input_cases})
  get_filename_component(file_name ${case} NAME)
  if(file_name MATCHES "[.]expect$" OR file_name STREQUAL "cases.run" OR file_name MATCHES "^_")
    continue()
  endif()
  string(REGEX REPLACE "[.][^.]*$" "" stem ${file_name})
  get_filename_component(dir ${case} DIRECTORY)
  get_filename_component(kind ${dir} NAME)
  add_test(NAME conformance.input.${kind}.${stem}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DSPEAK=${fapgen_speak_file}
                   -DCASE=${case} -DEXPECT=${dir}/${stem}.expect
                   -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work/input-${kind}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/run_input_case.cmake)
endforeach()

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/synth/CMakeLists.txt)
  add_subdirectory(synth)
endif()
