# End-to-end tests: real diddy-host and diddy-ctl processes over real LCM, each test in a
# network namespace of its own (and on a port of its own), with ttl=0.
set(e2e_environment
  DIDDY_BIN=${CMAKE_BINARY_DIR}/bin
  DIDDY_COMPONENTS=${CMAKE_BINARY_DIR}/components
  DIDDY_TEST_COMPONENTS=${TEST_COMPONENT_DIR}
  DIDDY_LCM_TYPE_COUNT=${DIDDY_LCM_TYPE_COUNT}
  DIDDY_LCMTYPES_PYTHON=${DIDDY_LCMTYPES_PYTHON}
  DIDDY_BUILD_DIR=${CMAKE_BINARY_DIR}
  DIDDY_SOURCE_DIR=${CMAKE_SOURCE_DIR})
set(port 17701)
# diddy_e2e_test(NAME [NO_MULTICAST_ROUTE] [SIMULATION_LOOP] [COST SECONDS])
#   COST: about how many seconds it takes on 2 cores; ctest -j starts the costliest tests
#   first, so that no long test is left to run alone at the end of a run.
function(diddy_e2e_test name)
  cmake_parse_arguments(ARG "NO_MULTICAST_ROUTE;SIMULATION_LOOP" "COST" "" ${ARGN})
  set(wrapper ${CMAKE_CURRENT_SOURCE_DIR}/in_private_network.sh)
  if(ARG_NO_MULTICAST_ROUTE)
    set(wrapper ${wrapper} --no-multicast-route)
  endif()
  add_test(NAME "e2e: ${name}" COMMAND ${wrapper} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.sh)
  set_tests_properties("e2e: ${name}" PROPERTIES
    ENVIRONMENT "${e2e_environment};LCM_DEFAULT_URL=udpm://239.255.76.67:${port}?ttl=0"
    TIMEOUT 300)  # only a hang's bound: a test waits for events, never for a time (docs/ci.md)
  if(ARG_COST)
    set_tests_properties("e2e: ${name}" PROPERTIES COST ${ARG_COST})
  endif()
  if(ARG_SIMULATION_LOOP)
    # A lockstep loop takes a whole core or more: two at once on a 2-core machine would each
    # run at half speed, and the tests that count on the 100 ms lockstep timeout (adaptation,
    # whiteboard_reload) would see it fire where it should not. One at a time (ctest -j still
    # runs the others beside).
    set_tests_properties("e2e: ${name}" PROPERTIES RESOURCE_LOCK simulation_loop)
  endif()
  math(EXPR next "${port} + 1")
  set(port ${next} PARENT_SCOPE)
endfunction()

diddy_e2e_test(host_and_ctl COST 8)
diddy_e2e_test(two_hosts)
diddy_e2e_test(in_host_burst)
diddy_e2e_test(isolation_crash COST 8)
diddy_e2e_test(isolation_watchdog_and_limit)
diddy_e2e_test(isolation_host_killed)
diddy_e2e_test(isolation_invisible COST 6)
diddy_e2e_test(isolation_mistakes COST 5)
diddy_e2e_test(isolation_robot_profile)
diddy_e2e_test(no_host COST 7)
# diddy-ctl task with no dispatcher on the bus, and its command line's mistakes.
diddy_e2e_test(ctl_task_mistakes COST 12)
diddy_e2e_test(no_multicast_route NO_MULTICAST_ROUTE)
if(DIDDY_WITH_SPY)  # cmake/LcmSpySupport.cmake
  diddy_e2e_test(lcm_spy)
  diddy_e2e_test(spy_no_display)
endif()
diddy_e2e_test(components_unloadable)
diddy_e2e_test(python_types)
diddy_e2e_test(config_typos)
# The installed SDK, used the way docs/writing-a-component.md tells a user to.
diddy_e2e_test(sdk_out_of_tree COST 9)
# An installed prefix moved elsewhere: its drivers and its robot profile (docs/cross-build.md).
diddy_e2e_test(installed_prefix_moved COST 5)

# The simulation loop over the bus.
diddy_e2e_test(sim_prototype_run SIMULATION_LOOP COST 8)
diddy_e2e_test(sim_lockstep_dropout SIMULATION_LOOP COST 6)
diddy_e2e_test(sim_realistic_run SIMULATION_LOOP COST 5)
diddy_e2e_test(late_samples SIMULATION_LOOP COST 52)
diddy_e2e_test(sim_route SIMULATION_LOOP COST 6)
diddy_e2e_test(sim_bad_input SIMULATION_LOOP COST 5)
diddy_e2e_test(sim_deadman SIMULATION_LOOP)
diddy_e2e_test(sim_noise SIMULATION_LOOP)
diddy_e2e_test(ctl_route_answers SIMULATION_LOOP)
diddy_e2e_test(ctl_goto_wait SIMULATION_LOOP COST 13)
diddy_e2e_test(sim_silent_sensor SIMULATION_LOOP COST 14)
diddy_e2e_test(sim_uncalibrated_compass SIMULATION_LOOP)
diddy_e2e_test(first_host_example SIMULATION_LOOP COST 9)
diddy_e2e_test(run_simulation_signals SIMULATION_LOOP COST 17)
diddy_e2e_test(run_simulation_two_runs SIMULATION_LOOP COST 9)
diddy_e2e_test(run_prototype_no_route NO_MULTICAST_ROUTE SIMULATION_LOOP)
diddy_e2e_test(readme_prototype_run SIMULATION_LOOP)
# A batch run: in one host, its event log, nothing on the bus; the same run as on the wire.
diddy_e2e_test(batch_run SIMULATION_LOOP COST 10)
# It reads the event log with LCM's Python lcm.EventLog, from the tests' venv (below).
set_property(TEST "e2e: batch_run" APPEND PROPERTY ENVIRONMENT DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
diddy_e2e_test(two_simulators COST 10)

# diddy-dbwriter: the whiteboard's one writer, fed by measurement-feeder (tests/unit/dbwriter).
diddy_e2e_test(dbwriter_ingest)
diddy_e2e_test(dbwriter_refusals)
diddy_e2e_test(dbwriter_faults)
diddy_e2e_test(dbwriter_status COST 7)

# The whiteboard: the simulation loop through diddy-dbwriter, and a replay from a log.
diddy_e2e_test(whiteboard_prototype_run SIMULATION_LOOP)
# A robot with a name: its channels, the writer, diddy-ctl --robot and diddy-trace (docs/bus-contract.md).
diddy_e2e_test(robot_named SIMULATION_LOOP COST 10)
diddy_e2e_test(robot_two_in_one_host COST 20)
diddy_e2e_test(fleet_one_world SIMULATION_LOOP COST 20)
diddy_e2e_test(fleet_sensors SIMULATION_LOOP COST 20)
diddy_e2e_test(fleet_traffic SIMULATION_LOOP COST 30)
# The traffic scenarios of docs/traffic.md in the real simulator, each a test of its own.
foreach(scenario fleet_head_on fleet_swap fleet_same_goal fleet_crossing fleet_idle_in_way fleet_failed_in_way)
  diddy_e2e_test(${scenario} SIMULATION_LOOP COST 15)
endforeach()
# Transport tasks through the dispatcher and the whiteboard (docs/tasks.md).
diddy_e2e_test(fleet_tasks SIMULATION_LOOP COST 30)
diddy_e2e_test(fleet_task_failed_robot SIMULATION_LOOP COST 15)
diddy_e2e_test(fleet_charging SIMULATION_LOOP COST 15)
# The fleet on three machines (network namespaces over veth), from one config with --only.
diddy_e2e_test(fleet_many_machines SIMULATION_LOOP COST 60)
diddy_e2e_test(whiteboard_replay SIMULATION_LOOP COST 54)
diddy_e2e_test(whiteboard_reload SIMULATION_LOOP)

# Hostile packets of every kind on every channel, against a live host and diddy-dbwriter.
diddy_e2e_test(fuzz_bus SIMULATION_LOOP COST 16)
diddy_e2e_test(adaptation_fallback SIMULATION_LOOP COST 26)
diddy_e2e_test(adaptation_low_battery SIMULATION_LOOP)
diddy_e2e_test(adaptation_range SIMULATION_LOOP COST 4)
diddy_e2e_test(adaptation_restart_failed COST 7)
diddy_e2e_test(adaptation_flapping SIMULATION_LOOP COST 7)
diddy_e2e_test(adaptation_mistakes SIMULATION_LOOP)
diddy_e2e_test(adaptation_idle)

# The robot profile on the fakes (components/fakes/fake_world) with the real drivers.
diddy_e2e_test(robot_fakes_route COST 41)
diddy_e2e_test(robot_deadman)

# diddy-ctl calibrate magnetometer: the turn, the fit, the file and the reload; and its mistakes.
diddy_e2e_test(calibrate_magnetometer SIMULATION_LOOP COST 41)
diddy_e2e_test(calibrate_mistakes SIMULATION_LOOP COST 46)

# diddy-ctl calibrate rotation and speed: the pathfinder's motor model measured in the
# simulator, written, merged and reloaded; and their mistakes.
diddy_e2e_test(calibrate_rotation SIMULATION_LOOP COST 20)
diddy_e2e_test(calibrate_speed SIMULATION_LOOP COST 15)
diddy_e2e_test(calibrate_motion_mistakes SIMULATION_LOOP COST 20)

# The control panel in a browser: Debian's chromium, headless, driven by Playwright from the
# venv scripts/browser-test-env.sh makes (scripts/run-tests.sh runs it before ctest), against
# the simulated robot in about 5x real time.
diddy_e2e_test(control_panel SIMULATION_LOOP COST 24)
set_property(TEST "e2e: control_panel" APPEND PROPERTY ENVIRONMENT
  DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
set_tests_properties("e2e: control_panel" PROPERTIES TIMEOUT 400)
diddy_e2e_test(control_panel_mistakes COST 11)
# The panel's map view: the map, obstacles dropped with the mouse, costmap, route and range cones.
diddy_e2e_test(control_panel_world SIMULATION_LOOP COST 20)
set_property(TEST "e2e: control_panel_world" APPEND PROPERTY ENVIRONMENT
  DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
# The same with a planning pathfinder: its costmap, a goal in a wall refused, its route drawn.
diddy_e2e_test(control_panel_planning SIMULATION_LOOP COST 12)
set_property(TEST "e2e: control_panel_planning" APPEND PROPERTY ENVIRONMENT
  DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
# The fleet view: a fleet's robots, its tasks, the filter by robot, a task added and cancelled.
diddy_e2e_test(control_panel_fleet COST 15)
set_property(TEST "e2e: control_panel_fleet" APPEND PROPERTY ENVIRONMENT
  DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
# The same against a real fleet in lockstep: two robots, traffic, the dispatcher, the writer.
diddy_e2e_test(control_panel_fleet_live SIMULATION_LOOP COST 40)
set_property(TEST "e2e: control_panel_fleet_live" APPEND PROPERTY ENVIRONMENT
  DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)

# The simulator on a map: walls that stop the robot, contacts counted, bad maps refused.
diddy_e2e_test(sim_map SIMULATION_LOOP COST 4)
# The pathfinder with a map: planned routes through the room and the warehouse, goals refused.
diddy_e2e_test(sim_planning SIMULATION_LOOP COST 4)
# Range sensors in the loop: an unknown box planned around, a robot boxed in; it reads the event log.
diddy_e2e_test(sim_avoidance SIMULATION_LOOP COST 4)
set_property(TEST "e2e: sim_avoidance" APPEND PROPERTY ENVIRONMENT DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
diddy_e2e_test(sim_back_off COST 45)
set_property(TEST "e2e: sim_back_off" APPEND PROPERTY ENVIRONMENT DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)
# Range measurements through the whiteboard, and the SQL of docs/whiteboard.md on them.
diddy_e2e_test(whiteboard_ranges SIMULATION_LOOP COST 4)
# Obstacles from config and from diddy-ctl obstacle; it reads a batch run's event log as batch_run does.
diddy_e2e_test(sim_obstacles SIMULATION_LOOP COST 4)
set_property(TEST "e2e: sim_obstacles" APPEND PROPERTY ENVIRONMENT DIDDY_BROWSER_VENV=${CMAKE_BINARY_DIR}/browser-venv)

# The navigation benchmark's trial in-process and as batch runs of the real components agree.
if(DIDDY_BUILD_BENCHMARKS)
  diddy_e2e_test(nav_bench_batch SIMULATION_LOOP COST 6)
  # The obstacle benchmark's smallest run: a map, a run without and one with an unknown box.
  diddy_e2e_test(nav_bench_obstacles SIMULATION_LOOP COST 4)
endif()
