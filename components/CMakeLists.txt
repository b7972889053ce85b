# One folder per component; each builds build/components/NAME.so with diddy_add_component().
add_subdirectory(command_log)
add_subdirectory(magnetometer)
add_subdirectory(accelerometer)
add_subdirectory(pathfinder)
add_subdirectory(robot)
add_subdirectory(simulator)
add_subdirectory(adaptation)
