# Tests of the video component (fapgen::video), added by tests/CMakeLists.txt when
# FAPGEN_BUILD_VIDEO is ON. Their videos are made at test time from a real photograph, the
# public-domain portrait of Grace Hopper that Debian's python-matplotlib-data ships.
find_file(FAPGEN_PORTRAIT grace_hopper.jpg
          PATHS /usr/share/matplotlib/mpl-data/sample_data
          DOC "A frontal portrait photograph the video tests move by a head track")
if(NOT FAPGEN_PORTRAIT)
  message(STATUS "fapgen: the video tests need grace_hopper.jpg (apt-get install "
                 "python-matplotlib-data); not registering them")
  return()
endif()

# The test tool: a portrait moved by a stream's FAP 48, written as a video.
add_executable(make_face_video make_face_video.cpp)
target_link_libraries(make_face_video PRIVATE fapgen::fap fmt::fmt opencv_core opencv_imgproc
                                              opencv_imgcodecs opencv_objdetect opencv_videoio)
fapgen_target_defaults(make_face_video)

find_program(FAPGEN_FFMPEG ffmpeg) # encodes the face video as H.264 too, when found

set(video_work ${CMAKE_CURRENT_BINARY_DIR}/videos)
add_test(NAME video.make_videos
         COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen>
                 -DMAKE_VIDEO=$<TARGET_FILE:make_face_video> -DPORTRAIT=${FAPGEN_PORTRAIT}
                 -DCASCADE=${FAPGEN_FACE_CASCADE} -DEXAMPLES=${PROJECT_SOURCE_DIR}/examples
                 -DWORK=${video_work} -DFFMPEG=${FAPGEN_FFMPEG}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/make_videos.cmake)
set_tests_properties(video.make_videos PROPERTIES FIXTURES_SETUP fapgen_videos)

add_executable(video_tests measure_video_test.cpp)
if(FAPGEN_FFMPEG)
  target_sources(video_tests PRIVATE measure_video_mp4_test.cpp)
endif()
target_link_libraries(video_tests PRIVATE fapgen::video fapgen::fap GTest::gtest_main)
target_compile_definitions(video_tests PRIVATE FAPGEN_VIDEO_WORK="${video_work}")
fapgen_target_defaults(video_tests)
# Each test measures a video of 186 frames in about 2 s of CPU (the fixture takes 5 s). The
# sanitizer run keeps the refined measure and the errors, and leaves out the other measures.
gtest_add_tests(TARGET video_tests TEST_PREFIX video. TEST_LIST video_unit_tests)
set_tests_properties(${video_unit_tests} PROPERTIES FIXTURES_REQUIRED fapgen_videos)
foreach(heavy BoxMethodIsReportedAgainstTheRefinedThresholds FollowsTheSpeakerPastASecondStillFace
              ReadsH264InMp4 SameVideoSameTrack ProgressCountsTheFrames)
  if(TEST video.MeasureVideo.${heavy})
    set_tests_properties(video.MeasureVideo.${heavy} PROPERTIES LABELS no-sanitizer)
  endif()
endforeach()

# The round trip through `fapgen calibrate --video`: a moved model synthesised over 200
# generated PWs, made a video and calibrated back (refined, then box reported). About 4,700
# frames measured twice: slow, and left out of the sanitizer run.
find_package(Python3 3.11 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 (3.11 or later, for tomllib) not found: the video round trip of "
                 "fapgen calibrate is left out")
  return()
endif()
add_test(NAME video.calibrate_roundtrip
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/video_roundtrip.py
                 $<TARGET_FILE:fapgen> $<TARGET_FILE:make_face_video> ${FAPGEN_PORTRAIT}
                 ${FAPGEN_FACE_CASCADE} ${PROJECT_SOURCE_DIR}/tests/calibrate/make_utterance.py
                 ${CMAKE_CURRENT_BINARY_DIR}/roundtrip)
set_tests_properties(video.calibrate_roundtrip PROPERTIES LABELS "no-sanitizer;slow"
                                                          TIMEOUT 600)
