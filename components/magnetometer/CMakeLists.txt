diddy_add_component(magnetometer SOURCES magnetometer.cpp)
target_include_directories(magnetometer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
