# Unit tests of the host protocol's bus-free client side (core/host_client): the request
# builder and reply matching every client uses, a component's status as JSON, and discovery.
include(Catch)
add_executable(host_client_tests test_host_request.cpp test_component_json.cpp)
target_link_libraries(host_client_tests PRIVATE diddy::host_protocol catch_main)
catch_discover_tests(host_client_tests TEST_PREFIX "host client: ")

# discover() on an in-process bus (memq://), against fake hosts.
add_executable(host_discover_tests test_discover.cpp)
target_link_libraries(host_discover_tests PRIVATE diddy::host_client catch_main)
catch_discover_tests(host_discover_tests TEST_PREFIX "host client: ")
