// The other robots of a world in a range sensor's view (robot_ray.hpp): a ray reflects off the
// face of a robot's rectangle it enters, nearer than the wall behind it, with the incidence the
// grazing limit judges; a robot never sees itself.
#include "range_model.hpp"
#include "range_test_world.hpp"
#include "robot_ray.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace diddy::simulator;
using diddy::simulator::test::facing_east;
using diddy::simulator::test::TestWorld;

namespace {

const diddy::map::Footprint kFootprint{0.24, 0.20};

RangeModelParameters noiseless() {
    RangeModelParameters model;
    model.noise_sd_m = 0.0;
    return model;
}

}  // namespace

TEST_CASE("robot ray: a ray east meets a robot facing north on its side, head on") {
    const auto grid = TestWorld(5.0, 5.0).grid();
    // The other robot at (2, 1) facing north: its west side is the face at x = 1.90.
    const auto hit = cast_ray_at_bodies(grid, kFootprint, {{2.0, 1.0, 0.0}}, {1.0, 1.0}, 0.0, 4.0);
    REQUIRE(hit);
    CHECK(hit->distance_m == Approx(0.90));
    CHECK(hit->cos_incidence == Approx(1.0));
    CHECK(hit->cell == grid.unbounded_cell_at({1.90, 1.0}));
    // Facing east, its tail is met instead: 0.12 m from its centre.
    CHECK(cast_ray_at_bodies(grid, kFootprint, {{2.0, 1.0, 90.0}}, {1.0, 1.0}, 0.0, 4.0)->distance_m == Approx(0.88));
}

TEST_CASE("robot ray: a miss, one out of range, a grazing one, and a ray from inside see nothing or glance") {
    const auto grid = TestWorld(5.0, 5.0).grid();
    CHECK_FALSE(cast_ray_at_bodies(grid, kFootprint, {{2.0, 1.5, 0.0}}, {1.0, 1.0}, 0.0, 4.0));  // passes below it
    CHECK_FALSE(cast_ray_at_bodies(grid, kFootprint, {{2.0, 1.0, 0.0}}, {1.0, 1.0}, 0.0, 0.5));  // beyond the range
    CHECK_FALSE(cast_ray_at_bodies(grid, kFootprint, {{1.0, 1.0, 0.0}}, {1.0, 1.0}, 0.0, 4.0));  // from inside
    // At 60 degrees to the west face's normal, meeting it at its middle (1.90, 1.0): cos 0.5.
    const double sixty = 60.0 * std::numbers::pi / 180.0;
    const auto slanted =
        cast_ray_at_bodies(grid, kFootprint, {{2.0, 1.0, 0.0}}, {1.5, 1.0 - 0.4 * std::tan(sixty)}, sixty, 4.0);
    REQUIRE(slanted);
    CHECK(slanted->cos_incidence == Approx(0.5));
    CHECK(slanted->distance_m == Approx(0.8));
}

TEST_CASE("robot ray: a module sees the robot before the wall behind it, and only with the robot there") {
    const auto grid = TestWorld(5.0, 3.0).wall(3.0, 0.0, 5.0, 3.0).grid();  // a wall from x = 3
    const UltrasonicModule front{1, 0.12, 0.0, 0.0};
    const Pose robot = facing_east(1.0, 1.5);
    const RobotBodies others{kFootprint, {{2.0, 1.5, 0.0}}};
    const auto alone = look(grid, robot, front, noiseless()).nearest_m();
    const auto among = look(grid, robot, front, noiseless(), &others).nearest_m();
    REQUIRE(alone);
    REQUIRE(among);
    CHECK(*alone == Approx(3.0 - 1.12).margin(0.01));  // the wall's face
    CHECK(*among == Approx(1.90 - 1.12).margin(0.01));  // the robot's side
}

TEST_CASE("robot ray: among many robots a module hears the same as with only those in its cone") {
    const auto grid = TestWorld(12.0, 12.0).grid();
    const UltrasonicModule front{1, 0.12, 0.0, 0.0};
    const Pose robot = facing_east(1.0, 6.0);  // the module at (1.12, 6.0), its cone east
    // At the cone's edge 2.5 m out (7.5 degrees: 0.33 m beside the axis), its near corner inside.
    const diddy::map::Pose at_edge{3.62, 6.0 + 0.33 + 0.09, 0.0};
    std::vector<diddy::map::Pose> fleet{at_edge};
    for (double y = 1.0; y <= 11.0; y += 1.0) {
        fleet.push_back({0.3, y, 0.0});   // behind the module
        if (std::abs(y - 6.0) >= 1.0) fleet.push_back({3.0, y, 90.0});  // beside the cone
        fleet.push_back({11.0, y, 0.0});  // beyond its range
    }
    const RobotBodies everyone{kFootprint, fleet};
    const RobotBodies only_it{kFootprint, {at_edge}};
    const ConeView among = look(grid, robot, front, noiseless(), &everyone);
    const ConeView alone = look(grid, robot, front, noiseless(), &only_it);
    REQUIRE(among.nearest_m());
    CHECK(*among.nearest_m() < 2.6);  // the robot at the edge, not the far wall
    REQUIRE(among.echoes.size() == alone.echoes.size());
    for (std::size_t i = 0; i < among.echoes.size(); ++i) {
        CHECK(among.echoes[i].distance_m == alone.echoes[i].distance_m);
        CHECK(among.echoes[i].cell == alone.echoes[i].cell);
    }
}
