# A fuzz target per parser (docs/fuzzing.md). With FAPGEN_FUZZ (clang) each is a libFuzzer
# program, fuzz_TARGET, that .ci/fuzz runs; otherwise each entry point is linked with
# regression_main.cpp and runs its kept crashes (regressions/TARGET/) and seeds (seeds/TARGET.list)
# as the test fuzz.TARGET, in every build, the sanitizer build included.
set(FAPGEN_FUZZ_TARGETS)
if(NOT FAPGEN_FUZZ)
  add_library(fapgen_fuzz_runner OBJECT regression_main.cpp)
  target_link_libraries(fapgen_fuzz_runner PRIVATE fapgen::fap)
  fapgen_target_defaults(fapgen_fuzz_runner)
endif()

# fapgen_add_fuzz_target(NAME SOURCE [DEFINITION]): fuzz_NAME from SOURCE.
function(fapgen_add_fuzz_target name source)
  set(exe fuzz_${name})
  if(FAPGEN_FUZZ)
    add_executable(${exe} ${source})
    target_link_options(${exe} PRIVATE -fsanitize=fuzzer)
  else()
    add_executable(${exe} ${source} $<TARGET_OBJECTS:fapgen_fuzz_runner>)
  endif()
  target_link_libraries(${exe} PRIVATE fapgen::synth)
  if(ARGC GREATER 2)
    target_compile_definitions(${exe} PRIVATE ${ARGV2})
  endif()
  fapgen_target_defaults(${exe})
  set(FAPGEN_FUZZ_TARGETS ${FAPGEN_FUZZ_TARGETS} ${exe} PARENT_SCOPE)
  if(NOT FAPGEN_FUZZ AND FAPGEN_BUILD_TESTS)
    set(items ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${name}
              @${CMAKE_CURRENT_SOURCE_DIR}/seeds/${name}.list)
    if(name STREQUAL "fap_reader" AND IS_DIRECTORY "${FAPGEN_CORPUS_DIR}")
      list(APPEND items ${FAPGEN_CORPUS_DIR})
    endif()
    add_test(NAME fuzz.${name} COMMAND ${exe} --root ${PROJECT_SOURCE_DIR} ${items})
    set_tests_properties(fuzz.${name} PROPERTIES TIMEOUT 120)
  endif()
endfunction()

fapgen_add_fuzz_target(fap_reader fap_reader.cpp)
fapgen_add_fuzz_target(pw_reader pw_reader.cpp)
fapgen_add_fuzz_target(model_file model_file.cpp)
fapgen_add_fuzz_target(batch_manifest batch_manifest.cpp)
fapgen_add_fuzz_target(load_utterance load_utterance.cpp)
# One target per timing format, named after its key (--timing-format) with '_' for '-'.
foreach(format textgrid polly azure syllable-list marytts festival flite htk audacity pho)
  string(REPLACE "-" "_" name timing_${format})
  fapgen_add_fuzz_target(${name} timing_format.cpp FAPGEN_FUZZ_TIMING_FORMAT="${format}")
endforeach()

add_custom_target(fuzz DEPENDS ${FAPGEN_FUZZ_TARGETS})
