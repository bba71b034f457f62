# The documentation's generated parts stay what fapgen makes: the lip picture of docs/lips.md
# and its settings tables, the plot picture of README.md and docs/plot.md, the living face's
# picture of docs/face.md; and every relative
# link of the docs and the README resolves.
find_package(Python3 COMPONENTS Interpreter)
if(NOT Python3_Interpreter_FOUND)
  message(STATUS "python3 not found: the docs tests are left out")
  return()
endif()

foreach(case fresh current bad)
  add_test(NAME docs.lips.picture.${case}
           COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DPYTHON=${Python3_EXECUTABLE}
                   -DSOURCE=${PROJECT_SOURCE_DIR} -DCASE=${case}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/lips-picture-${case}
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/lips_picture.cmake)
endforeach()
add_test(NAME docs.plot.picture.current
         COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DPYTHON=${Python3_EXECUTABLE}
                 -DSOURCE=${PROJECT_SOURCE_DIR} -DWORK=${CMAKE_CURRENT_BINARY_DIR}/plot-picture
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/plot_picture.cmake)
# The picture of docs/face.md: the example with --living, drawn by fapgen plot.
add_test(NAME docs.face.picture.current
         COMMAND ${CMAKE_COMMAND} -DFAPGEN=$<TARGET_FILE:fapgen> -DSOURCE=${PROJECT_SOURCE_DIR}
                 -DWORK=${CMAKE_CURRENT_BINARY_DIR}/face-picture
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/face_picture.cmake)
add_test(NAME docs.lips.settings
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/docs/tools/lip-settings-table.py
                 $<TARGET_FILE:fapgen> --check ${PROJECT_SOURCE_DIR}/docs/lips.md)
add_test(NAME docs.links
         COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_links.py
                 ${PROJECT_SOURCE_DIR})
