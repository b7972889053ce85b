# Benchmarks: not tests, never in ctest. `bench/run.sh` builds and runs them (see bench/README.md).
# navigation/'s trial library is also the pathfinder trial tests', so it is there without the
# benchmarks too (-DDIDDY_BUILD_BENCHMARKS=OFF, as the cross-build for the Pi has it).
# The benchmarks' statistics (common/percentile.hpp), one convention for every figure; also
# without the benchmarks, for its unit tests.
add_library(diddy_bench_stats STATIC common/percentile.cpp)
target_include_directories(diddy_bench_stats PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)

# The line a route's report says it arrived with (diddy-bench's sim_batch reads a batch run's
# figures from it); a library of its own for its unit tests, also without the benchmarks.
add_library(diddy_bench_route_arrival STATIC diddy-bench/route_arrival_line.cpp)
target_include_directories(diddy_bench_route_arrival PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/diddy-bench)
target_link_libraries(diddy_bench_route_arrival PUBLIC tomlplusplus::tomlplusplus)

# Starting a program as a child process and waiting for it: diddy-bench's hosts, and the
# navigation benchmark's batch runs.
add_library(diddy_bench_process STATIC common/child_process.cpp)
target_include_directories(diddy_bench_process PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/common)

add_subdirectory(navigation)
add_subdirectory(limit)
if(NOT DIDDY_BUILD_BENCHMARKS)
  return()
endif()
add_subdirectory(components)
add_subdirectory(planning)
add_subdirectory(fleet)

# diddy-bench drives real diddy-hosts; it talks to them with diddy-ctl's HostClient.
add_executable(diddy-bench
  diddy-bench/main.cpp
  diddy-bench/adaptation_scenario.cpp
  diddy-bench/bench_setup.cpp
  diddy-bench/deadman_scenario.cpp
  diddy-bench/footprint_scenario.cpp
  diddy-bench/hop_samples.cpp
  diddy-bench/hop_scenario.cpp
  diddy-bench/host_control.cpp
  diddy-bench/host_process.cpp
  diddy-bench/hw_io_scenario.cpp
  diddy-bench/isolation_scenario.cpp
  diddy-bench/process_usage.cpp
  diddy-bench/raw_lcm_hop.cpp
  diddy-bench/reload_scenario.cpp
  diddy-bench/results_report.cpp
  diddy-bench/route_watch.cpp
  diddy-bench/sim_batch_scenario.cpp
  diddy-bench/sim_latency_scenario.cpp
  diddy-bench/sim_limit_scenario.cpp
  diddy-bench/sim_lockstep_scenario.cpp
  diddy-bench/sim_loop.cpp
  diddy-bench/dbwriter_process.cpp
  diddy-bench/sim_whiteboard_scenario.cpp
  diddy-bench/sqlite_raw_scenario.cpp
  diddy-bench/wb_commit_latency_scenario.cpp
  diddy-bench/wb_ingest_lcm_scenario.cpp
  diddy-bench/wb_ingest_scenario.cpp
  diddy-bench/wb_step_scenario.cpp
  diddy-bench/whiteboard_bench.cpp)
target_include_directories(diddy-bench PRIVATE common)
# diddy_dbwriter_logic: the in-process ingest drives the dbwriter's WhiteboardWriter, CommitLoop
# and IngestQueue directly (it brings SQLite and the whiteboard's schema along).
# diddy_hardware and the fakes: hw_io drives the XLoBorg and motor drivers' logic on the fakes in-process.
# diddy_limit_loop: sim_limit, the prototype run's logic in one thread, from config/prototype-run.toml.
target_compile_definitions(diddy-bench PRIVATE DIDDY_PROTOTYPE_CONFIG="${PROJECT_SOURCE_DIR}/config/prototype-run.toml")
target_link_libraries(diddy-bench PRIVATE diddy_bench_stats diddy_bench_process diddy_bench_route_arrival diddy_limit_loop diddy_host_client diddy_dbwriter_logic diddy_hardware diddy::hw_fakes
  CLI11::CLI11 nlohmann_json::nlohmann_json)
# Building diddy-bench builds everything it runs, the simulation loop's components included.
# (diddy-host brings diddy-child-host, which runs its isolated instances.)
add_dependencies(diddy-bench diddy-host diddy-child-host diddy-dbwriter command_log bench_sender bench_receiver
  bench_crasher magnetometer accelerometer pathfinder robot simulator adaptation thunderborg fake_world)

# hot-paths: ns per token, per queued message, per failed wire send (bench/README.md).
add_executable(hot-paths hot_paths/hot_paths.cpp)
target_link_libraries(hot-paths PRIVATE diddy_bench_stats diddy::host_core)

# range-sim-bench: the simulated UltraBorg's microseconds per step on the shipped maps (bench/README.md).
add_executable(range-sim-bench range_sim/range_sim.cpp)
target_compile_definitions(range-sim-bench PRIVATE DIDDY_MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
target_link_libraries(range-sim-bench PRIVATE diddy_bench_stats simulator_logic)
