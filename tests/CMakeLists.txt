find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read the third-party corpus find it here when it exists.
set(FAPGEN_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/fap-corpus" CACHE PATH
    "Folder of real-world .fap files used by the corpus tests")

# Shared by the property tests: mutations of valid inputs.
add_library(fapgen_test_support STATIC support/mutation.cpp)
target_include_directories(fapgen_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
fapgen_target_defaults(fapgen_test_support)

add_subdirectory(fap)
add_subdirectory(synth)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(timing)
add_subdirectory(readings)
if(FAPGEN_BUILD_SPEAK)
  add_subdirectory(speak)
endif()

# The installed package works for a project outside this tree. Its libraries would carry
# sanitizer references the consumer does not link, so sanitizer runs leave it out.
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS no-sanitizer)
