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
add_subdirectory(batch)
add_subdirectory(bench)
add_subdirectory(cli)
add_subdirectory(timing)
add_subdirectory(readings)
add_subdirectory(lips)
add_subdirectory(face)
add_subdirectory(plot)
add_subdirectory(docs)
add_subdirectory(preview)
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
# The install carries the notices the README promises: fapgen's licence, Unicode's for the
# readings table, and the GPL note with fapgen-speak when it is built.
add_test(NAME package.install_notices
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR} -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/install-notices-work
                 -DDOCDIR=${CMAKE_INSTALL_DOCDIR} -DBINDIR=${CMAKE_INSTALL_BINDIR}
                 -DSPEAK=${FAPGEN_BUILD_SPEAK}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/notices.cmake)
# Both install from the same build folder, whose install manifest they would both write.
set_tests_properties(package.consumer package.install_notices PROPERTIES
                     RESOURCE_LOCK fapgen-install)
