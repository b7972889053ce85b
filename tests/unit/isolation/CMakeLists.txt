# isolation_tests: ComponentHost with isolated instances, for real: diddy-child-host processes
# running the test components on a UDP multicast bus. The child hosts are other processes, so
# memq:// cannot reach them: the program runs as ONE ctest in a network namespace of its own
# (a loopback that carries multicast), where its bus hears nobody else.
# (The isolation's pure parts, test_child_protocol.cpp & co., are in unit_tests.)
add_executable(isolation_tests ../bus_probe.cpp test_isolated_host.cpp)
target_include_directories(isolation_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(isolation_tests PRIVATE diddy::host_core catch_main)
target_compile_definitions(isolation_tests PRIVATE
  TEST_COMPONENT_DIR="${TEST_COMPONENT_DIR}"
  CHILD_HOST_PROGRAM="$<TARGET_FILE:diddy-child-host>")
add_dependencies(isolation_tests diddy-child-host ${test_components})
add_test(NAME "unit: isolated instances (own network)"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/e2e/in_private_network.sh $<TARGET_FILE:isolation_tests>)
set_tests_properties("unit: isolated instances (own network)" PROPERTIES TIMEOUT 120)
