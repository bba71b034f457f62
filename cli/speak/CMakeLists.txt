# fapgen-speak links libespeak-ng (GPL-3), so it is a separate, GPL-3 program (COPYING-NOTE.md):
# the fapgen library and the `fapgen` program do not link it and stay MIT. Built when
# FAPGEN_BUILD_SPEAK is ON (the default at top level); then espeak-ng must be there.
find_package(PkgConfig QUIET)
if(PkgConfig_FOUND)
  pkg_check_modules(ESPEAK_NG QUIET IMPORTED_TARGET espeak-ng)
endif()
if(NOT ESPEAK_NG_FOUND)
  message(FATAL_ERROR
    "fapgen: FAPGEN_BUILD_SPEAK is ON but libespeak-ng was not found through pkg-config. "
    "Install Debian's 'libespeak-ng-dev' and 'pkg-config' (apt-get install libespeak-ng-dev "
    "pkg-config), or configure with -DFAPGEN_BUILD_SPEAK=OFF to build fapgen without "
    "fapgen-speak.")
endif()
message(STATUS "fapgen: building fapgen-speak with espeak-ng ${ESPEAK_NG_VERSION} (GPL-3)")

# Everything but main, for fapgen-speak and its unit tests (tests/speak/); GPL-3 like them.
add_library(fapgen_speak_parts STATIC
  espeak_speech.cpp
  plain_text_words.cpp
  syllable_timing.cpp
  timing_output.cpp
  wav_file.cpp)
target_include_directories(fapgen_speak_parts PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fapgen_speak_parts PUBLIC fapgen::synth PkgConfig::ESPEAK_NG fmt::fmt)
fapgen_target_defaults(fapgen_speak_parts)

add_executable(fapgen-speak main.cpp)
target_link_libraries(fapgen-speak PRIVATE fapgen_speak_parts Boost::program_options)
target_compile_definitions(fapgen-speak PRIVATE FAPGEN_VERSION="${PROJECT_VERSION}")
fapgen_target_defaults(fapgen-speak)

if(FAPGEN_INSTALL)
  install(TARGETS fapgen-speak RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES COPYING-NOTE.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
          RENAME fapgen-speak-COPYING-NOTE.md)
endif()
