# The simulator's logic, tested without a bus: kinematics, sensor models, the sensor profiles and
# their chips, noise, faults, the battery, the stepper, the ultrasonic range model and the
# simulated UltraBorg.
include(Catch)
add_executable(simulator_tests
  test_kinematics.cpp
  test_magnetometer_model.cpp
  test_accelerometer_model.cpp
  test_sensor_noise.cpp
  test_stepper.cpp
  test_deadman.cpp
  test_latency_recorder.cpp
  test_saved_state.cpp
  test_settings.cpp
  test_fault_schedule.cpp
  test_faults_from_config.cpp
  test_simulated_faults.cpp
  test_sensor_chips.cpp
  test_sensor_profile.cpp
  test_run_draws.cpp
  test_realistic_robot.cpp
  test_speed_factors.cpp
  test_raw_sample_messages.cpp
  test_world_map.cpp
  test_obstacle_world.cpp
  test_config_entry.cpp
  test_range_model.cpp
  test_simulated_ultraborg.cpp
  test_ultrasonic_config.cpp
  test_fleet.cpp
  test_robot_ray.cpp
  test_battery_model.cpp)
target_link_libraries(simulator_tests PRIVATE simulator_logic diddy::sdk nlohmann_json::nlohmann_json catch_main)
target_compile_definitions(simulator_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")  # the shipped maps
target_include_directories(simulator_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temporary_directory.hpp
catch_discover_tests(simulator_tests TEST_PREFIX "simulator: ")
