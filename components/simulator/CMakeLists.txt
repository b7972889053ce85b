# The simulator: the true robot. Its logic (kinematics, sensor models, the sensor profiles and the
# chips, noise, faults, the battery, stepping) is a static library free of the bus, tested by
# tests/unit/simulator; the component wires it to LCM. (diddy::lanes: the chargers are the places
# of a lane drawing.)
find_package(Eigen3 REQUIRED NO_MODULE)

diddy_add_logic_library(simulator_logic
  SOURCES
    accelerometer_chip.cpp
    accelerometer_model.cpp
    battery_model.cpp
    config_entry.cpp
    deadman.cpp
    engine_power.cpp
    fault_schedule.cpp
    faults_from_config.cpp
    fleet_from_config.cpp
    kinematics.cpp
    latency_recorder.cpp
    lockstep_gate.cpp
    magnetometer_chip.cpp
    magnetometer_model.cpp
    motor_field.cpp
    obstacle_world.cpp
    mounting_tilt.cpp
    range_model.cpp
    robot_ray.cpp
    raw_sample_messages.cpp
    run_draws.cpp
    saved_state.cpp
    sensor_noise.cpp
    sensor_profile.cpp
    sensor_profile_from_config.cpp
    settings_from_config.cpp
    simulated_robot.cpp
    simulated_ultraborg.cpp
    simulator_settings.cpp
    stepper.cpp
    ultraborg_schedule.cpp
    ultrasonic_from_config.cpp
  LIBRARIES Eigen3::Eigen diddy::sdk diddy::map diddy::lanes)
target_link_libraries(simulator_logic PRIVATE nlohmann_json::nlohmann_json)

# The settings from the config table are in the library too: the navigation benchmark builds its
# simulators from the same keys.
diddy_add_component(simulator SOURCES simulator_component.cpp LIBRARIES simulator_logic)
