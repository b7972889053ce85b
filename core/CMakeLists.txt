# The SDK: the headers a component includes, nothing to link but what they use.
add_library(diddy_sdk INTERFACE)
target_include_directories(diddy_sdk INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/sdk/include)
target_link_libraries(diddy_sdk INTERFACE diddy::lcmtypes spdlog::spdlog tomlplusplus::tomlplusplus)
add_library(diddy::sdk ALIAS diddy_sdk)

# The host's machinery, shared by diddy-host, diddy-ctl and the tests.
add_library(diddy_host_core STATIC
  host/bus.cpp
  host/component_host.cpp
  host/component_instance.cpp
  host/component_library.cpp
  host/executor.cpp
  host/host_config.cpp
  host/host_service.cpp
  host/lifecycle.cpp
  host/load_spec.cpp
  host/sim_clock.cpp)
target_include_directories(diddy_host_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/host)
target_link_libraries(diddy_host_core PUBLIC diddy::sdk lcm::lcm Threads::Threads ${CMAKE_DL_LIBS})
add_library(diddy::host_core ALIAS diddy_host_core)

# The whiteboard's schema and its reader: diddy-dbwriter writes it, the pathfinder reads it.
# Position-independent: the pathfinder component links it into its .so.
find_package(SQLite3 REQUIRED)
add_library(diddy_whiteboard STATIC whiteboard/schema.cpp whiteboard/whiteboard_reader.cpp)
target_include_directories(diddy_whiteboard PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/whiteboard)
target_link_libraries(diddy_whiteboard PUBLIC SQLite::SQLite3)
set_target_properties(diddy_whiteboard PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
target_compile_options(diddy_whiteboard PRIVATE -fno-gnu-unique)
add_library(diddy::whiteboard ALIAS diddy_whiteboard)
