# The Unihan readings table (lib/src/utterance/readings/): generated at build time from Debian's
# unicode-data file, compiled into the synth library, no run-time dependency on the file.
#
#   include(readings/readings.cmake)      # from lib/CMakeLists.txt
#   fapgen_add_readings(<synth target>)

set(FAPGEN_UNIHAN_READINGS "/usr/share/unicode/Unihan_Readings.txt.bz2" CACHE FILEPATH
    "Unihan readings file (bzip2) from which the character readings table is generated")
if(NOT EXISTS "${FAPGEN_UNIHAN_READINGS}")
  message(FATAL_ERROR
    "fapgen: ${FAPGEN_UNIHAN_READINGS} not found. It comes with Debian's 'unicode-data' package "
    "(apt-get install unicode-data bzip2), or set FAPGEN_UNIHAN_READINGS to another "
    "Unihan_Readings.txt.bz2.")
endif()
find_program(FAPGEN_BZIP2 bzip2)
if(NOT FAPGEN_BZIP2)
  message(FATAL_ERROR "fapgen: bzip2 not found; it is needed to read ${FAPGEN_UNIHAN_READINGS} "
                      "(apt-get install bzip2).")
endif()

# A host tool: it runs during the build and is never installed or linked into fapgen.
add_executable(fapgen_generate_readings ${CMAKE_CURRENT_LIST_DIR}/generate_readings.cpp)
target_link_libraries(fapgen_generate_readings PRIVATE fapgen::fap) # fap::utf8
fapgen_target_defaults(fapgen_generate_readings)

set(FAPGEN_READINGS_DIR "${CMAKE_CURRENT_BINARY_DIR}/readings")
set(FAPGEN_READINGS_CPP "${FAPGEN_READINGS_DIR}/unihan_readings_table.cpp")
add_custom_command(
  OUTPUT "${FAPGEN_READINGS_CPP}"
  COMMAND ${CMAKE_COMMAND} -E make_directory "${FAPGEN_READINGS_DIR}"
  COMMAND ${CMAKE_COMMAND} -E copy "${FAPGEN_UNIHAN_READINGS}"
          "${FAPGEN_READINGS_DIR}/Unihan_Readings.txt.bz2"
  COMMAND ${FAPGEN_BZIP2} -d -k -f "${FAPGEN_READINGS_DIR}/Unihan_Readings.txt.bz2"
  COMMAND fapgen_generate_readings "${FAPGEN_READINGS_DIR}/Unihan_Readings.txt"
          "${FAPGEN_READINGS_CPP}"
  COMMAND ${CMAKE_COMMAND} -E remove "${FAPGEN_READINGS_DIR}/Unihan_Readings.txt"
          "${FAPGEN_READINGS_DIR}/Unihan_Readings.txt.bz2"
  DEPENDS "${FAPGEN_UNIHAN_READINGS}" fapgen_generate_readings
  COMMENT "Generating the character readings table from ${FAPGEN_UNIHAN_READINGS}"
  VERBATIM)

# Adds the generated table, and the lookup unless the target's sources already have it (a glob).
function(fapgen_add_readings target)
  set(lookup "${CMAKE_CURRENT_FUNCTION_LIST_DIR}/../src/utterance/readings/readings.cpp")
  cmake_path(NORMAL_PATH lookup)
  get_target_property(sources ${target} SOURCES)
  if(NOT lookup IN_LIST sources)
    target_sources(${target} PRIVATE "${lookup}")
  endif()
  target_sources(${target} PRIVATE "${FAPGEN_READINGS_CPP}")
endfunction()
