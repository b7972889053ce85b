# Unit tests of the robot's power mapping (components/robot), without the bus.
include(Catch)
add_executable(robot_tests test_engine_power_for.cpp)
target_link_libraries(robot_tests PRIVATE robot_logic catch_main)
catch_discover_tests(robot_tests TEST_PREFIX "robot: ")
