# Unit tests of the adaptation's logic (components/adaptation), without the bus.
include(Catch)
add_executable(adaptation_tests
  test_rule_text.cpp
  test_rules_from_config.cpp
  test_rule_tracker.cpp
  test_world.cpp
  test_mode_plan.cpp
  test_action_runner.cpp
  test_engine.cpp)
target_link_libraries(adaptation_tests PRIVATE adaptation_logic catch_main)
catch_discover_tests(adaptation_tests TEST_PREFIX "adaptation: ")
