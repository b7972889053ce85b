# Unit tests of the map library (core/map): the grid, the pixel rule, the images, the YAML and
# its errors, the footprint check, rays and range sensors' cones, and the shipped maps in maps/
# (MAPS_DIR).
include(Catch)
add_executable(map_tests
  test_occupancy_grid.cpp
  test_pixel_value.cpp
  test_map_image.cpp
  test_map_yaml.cpp
  test_map_file.cpp
  test_footprint.cpp
  test_obstacles.cpp
  test_grid_ray.cpp
  test_cone_rays.cpp
  test_shipped_maps.cpp)
target_link_libraries(map_tests PRIVATE diddy::map catch_main)
target_include_directories(map_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)  # temporary_directory.hpp
target_compile_definitions(map_tests PRIVATE MAPS_DIR="${PROJECT_SOURCE_DIR}/maps")
catch_discover_tests(map_tests TEST_PREFIX "map: ")

# The committed maps are the script's output (Python, so not run again under qemu: the name
# ends in .py, which scripts/cross-build-arm64.sh leaves out).
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME "map: the shipped maps are byte for byte those of make-maps.py"
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/check_make_maps.py)
