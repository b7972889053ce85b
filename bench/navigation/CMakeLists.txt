# diddy-nav-bench: the navigation's success rate on realistic sensors (main.cpp), from seeded
# in-process lockstep runs of the simulator's and the pathfinder's logic (navigation_trial).
add_library(diddy_navigation_trial STATIC navigation_trial.cpp warehouse_round.cpp)
target_include_directories(diddy_navigation_trial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diddy_navigation_trial PUBLIC pathfinder_logic simulator_logic magnetometer_logic range_logic
  diddy::calibration)

# --obstacles' starts, goals and unknown boxes (obstacle_scenario); also without the
# benchmarks, for its unit tests (tests/unit/bench).
add_library(diddy_obstacle_scenario STATIC obstacle_scenario.cpp)
target_include_directories(diddy_obstacle_scenario PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diddy_obstacle_scenario PUBLIC diddy::planning diddy::map)

if(DIDDY_BUILD_BENCHMARKS)
  # --batch: each trial a batch run of the real components in diddy-host (batch_trial);
  # --obstacles: the benchmark on the maps, batch runs with range sensors, read from their
  # event logs (LCM's C API) and drawn with libpng.
  find_package(PNG REQUIRED)
  # The pictures of routes on a map, also bench/fleet's.
  add_library(diddy_route_picture STATIC route_picture.cpp)
  target_include_directories(diddy_route_picture PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(diddy_route_picture PUBLIC diddy::map PRIVATE PNG::PNG)
  add_executable(diddy-nav-bench main.cpp batch_trial.cpp localisation_benchmark.cpp shove_benchmark.cpp obstacle_benchmark.cpp obstacle_trial.cpp
    truth_log.cpp)
  target_include_directories(diddy-nav-bench PRIVATE ${PROJECT_SOURCE_DIR}/apps/diddy-ctl)  # exit_codes.hpp
  target_link_libraries(diddy-nav-bench PRIVATE diddy_bench_stats diddy_bench_process diddy_navigation_trial
    diddy_obstacle_scenario diddy_route_picture diddy::lcmtypes lcm::lcm CLI11::CLI11 nlohmann_json::nlohmann_json)
  target_compile_definitions(diddy-nav-bench PRIVATE DIDDY_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
  add_dependencies(diddy-nav-bench diddy-host magnetometer accelerometer pathfinder range robot simulator)
endif()
