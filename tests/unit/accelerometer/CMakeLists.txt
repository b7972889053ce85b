# Unit tests of the accelerometer's conversion (components/accelerometer), without the bus.
include(Catch)
add_executable(accelerometer_tests test_acceleration.cpp)
target_link_libraries(accelerometer_tests PRIVATE accelerometer_logic catch_main)
catch_discover_tests(accelerometer_tests TEST_PREFIX "accelerometer: ")
