#include <diddy/robot_name.hpp>

#include <catch2/catch.hpp>

#include <string>

using diddy::robot_name_problem;

TEST_CASE("a robot name is 1 to 32 letters, digits, _ and -, beginning with a letter") {
    CHECK(robot_name_problem("r1").empty());
    CHECK(robot_name_problem("shelf_bot-2").empty());
    CHECK(robot_name_problem(std::string(32, 'r')).empty());
    CHECK_THAT(robot_name_problem(""), Catch::Contains("may not be empty"));
    CHECK_THAT(robot_name_problem(std::string(33, 'r')), Catch::Contains("33 characters, at most 32"));
    CHECK_THAT(robot_name_problem("r.1"), Catch::Contains("other than letters, digits, _ and -"));
    CHECK_THAT(robot_name_problem("r/1"), Catch::Contains("other than letters, digits, _ and -"));
    CHECK_THAT(robot_name_problem("1r"), Catch::Contains("must begin with a letter, e.g. r1r"));
}

TEST_CASE("a robot's channel is BASE/NAME, and the robot with no name keeps the bare base") {
    using diddy::channel::for_robot;
    CHECK(for_robot("DIDDY_ENGINE_POWER", "r1") == "DIDDY_ENGINE_POWER/r1");
    CHECK(for_robot("DIDDY_ENGINE_POWER", "") == "DIDDY_ENGINE_POWER");
    // The longest per-robot base with the longest name fits LCM's 63-byte channel names.
    CHECK(for_robot("DIDDY_ADAPTATION_STATUS", std::string(32, 'r')).size() <= 63);
}

TEST_CASE("the robot of a channel of a family, and none for another family or a bad name") {
    using diddy::channel::robot_of;
    CHECK(robot_of("DIDDY_MEASUREMENT/r1", "DIDDY_MEASUREMENT") == "r1");
    CHECK(robot_of("DIDDY_MEASUREMENT", "DIDDY_MEASUREMENT") == "");
    CHECK_FALSE(robot_of("DIDDY_MEASUREMENTS", "DIDDY_MEASUREMENT"));
    CHECK_FALSE(robot_of("DIDDY_MEASUREMENT/", "DIDDY_MEASUREMENT"));
    CHECK_FALSE(robot_of("DIDDY_MEASUREMENT/a.b", "DIDDY_MEASUREMENT"));
    CHECK_FALSE(robot_of("DIDDY_RAW_MAG/r1", "DIDDY_MEASUREMENT"));
}
