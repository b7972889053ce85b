#include "instance_name.hpp"
#include "load_spec.hpp"

#include <catch2/catch.hpp>

using diddy::host::parse_load_spec;

TEST_CASE("a load spec is PATH or NAME=PATH") {
    auto plain = parse_load_spec("build/components/magnetometer.so");
    CHECK(plain.name.empty());
    CHECK(plain.path == "build/components/magnetometer.so");

    auto named = parse_load_spec("mag_b=build/components/magnetometer.so");
    CHECK(named.name == "mag_b");
    CHECK(named.path == "build/components/magnetometer.so");

    auto equals_in_path = parse_load_spec("/opt/a=b/magnetometer.so");
    CHECK(equals_in_path.name.empty());
    CHECK(equals_in_path.path == "/opt/a=b/magnetometer.so");
}

TEST_CASE("diddy-host --only keeps the loads whose names match, and names a pattern that matches none") {
    using diddy::host::load_name;
    using diddy::host::only_matching;
    const std::vector<diddy::host::LoadSpec> loads{parse_load_spec("traffic.so"), parse_load_spec("r1-robot=robot.so"),
                                                   parse_load_spec("r1-pathfinder=pathfinder.so"),
                                                   parse_load_spec("r2-robot=robot.so"),
                                                   parse_load_spec("/opt/diddy/simulator.so")};
    CHECK(load_name(loads[0]) == "traffic");
    CHECK(load_name(loads[4]) == "simulator");
    const auto r1 = only_matching(loads, {"r1-*"});
    REQUIRE(r1.size() == 2);
    CHECK(r1[0].name == "r1-robot");
    CHECK(r1[1].name == "r1-pathfinder");
    const auto world = only_matching(loads, {"traffic", "simulator"});
    REQUIRE(world.size() == 2);
    CHECK(world[1].path == "/opt/diddy/simulator.so");  // in the file's order
    CHECK_THROWS_WITH(only_matching(loads, {"r1-*", "r9-*"}),
                      Catch::Matchers::Contains("--only 'r9-*' matches none of the loads (traffic, r1-robot, "
                                                "r1-pathfinder, r2-robot, simulator)"));
}

TEST_CASE("instance names are plain words and not the host's own section") {
    CHECK_FALSE(diddy::host::invalid_instance_name("mag_b-2.left"));
    CHECK(diddy::host::invalid_instance_name(""));
    CHECK(diddy::host::invalid_instance_name("two words"));
    CHECK(diddy::host::invalid_instance_name("host"));
}

TEST_CASE("instance names are short and never a path of their own") {
    CHECK_FALSE(diddy::host::invalid_instance_name(std::string(64, 'a')));
    CHECK_THAT(*diddy::host::invalid_instance_name(std::string(10000, 'a')), Catch::Contains("at most 64 characters"));
    CHECK_THAT(*diddy::host::invalid_instance_name("."), Catch::Contains("begin with a letter or a digit"));
    CHECK(diddy::host::invalid_instance_name(".."));
    CHECK(diddy::host::invalid_instance_name(".hidden"));
    CHECK(diddy::host::invalid_instance_name("-x"));
    CHECK(diddy::host::invalid_instance_name("../x"));
}
