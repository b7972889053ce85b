# in_host_delivery_tests: Bus::set_in_host_delivery for real, on a UDP multicast bus: own
# subscribers, a plain Bus (as lcm-spy or another process), a raw lcm_t (a process that is not a
# host), two in-host Buses publishing the same bytes, fragmented messages, bursts. memq:// has no
# echo to filter, so the program runs as ONE ctest in a network namespace of its own (a loopback
# that carries multicast), where its bus hears nobody else.
# (EchoFilter and WorkInFlight on their own are in unit_tests.)
add_executable(in_host_delivery_tests test_in_host_delivery.cpp)
target_link_libraries(in_host_delivery_tests PRIVATE diddy::host_core catch_main)
# The wrapper runs first, so ctest does not put the cross-build's emulator (qemu-user) before
# the program: the command names it itself (empty in a native build).
add_test(NAME "unit: in-host delivery (own network)"
  COMMAND ${PROJECT_SOURCE_DIR}/tests/e2e/in_private_network.sh ${CMAKE_CROSSCOMPILING_EMULATOR}
          $<TARGET_FILE:in_host_delivery_tests>)
set_tests_properties("unit: in-host delivery (own network)" PROPERTIES TIMEOUT 120)
