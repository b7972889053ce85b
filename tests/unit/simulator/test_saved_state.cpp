#include "saved_state.hpp"

#include <catch2/catch.hpp>

#include <cstring>
#include <stdexcept>

using namespace diddy::simulator;

TEST_CASE("the saved state round-trips through JSON bit for bit") {
    SavedState state;
    state.robot.pose = {1.0 / 3.0, 2.0 / 7.0, 359.99999999999994, 0.07999999999999999, -23.0, -0.04};
    state.robot.power = {-100, 100};
    state.robot.step_index = 123456;
    state.robot.random_state = "1 2 3";
    state.robot.battery_offset_volts = -1.0 / 3.0;
    state.sim_utime = 2234560000;
    const SavedState back = saved_state_from_json(to_json(state));
    CHECK(std::memcmp(&back.robot.pose, &state.robot.pose, sizeof(Pose)) == 0);
    CHECK(back.robot.power == state.robot.power);
    CHECK(back.robot.step_index == 123456);
    CHECK(back.robot.random_state == "1 2 3");
    CHECK(back.robot.battery_offset_volts == -1.0 / 3.0);
    CHECK(back.sim_utime == 2234560000);
    CHECK(back.robot.last_readings.empty());
    CHECK_FALSE(back.robot.last_battery_volts);
}

TEST_CASE("the saved state carries each sensor's last reading, which a stuck sensor repeats") {
    SavedState state;
    state.robot.last_readings = {{"sim_mag", {1.0 / 3.0, 13.5, -50.0}}, {"sim_accel", {0.01, -0.0, 9.80665}}};
    state.robot.last_battery_volts = 11.5 / 7.0;
    const SavedState back = saved_state_from_json(to_json(state));
    CHECK(back.robot.last_readings == state.robot.last_readings);
    CHECK(back.robot.last_battery_volts == state.robot.last_battery_volts);
    // The state of a simulator from before the fault schedule: nothing was stuck.
    const SavedState old = saved_state_from_json(R"({"x": 1, "y": 1, "bearing_deg": 90, "velocity": 0,
        "angular_velocity_dps": 0, "acceleration_mps2": 0, "left": 0, "right": 0, "step_index": 5,
        "sim_utime": 1050000, "random_state": ""})");
    CHECK(old.robot.step_index == 5);
    CHECK(old.robot.last_readings.empty());
    CHECK(old.robot.battery_offset_volts == 0.0);  // and from before the battery model: nothing drained
}

TEST_CASE("a saved state that does not fit is refused with the reason") {
    CHECK_THROWS_AS(saved_state_from_json("not json"), std::invalid_argument);
    CHECK_THROWS_WITH(saved_state_from_json(R"({"x": 1.0})"), Catch::Contains("saved simulator state is not usable"));
}

TEST_CASE("restoring a robot with a broken generator state throws") {
    SimulatedRobot robot{SimulatorSettings{}};
    RobotState state = robot.state();
    state.random_state = "garbage";
    CHECK_THROWS_AS(robot.restore(state), std::invalid_argument);
}
