diddy_add_component(command_log SOURCES command_log.cpp)
