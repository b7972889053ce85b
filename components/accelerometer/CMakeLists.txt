# The accelerometer's conversion, free of the bus so that the benchmark's in-process loop
# (bench/limit) converts as the component does.
diddy_add_logic_library(accelerometer_logic SOURCES acceleration.cpp)

diddy_add_component(accelerometer SOURCES accelerometer.cpp LIBRARIES accelerometer_logic)
