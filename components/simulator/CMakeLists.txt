# The simulator: the true robot. Its logic (kinematics, sensor models, noise, faults, stepping) is a
# static library free of the bus, tested by tests/unit/simulator; the component wires it to LCM.
find_package(Eigen3 REQUIRED NO_MODULE)

diddy_add_logic_library(simulator_logic
  SOURCES
    accelerometer_model.cpp
    engine_power.cpp
    fault_schedule.cpp
    kinematics.cpp
    latency_recorder.cpp
    lockstep_gate.cpp
    magnetometer_model.cpp
    saved_state.cpp
    sensor_noise.cpp
    simulated_robot.cpp
    simulator_settings.cpp
    stepper.cpp
  LIBRARIES Eigen3::Eigen diddy::sdk)
target_link_libraries(simulator_logic PRIVATE nlohmann_json::nlohmann_json)

diddy_add_component(simulator SOURCES simulator_component.cpp settings_from_config.cpp faults_from_config.cpp
  LIBRARIES simulator_logic)
