# Unit tests of the lane graphs (core/traffic: their files, their checks, routes, the deadlock
# bound of the shipped warehouse) and of the traffic component's logic on a kinematic fleet.
include(Catch)
add_executable(traffic_tests
  kinematic_fleet.cpp
  lane_drawings.cpp
  test_fleet_traffic.cpp
  test_lane_graph.cpp
  test_shipped_lanes.cpp)
target_link_libraries(traffic_tests PRIVATE traffic_logic catch_main)
target_compile_definitions(traffic_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
catch_discover_tests(traffic_tests TEST_PREFIX "traffic: ")
