# Unit tests of the pathfinder's logic (components/pathfinder), without the bus.
include(Catch)
add_executable(pathfinder_tests
  test_angles.cpp
  test_estimator.cpp
  test_navigator.cpp
  test_route.cpp
  test_arrival_claim.cpp
  test_measurement.cpp
  test_grouper.cpp
  test_sensor_watch.cpp
  test_saved_state.cpp
  test_prototype_run.cpp
  test_whiteboard_source.cpp
  test_plausibility.cpp
  test_standstill.cpp
  test_fused_estimator.cpp
  test_motor_model.cpp
  test_power_log.cpp
  test_late_samples.cpp
  test_navigator_arrival.cpp
  test_saved_state_filter.cpp
  test_traffic_grants.cpp
  test_turn_watch.cpp
  test_writer_watch.cpp
  test_problem_report.cpp
  test_physical_state_message.cpp
  test_planned_route.cpp
  test_back_off.cpp
  test_map_localisation.cpp
  test_relocalise.cpp)
target_compile_definitions(pathfinder_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")  # the shipped maps
target_include_directories(pathfinder_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # test_world.hpp
# The whiteboard source is tested against files written by diddy-dbwriter's own writer.
target_link_libraries(pathfinder_tests PRIVATE pathfinder_logic diddy_dbwriter_logic catch_main)
catch_discover_tests(pathfinder_tests TEST_PREFIX "pathfinder: ")

# The fused estimator against the truth: seeded closed-loop runs of the simulator's and the
# pathfinder's logic in lockstep (bench/navigation's diddy_navigation_trial), in an executable of
# their own so that the unit tests above stay quick and free of the simulator.
add_executable(pathfinder_trial_tests test_filter_consistency.cpp test_localisation_trial.cpp)
target_link_libraries(pathfinder_trial_tests PRIVATE diddy_navigation_trial catch_main)
target_compile_definitions(pathfinder_trial_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
catch_discover_tests(pathfinder_trial_tests TEST_PREFIX "pathfinder trial: ")
