# The pathfinder's logic, free of LCM and of the SDK so the unit tests use it directly
# (tests/unit/pathfinder). It is linked into pathfinder.so, so it is built the way
# diddy_add_component builds a component: PIC, hidden symbols, no STB_GNU_UNIQUE.
add_library(pathfinder_logic STATIC
  angles.cpp
  estimator.cpp
  measurement.cpp
  measurement_grouper.cpp
  movement_state.cpp
  navigator.cpp
  pathfinder.cpp
  route.cpp
  saved_state.cpp
  stale_watch.cpp
  text.cpp)
target_include_directories(pathfinder_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pathfinder_logic PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(pathfinder_logic PRIVATE -fno-gnu-unique)
set_target_properties(pathfinder_logic PROPERTIES
  POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)

diddy_add_component(pathfinder SOURCES pathfinder_component.cpp LIBRARIES pathfinder_logic diddy::whiteboard)
