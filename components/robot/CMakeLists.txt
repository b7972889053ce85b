diddy_add_component(robot SOURCES robot.cpp)
