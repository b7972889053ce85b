#include "bus_probe.hpp"
#include "host_config.hpp"

#include <catch2/catch.hpp>

#include <fstream>

using diddy::Config;
using diddy::ConfigError;

TEST_CASE("Config returns the value and the fallback when absent and and names the key when the type is wrong") {
    Config config("mag", toml::parse("rate_hz = 100\nname = 'mag'\noffset = 1.5\nflag = true"));
    CHECK(config.get<double>("rate_hz", 0.0) == 100.0);  // an integer serves where a number is wanted
    CHECK(config.get<int64_t>("rate_hz", 0) == 100);
    CHECK(config.get<std::string>("name", "") == "mag");
    CHECK(config.get<double>("missing", 7.5) == 7.5);
    CHECK(config.get<bool>("flag", false));
    try {
        config.get<int64_t>("name", 0);
        FAIL("a string read as an integer must throw");
    } catch (const ConfigError& error) {
        CHECK_THAT(error.what(), Catch::Contains("[mag] name: expected an integer, found string"));
    }
}

TEST_CASE("Config reads lists of numbers and names the key when a list does not fit") {
    Config config("mag", toml::parse("offset_ut = [1.5, -2, 0.25]\nshort = [1.0]\nwords = ['a', 'b', 'c']"));
    CHECK(config.get_array<3>("offset_ut", {}) == std::array<double, 3>{1.5, -2.0, 0.25});
    CHECK(config.get_array<3>("missing", {7.0, 8.0, 9.0}) == std::array<double, 3>{7.0, 8.0, 9.0});
    CHECK_THROWS_WITH(config.get_array<3>("short", {}), Catch::Contains("[mag] short: expected a list of 3 numbers"));
    CHECK_THROWS_WITH(config.get_array<3>("words", {}), Catch::Contains("[mag] words: expected a list of 3 numbers"));
}

TEST_CASE("the host config file gives the [host] table and one table per instance") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "robot.toml";
    std::ofstream(file) << "[host]\nname = 'bars'\nload = ['a.so', 'b=a.so']\nhook_timeout_ms = 250\n"
                           "[b]\ngreeting = 'hi'\n";
    const auto host = diddy::host::read_host_config(file);
    CHECK(host.name == "bars");
    CHECK(host.load == std::vector<std::string>{"a.so", "b=a.so"});
    CHECK(host.hook_timeout.count() == 250);
    CHECK(diddy::host::read_component_config(file, "b").get<std::string>("greeting", "") == "hi");
    CHECK(diddy::host::read_component_config(file, "a").table().empty());
}

TEST_CASE("a broken config file is an error naming the file and the line") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "broken.toml";
    std::ofstream(file) << "[host]\nname = \n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file), Catch::Contains("broken.toml (line 2"));
    CHECK_THROWS_WITH(diddy::host::read_host_config(scratch.path() / "absent.toml"), Catch::Contains("does not exist"));
    std::ofstream(file) << "[host]\nnmae = 'bars'\n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file), Catch::Contains("unknown key 'nmae' in [host]"));
}
