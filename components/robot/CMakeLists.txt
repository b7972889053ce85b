# The robot's power mapping, free of the bus so that the benchmark's in-process loop
# (bench/limit) maps as the component does.
diddy_add_logic_library(robot_logic SOURCES engine_power_for.cpp LIBRARIES diddy::sdk)

diddy_add_component(robot SOURCES robot.cpp LIBRARIES robot_logic)
