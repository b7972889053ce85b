// The battery beside the fault schedule (battery_model.hpp): the motors drain it with their power,
// a charger charges it up to battery_full_volts, each robot may start with its own, a reload
// carries on with it, and the keys' mistakes say the fix.
#include "saved_state.hpp"
#include "settings_from_config.hpp"
#include "simulated_robot.hpp"
#include "simulator_test_helpers.hpp"
#include "stepper.hpp"
#include "temporary_directory.hpp"

#include <catch2/catch.hpp>

#include <fstream>
#include <string>
#include <vector>

using namespace diddy::simulator;
using diddy::simulator::test::make_fault;
using diddy::simulator::test::refusal;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

// The voltage published after `steps` more steps (whole seconds: 100 steps of 10 ms each).
double volts_after(SimulatedRobot& robot, int steps) {
    for (int step = 0; step < steps; ++step) robot.advance();
    const StepOutput output = robot.observe(0);
    REQUIRE(output.battery_due);
    REQUIRE(output.battery_volts);
    return *output.battery_volts;
}

// A robot at (x, y) facing north.
SimulatorSettings standing_at(double x_m, double y_m) {
    SimulatorSettings settings;
    settings.start = {x_m, y_m, 0.0};
    return settings;
}

// A ring of four one-way lanes round a 2 m square, anticlockwise from (1, 1), with `places`
// (TOML [[places]] tables) at its points: (2, 1) is one.
std::string ring_lanes(const std::string& places) {
    return R"(spacing_m = 0.45
[[lanes]]
name = "south"
points = [[1.0, 1.0], [3.0, 1.0]]
[[lanes]]
name = "east"
points = [[3.0, 1.0], [3.0, 3.0]]
[[lanes]]
name = "north"
points = [[3.0, 3.0], [1.0, 3.0]]
[[lanes]]
name = "west"
points = [[1.0, 3.0], [1.0, 1.0]]
)" + places;
}

const std::string kCharger = "[[places]]\nname = \"charger-1\"\nkind = \"charger\"\nat = [2.0, 1.0]\n";

std::string written(const TemporaryDirectory& directory, const std::string& name, const std::string& text) {
    const auto path = directory.path / name;
    std::ofstream(path) << text;
    return path.string();
}

}  // namespace

TEST_CASE("battery: by default neither the motors nor a charger change it") {
    const SimulatorSettings settings = settings_from_config(config(""));
    CHECK(settings.battery.motor_drain_v_per_s == 0.0);
    CHECK(settings.battery.chargers.empty());
    CHECK(settings.battery.charge_v_per_s == 0.02);
    CHECK(settings.battery.charger_reach_m == 0.25);
    CHECK(settings.battery.full_volts == 12.0);
    CHECK(settings.lanes_file.empty());
    CHECK(settings.battery.none());
    SimulatedRobot robot(settings);
    robot.set_power({100, 100});
    CHECK(volts_after(robot, 1000) == 12.0);
    CHECK(robot.state().battery_offset_volts == 0.0);
}

TEST_CASE("battery: the motors drain it by the mean of |left| and |right|, and not at zero power") {
    SimulatorSettings settings = standing_at(5.0, 5.0);
    settings.battery.motor_drain_v_per_s = 0.1;
    SimulatedRobot full(settings);
    full.set_power({100, 100});
    CHECK(volts_after(full, 1000) == Approx(11.0));  // 10 s at full power

    SimulatedRobot turning(settings);
    turning.set_power({-50, 50});  // either way round: the mean of |power| is 0.5
    CHECK(volts_after(turning, 1000) == Approx(11.5));

    SimulatedRobot one_side(settings);
    one_side.set_power({100, 0});
    CHECK(volts_after(one_side, 1000) == Approx(11.5));

    SimulatedRobot standing(settings);
    CHECK(volts_after(standing, 1000) == 12.0);

    settings.battery.motor_drain_v_per_s = 5.0;
    SimulatedRobot flat(settings);
    flat.set_power({100, 100});
    CHECK(volts_after(flat, 300) == 0.0);  // flat, not below 0
}

TEST_CASE("battery: the motors' drain adds to the fault schedule's, which still sticks and recovers") {
    SimulatorSettings settings = standing_at(5.0, 5.0);
    settings.battery.motor_drain_v_per_s = 0.1;
    settings.battery_drain_v_per_s = 0.05;
    settings.faults = {make_fault(2.0, "battery", FaultKind::stuck), make_fault(4.0, "battery", FaultKind::recover)};
    SimulatedRobot robot(settings);
    robot.set_power({100, 100});
    CHECK(volts_after(robot, 100) == Approx(11.85));
    CHECK(volts_after(robot, 100) == Approx(11.85));  // stuck at the last published
    CHECK(volts_after(robot, 100) == Approx(11.85));
    CHECK(volts_after(robot, 100) == Approx(11.4));   // recovered: both drains went on meanwhile
}

TEST_CASE("battery: a robot within charger_reach_m of a charger charges up to battery_full_volts") {
    SimulatorSettings settings = standing_at(2.05, 1.0);
    settings.battery_volts = 11.0;
    settings.battery.chargers = {{"charger-1", 2.0, 1.0}};
    SimulatedRobot robot(settings);
    CHECK(volts_after(robot, 1000) == Approx(11.2));  // 10 s at 0.02 V/s
    CHECK(volts_after(robot, 10000) == 12.0);         // and there it stops
    CHECK(volts_after(robot, 1000) == 12.0);

    // A charger charges against the closed form's drain.
    settings.battery_drain_v_per_s = 0.01;
    SimulatedRobot draining(settings);
    CHECK(volts_after(draining, 1000) == Approx(11.1));

    // A battery the motors drained flat (turning in place on the charger) charges again from 0.
    settings.battery_drain_v_per_s = 0.0;
    settings.battery.motor_drain_v_per_s = 5.0;
    SimulatedRobot turning(settings);
    turning.set_power({-100, 100});
    // Flat, not below 0: each step drains it to 0, and the charger then gives it a step's charge.
    CHECK(volts_after(turning, 300) == Approx(0.0002));
    turning.set_power({});
    CHECK(volts_after(turning, 1000) == Approx(0.2002));

    // A battery above full is left as it is.
    SimulatorSettings above = standing_at(2.0, 1.0);
    above.battery_volts = 12.6;
    above.battery.chargers = settings.battery.chargers;
    SimulatedRobot high(above);
    CHECK(volts_after(high, 1000) == 12.6);
}

TEST_CASE("battery: a robot away from every charger does not charge, and its battery is as without chargers") {
    SimulatorSettings settings = standing_at(2.30, 1.0);  // 0.30 m from the charger, beyond its reach
    settings.battery_volts = 11.0;
    settings.faults = {make_fault(3.0, "battery", FaultKind::drain, 0.05),
                       make_fault(6.0, "battery", FaultKind::recover)};
    SimulatorSettings with_charger = settings;
    with_charger.battery.chargers = {{"charger-1", 2.0, 1.0}};
    SimulatedRobot plain(settings);
    SimulatedRobot away(with_charger);
    for (int second = 0; second < 10; ++second) {
        INFO("second " << second);
        CHECK(volts_after(away, 100) == volts_after(plain, 100));  // bit for bit
    }
    CHECK(volts_after(away, 0) == Approx(10.85));

    with_charger.battery.charger_reach_m = 0.35;  // now within reach
    SimulatedRobot reached(with_charger);
    CHECK(volts_after(reached, 100) > 11.0);
}

TEST_CASE("battery: each robot of a world may start with its own battery_volts") {
    const SimulatorSettings settings = settings_from_config(config(R"(
battery_volts = 12.5
rate = 0
[[robots]]
name = "r1"
start_x = 1.0
start_y = 1.0
start_bearing_deg = 90
battery_volts = 11.0
[[robots]]
name = "r2"
start_x = 3.0
start_y = 1.0
start_bearing_deg = 90
)"));
    REQUIRE(settings.robots.size() == 2);
    CHECK(settings.robots[0].battery_volts == 11.0);
    CHECK_FALSE(settings.robots[1].battery_volts);
    std::vector<StepOutput> published;
    Stepper stepper(settings, TimeMode::lockstep, [&](const StepOutput& step) { published.push_back(step); });
    stepper.start();
    REQUIRE(published.size() == 2);
    CHECK(published[0].battery_volts == 11.0);
    CHECK(published[1].battery_volts == 12.5);  // the world's

    CHECK_THAT(refusal("[[robots]]\nname = 'r1'\nstart_x = 1.0\nstart_y = 1.0\nstart_bearing_deg = 90\n"
                       "battery_volts = -1\n"),
               Catch::Contains("robots #1 (name = \"r1\"): battery_volts = -1: must be a finite number, at least 0") &&
                   Catch::Contains("fix the entry in the host's config file"));
    CHECK_THAT(refusal("[[robots]]\nname = 'r1'\nstart_x = 1.0\nstart_y = 1.0\nstart_bearing_deg = 90\n"
                       "battery_volt = 11\n"),
               Catch::Contains("battery_volt") && Catch::Contains("optionally, battery_volts"));
}

TEST_CASE("battery: a reload carries on with what the motors drained and the chargers charged") {
    SimulatorSettings settings = standing_at(2.0, 1.0);
    settings.battery.motor_drain_v_per_s = 0.2;
    settings.battery.chargers = {{"charger-1", 2.0, 1.0}};
    settings.battery.charger_reach_m = 0.5;
    SimulatedRobot original(settings);
    original.set_power({100, 100});
    const double before = volts_after(original, 500);
    REQUIRE(before < 12.0);  // drained faster than charged
    SimulatedRobot restored(settings);
    restored.restore(saved_state_from_json(to_json(SavedState{original.state(), 0, std::nullopt, {}})).robot);
    CHECK(restored.state().battery_offset_volts == original.state().battery_offset_volts);
    for (int second = 0; second < 10; ++second) {
        INFO("second " << second);
        CHECK(volts_after(restored, 100) == volts_after(original, 100));
    }
}

TEST_CASE("battery: lanes names the chargers, and a drawing that does not load or has none is refused") {
    const TemporaryDirectory directory;
    const std::string with_charger = written(directory, "ring.lanes.toml", ring_lanes(kCharger));
    const SimulatorSettings settings = settings_from_config(config("lanes = '" + with_charger + "'\n"));
    CHECK(settings.lanes_file == with_charger);
    REQUIRE(settings.battery.chargers.size() == 1);
    CHECK(settings.battery.chargers[0].name == "charger-1");
    CHECK(settings.battery.chargers[0].x_m == Approx(2.0));
    CHECK(settings.battery.chargers[0].y_m == Approx(1.0));

    const std::string broken = written(directory, "broken.lanes.toml", "[[lanes]]\nname = \"a\"\npoints = [[1.0]]\n");
    CHECK_THAT(refusal("lanes = '" + broken + "'\n"),
               Catch::Contains("config [simulator] lanes = \"" + broken + "\": " + broken) &&
                   Catch::Contains("lane a point 1 must be a point [x, y]"));
    const std::string missing = (directory.path / "no-such.lanes.toml").string();
    CHECK_THAT(refusal("lanes = '" + missing + "'\n"),
               Catch::Contains("config [simulator] lanes = \"" + missing + "\": " + missing + ": no such file") &&
                   Catch::Contains("give the lane drawing's path"));

    const std::string no_charger = written(
        directory, "stations.lanes.toml",
        ring_lanes("[[places]]\nname = \"shelf\"\nkind = \"station\"\nat = [2.0, 1.0]\n"));
    CHECK_THAT(refusal("lanes = '" + no_charger + "'\n"),
               Catch::Contains("config [simulator] lanes = \"" + no_charger + "\": the drawing has no charger") &&
                   Catch::Contains("add a place with kind = \"charger\"") && Catch::Contains("docs/traffic.md"));
}

TEST_CASE("battery: its keys are read, and a value out of range names the key, the value and the fix") {
    const diddy::Config every_key = config(R"(
battery_motor_drain_v_per_s = 0.01
charge_v_per_s = 0.05
charger_reach_m = 0.2
battery_full_volts = 12.6
lanes = ""
)");
    const SimulatorSettings settings = settings_from_config(every_key);
    CHECK(every_key.unknown_keys().empty());
    CHECK(settings.battery.motor_drain_v_per_s == 0.01);
    CHECK(settings.battery.charge_v_per_s == 0.05);
    CHECK(settings.battery.charger_reach_m == 0.2);
    CHECK(settings.battery.full_volts == 12.6);
    CHECK_FALSE(settings.battery.none());

    CHECK_THAT(refusal("battery_motor_drain_v_per_s = -0.01"),
               Catch::Contains("config [simulator] battery_motor_drain_v_per_s = -0.01: must be at least 0") &&
                   Catch::Contains("fix the value in the host's config file"));
    CHECK_THAT(refusal("charge_v_per_s = 0"),
               Catch::Contains("config [simulator] charge_v_per_s = 0: must be above 0"));
    CHECK_THAT(refusal("charger_reach_m = -0.1"),
               Catch::Contains("config [simulator] charger_reach_m = -0.1: must be above 0"));
    CHECK_THAT(refusal("battery_full_volts = 0"),
               Catch::Contains("config [simulator] battery_full_volts = 0: must be above 0"));
    CHECK_THAT(refusal("lanes = 3"), Catch::Contains("config [simulator] lanes: expected a string"));
}
