# What both motor-board components share: the config keys and the wiring to the bus.
diddy_add_logic_library(motor_driver_component
  SOURCES motor_driver_component.cpp motor_settings_from_config.cpp
  LIBRARIES hw_driver_common)
