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
    state.sim_utime = 2234560000;
    const SavedState back = saved_state_from_json(to_json(state));
    CHECK(std::memcmp(&back.robot.pose, &state.robot.pose, sizeof(Pose)) == 0);
    CHECK(back.robot.power == state.robot.power);
    CHECK(back.robot.step_index == 123456);
    CHECK(back.robot.random_state == "1 2 3");
    CHECK(back.sim_utime == 2234560000);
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
