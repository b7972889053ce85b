# The dispatcher (docs/tasks.md): assigns transport tasks to the traffic component's robots and
# steps them through pickup and delivery, every step stored in the whiteboard before the next.
# Its logic is free of the bus, so that tests/unit/dispatch drives it directly.
diddy_add_logic_library(dispatcher_logic
  SOURCES dispatcher.cpp dispatcher_charging.cpp dispatcher_config.cpp recovered_tasks.cpp task.cpp
  LIBRARIES diddy::sdk diddy::lanes diddy::whiteboard fmt::fmt)

diddy_add_component(dispatcher SOURCES dispatcher_component.cpp LIBRARIES dispatcher_logic)
