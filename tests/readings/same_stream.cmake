# Runs `fapgen synth` on two annotations and checks that the streams are byte-identical.
#   cmake -DFAPGEN=... -DLANG=yue|cmn -DPW_A=... -DPW_B=... -DWORK_DIR=... -P same_stream.cmake
foreach(side A B)
  set(dir "${WORK_DIR}/${side}")
  file(MAKE_DIRECTORY "${dir}")
  # The same output name on both sides: the stream's header names its file.
  execute_process(COMMAND "${FAPGEN}" synth --pw "${PW_${side}}" --lang ${LANG} -o "${dir}/vp.fap"
                  RESULT_VARIABLE status ERROR_VARIABLE errors)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "fapgen synth --pw ${PW_${side}} --lang ${LANG} failed (${status}):\n${errors}")
  endif()
endforeach()
execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files "${WORK_DIR}/A/vp.fap"
                        "${WORK_DIR}/B/vp.fap" RESULT_VARIABLE differ)
if(differ)
  execute_process(COMMAND "${FAPGEN}" diff "${WORK_DIR}/A/vp.fap" "${WORK_DIR}/B/vp.fap")
  message(FATAL_ERROR "${PW_A} and ${PW_B} give different streams (--lang ${LANG})")
endif()
