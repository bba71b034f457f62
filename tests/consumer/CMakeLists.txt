# A project outside fapgen that uses the installed package, as a user's would.
cmake_minimum_required(VERSION 3.20)
project(fapgen_consumer LANGUAGES CXX)

find_package(fapgen 0.1 REQUIRED)

add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE fapgen::fap fapgen::synth)
# The video component, when the package was built with it: its OpenCV comes with it.
if(TARGET fapgen::video)
  target_link_libraries(consumer PRIVATE fapgen::video)
endif()
