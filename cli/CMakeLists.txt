add_executable(fapgen
  main.cpp
  input.cpp
  utterance_options.cpp
  options.cpp
  progress.cpp
  fap_commands.cpp
  synth_commands.cpp
  analysis_report.cpp
  calibrate_command.cpp
  synth_job.cpp
  batch_command.cpp
  plot_command.cpp
  preview_command.cpp)
target_link_libraries(fapgen PRIVATE fapgen::fap fapgen::synth Boost::program_options)
target_compile_definitions(fapgen PRIVATE FAPGEN_VERSION="${PROJECT_VERSION}")
fapgen_target_defaults(fapgen)
if(FAPGEN_BUILD_VIDEO)
  target_link_libraries(fapgen PRIVATE fapgen::video) # calibrate --video; FAPGEN_HAVE_VIDEO
endif()

if(FAPGEN_INSTALL)
  install(TARGETS fapgen EXPORT fapgenTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()

if(FAPGEN_BUILD_SPEAK)
  add_subdirectory(speak) # fapgen-speak: GPL-3 (links libespeak-ng)
endif()
