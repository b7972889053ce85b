// The simulator on a map: [simulator] map and the footprint keys, the start pose checked on the
// map, and a robot that drives into a wall stopping at it, the contact counted.
#include "settings_from_config.hpp"
#include "simulated_robot.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace diddy::simulator;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

const std::string kArena = std::string(MAPS_DIR) + "/arena.yaml";

}  // namespace

TEST_CASE("world map: no map by default, the DiddyBorg's footprint") {
    const SimulatorSettings settings = settings_from_config(config(""));
    CHECK_FALSE(settings.world);
    CHECK(settings.footprint.length == 0.24);
    CHECK(settings.footprint.width == 0.20);
}

TEST_CASE("world map: [simulator] map loads the map, and the start pose is checked on it") {
    const SimulatorSettings settings =
        settings_from_config(config("map = '" + kArena + "'\nfootprint_length_m = 0.3\nfootprint_width_m = 0.25\n"));
    REQUIRE(settings.world);
    CHECK(settings.world->width() == 200);
    CHECK(settings.world_file == kArena);
    CHECK(settings.footprint.length == 0.3);
    // The arena's border wall is 0.10 m thick: a robot centred 0.05 m from the edge stands in it.
    CHECK_THROWS_WITH(settings_from_config(config("map = '" + kArena + "'\nstart_x = 0.05\n")),
                      Catch::Contains("config [simulator] map = \"" + kArena + "\": start pose (0.05, 1.00) is inside a wall") &&
                          Catch::Contains("move start_x/start_y or edit the map"));
    CHECK_THROWS_WITH(settings_from_config(config("map = 'no/such/map.yaml'\n")),
                      Catch::Contains("config [simulator] map = \"no/such/map.yaml\": ") && Catch::Contains("not found"));
    CHECK_THROWS_WITH(settings_from_config(config("map = '" + kArena + "'\nfootprint_width_m = 0\n")),
                      Catch::Contains("footprint_width_m"));
}

TEST_CASE("world map: a robot driving into a wall stops at it, and the contact is counted once") {
    SimulatorSettings settings = settings_from_config(config("map = '" + kArena + "'\nstart_x = 9.0\nstart_y = 5.0\n"));
    settings.dynamics.top_speed_mps = 0.5;  // there within seconds
    settings.dynamics.acceleration_mps2 = 1.0;
    settings.dynamics.braking_mps2 = 1.0;
    SimulatedRobot robot(settings);  // facing east (90), the wall at x = 9.9
    robot.set_power({100, 100});
    for (int step = 0; step < 1000; ++step) robot.advance();
    const Pose pose = robot.pose();
    // The footprint's front edge (0.12 m ahead of its centre) is at the wall's face, not in it.
    CHECK(pose.x_m + 0.12 <= 9.9 + 1e-9);
    CHECK(pose.x_m > 9.6);
    CHECK(pose.velocity_mps == 0.0);
    CHECK(robot.contacts() == 1);
    REQUIRE(robot.contact());
    CHECK(robot.contact()->center.x > 9.9);
    // Backing away ends the contact; driving on again is a second one.
    robot.set_power({-100, -100});
    for (int step = 0; step < 100; ++step) robot.advance();
    CHECK_FALSE(robot.contact());
    CHECK(robot.pose().x_m < pose.x_m);
    INFO("backed away to x " << robot.pose().x_m);
    robot.set_power({100, 100});
    for (int step = 0; step < 1000; ++step) robot.advance();
    INFO("then drove to x " << robot.pose().x_m << " at " << robot.pose().velocity_mps << " m/s");
    CHECK(robot.contacts() == 2);
}

TEST_CASE("world map: without a map the robot drives through where the walls would be") {
    SimulatorSettings settings = settings_from_config(config("start_x = 9.0\nstart_y = 5.0\n"));
    settings.dynamics.top_speed_mps = 0.5;
    settings.dynamics.acceleration_mps2 = 1.0;
    settings.dynamics.braking_mps2 = 1.0;
    SimulatedRobot robot(settings);
    robot.set_power({100, 100});
    for (int step = 0; step < 1000; ++step) robot.advance();
    CHECK(robot.pose().x_m > 10.0);
    CHECK(robot.contacts() == 0);
}
