# The fake world: the simulator's true robot driven by a fake motor board's outputs, with its
# motion written into the fake XLoBorg's chips. Its logic is tested directly (tests/unit/hardware).
diddy_add_logic_library(fake_world_logic
  SOURCES fake_world.cpp
  LIBRARIES simulator_logic diddy_hardware diddy::hw_fakes)
diddy_add_component(fake_world SOURCES fake_world_component.cpp LIBRARIES fake_world_logic
  OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/components/fakes)
