# One folder per component; each builds build/components/NAME.so with diddy_add_component().
foreach(component command_log magnetometer accelerometer pathfinder robot simulator)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${component}/CMakeLists.txt)
    add_subdirectory(${component})
  endif()
endforeach()
