# fapgen::video: the head track of a speaker in a video (measure_video, video_track.hpp), through
# OpenCV's video reading and its frontal-face cascade. Added by lib/CMakeLists.txt when
# FAPGEN_BUILD_VIDEO is ON; whatever links it sees FAPGEN_HAVE_VIDEO.
find_file(FAPGEN_FACE_CASCADE haarcascade_frontalface_default.xml
          HINTS ${OpenCV_INSTALL_PATH}/share/opencv4/haarcascades
          PATHS /usr/share/opencv4/haarcascades /usr/local/share/opencv4/haarcascades
          DOC "OpenCV's frontal-face Haar cascade, read by fapgen::video at run time")
if(NOT FAPGEN_FACE_CASCADE)
  message(FATAL_ERROR
    "fapgen: FAPGEN_BUILD_VIDEO is ON but OpenCV's haarcascade_frontalface_default.xml was not "
    "found. Install Debian's 'opencv-data' (apt-get install opencv-data), set "
    "FAPGEN_FACE_CASCADE to the file, or configure with -DFAPGEN_BUILD_VIDEO=OFF.")
endif()
message(STATUS "fapgen: face cascade ${FAPGEN_FACE_CASCADE}")

# The OpenCV part is a module that measure_video loads when it is first called (a program that
# links OpenCV's libraries starts with some 250 of them and 75 MB: every fapgen command would).
add_library(video_module MODULE face_tracker.cpp opencv_measure.cpp)
set_target_properties(video_module PROPERTIES OUTPUT_NAME fapgen_video_module PREFIX ""
                                              CXX_VISIBILITY_PRESET hidden)
target_include_directories(video_module PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                ${PROJECT_SOURCE_DIR}/lib/include)
target_link_libraries(video_module PRIVATE fapgen::fap fmt::fmt opencv_core opencv_imgproc
                                           opencv_objdetect opencv_videoio)
target_compile_definitions(video_module PRIVATE FAPGEN_FACE_CASCADE="${FAPGEN_FACE_CASCADE}")
fapgen_target_defaults(video_module)

# fapgen::video: measure_video, which loads the module (installed, or this build's).
set(module_name fapgen_video_module${CMAKE_SHARED_MODULE_SUFFIX})
add_library(video module_loader.cpp)
add_library(fapgen::video ALIAS video)
set_target_properties(video PROPERTIES OUTPUT_NAME fapgen_video EXPORT_NAME video
                                       POSITION_INDEPENDENT_CODE ON)
target_link_libraries(video PUBLIC fapgen::synth PRIVATE ${CMAKE_DL_LIBS})
target_compile_definitions(video PUBLIC FAPGEN_HAVE_VIDEO
  PRIVATE FAPGEN_VIDEO_MODULE_INSTALLED="${CMAKE_INSTALL_FULL_LIBDIR}/fapgen/${module_name}"
          FAPGEN_VIDEO_MODULE_BUILT="${CMAKE_CURRENT_BINARY_DIR}/${module_name}")
add_dependencies(video video_module)
fapgen_target_defaults(video)

if(FAPGEN_INSTALL)
  install(TARGETS video EXPORT fapgenTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(TARGETS video_module LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/fapgen)
endif()
