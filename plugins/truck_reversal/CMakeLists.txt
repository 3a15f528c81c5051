# The truck backer-upper task plug-in. Out of tree, against an installed SDK:
#   cmake -S plugins/truck_reversal -B build-truck -DCMAKE_PREFIX_PATH=<where the neuroevo SDK is installed>
#   cmake --build build-truck   →   neuroevo run configs/truck/quick_sbb.yaml --plugin build-truck/truck_reversal.so
cmake_minimum_required(VERSION 3.25)
project(neuroevo_truck_reversal LANGUAGES CXX)
if(NOT TARGET neuroevo::framework)
  find_package(neuroevo 0.2 REQUIRED)
endif()
if(NOT TARGET fmt::fmt)
  find_package(fmt REQUIRED)  # messages; the SDK itself does not need it
endif()
add_library(truck_reversal MODULE truck_task.cpp)
target_compile_features(truck_reversal PRIVATE cxx_std_20)
target_link_libraries(truck_reversal PRIVATE neuroevo::framework fmt::fmt)
set_target_properties(truck_reversal PROPERTIES PREFIX "")
if(TARGET neuroevo_warnings)
  target_link_libraries(truck_reversal PRIVATE neuroevo_warnings)
  set_target_properties(truck_reversal PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/plugins)
  # The picture script the task declares (Task::pictures) lives beside the plug-in's file.
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/truck_pictures.py ${CMAKE_BINARY_DIR}/plugins/truck_pictures.py COPYONLY)
else()
  configure_file(${CMAKE_CURRENT_SOURCE_DIR}/truck_pictures.py ${CMAKE_CURRENT_BINARY_DIR}/truck_pictures.py COPYONLY)
endif()
