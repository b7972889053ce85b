include(Catch)
# Every test program's main(), compiled once: Catch2 v2 builds its whole runner into the file
# that defines CATCH_CONFIG_MAIN, half a minute of a core on these machines.
add_library(catch_main STATIC catch_main.cpp)
target_link_libraries(catch_main PUBLIC Catch2::Catch2)

add_executable(unit_tests
  bus_probe.cpp
  test_lifecycle.cpp
  test_load_spec.cpp
  test_component_directories.cpp
  test_bearing.cpp
  test_config.cpp
  test_known_keys.cpp
  test_refusals.cpp
  test_executor.cpp
  test_shared_thread.cpp
  test_time_follower.cpp
  test_sim_time.cpp
  test_followed_simulator.cpp
  test_lcm_url.cpp
  test_component_library.cpp
  test_component_host.cpp
  test_host_service.cpp
  test_sensor_components.cpp
  test_queue_clock.cpp
  test_echo_filter.cpp
  test_work_in_flight.cpp
  test_batch_run.cpp
  test_event_log_writer.cpp
  test_bus_kept_in_host.cpp
  test_bus_families.cpp
  test_robot_name.cpp
  test_task_request_message.cpp
  test_queued_message.cpp
  isolation/test_child_protocol.cpp
  isolation/test_restart_policy.cpp
  isolation/test_isolation_settings.cpp)
target_link_libraries(unit_tests PRIVATE diddy::host_core catch_main)
target_compile_definitions(unit_tests PRIVATE
  TEST_COMPONENT_DIR="${TEST_COMPONENT_DIR}"
  COMPONENT_DIR="${CMAKE_BINARY_DIR}/components"
  LIBM_PATH="/lib/${CMAKE_LIBRARY_ARCHITECTURE}/libm.so.6")
add_dependencies(unit_tests ${test_components} magnetometer accelerometer range robot)
catch_discover_tests(unit_tests TEST_PREFIX "unit: ")

# Isolated instances for real: child host processes on a multicast bus, in a network namespace
# (not under qemu-user, which cannot exec the arm64 child program: with the end-to-end tests).
if(DIDDY_BUILD_E2E_TESTS)
  add_subdirectory(isolation)
endif()

# In-host delivery on a real multicast bus (echoes, large messages, bursts), in a network namespace.
add_subdirectory(in_host_delivery)

# The logic of the simulation-loop components, each tested on its own.
add_subdirectory(pathfinder)
add_subdirectory(magnetometer)
add_subdirectory(accelerometer)
add_subdirectory(range)
add_subdirectory(robot)
add_subdirectory(simulator)
add_subdirectory(dbwriter)
add_subdirectory(wire)
add_subdirectory(adaptation)
add_subdirectory(hardware)
add_subdirectory(calibration)
add_subdirectory(map)
add_subdirectory(planning)
add_subdirectory(traffic)
add_subdirectory(dispatch)
add_subdirectory(control_panel)
add_subdirectory(host_client)
add_subdirectory(bench)
