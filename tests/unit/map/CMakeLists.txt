# Unit tests of the map library (core/map): the grid, the pixel rule, the images, the YAML and
# its errors, the footprint check, and the shipped maps in maps/ (MAPS_DIR).
include(Catch)
add_executable(map_tests
  test_occupancy_grid.cpp
  test_pixel_value.cpp
  test_map_image.cpp
  test_map_yaml.cpp
  test_map_file.cpp
  test_footprint.cpp
  test_shipped_maps.cpp)
target_link_libraries(map_tests PRIVATE diddy::map catch_main)
target_include_directories(map_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temporary_directory.hpp
target_compile_definitions(map_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
catch_discover_tests(map_tests TEST_PREFIX "map: ")
