# Unit tests of the pathfinder's logic (components/pathfinder), without the bus.
include(Catch)
add_executable(pathfinder_tests
  main.cpp
  test_angles.cpp
  test_estimator.cpp
  test_navigator.cpp
  test_route.cpp
  test_measurement.cpp
  test_grouper.cpp
  test_sensor_watch.cpp
  test_saved_state.cpp
  test_prototype_run.cpp
  test_whiteboard_source.cpp
  test_plausibility.cpp
  test_standstill.cpp)
# The whiteboard source is tested against files written by diddy-dbwriter's own writer.
target_link_libraries(pathfinder_tests PRIVATE pathfinder_logic diddy_dbwriter_logic Catch2::Catch2)
catch_discover_tests(pathfinder_tests TEST_PREFIX "pathfinder: ")
