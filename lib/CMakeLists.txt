# The synthesis library, a folder per stage (src/utterance, src/layers/*, src/face, src/settings,
# src/analysis, src/view, src/batch): annotation and timing in, the face as layers, frames out,
# and the stream measured, drawn and previewed.
# Sources are globbed so that each timing format, stage or layer added beside the others is built.
file(GLOB_RECURSE synth_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# The video component is a library of its own (it links OpenCV), built when FAPGEN_BUILD_VIDEO.
list(FILTER synth_sources EXCLUDE REGEX "/src/calibrate/video/")
add_library(synth ${synth_sources})
add_library(fapgen::synth ALIAS synth)
set_target_properties(synth PROPERTIES OUTPUT_NAME fapgen_synth EXPORT_NAME synth
                                       POSITION_INDEPENDENT_CODE ON)
target_include_directories(synth PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                        $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
                                 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(synth PUBLIC cxx_std_20)
target_link_libraries(synth PUBLIC fapgen::fap)
# The model file is TOML (lib/src/settings/model_file.cpp); Debian's toml++ is a shared library.
find_package(tomlplusplus 3.3 REQUIRED)
target_link_libraries(synth PRIVATE tomlplusplus::tomlplusplus)
fapgen_target_defaults(synth)
include(layers.cmake) # the table of layers, one per folder of src/layers/
fapgen_register_layers(synth)
# The preview page (lib/src/view/preview/: HTML, CSS, JS as what they are), embedded as a .cpp.
set(FAPGEN_PREVIEW_DIR ${CMAKE_CURRENT_SOURCE_DIR}/src/view/preview)
set(FAPGEN_PREVIEW_CPP ${CMAKE_CURRENT_BINARY_DIR}/preview/preview_page.cpp)
add_custom_command(
  OUTPUT ${FAPGEN_PREVIEW_CPP}
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${FAPGEN_PREVIEW_DIR} -DOUTPUT=${FAPGEN_PREVIEW_CPP}
          -P ${FAPGEN_PREVIEW_DIR}/embed.cmake
  DEPENDS ${FAPGEN_PREVIEW_DIR}/embed.cmake ${FAPGEN_PREVIEW_DIR}/page.html
          ${FAPGEN_PREVIEW_DIR}/preview.css ${FAPGEN_PREVIEW_DIR}/preview.js
  COMMENT "Embedding the preview page"
  VERBATIM)
target_sources(synth PRIVATE ${FAPGEN_PREVIEW_CPP})
include(readings/readings.cmake) # Unihan readings table, generated at build time
fapgen_add_readings(synth)

if(FAPGEN_BUILD_VIDEO)
  add_subdirectory(src/calibrate/video) # fapgen::video: head tracks from videos (OpenCV)
endif()

if(FAPGEN_INSTALL)
  install(TARGETS synth EXPORT fapgenTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  # The readings table comes from Unicode's data: its notice goes with every install.
  install(FILES readings/UNICODE-NOTICE.md DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()
