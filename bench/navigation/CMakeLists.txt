# diddy-nav-bench: the navigation's success rate on realistic sensors (main.cpp), from seeded
# in-process lockstep runs of the simulator's and the pathfinder's logic (navigation_trial).
add_library(diddy_navigation_trial STATIC navigation_trial.cpp)
target_include_directories(diddy_navigation_trial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diddy_navigation_trial PUBLIC pathfinder_logic simulator_logic magnetometer_logic diddy::calibration)

if(DIDDY_BUILD_BENCHMARKS)
  add_executable(diddy-nav-bench main.cpp)
  target_link_libraries(diddy-nav-bench PRIVATE diddy_bench_stats diddy_navigation_trial CLI11::CLI11 nlohmann_json::nlohmann_json)
endif()
