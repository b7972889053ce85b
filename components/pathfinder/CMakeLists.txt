# The pathfinder's logic, free of LCM and of the bus so the unit tests use it directly
# (tests/unit/pathfinder); the component wires it to the bus.
diddy_add_logic_library(pathfinder_logic
  SOURCES
    angles.cpp
    estimator.cpp
    measurement.cpp
    measurement_grouper.cpp
    movement_state.cpp
    navigator.cpp
    pathfinder.cpp
    route.cpp
    saved_state.cpp
    sensor_problem.cpp
    sensor_watch.cpp
    standstill.cpp
    text.cpp
    whiteboard_source.cpp
  LIBRARIES diddy::whiteboard diddy::sdk)
target_link_libraries(pathfinder_logic PRIVATE nlohmann_json::nlohmann_json)

diddy_add_component(pathfinder SOURCES pathfinder_component.cpp settings_from_config.cpp LIBRARIES pathfinder_logic)
