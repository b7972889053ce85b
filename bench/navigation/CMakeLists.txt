# diddy-nav-bench: the navigation's success rate on realistic sensors (main.cpp), from seeded
# in-process lockstep runs of the simulator's and the pathfinder's logic (navigation_trial).
add_library(diddy_navigation_trial STATIC navigation_trial.cpp)
target_include_directories(diddy_navigation_trial PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(diddy_navigation_trial PUBLIC pathfinder_logic simulator_logic magnetometer_logic diddy::calibration)

if(DIDDY_BUILD_BENCHMARKS)
  # --batch: each trial a batch run of the real components in diddy-host (batch_trial).
  add_executable(diddy-nav-bench main.cpp batch_trial.cpp)
  target_include_directories(diddy-nav-bench PRIVATE ${PROJECT_SOURCE_DIR}/apps/diddy-ctl)  # exit_codes.hpp
  target_link_libraries(diddy-nav-bench PRIVATE diddy_bench_stats diddy_bench_process diddy_navigation_trial
    CLI11::CLI11 nlohmann_json::nlohmann_json)
  add_dependencies(diddy-nav-bench diddy-host magnetometer accelerometer pathfinder robot simulator)
endif()
