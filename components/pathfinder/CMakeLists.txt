find_package(Eigen3 REQUIRED NO_MODULE)

# The pathfinder's logic, free of LCM and of the bus so the unit tests use it directly
# (tests/unit/pathfinder); the component wires it to the bus.
diddy_add_logic_library(pathfinder_logic
  SOURCES
    angles.cpp
    dead_reckoning.cpp
    estimate_history.cpp
    estimator.cpp
    expected_range.cpp
    map_localisation.cpp
    relocalise.cpp
    fused_estimator.cpp
    measurement.cpp
    measurement_grouper.cpp
    motor_model.cpp
    movement_state.cpp
    navigator.cpp
    pathfinder.cpp
    power_log.cpp
    route.cpp
    saved_state.cpp
    sensor_problem.cpp
    sensor_watch.cpp
    pathfinder_config.cpp
    physical_state_message.cpp
    standstill.cpp
    text.cpp
    turn_watch.cpp
    whiteboard_source.cpp
    writer_watch.cpp
    problem_report.cpp
    planning_from_config.cpp
    range_observation.cpp
    planning_messages.cpp
    route_planner.cpp
    safety_stop.cpp
    back_off.cpp
  LIBRARIES diddy::whiteboard diddy::sdk diddy::calibration diddy::planning Eigen3::Eigen)
target_link_libraries(pathfinder_logic PRIVATE nlohmann_json::nlohmann_json)

diddy_add_component(pathfinder SOURCES pathfinder_component.cpp LIBRARIES pathfinder_logic)
