#include "faults_from_config.hpp"
#include "settings_from_config.hpp"

#include <catch2/catch.hpp>

#include <string>

using namespace diddy::simulator;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

const std::vector<std::string> kMagnetometers{"sim_mag", "mag_b"};

std::vector<Fault> faults(const std::string& toml) { return faults_from_config(config(toml), kMagnetometers); }

// The schedule of one [[simulator.fault]] entry with these lines.
std::vector<Fault> entry(const std::string& lines) { return faults("[[fault]]\n" + lines); }

}  // namespace

TEST_CASE("the fault schedule is read in the file's order, every kind with its value") {
    const diddy::Config table = config(R"(
        [[fault]]
        at_s = 20.0
        sensor = "sim_mag"
        kind = "silent"
        [[fault]]
        at_s = 5
        sensor = "mag_b"
        kind = "bias"
        value = [1, -2.5, 0]
        [[fault]]
        at_s = 7.5
        sensor = "sim_accel"
        kind = "noise"
        value = 0.02
        [[fault]]
        at_s = 0
        sensor = "battery"
        kind = "drain"
        value = -0.25
        [[fault]]
        at_s = 30
        sensor = "battery"
        kind = "stuck"
        [[fault]]
        at_s = 40
        sensor = "mag_b"
        kind = "recover"
    )");
    const std::vector<Fault> read = faults_from_config(table, kMagnetometers);
    REQUIRE(read.size() == 6);
    CHECK(read[0].at_s == 20.0);
    CHECK(read[0].sensor == "sim_mag");
    CHECK(read[0].kind == FaultKind::silent);
    CHECK(read[1].at_s == 5.0);
    CHECK(read[1].kind == FaultKind::bias);
    CHECK(read[1].bias == Eigen::Vector3d(1.0, -2.5, 0.0));
    CHECK(read[2].kind == FaultKind::noise);
    CHECK(read[2].value == 0.02);
    CHECK(read[3].kind == FaultKind::drain);
    CHECK(read[3].value == -0.25);
    CHECK(read[4].kind == FaultKind::stuck);
    CHECK(read[5].kind == FaultKind::recover);
    CHECK(table.unknown_keys().empty());  // `fault` was asked for: the host does not refuse the table

    CHECK(faults("").empty());
    CHECK(faults("fault = []").empty());
}

TEST_CASE("a fault entry that does not fit names the entry, the key, the value and what is allowed") {
    CHECK_THROWS_WITH(faults("[[fault]]\nat_s = 1\nsensor = 'sim_mag'\nkind = 'silent'\n"
                             "[[fault]]\nat_s = 20.0\nsensor = 'sim_mag'\nknd = 'silent'"),
                      Catch::Contains("config [simulator] fault #2 (at_s = 20): unknown key 'knd'") &&
                          Catch::Contains("an entry has at_s, sensor, kind and"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mgn'\nkind = 'silent'"),
                      Catch::Contains("fault #1 (at_s = 1): sensor = \"sim_mgn\": expected a magnetometer's name "
                                      "(\"sim_mag\", \"mag_b\"), \"sim_accel\" or \"battery\""));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mag'\nkind = 'silence'"),
                      Catch::Contains("kind = \"silence\": expected \"silent\", \"stuck\", \"bias\", \"noise\", "
                                      "\"recover\" or \"drain\""));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mag'\nkind = 'bias'"),
                      Catch::Contains("value is missing: kind = \"bias\" needs the bias [x, y, z] in uT"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_accel'\nkind = 'bias'\nvalue = [1, 2]"),
                      Catch::Contains("value = [ 1, 2 ]: expected three finite numbers") &&
                          Catch::Contains("in m/s^2"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mag'\nkind = 'noise'\nvalue = 'high'"),
                      Catch::Contains("value = \"high\": must be a finite number, at least 0"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mag'\nkind = 'noise'\nvalue = -0.1"),
                      Catch::Contains("value = -0.1: must be a finite number, at least 0"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'battery'\nkind = 'drain'\nvalue = nan"),
                      Catch::Contains("value = nan: must be a finite number (kind = \"drain\" needs volts per second"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mag'\nkind = 'silent'\nvalue = 1.0"),
                      Catch::Contains("value = 1: kind = \"silent\" takes no value; remove it"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'sim_mag'\nkind = 'drain'\nvalue = 1.0"),
                      Catch::Contains("kind = \"drain\" applies to the battery only"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 'battery'\nkind = 'bias'\nvalue = [1, 0, 0]"),
                      Catch::Contains("kind = \"bias\" does not apply to the battery"));
    CHECK_THROWS_WITH(entry("sensor = 'sim_mag'\nkind = 'silent'"),
                      Catch::Contains("fault #1 (no at_s): at_s is missing"));
    CHECK_THROWS_WITH(entry("at_s = -1\nsensor = 'sim_mag'\nkind = 'silent'"),
                      Catch::Contains("fault #1 (at_s = -1): at_s = -1: must be a finite number, at least 0"));
    CHECK_THROWS_WITH(entry("at_s = inf\nsensor = 'sim_mag'\nkind = 'silent'"),
                      Catch::Contains("at_s = inf: must be a finite number"));
    CHECK_THROWS_WITH(entry("at_s = '20'\nsensor = 'sim_mag'\nkind = 'silent'"),
                      Catch::Contains("fault #1 (at_s = \"20\"): at_s = \"20\": must be a finite number"));
    CHECK_THROWS_WITH(entry("at_s = 1\nsensor = 3\nkind = 'silent'"),
                      Catch::Contains("sensor = 3: expected a string, found integer"));
    CHECK_THROWS_WITH(faults("fault = 3"), Catch::Contains("config [simulator] fault: expected an array of tables"));
    CHECK_THROWS_WITH(faults("fault = [1]"), Catch::Contains("fault #1 (no at_s): expected a table, found integer"));
    CHECK_THROWS_AS(faults("[[fault]]\nat_s = 1\nsensor = 'sim_mag'\nkind = 'silent'\nvalue = 1"), diddy::ConfigError);
}

TEST_CASE("the simulator's settings carry its fault schedule, checked against its magnetometers") {
    const SimulatorSettings settings = settings_from_config(config(R"(
        magnetometers = ["sim_mag", "mag_b"]
        [[fault]]
        at_s = 3
        sensor = "mag_b"
        kind = "stuck"
    )"));
    REQUIRE(settings.faults.size() == 1);
    CHECK(settings.faults[0].sensor == "mag_b");
    // mag_b is not one of the default magnetometers.
    CHECK_THROWS_WITH(settings_from_config(config("[[fault]]\nat_s = 3\nsensor = 'mag_b'\nkind = 'stuck'")),
                      Catch::Contains("sensor = \"mag_b\": expected a magnetometer's name (\"sim_mag\")"));
}
