#include "settings_from_config.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <string>

using namespace diddy::simulator;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

}  // namespace

TEST_CASE("the simulator settings default to the thesis's robot") {
    const SimulatorSettings settings = settings_from_config(config(""));
    CHECK(settings.start.x_m == 1.0);
    CHECK(settings.start.y_m == 1.0);
    CHECK(settings.start.bearing_deg == 90.0);
    CHECK(settings.dynamics.acceleration_mps2 == 0.01);
    CHECK(settings.dynamics.braking_mps2 == 0.04);
    CHECK(settings.dynamics.top_speed_mps == 0.08);
    CHECK(settings.dynamics.rotation_dps == 23.0);
    CHECK(settings.dynamics.track_width_m == 0.2);
    CHECK(settings.step_ms == 10);
    CHECK(settings.sensor_rate_hz == 100.0);
    CHECK(settings.earth_field_ut == Eigen::Vector3d(0.0, 13.5, -50.0));
    CHECK(settings.magnetometer.stddev == 0.0);
    CHECK(settings.magnetometer.bias == Eigen::Vector3d::Zero());
    CHECK(settings.accelerometer.dropout == 0.0);
    CHECK(settings.seed == 1);
    CHECK(settings.battery_volts == 12.0);
    CHECK(settings.battery_drain_v_per_s == 0.0);
    CHECK(settings.magnetometers == std::vector<std::string>{"sim_mag"});
    CHECK(settings.faults.empty());
    CHECK(settings.start_utime == 1000000);
    CHECK(settings.rate == 1.0);
    CHECK(settings.lockstep_timeout_ms == 100);
    CHECK(settings.deadman_ms == diddy::motor_deadman_ms);  // the motor drivers' default: one definition
    CHECK(settings.latency_report_path.empty());
}

TEST_CASE("the simulator settings read every key") {
    const SimulatorSettings settings = settings_from_config(config(R"(
        start_x = 2
        start_bearing_deg = 45.5
        step_ms = 5
        rate = 0
        earth_field_ut = [1, 20.0, -40]
        mag_bias_ut = [0.5, 0, 0]
        mag_noise_ut = 0.2
        accel_dropout = 0.1
        seed = 77
        temperature_c = 25
        latency_report_path = "/tmp/latency.json"
        magnetometers = ["front", "mag b"]
        battery_drain_v_per_s = -0.5
        deadman_ms = 400
    )"));
    CHECK(settings.deadman_us() == 400'000);
    CHECK(settings.magnetometers == std::vector<std::string>{"front", "mag b"});
    CHECK(settings.battery_drain_v_per_s == -0.5);
    CHECK(settings.start.x_m == 2.0);
    CHECK(settings.start.bearing_deg == 45.5);
    CHECK(settings.step_ms == 5);
    CHECK(settings.rate == 0.0);
    CHECK(settings.earth_field_ut == Eigen::Vector3d(1.0, 20.0, -40.0));
    CHECK(settings.magnetometer.bias == Eigen::Vector3d(0.5, 0.0, 0.0));
    CHECK(settings.magnetometer.stddev == 0.2);
    CHECK(settings.accelerometer.dropout == 0.1);
    CHECK(settings.seed == 77);
    CHECK(settings.temperature_c == 25.0);
    CHECK(settings.latency_report_path == "/tmp/latency.json");
}

TEST_CASE("a wrong type names the key") {
    CHECK_THROWS_WITH(settings_from_config(config("step_ms = 'ten'")),
                      Catch::Contains("[simulator] step_ms: expected an integer, found string"));
    CHECK_THROWS_WITH(settings_from_config(config("top_speed_mps = true")),
                      Catch::Contains("[simulator] top_speed_mps: expected a number"));
    CHECK_THROWS_WITH(settings_from_config(config("earth_field_ut = [1.0, 2.0]")),
                      Catch::Contains("[simulator] earth_field_ut: expected a list of 3 numbers"));
    CHECK_THROWS_WITH(settings_from_config(config("mag_bias_ut = 'up'")),
                      Catch::Contains("[simulator] mag_bias_ut: expected a list of 3 numbers"));
    CHECK_THROWS_WITH(settings_from_config(config("accel_bias_mps2 = [1, 'a', 2]")),
                      Catch::Contains("[simulator] accel_bias_mps2: expected a list of 3 numbers"));
    CHECK_THROWS_AS(settings_from_config(config("seed = 1.5")), diddy::ConfigError);
}

TEST_CASE("a value out of range names the key and the value") {
    CHECK_THROWS_WITH(settings_from_config(config("step_ms = 0")), Catch::Contains("[simulator] step_ms = 0: must be"));
    CHECK_THROWS_WITH(settings_from_config(config("mag_dropout = 1.0")),
                      Catch::Contains("[simulator] mag_dropout = 1: must be at least 0 and below 1"));
    CHECK_THROWS_WITH(settings_from_config(config("braking_mps2 = -0.04")),
                      Catch::Contains("[simulator] braking_mps2 = -0.04: must be above 0"));
    CHECK_THROWS_WITH(settings_from_config(config("rate = -1")), Catch::Contains("[simulator] rate = -1"));
    CHECK_THROWS_WITH(settings_from_config(config("sensor_rate_hz = 0")), Catch::Contains("sensor_rate_hz = 0"));
    CHECK_THROWS_WITH(settings_from_config(config("start_x = nan")), Catch::Contains("start_x = nan"));
}

TEST_CASE("every key the simulator reads is known, and only those") {
    const diddy::Config typo = config("step_ms = 10\nstep_mss = 5\nrate = 0\ntopspeed = 1");
    settings_from_config(typo);
    CHECK(typo.unknown_keys() == std::vector<std::string>{"step_mss", "topspeed"});
    CHECK_THAT(typo.unknown_keys_problem(), Catch::Contains("'step_mss' (did you mean step_ms?)"));
    const diddy::Config every_key = config(R"(
        start_x = 1
        start_y = 1
        start_bearing_deg = 90
        acceleration_mps2 = 0.01
        braking_mps2 = 0.04
        top_speed_mps = 0.08
        rotation_dps = 23
        track_width_m = 0.2
        step_ms = 10
        sensor_rate_hz = 100
        earth_field_ut = [0, 13.5, -50]
        mag_noise_ut = 0
        mag_bias_ut = [0, 0, 0]
        mag_dropout = 0
        accel_noise_mps2 = 0
        accel_bias_mps2 = [0, 0, 0]
        accel_dropout = 0
        seed = 1
        battery_volts = 12
        temperature_c = 20
        start_utime = 1000000
        rate = 1
        lockstep_timeout_ms = 100
        lockstep_poll_ms = 2
        latency_report_path = ""
        magnetometers = ["sim_mag"]
        battery_drain_v_per_s = 0.0
        [[fault]]
        at_s = 1.0
        sensor = "sim_mag"
        kind = "recover"
    )");
    settings_from_config(every_key);
    CHECK(every_key.unknown_keys().empty());
}

TEST_CASE("magnetometer names are non-empty, unique, printable, at most 64 characters and not another sensor's") {
    CHECK(settings_from_config(config("magnetometers = []")).magnetometers.empty());
    CHECK(settings_from_config(config("magnetometers = ['" + std::string(64, 'm') + "']")).magnetometers.size() == 1);
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = ['a', '']")),
                      Catch::Contains("config [simulator] magnetometers: entry 2 (\"\") is empty: give each "
                                      "magnetometer a name of its own, 1 to 64 printable characters"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = ['sim_mag', 'mag_b', 'sim_mag']")),
                      Catch::Contains("entry 3 (\"sim_mag\") names a magnetometer already listed"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = ['" + std::string(65, 'm') + "']")),
                      Catch::Contains("has 65 characters"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = [\"mag\\tb\"]")),
                      Catch::Contains("entry 1 (\"mag?b\") has a character that is not printable"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = ['battery']")),
                      Catch::Contains("is what the fault schedule calls the battery"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = ['sim_accel']")),
                      Catch::Contains("is what the fault schedule calls the accelerometer"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = 'sim_mag'")),
                      Catch::Contains("[simulator] magnetometers: expected a list of strings, e.g. magnetometers = "
                                      "[\"name\"], found string"));
    CHECK_THROWS_WITH(settings_from_config(config("magnetometers = ['a', 2]")),
                      Catch::Contains("found integer as entry 2"));
    CHECK_THROWS_WITH(settings_from_config(config("battery_drain_v_per_s = inf")),
                      Catch::Contains("battery_drain_v_per_s = inf: must be a finite number"));
}
