# The limit of a lockstep run (limit_loop.hpp): the prototype run's components' logic in one
# thread. Also without the benchmarks, for its unit test (tests/unit/bench).
add_library(diddy_limit_loop STATIC limit_loop.cpp)
target_include_directories(diddy_limit_loop PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diddy_limit_loop PUBLIC simulator_logic pathfinder_logic magnetometer_logic accelerometer_logic
  robot_logic diddy::sdk)
