# Unit tests of the control panel's logic (components/control_panel): the checks of what the
# page asks, the route it shows, the token, the state it is sent (a fleet's too), the map it draws (the shipped
# maps/, MAPS_DIR); without the bus or HTTP.
include(Catch)
add_executable(control_panel_tests
  test_panel_requests.cpp
  test_route_mirror.cpp
  test_access_token.cpp
  test_panel_model.cpp
  test_pending_replies.cpp
  test_library_list.cpp
  test_component_actions.cpp
  test_costmap_cells.cpp
  test_world_map.cpp
  test_fleet_view.cpp)
target_link_libraries(control_panel_tests PRIVATE control_panel_logic catch_main)
target_compile_definitions(control_panel_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
catch_discover_tests(control_panel_tests TEST_PREFIX "control panel: ")
