# The magnetometer's logic, free of the bus so that tests/unit/magnetometer uses it directly
# (and the benchmarks' in-process loops convert as the component does).
diddy_add_logic_library(magnetometer_logic SOURCES field_bearing.cpp hard_iron_sign.cpp LIBRARIES diddy::calibration diddy::sdk)

diddy_add_component(magnetometer SOURCES magnetometer.cpp LIBRARIES diddy::calibration magnetometer_logic)
