# diddy-fleet-picture: a fleet run's true routes on its map (bench/README.md), drawn as the
# navigation benchmark draws its own.
add_executable(diddy-fleet-picture fleet_picture.cpp)
target_link_libraries(diddy-fleet-picture PRIVATE diddy_route_picture diddy::map CLI11::CLI11)
