# The traffic component (docs/traffic.md): grants each robot of a fleet the lane nodes ahead of
# it, so that no two collide and none deadlocks. Its logic is free of the bus, so that
# tests/unit/traffic drives it with a kinematic fleet directly.
diddy_add_logic_library(traffic_logic
  SOURCES fleet_traffic.cpp fleet_traffic_state.cpp traffic_config.cpp
  LIBRARIES diddy::sdk diddy::lanes)
target_link_libraries(traffic_logic PRIVATE nlohmann_json::nlohmann_json)

diddy_add_component(traffic SOURCES traffic_component.cpp LIBRARIES traffic_logic)
