find_package(GTest REQUIRED)
include(GoogleTest)

# Tests that read the third-party corpus find it here when it exists.
set(FAPGEN_CORPUS_DIR "${PROJECT_SOURCE_DIR}/../shared/fap-corpus" CACHE PATH
    "Folder of real-world .fap files used by the corpus tests")

add_subdirectory(fap)
add_subdirectory(synth)
add_subdirectory(bench)
add_subdirectory(cli)
foreach(area timing readings speak)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()

# The installed package works for a project outside this tree. Its libraries would carry
# sanitizer references the consumer does not link, so sanitizer runs leave it out.
add_test(NAME package.consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD=${PROJECT_BINARY_DIR}
                 -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/consumer-work -DGENERATOR=${CMAKE_GENERATOR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer/run.cmake)
set_tests_properties(package.consumer PROPERTIES LABELS no-sanitizer)
