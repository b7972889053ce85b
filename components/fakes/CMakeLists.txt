# Stand-ins for the robot's hardware, for tests and for trying the robot profile on a PC:
# build/components/fakes/NAME.so (not in components/, so `--load build/components/*.so`
# never loads them beside the simulator).
add_subdirectory(fake_world)
