# The magnetometer's logic, free of the bus so that tests/unit/magnetometer uses it directly.
diddy_add_logic_library(magnetometer_logic SOURCES hard_iron_sign.cpp)

diddy_add_component(magnetometer SOURCES magnetometer.cpp LIBRARIES diddy::calibration magnetometer_logic)
