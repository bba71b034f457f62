# The living face measured on the stream by a reader of its own: blink rate, places, closure and
# gaps, brow raises against stressed syllables, arousal, determinism, --living against the head
# and lips, validation for every player, and analyze's counts (living_face_test.py). About 5 s
# (20 s under the sanitizers): seven syntheses of a 10-minute utterance.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the living face's stream tests are left out")
  return()
endif()
add_test(NAME face.living.stream
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/living_face_test.py
                 $<TARGET_FILE:fapgen> ${CMAKE_CURRENT_BINARY_DIR}/living-work)
