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

add_library(video face_tracker.cpp measure_video.cpp)
add_library(fapgen::video ALIAS video)
set_target_properties(video PROPERTIES OUTPUT_NAME fapgen_video EXPORT_NAME video
                                       POSITION_INDEPENDENT_CODE ON)
target_include_directories(video PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(video PUBLIC fapgen::synth
                            PRIVATE opencv_core opencv_imgproc opencv_objdetect opencv_videoio)
target_compile_definitions(video PUBLIC FAPGEN_HAVE_VIDEO
                                 PRIVATE FAPGEN_FACE_CASCADE="${FAPGEN_FACE_CASCADE}")
fapgen_target_defaults(video)

if(FAPGEN_INSTALL)
  install(TARGETS video EXPORT fapgenTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
endif()
