// One HC-SR04 on a map (range_model.hpp): the nearest echo in its 15-degree cone, from 2 cm to
// 4 m, none from a surface met at a grazing angle, with noise, on the 3 mm step, as the
// UltraBorg's round-trip microseconds.
#include "range_model.hpp"
#include "range_test_world.hpp"
#include "simulated_ultraborg.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace diddy::simulator;
using diddy::simulator::test::facing_east;
using diddy::simulator::test::TestWorld;

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

double metres_of(int32_t echo_us) { return echo_us * kMillimetresPerEchoMicrosecond / 1000.0; }

RangeModelParameters noiseless() {
    RangeModelParameters model;
    model.noise_sd_m = 0.0;
    return model;
}

// What one module reads at once (noise drawn as the board draws it, at step 0 of seed 1).
int32_t reading(const diddy::map::OccupancyGrid& world, const Pose& robot, const UltrasonicModule& module,
                const RangeModelParameters& model) {
    return measured_echo_us(look(world, robot, module, model).nearest_m(), 0.0, model);
}

// The single cell holding (x, y) becomes a post.
TestWorld& post(TestWorld& world, double x, double y) {
    const double cell = TestWorld::cell;
    const double cx = (std::floor(x / cell) + 0.5) * cell;
    const double cy = (std::floor(y / cell) + 0.5) * cell;
    return world.wall(cx - 0.001, cy - 0.001, cx + 0.001, cy + 0.001);
}

}  // namespace

TEST_CASE("range model: a module's place and direction in the world follow the robot's pose") {
    Pose robot = facing_east(2.0, 3.0);
    const UltrasonicModule front_left{2, 0.1, 0.05, 30.0};
    const ModuleInWorld east = module_in_world(robot, front_left);
    CHECK(east.position.x == Approx(2.1));
    CHECK(east.position.y == Approx(3.05));
    CHECK(east.direction_rad == Approx(30.0 * kDegree));
    robot.bearing_deg = 0.0;  // facing north: forward is +y, left is -x
    const ModuleInWorld north = module_in_world(robot, front_left);
    CHECK(north.position.x == Approx(1.95));
    CHECK(north.position.y == Approx(3.1));
    CHECK(north.direction_rad == Approx(120.0 * kDegree));
}

TEST_CASE("range model: a wall straight ahead gives its echo time, within the noise") {
    const auto world = TestWorld(10.0, 5.0).wall(3.0, 0.0, 3.2, 5.0).grid();  // its face at x = 3.0
    const Pose robot = facing_east(2.0, 2.5);
    const UltrasonicModule front{1, 0.1, 0.0, 0.0};  // 0.9 m from the wall

    // Without noise: 900 mm on the 3 mm step, 900 / 0.1715 us.
    CHECK(reading(world, robot, front, noiseless()) == std::lround(900.0 / 0.1715));

    UltrasonicSettings settings;
    settings.modules = {front};
    settings.cycle_ms = 60;
    const SimulatedUltraBorg board(settings, 60'000, 7);  // a step per cycle: the module fires every step
    double sum = 0.0;
    double sum_of_squares = 0.0;
    const int firings = 1000;
    for (int step = 0; step < firings; ++step) {
        const auto echoes = board.fire(step, robot, world);
        REQUIRE(echoes.size() == 1);
        const double metres = metres_of(echoes[0].echo_us);
        // Five standard deviations of 3 mm, half the 3 mm step, a microsecond's 0.17 mm.
        CHECK(std::abs(metres - 0.9) <= 5 * 0.003 + 0.0015 + 0.0002);
        sum += metres;
        sum_of_squares += metres * metres;
    }
    const double mean = sum / firings;
    const double sd = std::sqrt(sum_of_squares / firings - mean * mean);
    CHECK(mean == Approx(0.9).margin(0.0005));
    CHECK(sd > 0.0025);  // 3 mm, and the 3 mm step's own 0.9 mm
    CHECK(sd < 0.0035);
}

TEST_CASE("range model: nothing within 4 m gives NO_ECHO; 3.9 m echoes, 4.2 m does not") {
    const Pose robot = facing_east(6.0, 6.0);
    const UltrasonicModule front{1, 0.0, 0.0, 0.0};
    const auto empty = TestWorld(12.0, 12.0).grid();  // its edges 6 m away
    CHECK(reading(empty, robot, front, noiseless()) == kNoEcho);
    CHECK(look(empty, robot, front, noiseless()).echoes.empty());

    const auto near = TestWorld(12.0, 12.0).wall(9.9, 0.0, 12.0, 12.0).grid();  // its face at 9.9
    CHECK(metres_of(reading(near, robot, front, noiseless())) == Approx(3.9).margin(0.0015));
    const auto far = TestWorld(12.0, 12.0).wall(10.2, 0.0, 12.0, 12.0).grid();
    CHECK(reading(far, robot, front, noiseless()) == kNoEcho);
    // The range is the configured one.
    RangeModelParameters shorter = noiseless();
    shorter.max_range_m = 3.0;
    CHECK(reading(near, robot, front, shorter) == kNoEcho);
}

TEST_CASE("range model: noise that takes a reading past the maximum range is no echo") {
    const RangeModelParameters model = noiseless();
    CHECK(measured_echo_us(3.99, 0.02, model) == kNoEcho);
    CHECK(measured_echo_us(3.99, -0.02, model) == std::lround(3969.0 / 0.1715));
    CHECK(measured_echo_us(std::nullopt, -1.0, model) == kNoEcho);
}

TEST_CASE("range model: a surface nearer than 2 cm reads as 2 cm, never as nothing") {
    const RangeModelParameters model = noiseless();
    const int32_t two_cm = std::lround(20.0 / 0.1715);
    CHECK(measured_echo_us(0.005, 0.0, model) == two_cm);
    CHECK(measured_echo_us(0.0, -0.01, model) == two_cm);
    // A module mounted right at a wall (here: inside its cell).
    const auto world = TestWorld(10.0, 5.0).wall(3.0, 0.0, 3.2, 5.0).grid();
    CHECK(reading(world, facing_east(2.9, 2.5), UltrasonicModule{1, 0.11, 0.0, 0.0}, model) == two_cm);
    CHECK(reading(world, facing_east(2.9, 2.5), UltrasonicModule{1, 0.09, 0.0, 0.0}, model) == two_cm);
}

TEST_CASE("range model: readings lie on the 3 mm step") {
    const RangeModelParameters model = noiseless();
    CHECK(measured_echo_us(1.0004, 0.0, model) == std::lround(999.0 / 0.1715));
    CHECK(measured_echo_us(1.0016, 0.0, model) == std::lround(1002.0 / 0.1715));
}

TEST_CASE("range model: a wall met at a grazing angle gives no echo") {
    // A wall along the x axis, its face at y = 6.5, half a metre to the module's left.
    const auto world = TestWorld(12.0, 12.0).wall(0.0, 6.5, 12.0, 6.7).grid();
    const Pose robot = facing_east(6.0, 6.0);
    const RangeModelParameters model = noiseless();  // the grazing limit 45 degrees
    // Pointing 20 degrees to the left of the wall's line: the cone meets it 62.5 to 77.5 degrees
    // from its normal, 1.1 to 2.3 m away.
    const UltrasonicModule glancing{1, 0.0, 0.0, 20.0};
    CHECK(reading(world, robot, glancing, model) == kNoEcho);
    // Pointing 70 degrees to the left (20 from the normal): the ray nearest the normal echoes.
    const UltrasonicModule facing{1, 0.0, 0.0, 70.0};
    CHECK(metres_of(reading(world, robot, facing, model)) == Approx(0.5 / std::sin(77.5 * kDegree)).margin(0.002));
    // A wider limit lets the glancing cone's edge (62.5 degrees) echo, from 0.5 / sin 27.5 away.
    RangeModelParameters wider = model;
    wider.grazing_limit_deg = 70.0;
    CHECK(metres_of(reading(world, robot, glancing, wider)) == Approx(0.5 / std::sin(27.5 * kDegree)).margin(0.002));
}

TEST_CASE("range model: the cone sees a post 2 m off axis within 7.5 degrees, not beyond") {
    const Pose robot = facing_east(6.0, 6.0);
    const UltrasonicModule front{1, 0.0, 0.0, 0.0};
    const RangeModelParameters model = noiseless();
    const auto world_with_post_at = [](double degrees) {
        TestWorld world(12.0, 12.0);  // nothing else within 4 m
        return post(world, 6.0 + 2.0 * std::cos(degrees * kDegree), 6.0 + 2.0 * std::sin(degrees * kDegree)).grid();
    };
    // Its cell spans 5.7 to 7.3 degrees from the axis: inside the cone, to either side.
    for (const double degrees : {6.5, -6.5}) {
        INFO("post at " << degrees << " degrees");
        const double metres = metres_of(reading(world_with_post_at(degrees), robot, front, model));
        CHECK(metres > 1.94);
        CHECK(metres < 2.0);
    }
    // Its cell spans 8.5 to 10.3 degrees: outside.
    for (const double degrees : {9.5, -9.5}) {
        INFO("post at " << degrees << " degrees");
        CHECK(reading(world_with_post_at(degrees), robot, front, model) == kNoEcho);
    }
    // The module turned 5 degrees towards it brings the outside post into the cone.
    const UltrasonicModule turned{1, 0.0, 0.0, 5.0};
    CHECK(reading(world_with_post_at(9.5), robot, turned, model) != kNoEcho);
}
