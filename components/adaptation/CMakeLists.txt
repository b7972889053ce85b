# The adaptation's logic, free of the bus so the unit tests use it directly
# (tests/unit/adaptation); the component wires it to the bus.
diddy_add_logic_library(adaptation_logic
  SOURCES
    action_runner.cpp
    adaptation_engine.cpp
    channel_catalog.cpp
    mode_plan.cpp
    rule_text.cpp
    rule_tracker.cpp
    rules.cpp
    rules_from_config.cpp
    world.cpp
  LIBRARIES diddy::sdk)

diddy_add_component(adaptation SOURCES adaptation_component.cpp LIBRARIES adaptation_logic diddy::host_protocol)
