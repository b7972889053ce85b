add_executable(diddy-host diddy-host/main.cpp)
target_link_libraries(diddy-host PRIVATE diddy::host_core CLI11::CLI11)

# The client side of the host protocol: diddy-ctl and the benchmarks use it.
add_library(diddy_host_client STATIC diddy-ctl/host_client.cpp)
target_include_directories(diddy_host_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/diddy-ctl)
target_link_libraries(diddy_host_client PUBLIC diddy::host_core)

add_executable(diddy-ctl diddy-ctl/main.cpp diddy-ctl/output.cpp diddy-ctl/route_commands.cpp)
target_link_libraries(diddy-ctl PRIVATE diddy_host_client CLI11::CLI11 nlohmann_json::nlohmann_json)

# diddy-spy: lcm-spy with the diddy types, started the way that works on Debian 12's Java 17.
configure_file(diddy-spy/diddy-spy.in ${CMAKE_BINARY_DIR}/bin/diddy-spy @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

add_executable(diddy-trace diddy-trace/main.cpp)
target_link_libraries(diddy-trace PRIVATE diddy::host_core CLI11::CLI11)

# diddy-dbwriter: the one process that writes the SQLite whiteboard. Its logic is a library
# of its own, so that tests/unit/dbwriter can link it.
add_library(diddy_dbwriter_logic STATIC
  diddy-dbwriter/loss_tracker.cpp
  diddy-dbwriter/writer_lock.cpp
  diddy-dbwriter/whiteboard_writer.cpp
  diddy-dbwriter/commit_loop.cpp)
target_include_directories(diddy_dbwriter_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/diddy-dbwriter)
target_link_libraries(diddy_dbwriter_logic PUBLIC diddy::whiteboard diddy::lcmtypes spdlog::spdlog Threads::Threads)
add_executable(diddy-dbwriter diddy-dbwriter/main.cpp)
target_link_libraries(diddy-dbwriter PRIVATE diddy_dbwriter_logic diddy::host_core CLI11::CLI11)
