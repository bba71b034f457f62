# The bundled example (examples/victoria-peak.*) regenerated and compared byte for byte with
# its reference streams: one per condition of the paper's evaluation, and one per way of writing
# the lips. When the model changes
# on purpose, update the references (see docs/model.md, "Reference streams"):
#   cmake -DFAPGEN=build/cli/fapgen -DUPDATE=ON -P conformance/synth/regenerate.cmake
foreach(head prosodic random none lips-viseme lips-both lips-none)
  add_test(NAME conformance.synth.victoria-peak.${head}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DHEAD=${head}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/work
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/regenerate.cmake)
endforeach()
