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

add_executable(fapgen-speak
  main.cpp
  espeak_speech.cpp
  syllable_timing.cpp
  timing_output.cpp
  wav_file.cpp)
target_link_libraries(fapgen-speak PRIVATE fapgen::synth PkgConfig::ESPEAK_NG
                                           Boost::program_options fmt::fmt)
target_compile_definitions(fapgen-speak PRIVATE FAPGEN_VERSION="${PROJECT_VERSION}")
fapgen_target_defaults(fapgen-speak)

if(FAPGEN_INSTALL)
  install(TARGETS fapgen-speak RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
  install(FILES COPYING-NOTE.md DESTINATION ${CMAKE_INSTALL_DOCDIR}
          RENAME fapgen-speak-COPYING-NOTE.md)
endif()
