# Unit tests of the magnetometer's logic (components/magnetometer), without the bus.
include(Catch)
add_executable(magnetometer_tests test_field_bearing.cpp test_hard_iron_sign.cpp)
target_link_libraries(magnetometer_tests PRIVATE magnetometer_logic catch_main)
catch_discover_tests(magnetometer_tests TEST_PREFIX "magnetometer: ")
