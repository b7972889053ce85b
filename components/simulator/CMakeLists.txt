# The simulator: the true robot. Its logic (kinematics, sensor models, noise, stepping) is a
# static library free of the bus, tested by tests/unit/simulator; the component wires it to LCM.
find_package(Eigen3 REQUIRED NO_MODULE)

add_library(simulator_logic STATIC
  accelerometer_model.cpp
  engine_power.cpp
  kinematics.cpp
  latency_recorder.cpp
  lockstep_gate.cpp
  magnetometer_model.cpp
  pose.cpp
  saved_state.cpp
  sensor_noise.cpp
  simulated_robot.cpp
  simulator_settings.cpp
  stepper.cpp)
target_include_directories(simulator_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(simulator_logic PUBLIC Eigen3::Eigen PRIVATE nlohmann_json::nlohmann_json)
# Linked into the component's .so: the same flags that let the host unload it.
target_compile_options(simulator_logic PRIVATE -fno-gnu-unique)
set_target_properties(simulator_logic PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

diddy_add_component(simulator SOURCES simulator_component.cpp settings_from_config.cpp LIBRARIES simulator_logic)
