// Obstacles the robot's map does not have: [simulator] obstacles, boxes placed and taken away
// while the simulator runs, a robot that meets one, and the obstacles kept across a reload.
#include "obstacle_world.hpp"
#include "saved_state.hpp"
#include "settings_from_config.hpp"
#include "simulated_robot.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace diddy::simulator;
using diddy::map::Box;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

const std::string kArena = std::string(MAPS_DIR) + "/arena.yaml";
const std::string kOnArena = "map = '" + kArena + "'\n";

}  // namespace

TEST_CASE("obstacles: [simulator] obstacles are boxes in the world, not in the map") {
    const SimulatorSettings settings = settings_from_config(config(kOnArena + "obstacles = [[3.0, 0.5, 3.5, 1.5], [5, 5, 6, 6]]\n"));
    REQUIRE(settings.obstacles.size() == 2);
    CHECK(settings.obstacles[0] == Box{"obstacle-1", 3.0, 0.5, 3.5, 1.5});
    CHECK(settings.obstacles[1].name == "obstacle-2");
    CHECK(settings.world->occupancy_at({3.2, 1.0}) == diddy::map::Occupancy::occupied);
    CHECK(settings.map->occupancy_at({3.2, 1.0}) == diddy::map::Occupancy::free);
    // Without obstacles the world is the map itself.
    const SimulatorSettings plain = settings_from_config(config(kOnArena));
    CHECK(plain.world == plain.map);
}

TEST_CASE("obstacles: an obstacle without a map, beyond it, empty or on the start is refused with the fix") {
    CHECK_THROWS_WITH(settings_from_config(config("obstacles = [[3, 0.5, 3.5, 1.5]]\n")),
                      Catch::Contains("config [simulator] obstacles: obstacles need a map") &&
                          Catch::Contains("map = \"maps/arena.yaml\""));
    CHECK_THROWS_WITH(settings_from_config(config(kOnArena + "obstacles = [[3, 0.5, 3.5, 1.5], [9, 9, 11, 9.5]]\n")),
                      Catch::Contains("obstacles entry 2: box (9, 9)-(11, 9.5) reaches beyond the map, which spans x [0, 10] y [0, 10]"));
    CHECK_THROWS_WITH(settings_from_config(config(kOnArena + "obstacles = [[4, 4, 3, 5]]\n")),
                      Catch::Contains("is empty: give the lower-left corner first"));
    CHECK_THROWS_WITH(settings_from_config(config(kOnArena + "obstacles = [[0.9, 0.9, 1.2, 1.2]]\n")),
                      Catch::Contains("obstacles entry 1: box (0.9, 0.9)-(1.2, 1.2) covers the robot's start pose (1, 1): "
                                      "move the obstacle or start_x/start_y"));
    CHECK_THROWS_WITH(settings_from_config(config(kOnArena + "obstacles = [[1, 2, 3]]\n")),
                      Catch::Contains("entry 1 is not a list of 4 numbers"));
}

TEST_CASE("obstacles: placed and taken away at run time, named, never on the robot") {
    const SimulatorSettings settings = settings_from_config(config(kOnArena + "obstacles = [[3, 0.5, 3.5, 1.5]]\n"));
    ObstacleWorld world(settings.map, settings.obstacles);
    const diddy::map::Pose robot{1.0, 1.0, 90.0};
    auto placed = world.add({"", 5.0, 5.0, 5.5, 5.5}, settings.footprint, robot);
    CHECK(placed.accepted);
    CHECK(placed.message == "obstacle obstacle-2 placed: box (5, 5)-(5.5, 5.5)");
    CHECK(world.world()->occupancy_at({5.2, 5.2}) == diddy::map::Occupancy::occupied);

    auto on_robot = world.add({"chair", 0.8, 0.8, 1.1, 1.1}, settings.footprint, robot);
    CHECK_FALSE(on_robot.accepted);
    CHECK(on_robot.message == "obstacle chair: box (0.8, 0.8)-(1.1, 1.1) would cover the robot, at (1.00, 1.00): "
                              "place it beside the robot");
    CHECK_FALSE(world.add({"obstacle-1", 7, 7, 8, 8}, settings.footprint, robot).accepted);
    CHECK_THAT(world.add({"obstacle-1", 7, 7, 8, 8}, settings.footprint, robot).message,
               Catch::Contains("named obstacle-1 is there already"));
    CHECK_THAT(world.add({"two words", 7, 7, 8, 8}, settings.footprint, robot).message,
               Catch::Contains("is not 1 to 64 printable characters"));
    CHECK_THAT(world.add({"far", 7, 7, 18, 8}, settings.footprint, robot).message, Catch::Contains("beyond the map"));

    CHECK(world.remove("obstacle-1").accepted);
    CHECK(world.world()->occupancy_at({3.2, 1.0}) == diddy::map::Occupancy::free);
    CHECK(world.world()->occupancy_at({5.2, 5.2}) == diddy::map::Occupancy::occupied);
    CHECK(world.remove("nothing").message == "no obstacle named 'nothing'; the world has obstacle-2");
    CHECK(world.clear().message == "1 obstacle taken away");
    CHECK(world.world() == settings.map);
    CHECK(world.remove("obstacle-2").message == "no obstacle named 'obstacle-2'; the world has none");
}


TEST_CASE("obstacles: a box over any robot of a world is refused, naming the robot") {
    const SimulatorSettings settings = settings_from_config(config(kOnArena));
    ObstacleWorld world(settings.map, settings.obstacles);
    const std::vector<ObstacleWorld::PlacedRobot> robots{{"r1", {1.0, 1.0, 90.0}}, {"r2", {3.0, 1.0, 0.0}}};
    auto on_second = world.add({"crate", 2.9, 0.9, 3.2, 1.2}, settings.footprint, robots);
    CHECK_FALSE(on_second.accepted);
    CHECK(on_second.message == "obstacle crate: box (2.9, 0.9)-(3.2, 1.2) would cover robot r2, at (3.00, 1.00): "
                               "place it beside robot r2");
    CHECK(world.add({"crate", 2.0, 0.9, 2.3, 1.2}, settings.footprint, robots).accepted);  // between them
}

TEST_CASE("obstacles: a robot meets an obstacle placed in its way, and the contact is counted") {
    SimulatorSettings settings = settings_from_config(config(kOnArena + "start_x = 2.0\nstart_y = 5.0\n"));
    settings.dynamics.top_speed_mps = 0.5;
    settings.dynamics.acceleration_mps2 = 1.0;
    SimulatedRobot robot(settings);  // facing east
    ObstacleWorld world(settings.map, {});
    REQUIRE(world.add({"parcel", 3.0, 4.5, 3.4, 5.5}, settings.footprint, {2.0, 5.0, 90.0}).accepted);
    robot.set_world(world.world());
    robot.set_power({100, 100});
    for (int step = 0; step < 1000; ++step) robot.advance();
    CHECK(robot.pose().x_m + 0.12 <= 3.0 + 1e-9);
    CHECK(robot.pose().x_m > 2.7);
    CHECK(robot.contacts() == 1);
}

TEST_CASE("obstacles: the saved state keeps the world's obstacles and the contact count") {
    SavedState state;
    state.robot.contacts = 3;
    state.obstacles = std::vector<Box>{{"parcel", 3.0, 4.5, 3.4, 5.5}};
    const SavedState back = saved_state_from_json(to_json(state));
    CHECK(back.robot.contacts == 3);
    REQUIRE(back.obstacles);
    CHECK(*back.obstacles == *state.obstacles);
    SavedState without;
    CHECK_FALSE(saved_state_from_json(to_json(without)).obstacles);
}
