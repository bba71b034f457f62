# Writes the test videos of the video tests into WORK: a stream synthesized from the bundled
# example at a fixed seed, its face video, the same with a second, smaller face, a video of
# the background alone, a file that is no video, and with ffmpeg the
# face video as H.264 in MP4. Run as
#   cmake -DFAPGEN= -DMAKE_VIDEO= -DPORTRAIT= -DCASCADE= -DEXAMPLES= -DWORK= [-DFFMPEG=] -P make_videos.cmake
file(REMOVE_RECURSE ${WORK})
file(MAKE_DIRECTORY ${WORK})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "failed (${status}): ${ARGN}\n${out}\n${err}")
  endif()
  message(STATUS "${out}")
endfunction()
run(${FAPGEN} synth --pw ${EXAMPLES}/victoria-peak.pw --timing ${EXAMPLES}/victoria-peak.txt
    --lips none --seed 7 -o ${WORK}/speaker.fap)
set(common --portrait ${PORTRAIT} --cascade ${CASCADE} --face-height 80 --size 320x240)
run(${MAKE_VIDEO} ${common} --fap ${WORK}/speaker.fap -o ${WORK}/speaker.avi)
run(${MAKE_VIDEO} ${common} --fap ${WORK}/speaker.fap --second-face -o ${WORK}/two-faces.avi)
run(${MAKE_VIDEO} ${common} --frames 25 --no-face -o ${WORK}/background.avi)
# The same as H.264 in MP4, as phones and cameras record, when ffmpeg is there.
if(FFMPEG)
  run(${FFMPEG} -v error -y -i ${WORK}/speaker.avi -c:v libx264 -crf 20 -pix_fmt yuv420p
      -threads 1 ${WORK}/speaker.mp4)
endif()
file(WRITE ${WORK}/not-a-video.avi "time,pitch_face_heights\n0.000000,0.000000\n")
