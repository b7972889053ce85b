// A compass that does not follow the robot's turns (an uncalibrated XLoBorg: its hard iron
// outweighs the Earth's field) must stop the robot and say why, not turn it for thousands of
// seconds; a compass that follows them must never be blamed.

#include "pathfinder.hpp"
#include "readings.hpp"
#include "turn_watch.hpp"

#include <diddy/bearing.hpp>

#include <catch2/catch.hpp>

#include <cmath>

using namespace diddy::pathfinder;

namespace {

constexpr double kRate = 23.0;   // deg/s at full power: the motor model's default
constexpr double kStep = 0.01;   // s between groups

// The compass's noise, as a fixed pattern: about a degree, no generator to seed.
double noise(int step) { return 1.5 * std::sin(step * 2.3); }

}  // namespace

TEST_CASE("turn watch: a bearing that follows the model's turn is never blamed", "[turn]") {
    TurnWatch watch;
    double bearing = 10.0;
    // Two full turns' worth would be given up as endless; a navigator turns half a turn at most.
    for (int step = 0; step < static_cast<int>(180.0 / kRate / kStep); ++step) {
        bearing += kRate * kStep * 0.8;  // the robot turns a fifth slower than calibrated
        CHECK_FALSE(watch.observe(kRate, kStep, diddy::wrap_bearing_deg(bearing + noise(step))));
    }
    CHECK(watch.measured_turn_deg() > 0.7 * watch.model_turn_deg());
}

TEST_CASE("turn watch: a bearing that swings a few degrees while the model turns is given up once", "[turn]") {
    TurnWatch watch;
    std::optional<std::string> given_up;
    int steps = 0;
    for (; steps < 100'000 && !given_up; ++steps) {
        // The hard iron's compass: the bearing sways +-11 deg about 294 as the robot turns.
        const double turned_rad = kRate * kStep * steps * M_PI / 180.0;
        given_up = watch.observe(kRate, kStep, 294.0 + 11.0 * std::sin(turned_rad) + noise(steps));
    }
    REQUIRE(given_up);
    CHECK_THAT(*given_up, Catch::Contains("the bearing does not follow the turn"));
    CHECK_THAT(*given_up, Catch::Contains("the magnetometer needs calibrating: diddy-ctl calibrate magnetometer"));
    // Judged after the model's 90 deg, about 4 s of turning, not thousands.
    CHECK(steps * kStep < 5.0);
}

TEST_CASE("turn watch: a bearing that moves the wrong way is given up", "[turn]") {
    TurnWatch watch;
    std::optional<std::string> given_up;
    double bearing = 100.0;
    for (int step = 0; step < 1000 && !given_up; ++step) {
        bearing -= kRate * kStep;  // told to turn right, the compass turns left: axes swapped
        given_up = watch.observe(kRate, kStep, diddy::wrap_bearing_deg(bearing));
    }
    REQUIRE(given_up);
    CHECK_THAT(*given_up, Catch::Contains("turning right") && Catch::Contains("does not follow the turn"));
}

TEST_CASE("turn watch: the turn counts anew when the robot stops turning or turns the other way", "[turn]") {
    TurnWatch watch;
    // Short turns (the stop-go of a navigator near its aim) never add up to a judgement.
    for (int turn = 0; turn < 50; ++turn) {
        for (int step = 0; step < 200; ++step) CHECK_FALSE(watch.observe(turn % 2 ? kRate : -kRate, kStep, 50.0));
        CHECK_FALSE(watch.observe(0.0, kStep, 50.0));
    }
    CHECK(watch.model_turn_deg() == 0.0);
}

TEST_CASE("turn watch: a turn that follows but never arrives is given up after one and a half turns", "[turn]") {
    TurnWatch watch;
    std::optional<std::string> given_up;
    double bearing = 0.0;
    int steps = 0;
    for (; steps < 100'000 && !given_up; ++steps) {
        bearing += kRate * kStep;
        given_up = watch.observe(kRate, kStep, diddy::wrap_bearing_deg(bearing));
    }
    REQUIRE(given_up);
    CHECK_THAT(*given_up, Catch::Contains("never reaches") && Catch::Contains("diddy-ctl calibrate rotation"));
}

TEST_CASE("pathfinder: an uncalibrated compass stops the turn and says why", "[turn]") {
    // The run: `goto 2.5 3.5` with the compass's bearing stuck near 294 deg: the
    // navigator turns right towards 31 deg and, before this check, turned for ever.
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5, 1}).outcome.accepted);
    std::string given_up;
    bool turned = false;
    int64_t utime = 1'000'000;
    for (int step = 0; step < 100'000 && given_up.empty(); ++step, utime += 10'000) {
        pathfinder.on_measurement(test::magnetometer(utime, 294.0 + noise(step)), utime);
        const MeasurementOutcome outcome = pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
        for (const ProcessedGroup& group : outcome.processed) {
            turned = turned || group.state.movement_state == MovementState::rotate_right;
            if (!group.turn_given_up.empty()) {
                given_up = group.turn_given_up;
                CHECK(group.state.movement_state == MovementState::stopped);
                CHECK_FALSE(group.state.destination);
            }
        }
    }
    CHECK(turned);
    CHECK_THAT(given_up, Catch::Contains("the bearing does not follow the turn") &&
                             Catch::Contains("diddy-ctl calibrate magnetometer"));
    CHECK(utime - 1'000'000 < 10'000'000);  // within seconds of robot time
    CHECK(pathfinder.turn_problem() == given_up);
    CHECK(pathfinder.route().waypoints().empty());
    // A new destination is the user's answer: the problem is over and its turn judged anew.
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5, 2}).outcome.accepted);
    CHECK(pathfinder.turn_problem().empty());
}

TEST_CASE("pathfinder: a compass that follows the turn lets the robot turn and drive on", "[turn]") {
    Pathfinder pathfinder(PathfinderSettings{});
    REQUIRE(pathfinder.on_command({route_action::go_to, 2.5, 3.5, 1}).outcome.accepted);
    double bearing = 90.0;  // the start: facing east; the destination is at 31 deg
    bool drove = false;
    int64_t utime = 1'000'000;
    for (int step = 0; step < 2000 && !drove; ++step, utime += 10'000) {
        pathfinder.on_measurement(test::magnetometer(utime, diddy::wrap_bearing_deg(bearing)), utime);
        const MeasurementOutcome outcome = pathfinder.on_measurement(test::accelerometer(utime, 0.0), utime);
        for (const ProcessedGroup& group : outcome.processed) {
            CHECK(group.turn_given_up.empty());
            if (group.state.movement_state == MovementState::rotate_left) bearing -= kRate * kStep;
            if (group.state.movement_state == MovementState::rotate_right) bearing += kRate * kStep;
            drove = drove || group.state.movement_state == MovementState::forward;
        }
    }
    CHECK(drove);
    CHECK(pathfinder.turn_problem().empty());
}
