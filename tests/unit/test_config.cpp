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

TEST_CASE("Config reads lists of points and names the entry that does not fit") {
    Config config("batch", toml::parse("route = [[1.5, 1], [2.5, 3.5]]\nflat = [1.0, 2.0]\nempty = []\n"
                                       "short = [[1, 2], [3]]\nfar = [[1, 2], [1, 1e9]]"));
    const auto route = config.get_arrays<2>("route");
    REQUIRE(route.size() == 2);
    CHECK(route[0] == std::array<double, 2>{1.5, 1.0});
    CHECK(route[1] == std::array<double, 2>{2.5, 3.5});
    CHECK(config.get_arrays<2>("missing").empty());
    CHECK_THROWS_WITH(config.get_arrays<2>("flat"), Catch::Contains("[batch] flat: entry 1 is not a list of 2 numbers") &&
                                                        Catch::Contains("e.g. flat = [[1.5, 1.0], [2.5, 3.5]]"));
    CHECK_THROWS_WITH(config.get_arrays<2>("empty"), Catch::Contains("[batch] empty: expected a list of lists of 2"));
    CHECK_THROWS_WITH(config.get_arrays<2>("short"), Catch::Contains("[batch] short: entry 2 is not a list of 2"));
    CHECK_THROWS_WITH(config.get_arrays<2>("far", diddy::between(-100, 100)), Catch::Contains("[batch] far = 1000000000"));
}

TEST_CASE("the host config file gives the [host] table and one table per instance") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "robot.toml";
    std::ofstream(file) << "[host]\nname = 'bars'\nload = ['a.so', 'b=a.so']\nhook_timeout_ms = 250\n"
                           "[b]\ngreeting = 'hi'\n";
    const auto host = diddy::host::read_host_config(file);
    CHECK(host.name == "bars");
    REQUIRE(host.load.size() == 2);
    CHECK(host.load[0].name.empty());
    CHECK(host.load[0].path == "a.so");
    CHECK(host.load[1].name == "b");
    CHECK(host.load[1].base == scratch.path());  // relative to the file's folder, not the working directory
    CHECK(host.hook_timeout.count() == 250);
    CHECK(diddy::host::read_component_config(file, "b").get<std::string>("greeting", "") == "hi");
    CHECK(diddy::host::read_component_config(file, "a").table().empty());
}

TEST_CASE("[host] not_started lists the instances the host installs but does not start") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "robot.toml";
    std::ofstream(file) << "[host]\nload = ['mag_b=m.so', 'm.so']\nnot_started = ['mag_b']\n";
    CHECK(diddy::host::read_host_config(file).not_started == std::vector<std::string>{"mag_b"});
    std::ofstream(file) << "[host]\nload = ['m.so']\n";
    CHECK(diddy::host::read_host_config(file).not_started.empty());
    std::ofstream(file) << "[host]\nnot_started = 'mag_b'\n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file),
                      Catch::Contains("[host] not_started must be a list, e.g. not_started = [\"mag_b\"]"));
    std::ofstream(file) << "[host]\nnot_started = [1]\n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file),
                      Catch::Contains("every entry of [host] not_started must be a string"));
    std::ofstream(file) << "[host]\nnot_startd = ['mag_b']\n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file), Catch::Contains("(did you mean not_started?)"));
}

TEST_CASE("Config reads lists of strings and names the key and the entry that is not one") {
    Config config("simulator", toml::parse("names = ['a', 'b c']\nnone = []\nmixed = ['a', 2]\nword = 'a'"));
    CHECK(config.get_strings("names", {}) == std::vector<std::string>{"a", "b c"});
    CHECK(config.get_strings("none", {"x"}).empty());
    CHECK(config.get_strings("missing", {"x"}) == std::vector<std::string>{"x"});
    CHECK_THROWS_WITH(config.get_strings("mixed", {}),
                      Catch::Contains("[simulator] mixed: expected a list of strings, e.g. mixed = [\"name\"], found "
                                      "integer as entry 2"));
    CHECK_THROWS_WITH(config.get_strings("word", {}), Catch::Contains("[simulator] word: expected a list of strings"));
    CHECK(config.unknown_keys().empty());
}

TEST_CASE("a broken config file is an error naming the file and the line") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "broken.toml";
    std::ofstream(file) << "[host]\nname = \n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file), Catch::Contains("broken.toml (line 2"));
    CHECK_THROWS_WITH(diddy::host::read_host_config(scratch.path() / "absent.toml"), Catch::Contains("does not exist"));
    std::ofstream(file) << "[host]\nnmae = 'bars'\n";
    CHECK_THROWS_WITH(diddy::host::read_host_config(file),
                      Catch::Contains("config [host]: unknown key 'nmae' at " + file.string() + ":2 (did you mean name?)"));
}

TEST_CASE("Config checks ranges and names the key, the value and what is allowed") {
    Config config("simulator", toml::parse("rate = -1\nstep_ms = 0\nmargin = 200.0\nnoise = nan\nok = 5"));
    CHECK_THROWS_WITH(config.get<double>("rate", 1.0, diddy::at_least(0.0)),
                      Catch::Contains("[simulator] rate = -1: must be at least 0"));
    CHECK_THROWS_WITH(config.get<int64_t>("step_ms", 10, diddy::at_least(1)),
                      Catch::Contains("[simulator] step_ms = 0: must be at least 1"));
    CHECK_THROWS_WITH(config.get<double>("margin", 5.0, diddy::Range{0.0, 180.0, false, false}),
                      Catch::Contains("margin = 200: must be above 0 and below 180"));
    CHECK_THROWS_WITH(config.get<double>("noise", 0.0), Catch::Contains("noise = nan: must be a finite number"));
    CHECK(config.get<double>("ok", 0.0, diddy::between(0.0, 10.0)) == 5.0);
    CHECK(config.get<double>("absent", 42.0, diddy::between(0.0, 10.0)) == 42.0);  // the default is the author's
}

TEST_CASE("Config offers a choice of strings and lists them when the value is none of them") {
    Config config("pathfinder", toml::parse("source = 'bus'"));
    CHECK_THROWS_WITH(config.get_choice("source", "whiteboard", {"whiteboard", "direct"}),
                      Catch::Contains("source = \"bus\": expected one of \"whiteboard\", \"direct\""));
    CHECK(Config("p", toml::parse("")).get_choice("source", "whiteboard", {"whiteboard", "direct"}) == "whiteboard");
}

TEST_CASE("Config knows the keys it was asked for and names the others with the nearest known one") {
    Config config("pathfinder", toml::parse("destinaton_margin_m = 0.2\nstart_x = 1.0\nwhatever = 3"));
    config.get<double>("destination_margin_m", 0.1);
    config.get<double>("start_x", 1.0);
    config.get<double>("start_y", 1.0);
    CHECK(config.unknown_keys() == std::vector<std::string>{"destinaton_margin_m", "whatever"});
    const std::string problem = config.unknown_keys_problem();
    CHECK_THAT(problem, Catch::Contains("config [pathfinder]: unknown keys 'destinaton_margin_m' "
                                        "(did you mean destination_margin_m?), 'whatever'"));
    CHECK_THAT(problem, Catch::Contains("the keys it reads: destination_margin_m, start_x, start_y"));
    Config clean("robot", toml::parse("power_percent = 50"));
    clean.get<double>("power_percent", 100.0);
    CHECK(clean.unknown_keys_problem().empty());
}
