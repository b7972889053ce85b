# bus-fuzzer: hostile packets on the real bus, for end-to-end tests (not a ctest of its own).
add_executable(bus-fuzzer bus_fuzzer.cpp)
# tests/support: the types' fields and samples the packets are made from.
target_include_directories(bus-fuzzer PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_link_libraries(bus-fuzzer PRIVATE lcm::lcm diddy::lcmtypes CLI11::CLI11)
set_target_properties(bus-fuzzer PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# fake-motors-watch: kills a process once the fake board's motors run and times their stop
# (the deadman's end-to-end test).
add_executable(fake-motors-watch fake_motors_watch.cpp)
target_link_libraries(fake-motors-watch PRIVATE diddy::runtime diddy::lcmtypes CLI11::CLI11)
set_target_properties(fake-motors-watch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

# isolation-probe: crashes the crasher, reads the sequence counter, pings the echo component
# (the isolation's end-to-end tests and bench/isolation).
add_executable(isolation-probe isolation_probe.cpp)
target_link_libraries(isolation-probe PRIVATE diddy::runtime diddy::lcmtypes CLI11::CLI11)
set_target_properties(isolation-probe PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
