# The SDK: the headers a component includes, nothing to link but what they use. Installed
# and exported as diddy::sdk (cmake/DiddyPackage.cmake), so that the same name works in this
# tree and for a component built against the installed SDK.
add_library(diddy_sdk INTERFACE)
file(GLOB sdk_headers CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include/diddy/*.h*)
target_sources(diddy_sdk INTERFACE FILE_SET HEADERS BASE_DIRS ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include FILES ${sdk_headers})
target_link_libraries(diddy_sdk INTERFACE diddy::lcmtypes spdlog::spdlog tomlplusplus::tomlplusplus)
# The standard the host is built with, for a component whose project sets none.
target_compile_features(diddy_sdk INTERFACE cxx_std_20)
set_target_properties(diddy_sdk PROPERTIES EXPORT_NAME sdk)
add_library(diddy::sdk ALIAS diddy_sdk)

# What every diddy program uses: the LCM bus (typed, checked), the default URL, the wall
# clock, the signal wait, and the follower that refuses implausible times.
add_library(diddy_runtime STATIC
  runtime/bus.cpp
  runtime/echo_filter.cpp
  runtime/event_log_writer.cpp
  runtime/lcm_url.cpp
  runtime/time_follower.cpp
  runtime/wire_sender.cpp
  runtime/work_in_flight.cpp)
target_include_directories(diddy_runtime PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/runtime)
target_link_libraries(diddy_runtime PUBLIC diddy::sdk lcm::lcm Threads::Threads)
add_library(diddy::runtime ALIAS diddy_runtime)

# The host's machinery: loader, life-cycle, executors, host protocol, and (isolation/) the
# child hosts of isolated instances. Only diddy-host, diddy-child-host and their tests use it.
add_library(diddy_host_core STATIC
  host/batch_run.cpp
  host/component_directories.cpp
  host/component_host.cpp
  host/component_instance.cpp
  host/component_library.cpp
  host/executor.cpp
  host/shared_thread.cpp
  host/followed_simulator.cpp
  host/host_config.cpp
  host/host_service.cpp
  host/instance_name.cpp
  host/isolation/child_connection.cpp
  host/isolation/child_host.cpp
  host/isolation/child_process.cpp
  host/isolation/child_protocol.cpp
  host/isolation/isolated_instance.cpp
  host/isolation/isolation_settings.cpp
  host/isolation/restart_policy.cpp
  host/lifecycle.cpp
  host/load_list.cpp
  host/load_spec.cpp
  host/origin_dependencies.cpp
  host/sim_clock.cpp)
target_include_directories(diddy_host_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host)
target_link_libraries(diddy_host_core PUBLIC diddy::runtime ${CMAKE_DL_LIBS})
add_library(diddy::host_core ALIAS diddy_host_core)

# The host protocol's client side free of the bus, for programs and components alike (hence
# built unloadable): one way to build a request and match its replies (HostRequester), and a
# component's status as JSON. The control panel and the adaptation component link it.
diddy_add_logic_library(diddy_host_protocol
  SOURCES host_client/component_json.cpp host_client/host_request.cpp
  LIBRARIES diddy::sdk nlohmann_json::nlohmann_json Threads::Threads
  INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/host_client)
add_library(diddy::host_protocol ALIAS diddy_host_protocol)

# The other side of the host protocol on a runtime::Bus: finds hosts, sends them requests,
# collects their replies and statuses (and diddy-dbwriter's). diddy-ctl and the benchmarks use it.
add_library(diddy_host_client STATIC host_client/host_client.cpp)
target_include_directories(diddy_host_client PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host_client)
target_link_libraries(diddy_host_client PUBLIC diddy::host_protocol diddy::runtime)
add_library(diddy::host_client ALIAS diddy_host_client)

# The whiteboard's schema and its readers: diddy-dbwriter writes it, the pathfinder reads its
# measurements and the dispatcher its tasks (linked into pathfinder.so, hence built to be unloadable).
find_package(SQLite3 REQUIRED)
diddy_add_logic_library(diddy_whiteboard
  SOURCES whiteboard/schema.cpp whiteboard/whiteboard_reader.cpp whiteboard/task_reader.cpp
  LIBRARIES SQLite::SQLite3
  INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/whiteboard)
add_library(diddy::whiteboard ALIAS diddy_whiteboard)

# The calibrations: the fits' maths (diddy-ctl calibrate) and the calibration file that
# diddy-ctl writes and components read (linked into magnetometer.so, hence built unloadable).
find_package(Eigen3 REQUIRED NO_MODULE)
diddy_add_logic_library(diddy_calibration
  SOURCES
    calibration/calibration_file.cpp
    calibration/circle_fit.cpp
    calibration/ellipse_fit.cpp
    calibration/fit_verdict.cpp
    calibration/magnetometer_calibration.cpp
    calibration/magnetometer_fit.cpp
    calibration/motion_calibration.cpp
    calibration/turn_coverage.cpp
  LIBRARIES diddy::sdk Eigen3::Eigen
  INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/calibration)
add_library(diddy::calibration ALIAS diddy_calibration)

# Maps in the ROS map_server convention (a YAML file and a PGM or PNG image), as occupancy
# grids: the simulator's world, the costmap's base layer and the panel's picture; and the rays
# of range sensors' cones cast on them. Linked into components, hence built unloadable. yaml-cpp and libpng are Debian's (scripts/bootstrap.sh).
find_package(yaml-cpp REQUIRED)
find_package(PNG REQUIRED)
diddy_add_logic_library(diddy_map
  SOURCES
    map/cone_rays.cpp
    map/footprint.cpp
    map/grid_ray.cpp
    map/map_file.cpp
    map/map_image.cpp
    map/map_yaml.cpp
    map/obstacles.cpp
    map/occupancy_grid.cpp
    map/pgm_image.cpp
    map/pixel_value.cpp
    map/png_image.cpp
  LIBRARIES yaml-cpp PNG::PNG fmt::fmt
  INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/map)
add_library(diddy::map ALIAS diddy_map)

# The costmap (the map inflated by the robot's size, plus what the range sensors mark and
# clear) and the grid planner on it (A*, then string pulling): the pathfinder's, hence built
# unloadable. docs/planning.md describes them. (fmt::fmt: its messages; spdlog brings it.)
diddy_add_logic_library(diddy_planning
  SOURCES
    planning/any_angle.cpp
    planning/costmap.cpp
    planning/grid_planner.cpp
    planning/grid_search.cpp
    planning/plan_refusal.cpp
    planning/range_cone.cpp
    planning/shortest_route.cpp
  LIBRARIES diddy::map fmt::fmt
  INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/planning)
add_library(diddy::planning ALIAS diddy_planning)

# The lane graphs a fleet drives on (maps/*.lanes.toml): read, built, checked against their map,
# and routed on. The traffic component's, hence built unloadable. docs/traffic.md describes them.
diddy_add_logic_library(diddy_lanes
  SOURCES traffic/lane_file.cpp traffic/lane_graph.cpp traffic/lane_routes.cpp
  LIBRARIES diddy::planning tomlplusplus::tomlplusplus fmt::fmt
  INCLUDE_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/traffic)
add_library(diddy::lanes ALIAS diddy_lanes)
