add_executable(diddy-host diddy-host/main.cpp diddy-host/batch_route.cpp)
target_link_libraries(diddy-host PRIVATE diddy::host_core diddy::host_client diddy_ctl_route CLI11::CLI11)
# The host starts it for every isolated instance; it lives beside diddy-host.
add_executable(diddy-child-host diddy-child-host/main.cpp)
target_link_libraries(diddy-child-host PRIVATE diddy::host_core CLI11::CLI11)
add_dependencies(diddy-host diddy-child-host)

# What diddy-ctl's commands and the calibrations share: the options before a command, how
# hosts and their components are shown, which instance is which, the exit codes, and the name
# the messages start with.
add_library(diddy_ctl_common STATIC diddy-ctl/global_options.cpp diddy-ctl/hardware_status.cpp diddy-ctl/output.cpp
  diddy-ctl/instance_lookup.cpp diddy-ctl/program_name.cpp)
target_include_directories(diddy_ctl_common PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/diddy-ctl)
target_link_libraries(diddy_ctl_common PUBLIC diddy::host_client CLI11::CLI11 nlohmann_json::nlohmann_json)

# The calibrations (docs/calibration.md): calibrate magnetometer (the turn, the fit's report, the
# file and the reload), calibrate rotation and speed (the pathfinder's motor model, its file and
# its update), and what they share: the setup, the drive, the robot paused, the recorder, the
# reload. A library of their own, with their command line, so that diddy-calibrate runs them and
# `diddy-ctl calibrate` too, and tests/unit/calibration can link them.
add_library(diddy_calibrate STATIC
  diddy-calibrate/bearing_check.cpp
  diddy-calibrate/calibrate_cli.cpp
  diddy-calibrate/calibrate_magnetometer.cpp
  diddy-calibrate/calibrate_rotation.cpp
  diddy-calibrate/calibrate_speed.cpp
  diddy-calibrate/calibration_report.cpp
  diddy-calibrate/calibration_setup.cpp
  diddy-calibrate/channel_recorders.cpp
  diddy-calibrate/drive_control.cpp
  diddy-calibrate/instance_reload.cpp
  diddy-calibrate/magnetometer_reload.cpp
  diddy-calibrate/motion_file.cpp
  diddy-calibrate/pathfinder_update.cpp
  diddy-calibrate/paused_component.cpp
  diddy-calibrate/turn_in_place.cpp)
target_include_directories(diddy_calibrate PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/diddy-calibrate)
target_link_libraries(diddy_calibrate PUBLIC diddy_ctl_common diddy::calibration)
add_executable(diddy-calibrate diddy-calibrate/main.cpp)
target_link_libraries(diddy-calibrate PRIVATE diddy_calibrate)

# goto and its --wait, with its arrival report: diddy-ctl's, and a batch run's in diddy-host.
add_library(diddy_ctl_route STATIC diddy-ctl/route_commands.cpp diddy-ctl/route_session.cpp diddy-ctl/route_watch.cpp)
target_link_libraries(diddy_ctl_route PUBLIC diddy_ctl_common)
add_executable(diddy-ctl diddy-ctl/main.cpp diddy-ctl/adaptation_command.cpp diddy-ctl/obstacle_command.cpp
  diddy-ctl/task_command.cpp diddy-ctl/traffic_command.cpp)
target_link_libraries(diddy-ctl PRIVATE diddy_ctl_route diddy_calibrate)

# diddy-spy: lcm-spy with the diddy types, started the way that works on Debian 12's Java 17.
# Only with the type jar (cmake/LcmSpySupport.cmake).
if(DIDDY_WITH_SPY)
  configure_file(diddy-spy/diddy-spy.in ${CMAKE_BINARY_DIR}/bin/diddy-spy @ONLY
    FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)
  # The installed copy finds the installed jar from where it lies itself, so the prefix
  # (cmake --install --prefix) can be anything and can move.
  block()
    file(RELATIVE_PATH jar_from_bin /bin /${DIDDY_INSTALL_JAVA_DIR}/diddy_lcmtypes.jar)
    set(DIDDY_LCMTYPES_JAR "$(dirname \"$(readlink -f \"$0\")\")/${jar_from_bin}")
    configure_file(diddy-spy/diddy-spy.in ${CMAKE_CURRENT_BINARY_DIR}/installed/diddy-spy @ONLY)
  endblock()
  install(PROGRAMS ${CMAKE_CURRENT_BINARY_DIR}/installed/diddy-spy DESTINATION bin)
endif()

add_executable(diddy-trace diddy-trace/main.cpp)
target_link_libraries(diddy-trace PRIVATE diddy::runtime CLI11::CLI11)

# diddy-dbwriter: the one process that writes the SQLite whiteboard. Its logic is a library
# of its own, so that tests/unit/dbwriter can link it.
add_library(diddy_dbwriter_logic STATIC
  diddy-dbwriter/loss_tracker.cpp
  diddy-dbwriter/writer_lock.cpp
  diddy-dbwriter/whiteboard_writer.cpp
  diddy-dbwriter/commit_loop.cpp
  diddy-dbwriter/writer_status.cpp)
target_include_directories(diddy_dbwriter_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/diddy-dbwriter)
target_link_libraries(diddy_dbwriter_logic PUBLIC diddy::whiteboard diddy::runtime spdlog::spdlog Threads::Threads)
add_executable(diddy-dbwriter diddy-dbwriter/main.cpp)
target_link_libraries(diddy-dbwriter PRIVATE diddy_dbwriter_logic CLI11::CLI11)

set(installed_programs diddy-host diddy-child-host diddy-ctl diddy-calibrate diddy-dbwriter diddy-trace)
# Any library of this project they link is found in the prefix's lib/ relative to bin/, so that
# the prefix can be moved or copied anywhere (docs/cross-build.md).
set_target_properties(${installed_programs} PROPERTIES INSTALL_RPATH "\$ORIGIN/../lib")
install(TARGETS ${installed_programs} RUNTIME DESTINATION bin)
