add_executable(diddy-host diddy-host/main.cpp)
target_link_libraries(diddy-host PRIVATE diddy::host_core CLI11::CLI11)

add_executable(diddy-ctl diddy-ctl/main.cpp diddy-ctl/host_client.cpp diddy-ctl/output.cpp diddy-ctl/route_commands.cpp)
target_link_libraries(diddy-ctl PRIVATE diddy::host_core CLI11::CLI11 nlohmann_json::nlohmann_json)

# diddy-spy: lcm-spy with the diddy types, started the way that works on Debian 12's Java 17.
configure_file(diddy-spy/diddy-spy.in ${CMAKE_BINARY_DIR}/bin/diddy-spy @ONLY
  FILE_PERMISSIONS OWNER_READ OWNER_WRITE OWNER_EXECUTE GROUP_READ GROUP_EXECUTE WORLD_READ WORLD_EXECUTE)

add_executable(diddy-trace diddy-trace/main.cpp)
target_link_libraries(diddy-trace PRIVATE diddy::host_core CLI11::CLI11)
