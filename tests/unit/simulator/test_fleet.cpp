// A world of robots ([[simulator.robots]]): one lockstep time that waits for every robot's power,
// robots that run into each other stop as at a wall whatever their order, a run per robot that
// does not change when another robot is added, and a saved state per robot.
#include "saved_state.hpp"
#include "settings_from_config.hpp"
#include "simulator_test_helpers.hpp"
#include "stepper.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <set>
#include <string>
#include <vector>

using namespace diddy::simulator;
using diddy::simulator::test::refusal;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

SimulatorSettings world(const std::vector<RobotStart>& robots) {
    SimulatorSettings settings;
    settings.rate = 0.0;
    settings.robots = robots;
    return settings;
}

// A stepper over a world, recording every step it publishes, per robot.
struct Fleet {
    explicit Fleet(const SimulatorSettings& settings)
        : stepper(settings, TimeMode::lockstep, [this](const StepOutput& step) { published.push_back(step); },
                  [this] { return now; }) {}
    std::vector<StepOutput> of(std::size_t robot) const {
        std::vector<StepOutput> steps;
        for (const auto& step : published)
            if (step.robot == robot) steps.push_back(step);
        return steps;
    }
    void answer(std::size_t robot, int left, int right) {
        stepper.on_engine_power(robot, of(robot).back().utime, left, right);
    }
    std::vector<StepOutput> published;
    std::chrono::steady_clock::time_point now{};  // the stepper's steady clock, moved by hand
    Stepper stepper;
};

bool same_pose(const Pose& a, const Pose& b) { return std::memcmp(&a, &b, sizeof(Pose)) == 0; }

}  // namespace

TEST_CASE("fleet: a lockstep step waits for the power of every robot, then steps them all at once") {
    Fleet fleet(world({{"r1", {1.0, 1.0, 90.0}}, {"r2", {3.0, 1.0, 90.0}}}));
    fleet.stepper.start();
    REQUIRE(fleet.published.size() == 2);  // one step: both robots' samples
    CHECK(fleet.published[0].robot == 0);
    CHECK(fleet.published[1].robot == 1);
    CHECK(fleet.stepper.awaiting_power_of(0));
    CHECK(fleet.stepper.awaiting_power_of(1));
    fleet.answer(0, 100, 100);
    CHECK(fleet.published.size() == 2);  // r2 has not answered: no step yet
    CHECK_FALSE(fleet.stepper.awaiting_power_of(0));
    fleet.answer(1, 0, 0);
    REQUIRE(fleet.published.size() == 4);
    CHECK(fleet.of(0).back().utime == fleet.of(1).back().utime);  // one time for the world
    CHECK(fleet.of(0).back().pose.velocity_mps > 0.0);             // r1 drives
    CHECK(fleet.of(1).back().pose.velocity_mps == 0.0);            // r2 stands
}

TEST_CASE("fleet: a robot that missed a step's wait is not waited for until its next power") {
    using namespace std::chrono_literals;
    Fleet fleet(world({{"r1", {1.0, 1.0, 90.0}}, {"r2", {3.0, 1.0, 90.0}}}));
    fleet.stepper.start();
    fleet.answer(0, 100, 100);
    fleet.now += 100ms;  // lockstep_timeout_ms: r2's pathfinder has stopped, say
    fleet.stepper.poll();
    REQUIRE(fleet.stepper.lockstep_timeouts() == 1);
    REQUIRE(fleet.published.size() == 4);
    CHECK_FALSE(fleet.stepper.awaiting_power_of(1));  // r2 is not waited for any more
    fleet.answer(0, 100, 100);
    REQUIRE(fleet.published.size() == 6);  // r1's answer alone steps the world
    CHECK(fleet.stepper.lockstep_timeouts() == 1);
    fleet.answer(1, 100, 100);  // r2 answers again: it drives with it, and is waited for again
    CHECK(fleet.stepper.robot(1).power() == EnginePower{100, 100});
    fleet.answer(0, 100, 100);
    REQUIRE(fleet.published.size() == 8);
    CHECK(fleet.stepper.awaiting_power_of(1));
}

TEST_CASE("fleet: two robots driving head on both stop at contact, and their order does not matter") {
    // Facing each other along y = 1: r1 east from x 1.0, r2 west from x 1.40 (0.16 m of gap).
    std::set<std::string> told;  // whom each robot said it ran into, while in contact
    auto run = [&told](const std::vector<RobotStart>& robots) {
        Fleet fleet(world(robots));
        fleet.stepper.start();
        for (int step = 0; step < 3000; ++step) {
            for (std::size_t i = 0; i < robots.size(); ++i) fleet.answer(i, 100, 100);
            for (std::size_t i = 0; i < robots.size(); ++i) {
                if (const auto& other = fleet.stepper.robot(i).robot_contact()) {
                    told.insert(fleet.stepper.robot_name(i) + " ran into " + *other);
                }
            }
        }
        return fleet;
    };
    const RobotStart r1{"r1", {1.0, 1.0, 90.0}}, r2{"r2", {1.40, 1.0, 270.0}};
    const Fleet forward = run({r1, r2});
    const Fleet backward = run({r2, r1});
    const auto& one = forward.stepper.robot(0);
    const auto& two = forward.stepper.robot(1);
    // Each pushes on from a standstill and is stopped again, as against a wall: every onset counts.
    CHECK(one.contacts() >= 1);
    CHECK(two.contacts() == one.contacts());
    CHECK(one.pose().velocity_mps < 0.001);
    CHECK(told == std::set<std::string>{"r1 ran into r2", "r2 ran into r1"});
    CHECK(two.pose().x_m - one.pose().x_m >= 0.24 - 1e-9);  // nose to nose, never through each other
    CHECK(same_pose(one.pose(), backward.stepper.robot(1).pose()));
    CHECK(same_pose(two.pose(), backward.stepper.robot(0).pose()));
}

TEST_CASE("fleet: a robot's run is its own: another robot in the world changes none of its samples") {
    auto first_samples = [](const std::vector<RobotStart>& robots) {
        SimulatorSettings settings = world(robots);
        settings.magnetometer.stddev = 0.5;
        Fleet fleet(settings);
        fleet.stepper.start();
        for (int step = 0; step < 50; ++step) {
            for (std::size_t i = 0; i < robots.size(); ++i) fleet.answer(i, 50, 50);
        }
        std::vector<double> fields;
        for (const auto& step : fleet.of(0))
            if (step.magnetic_fields_ut[0]) fields.push_back(step.magnetic_fields_ut[0]->x());
        return fields;
    };
    const auto alone = first_samples({{"r1", {1.0, 1.0, 90.0}}});
    const auto with_another = first_samples({{"r1", {1.0, 1.0, 90.0}}, {"r2", {3.0, 3.0, 0.0}}});
    REQUIRE(alone.size() == 51);
    CHECK(alone == with_another);
    // And a named robot's noise is not the unnamed robot's of the same seed.
    SimulatorSettings unnamed;
    unnamed.rate = 0.0;
    unnamed.magnetometer.stddev = 0.5;
    std::vector<StepOutput> plain_steps;
    Stepper recorded(unnamed, TimeMode::lockstep, [&](const StepOutput& step) { plain_steps.push_back(step); });
    recorded.start();
    CHECK(plain_steps.front().magnetic_fields_ut[0]->x() != alone.front());
}

TEST_CASE("fleet: the saved state holds every robot by name, and a world of other robots refuses it") {
    Fleet fleet(world({{"r1", {1.0, 1.0, 90.0}}, {"r2", {3.0, 1.0, 0.0}}}));
    fleet.stepper.start();
    for (int step = 0; step < 20; ++step) {
        fleet.answer(0, 100, 100);
        fleet.answer(1, -100, 100);
    }
    const SavedState saved = saved_state_from_json(to_json(fleet.stepper.state()));
    REQUIRE(saved.robots.size() == 2);
    CHECK(saved.robots[1].name == "r2");
    Fleet again(world({{"r1", {1.0, 1.0, 90.0}}, {"r2", {3.0, 1.0, 0.0}}}));
    again.stepper.restore(saved);
    CHECK(same_pose(again.stepper.robot(1).pose(), fleet.stepper.robot(1).pose()));
    CHECK(same_pose(again.stepper.robot(0).pose(), fleet.stepper.robot(0).pose()));
    Fleet other(world({{"r1", {1.0, 1.0, 90.0}}, {"r3", {3.0, 1.0, 0.0}}}));
    CHECK_THROWS_WITH(other.stepper.restore(saved), Catch::Contains("the saved state is of r1, r2, this world's "
                                                                    "robots are r1, r3"));
}

TEST_CASE("fleet: [[simulator.robots]] tables name each robot and its start; mistakes say the fix") {
    const auto settings = settings_from_config(config(R"(
[[robots]]
name = "r1"
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90
[[robots]]
name = "r2"
start_x = 2.0
start_y = 1.0
start_bearing_deg = 0
)"));
    REQUIRE(settings.robots.size() == 2);
    CHECK(settings.robots[1].name == "r2");
    CHECK(settings.robots[1].start.x_m == 2.0);
    CHECK(settings.robots[1].start.bearing_deg == 0.0);

    const std::string r1 = "[[robots]]\nname = 'r1'\nstart_x = 1.0\nstart_y = 1.0\nstart_bearing_deg = 90\n";
    CHECK_THAT(refusal(r1 + "[[robots]]\nname = 'r1'\nstart_x = 3.0\nstart_y = 1.0\nstart_bearing_deg = 90\n"),
               Catch::Contains("robot r1 is named twice"));
    CHECK_THAT(refusal(r1 + "[[robots]]\nname = 'r2'\nstart_x = 1.1\nstart_y = 1.0\nstart_bearing_deg = 90\n"),
               Catch::Contains("r2 would start on top of r1 at (1, 1): start them at least 0.31 m apart"));
    CHECK_THAT(refusal(r1 + "[[robots]]\nname = 'r.2'\nstart_x = 3.0\nstart_y = 1.0\nstart_bearing_deg = 90\n"),
               Catch::Contains("robot name 'r.2' has a character other than"));
    CHECK_THAT(refusal("start_x = 2.0\n" + r1), Catch::Contains("start_x: the start of the robot with no name, but "
                                                                "the world's robots are [[simulator.robots]] tables"));
    CHECK_THAT(refusal("[[robots]]\nname = 'r1'\nstart_y = 1.0\nstart_bearing_deg = 90\n"), Catch::Contains("start_x"));
}
