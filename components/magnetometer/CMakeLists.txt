diddy_add_component(magnetometer SOURCES magnetometer.cpp LIBRARIES diddy::calibration)
