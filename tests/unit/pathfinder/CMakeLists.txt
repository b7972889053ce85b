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
  test_stale_watch.cpp
  test_saved_state.cpp
  test_prototype_run.cpp)
target_link_libraries(pathfinder_tests PRIVATE pathfinder_logic Catch2::Catch2)
catch_discover_tests(pathfinder_tests TEST_PREFIX "pathfinder: ")
