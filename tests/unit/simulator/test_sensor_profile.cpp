// The sensor profiles and their keys in [simulator]: a profile sets the defaults, each key
// given overrides it, and a wrong value is refused naming the key, the value and the fix.

#include "sensor_profile.hpp"
#include "settings_from_config.hpp"

#include <catch2/catch.hpp>

#include <stdexcept>
#include <string>

using namespace diddy::simulator;

namespace {

diddy::Config config(const std::string& toml) { return diddy::Config("simulator", toml::parse(toml)); }

SimulatorSettings read(const std::string& toml) { return settings_from_config(config(toml)); }

void check_clean(const SimulatorSettings& settings) {
    const SensorProfile& clean = settings.sensors;
    CHECK(clean.name == "clean");
    CHECK(clean.accel_range_g == 0);
    CHECK(clean.accel_noise_density_ug == 0.0);
    CHECK_FALSE(clean.accel_rate_hz);
    CHECK(clean.accel_zero_g_offset_sd_mg == Eigen::Vector3d::Zero());
    CHECK(clean.accel_offset_tempco_mg_per_c == 0.0);
    CHECK(clean.tilt_sd_deg == 0.0);
    CHECK_FALSE(clean.tilt);
    CHECK(clean.mag_resolution_ut == 0.0);
    CHECK(clean.mag_range_ut == 0.0);
    CHECK(clean.mag_hard_iron_sd_ut == 0.0);
    CHECK_FALSE(clean.mag_hard_iron_ut);
    CHECK(clean.motor_field_ut == 0.0);
    CHECK(clean.motor_speed_sd == 0.0);
    CHECK_FALSE(clean.motor_speed_factors);
    CHECK(settings.magnetometer.stddev == 0.0);
}

}  // namespace

TEST_CASE("without a sensors key the profile is clean: nothing of it is on") {
    check_clean(read(""));
    check_clean(read("sensors = 'clean'"));
    check_clean(SimulatorSettings{});
}

TEST_CASE("the xloborg profile has the XLoBorg's chips, a tilted board and motors that differ") {
    const SimulatorSettings settings = read("sensors = 'xloborg'");
    const SensorProfile& xloborg = settings.sensors;
    CHECK(xloborg.name == "xloborg");
    CHECK(xloborg.accel_range_g == 2);
    CHECK(xloborg.accel_noise_density_ug == 99.0);
    CHECK_FALSE(xloborg.accel_rate_hz);  // sensor_rate_hz
    CHECK(xloborg.accel_output_rate_hz(settings.sensor_rate_hz) == 100.0);
    CHECK(xloborg.accel_zero_g_offset_sd_mg == Eigen::Vector3d(17.0, 17.0, 17.0));
    CHECK(xloborg.accel_offset_tempco_mg_per_c == 0.15);
    CHECK(xloborg.tilt_sd_deg == 1.0);
    CHECK(xloborg.mag_resolution_ut == 0.1);
    CHECK(xloborg.mag_range_ut == 1000.0);
    CHECK(settings.magnetometer.stddev == 0.25);
    CHECK(xloborg.mag_hard_iron_sd_ut == 50.0);
    CHECK(xloborg.motor_field_ut == 0.5);
    CHECK(xloborg.motor_speed_sd == 0.02);
    // What the profile does not govern stays as configured.
    CHECK(settings.accelerometer.stddev == 0.0);
    CHECK(settings.magnetometer.bias == Eigen::Vector3d::Zero());
}

TEST_CASE("apply_sensor_profile sets what a profile governs and refuses an unknown name with the known ones") {
    SimulatorSettings settings;
    settings.magnetometer.bias = {1.0, 2.0, 3.0};
    apply_sensor_profile(settings, "xloborg");
    CHECK(settings.sensors.accel_range_g == 2);
    CHECK(settings.magnetometer.stddev == 0.25);
    CHECK(settings.magnetometer.bias == Eigen::Vector3d(1.0, 2.0, 3.0));
    apply_sensor_profile(settings, "clean");
    check_clean(settings);
    CHECK_THROWS_AS(apply_sensor_profile(settings, "real"), std::invalid_argument);
    CHECK_THROWS_WITH(apply_sensor_profile(settings, "real"),
                      Catch::Contains("\"real\"") && Catch::Contains("\"clean\", \"xloborg\""));
    CHECK(sensor_profile_names() == std::vector<std::string>{"clean", "xloborg"});
    for (const auto& name : sensor_profile_names()) {
        CHECK(read("sensors = '" + name + "'").sensors.name == name);  // the config knows every one
    }
}

TEST_CASE("a key given overrides the profile's value, with any profile") {
    const SimulatorSettings less_iron = read("sensors = 'xloborg'\nmag_hard_iron_sd_ut = 0\nmag_noise_ut = 0.4");
    CHECK(less_iron.sensors.mag_hard_iron_sd_ut == 0.0);
    CHECK(less_iron.magnetometer.stddev == 0.4);
    CHECK(less_iron.sensors.accel_range_g == 2);  // the rest is the profile's

    const SimulatorSettings tilt_alone = read("tilt_deg = [1.5, -2]");
    CHECK(tilt_alone.sensors.name == "clean");
    REQUIRE(tilt_alone.sensors.tilt);
    CHECK(tilt_alone.sensors.tilt->roll_deg == 1.5);
    CHECK(tilt_alone.sensors.tilt->pitch_deg == -2.0);
    CHECK(tilt_alone.sensors.accel_range_g == 0);

    const SimulatorSettings every = read(R"(
        sensors = "clean"
        accel_range_g = 8
        accel_noise_density_ug = 126
        accel_rate_hz = 400
        accel_zero_g_offset_sd_mg = [10, 10, 25]
        accel_offset_tempco_mg_per_c = 0.2
        tilt_sd_deg = 2
        mag_resolution_ut = 0.2
        mag_range_ut = 500
        mag_hard_iron_sd_ut = 20
        mag_hard_iron_ut = [1, -2, 3]
        motor_field_ut = 1.5
        motor_speed_sd = 0.05
        motor_speed_factors = [1.03, 0.97]
    )");
    const SensorProfile& profile = every.sensors;
    CHECK(profile.accel_range_g == 8);
    CHECK(profile.accel_noise_density_ug == 126.0);
    CHECK(profile.accel_rate_hz == 400.0);
    CHECK(profile.accel_zero_g_offset_sd_mg == Eigen::Vector3d(10.0, 10.0, 25.0));
    CHECK(profile.accel_offset_tempco_mg_per_c == 0.2);
    CHECK(profile.tilt_sd_deg == 2.0);
    CHECK(profile.mag_resolution_ut == 0.2);
    CHECK(profile.mag_range_ut == 500.0);
    CHECK(profile.mag_hard_iron_sd_ut == 20.0);
    CHECK(profile.mag_hard_iron_ut == Eigen::Vector3d(1.0, -2.0, 3.0));
    CHECK(profile.motor_field_ut == 1.5);
    CHECK(profile.motor_speed_sd == 0.05);
    REQUIRE(profile.motor_speed_factors);
    CHECK(profile.motor_speed_factors->left == 1.03);
    CHECK(profile.motor_speed_factors->right == 0.97);
}

TEST_CASE("every sensor profile key is known to the simulator") {
    const diddy::Config table = config(R"(
        sensors = "xloborg"
        accel_range_g = 4
        accel_noise_density_ug = 99
        accel_rate_hz = 100
        accel_zero_g_offset_sd_mg = [17, 17, 17]
        accel_offset_tempco_mg_per_c = 0.15
        tilt_sd_deg = 1
        tilt_deg = [0, 0]
        mag_resolution_ut = 0.1
        mag_range_ut = 1000
        mag_hard_iron_sd_ut = 50
        mag_hard_iron_ut = [0, 0, 0]
        motor_field_ut = 0.5
        motor_speed_sd = 0.02
        motor_speed_factors = [1, 1]
    )");
    settings_from_config(table);
    CHECK(table.unknown_keys().empty());
    const diddy::Config typo = config("sensor = 'xloborg'\ntilt_sd_dg = 1");
    settings_from_config(typo);
    CHECK_THAT(typo.unknown_keys_problem(), Catch::Contains("'sensor' (did you mean sensors?)"));
    CHECK_THAT(typo.unknown_keys_problem(), Catch::Contains("'tilt_sd_dg' (did you mean tilt_sd_deg?)"));
}

TEST_CASE("a wrong sensor profile value is refused naming the key, the value and the fix") {
    CHECK_THROWS_WITH(read("sensors = 'real'"),
                      Catch::Contains("config [simulator] sensors = \"real\": expected one of \"clean\", \"xloborg\"") &&
                          Catch::Contains("fix the value in the host's config file"));
    CHECK_THROWS_WITH(read("accel_range_g = 3"),
                      Catch::Contains("config [simulator] accel_range_g = 3: expected 2, 4 or 8") &&
                          Catch::Contains("or 0 (no quantisation); fix the value"));
    CHECK_THROWS_WITH(read("accel_range_g = 16"), Catch::Contains("accel_range_g = 16: expected 2, 4 or 8"));
    CHECK_THROWS_WITH(read("accel_range_g = -2"), Catch::Contains("accel_range_g = -2: expected 2, 4 or 8"));
    CHECK_THROWS_WITH(read("accel_range_g = 2.5"), Catch::Contains("[simulator] accel_range_g: expected an integer"));
    CHECK_THROWS_WITH(read("accel_noise_density_ug = -99"),
                      Catch::Contains("[simulator] accel_noise_density_ug = -99: must be at least 0"));
    CHECK_THROWS_WITH(read("accel_rate_hz = 0"), Catch::Contains("[simulator] accel_rate_hz = 0: must be above 0"));
    CHECK_THROWS_WITH(read("accel_zero_g_offset_sd_mg = [17, -17, 17]"),
                      Catch::Contains("[simulator] accel_zero_g_offset_sd_mg = -17: must be at least 0"));
    CHECK_THROWS_WITH(read("accel_zero_g_offset_sd_mg = 17"),
                      Catch::Contains("[simulator] accel_zero_g_offset_sd_mg: expected a list of 3 numbers"));
    CHECK_THROWS_WITH(read("accel_offset_tempco_mg_per_c = -0.15"),
                      Catch::Contains("accel_offset_tempco_mg_per_c = -0.15: must be at least 0"));
    CHECK_THROWS_WITH(read("tilt_sd_deg = 20"), Catch::Contains("[simulator] tilt_sd_deg = 20: must be from 0 to 10"));
    CHECK_THROWS_WITH(read("tilt_deg = [1]"), Catch::Contains("[simulator] tilt_deg: expected a list of 2 numbers"));
    CHECK_THROWS_WITH(read("tilt_deg = [1, 50]"), Catch::Contains("[simulator] tilt_deg = 50: must be from -45 to 45"));
    CHECK_THROWS_WITH(read("mag_resolution_ut = -0.1"), Catch::Contains("mag_resolution_ut = -0.1: must be at least 0"));
    CHECK_THROWS_WITH(read("mag_range_ut = -1"), Catch::Contains("mag_range_ut = -1: must be at least 0"));
    CHECK_THROWS_WITH(read("mag_hard_iron_sd_ut = -5"), Catch::Contains("mag_hard_iron_sd_ut = -5: must be at least 0"));
    CHECK_THROWS_WITH(read("mag_hard_iron_ut = [1, 2]"),
                      Catch::Contains("[simulator] mag_hard_iron_ut: expected a list of 3 numbers"));
    CHECK_THROWS_WITH(read("motor_field_ut = -0.5"), Catch::Contains("motor_field_ut = -0.5: must be at least 0"));
    CHECK_THROWS_WITH(read("motor_speed_sd = 0.5"), Catch::Contains("motor_speed_sd = 0.5: must be from 0 to 0.2"));
    CHECK_THROWS_WITH(read("motor_speed_factors = [1, 0]"),
                      Catch::Contains("[simulator] motor_speed_factors = 0: must be above 0 and at most 2"));
    CHECK_THROWS_WITH(read("motor_speed_factors = 1.0"),
                      Catch::Contains("[simulator] motor_speed_factors: expected a list of 2 numbers"));
}
