# What every driver component shares: its I2C address and bus keys, and DIDDY_HW_STATUS.
diddy_add_logic_library(hw_driver_common
  SOURCES bus_from_config.cpp hw_status_publisher.cpp
  LIBRARIES diddy_hardware diddy::sdk)
