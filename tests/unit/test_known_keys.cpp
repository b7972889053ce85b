// diddy/known_keys.hpp: the one check of a table's keys, and the places diddy::Config keeps
// for it after toml++'s copies have dropped them.
#include <diddy/config.hpp>
#include <diddy/known_keys.hpp>

#include <catch2/catch.hpp>

using diddy::Config;
using diddy::KnownKeys;

TEST_CASE("KnownKeys names each unknown key with its file and line and the known key it is nearest") {
    const toml::table table = toml::parse("power_percent = [100.0]\nmsp = [0.08]\nwhatever = 1\n", std::string("/robot/calibration.toml"));
    const KnownKeys known{"power_percent", "mps", "fit"};
    const auto unknown = known.unknown_in(table);
    REQUIRE(unknown.size() == 2);
    CHECK(unknown[0].key == "msp");
    CHECK(unknown[0].place == "/robot/calibration.toml:2");
    CHECK(unknown[0].nearest == "mps");
    CHECK(unknown[0].value->source().begin.line == 2);
    CHECK(unknown[1].nearest.empty());  // "whatever" is more than two edits from every known key
    CHECK(KnownKeys::describe(unknown) ==
          "unknown keys 'msp' at /robot/calibration.toml:2 (did you mean mps?), 'whatever' at /robot/calibration.toml:3");
    CHECK(KnownKeys::describe({unknown[0]}, false) == "unknown key 'msp' (did you mean mps?)");
    CHECK(known.listed() == "power_percent, mps, fit");  // in the order given, not sorted
    CHECK(known.problem(table) == KnownKeys::describe(unknown) + "; the keys it reads: power_percent, mps, fit");
    CHECK(known.problem(toml::parse("mps = [1]\nfit = {}\n")).empty());
    CHECK(KnownKeys(std::vector<std::string>{}).listed() == "none");
}

TEST_CASE("a key parsed from text that names no file, or made in code, has no place, rather than a wrong line") {
    // A child host parses the copy of its instance's table it is sent: its lines are not the file's.
    const toml::table parsed = toml::parse("\n\nrat = 0\n");
    CHECK(KnownKeys{"rate"}.unknown_in(parsed).front().place.empty());
    CHECK(KnownKeys{"rate"}.problem(parsed) == "unknown key 'rat' (did you mean rate?); the keys it reads: rate");
    toml::table made;
    made.insert("rat", 0);
    CHECK(KnownKeys{"rate"}.unknown_in(made).front().place.empty());
    // The caller may know the place from elsewhere.
    const auto unknown = KnownKeys{"rate"}.unknown_in(made, [](const std::string& key) { return "x.toml:9 (" + key + ")"; });
    CHECK(unknown.front().place == "x.toml:9 (rat)");
}

TEST_CASE("the nearest known key is at most two edits away, the first of the nearest") {
    CHECK(diddy::edit_distance("destinaton_margin_m", "destination_margin_m") == 1);
    CHECK(diddy::edit_distance("", "abc") == 3);
    const KnownKeys known{"start_x", "start_y", "step_ms"};
    CHECK(known.unknown_in(toml::parse("start_z = 1")).front().nearest == "start_x");
    CHECK(known.unknown_in(toml::parse("stepms = 1")).front().nearest == "step_ms");
    CHECK(known.unknown_in(toml::parse("sta = 1")).front().nearest.empty());
}

TEST_CASE("Config keeps the places of its keys through copies, without() and child(), and for nested tables") {
    const toml::table root = toml::parse(
        "[sim]\nrate = 1\nrat = 2\nisolated = true\n[sim.isolation]\nwatchdog_msec = 5\n[[sim.fault]]\nat_s = 1\nknd = 'x'\n",
        std::string("/robot/sim.toml"));
    const Config whole("sim", *root.get("sim")->as_table());
    const Config copy = whole;  // a copy of a toml++ table has no source regions: the Config's places remain
    CHECK(copy.table().get("rat")->source().begin.line == 0);
    CHECK(copy.places_under("")("rat") == "/robot/sim.toml:3");
    CHECK(copy.places_under("fault[1]")("knd") == "/robot/sim.toml:9");
    CHECK(copy.places_under("fault[2]")("knd").empty());

    Config component = whole.without({"isolated", "isolation"});
    component.get<double>("rate", 1.0);
    component.contains("fault");
    CHECK(component.unknown_keys() == std::vector<std::string>{"rat"});
    CHECK(component.unknown_keys_problem() ==
          "config [sim]: unknown key 'rat' at /robot/sim.toml:3 (did you mean rate?); the keys it reads: fault, rate; "
          "fix the key in the host's config file");

    Config isolation = whole.child("isolation", "sim.isolation");
    isolation.get<int64_t>("watchdog_ms", 1000);
    CHECK(isolation.unknown_keys_problem() ==
          "config [sim.isolation]: unknown key 'watchdog_msec' at /robot/sim.toml:6 (did you mean watchdog_ms?); the keys "
          "it reads: watchdog_ms; fix the key in the host's config file");
}
