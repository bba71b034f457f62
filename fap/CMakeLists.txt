add_library(fap
  src/compare.cpp
  src/diagnostic.cpp
  src/json.cpp
  src/output.cpp
  src/players.cpp
  src/reader.cpp
  src/statistics.cpp
  src/stream.cpp
  src/table.cpp
  src/text_input.cpp
  src/utf8.cpp
  src/writer.cpp)
add_library(fapgen::fap ALIAS fap)
set_target_properties(fap PROPERTIES OUTPUT_NAME fapgen_fap EXPORT_NAME fap
                                     POSITION_INDEPENDENT_CODE ON)
target_include_directories(fap PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                      $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(fap PUBLIC cxx_std_20)
target_link_libraries(fap PUBLIC fmt::fmt)
# utf8cpp is header-only and used by src/utf8.cpp alone: the installed package does not need it.
find_package(utf8cpp QUIET)
if(NOT utf8cpp_FOUND)
  message(FATAL_ERROR "fapgen: utf8cpp not found; it comes with Debian's 'libutfcpp-dev' "
                      "(apt-get install libutfcpp-dev).")
endif()
target_link_libraries(fap PRIVATE $<BUILD_INTERFACE:utf8cpp>)
# compare_streams may read one of its streams on a second thread (src/compare.cpp).
find_package(Threads REQUIRED)
target_link_libraries(fap PRIVATE Threads::Threads)
fapgen_target_defaults(fap)

if(FAPGEN_INSTALL)
  install(TARGETS fap EXPORT fapgenTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endif()
