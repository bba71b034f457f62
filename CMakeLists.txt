cmake_minimum_required(VERSION 3.20)
project(fapgen VERSION 0.1.0 DESCRIPTION "MPEG-4 FAP streams with prosodic head movement"
        LANGUAGES CXX)

set(FAPGEN_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(FAPGEN_TOP_LEVEL ON)
endif()

option(FAPGEN_BUILD_TESTS "Build fapgen's unit and conformance tests" ${FAPGEN_TOP_LEVEL})
option(FAPGEN_INSTALL "Generate fapgen's install rules" ${FAPGEN_TOP_LEVEL})
option(FAPGEN_BUILD_SPEAK "Build fapgen-speak (GPL-3, links libespeak-ng)" ${FAPGEN_TOP_LEVEL})
set(FAPGEN_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
option(FAPGEN_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; docs/fuzzing.md)" OFF)
if(FAPGEN_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "fapgen: FAPGEN_FUZZ needs clang (libFuzzer), found "
                        "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER}; configure with "
                        "-DCMAKE_CXX_COMPILER=clang++-14 (Debian: clang-14 libclang-rt-14-dev)")
  endif()
  # Everything fapgen builds is instrumented for coverage and checked by the sanitizers.
  if(NOT FAPGEN_SANITIZE)
    set(FAPGEN_SANITIZE address,undefined)
  endif()
endif()

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

include(GNUInstallDirs)
find_package(fmt REQUIRED)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)

# The video component of `fapgen calibrate` (lib/src/calibrate/video/) links OpenCV; it is built
# by default when OpenCV is there, and asking for it without OpenCV is an error.
set(FAPGEN_OPENCV_COMPONENTS core imgproc imgcodecs objdetect videoio)
find_package(OpenCV 4 QUIET COMPONENTS ${FAPGEN_OPENCV_COMPONENTS})
option(FAPGEN_BUILD_VIDEO "Build the video component of fapgen calibrate (links OpenCV)"
       ${OpenCV_FOUND})
if(FAPGEN_BUILD_VIDEO AND NOT OpenCV_FOUND)
  message(FATAL_ERROR
    "fapgen: FAPGEN_BUILD_VIDEO is ON but OpenCV 4 (${FAPGEN_OPENCV_COMPONENTS}) was not found. "
    "Install Debian's 'libopencv-dev' and 'opencv-data' (apt-get install libopencv-dev "
    "opencv-data), or configure with -DFAPGEN_BUILD_VIDEO=OFF to build fapgen without "
    "`fapgen calibrate --video`.")
elseif(FAPGEN_BUILD_VIDEO)
  message(STATUS "fapgen: building the video component with OpenCV ${OpenCV_VERSION}")
elseif(OpenCV_FOUND)
  message(STATUS "fapgen: not building the video component (FAPGEN_BUILD_VIDEO is OFF)")
else()
  message(STATUS "fapgen: not building the video component: OpenCV 4 not found "
                 "(apt-get install libopencv-dev opencv-data to build it)")
endif()

# Warnings and sanitizers apply to fapgen's own targets only.
function(fapgen_target_defaults target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                           -Wno-sign-conversion)
  if(FAPGEN_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=${FAPGEN_SANITIZE}
                                             -fno-omit-frame-pointer -fno-sanitize-recover=all)
    target_link_options(${target} PRIVATE -fsanitize=${FAPGEN_SANITIZE})
  endif()
  if(FAPGEN_FUZZ)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

add_subdirectory(fap)
add_subdirectory(lib)
add_subdirectory(cli)

if(FAPGEN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(conformance)
elseif(FAPGEN_FUZZ)
  add_subdirectory(tests/fuzz) # the fuzz targets alone (.ci/fuzz)
endif()

if(FAPGEN_INSTALL)
  include(CMakePackageConfigHelpers)
  install(EXPORT fapgenTargets NAMESPACE fapgen:: FILE fapgenTargets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapgen)
  configure_package_config_file(cmake/fapgenConfig.cmake.in
                                ${PROJECT_BINARY_DIR}/fapgenConfig.cmake
                                INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapgen)
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/fapgenConfigVersion.cmake
                                   COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/fapgenConfig.cmake
                ${PROJECT_BINARY_DIR}/fapgenConfigVersion.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/fapgen)
  install(FILES LICENSE DESTINATION ${CMAKE_INSTALL_DOCDIR})
endif()
