diddy_add_component(accelerometer SOURCES accelerometer.cpp)
target_include_directories(accelerometer PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
