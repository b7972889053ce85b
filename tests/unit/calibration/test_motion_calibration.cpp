#include "calibration_file.hpp"
#include "motion_calibration.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <sstream>

using namespace diddy::calibration;

namespace {

const std::filesystem::path kPath = "/robot/calibration.toml";

std::optional<MotionCalibration> read(const std::string& text) {
    return motion_calibration(toml::parse(text, kPath.string()), "pathfinder", kPath);
}

PowerCurve curve(std::vector<double> powers, std::vector<double> values) { return {std::move(powers), std::move(values)}; }

// Bearings of a steady turn at `dps` from `start_deg`, one every 10 ms, wrapped to [0, 360) as
// the magnetometer publishes them, with uniform noise of +-noise_deg.
std::vector<TimedBearing> turn(double start_deg, double dps, double seconds, double noise_deg = 0.0) {
    std::mt19937 random(7);
    std::uniform_real_distribution<double> noise(-noise_deg, noise_deg);
    std::vector<TimedBearing> bearings;
    for (int64_t utime = 5'000'000; utime <= 5'000'000 + static_cast<int64_t>(seconds * 1e6); utime += 10'000) {
        const double bearing = start_deg + dps * static_cast<double>(utime - 5'000'000) / 1e6 + noise(random);
        bearings.push_back({utime, bearing - 360.0 * std::floor(bearing / 360.0)});
    }
    return bearings;
}

}  // namespace

TEST_CASE("the tables diddy-ctl writes read back as the curves, rounded to 1e-5") {
    const PowerCurve speed = curve({50.0, 100.0}, {0.0410004, 0.079296});
    const PowerCurve rotation = curve({100.0}, {22.7});
    toml::table instance{{"speed", motion_part_table(speed, "mps", toml::table{{"distance_m", 3.76}})},
                         {"rotation", motion_part_table(rotation, "dps", toml::table{})}};
    toml::table root{{"pathfinder", instance}, {"magnetometer", toml::table{{"offset_ut", toml::array{1.0, 2.0, 0.0}}}}};
    std::ostringstream text;
    text << root;  // through the text, as in the file
    const auto calibration = read(text.str());
    REQUIRE(calibration);
    REQUIRE(calibration->speed_mps);
    REQUIRE(calibration->rotation_dps);
    CHECK(calibration->speed_mps->power_percent == std::vector<double>{50.0, 100.0});
    CHECK(calibration->speed_mps->value[0] == Approx(0.041).margin(1e-12));
    CHECK(calibration->speed_mps->value[1] == Approx(0.0793).margin(1e-12));
    CHECK(calibration->rotation_dps->value == std::vector<double>{22.7});
}

TEST_CASE("either part may be missing, and a file with neither has no motion calibration") {
    const auto rotation_only = read("[pathfinder.rotation]\npower_percent = [100]\ndps = [23]\n");
    REQUIRE(rotation_only);
    CHECK_FALSE(rotation_only->speed_mps);
    REQUIRE(rotation_only->rotation_dps);
    CHECK(rotation_only->rotation_dps->value == std::vector<double>{23.0});  // integers count
    const auto speed_only = read("[pathfinder.speed]\npower_percent = [100.0]\nmps = [0.08]\n[pathfinder.speed.fit]\nanything = 'x'\n");
    REQUIRE(speed_only);
    CHECK(speed_only->speed_mps);
    CHECK_FALSE(speed_only->rotation_dps);
    CHECK_FALSE(read("[magnetometer]\noffset_ut = [1.0, 2.0, 3.0]\n"));
    CHECK_FALSE(read("[pathfinder]\n"));
    // Another instance's table is not this one's.
    CHECK_FALSE(motion_calibration(toml::parse("[pathfinder.speed]\npower_percent = [100.0]\nmps = [0.08]\n"),
                                   "pathfinder_b", kPath));
}

TEST_CASE("a malformed motion table names the file, the line, the key and the fix") {
    const std::string speed_fix = "; fix that line, or run diddy-ctl calibrate speed again";
    const std::string rotation_fix = "; fix that line, or run diddy-ctl calibrate rotation again";
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [50.0, 100.0]\nmps = [0.04]\n"),
                      Catch::Contains("calibration file /robot/calibration.toml line 3: [pathfinder.speed] "
                                      "power_percent has 2 powers but mps has 1 values: one value per power" +
                                      speed_fix));
    CHECK_THROWS_WITH(read("[pathfinder.rotation]\npower_percent = [120.0]\ndps = [23.0]\n"),
                      Catch::Contains("line 2: [pathfinder.rotation] power_percent: 120 is not a power: each is above 0 "
                                      "and at most 100" +
                                      rotation_fix));
    CHECK_THROWS_WITH(read("[pathfinder.rotation]\npower_percent = [0.0]\ndps = [23.0]\n"),
                      Catch::Contains("line 2") && Catch::Contains("0 is not a power"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0, 50.0]\nmps = [0.08, 0.04]\n"),
                      Catch::Contains("line 2: [pathfinder.speed] power_percent: not ascending (50 after 100)"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [50.0, 50.0]\nmps = [0.04, 0.04]\n"),
                      Catch::Contains("not ascending (50 after 50)"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0]\nmps = [-0.08]\n"),
                      Catch::Contains("line 3: [pathfinder.speed] mps: -0.08 is not a speed: each is a finite number "
                                      "above 0" +
                                      speed_fix));
    CHECK_THROWS_WITH(read("[pathfinder.rotation]\npower_percent = [100.0]\ndps = [0.0]\n"),
                      Catch::Contains("line 3") && Catch::Contains("dps: 0 is not a rotation rate"));
    CHECK_THROWS_WITH(read("[pathfinder.rotation]\npower_percent = [100.0]\ndps = [nan]\n"),
                      Catch::Contains("line 3") && Catch::Contains("dps: element 1 is not a finite number"));
    CHECK_THROWS_WITH(read("[pathfinder.rotation]\npower_percent = [100.0]\ndps = [inf]\n"),
                      Catch::Contains("line 3") && Catch::Contains("not a finite number"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0]\nmps = ['fast']\n"),
                      Catch::Contains("line 3") && Catch::Contains("mps: element 1 is not a finite number"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0]\nmps = 0.08\n"),
                      Catch::Contains("line 3") && Catch::Contains("mps: expected a list of one or more numbers"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = []\nmps = []\n"),
                      Catch::Contains("line 2") && Catch::Contains("power_percent: expected a list of one or more numbers"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0]\n"),
                      Catch::Contains("line 1: [pathfinder.speed] has no mps, e.g. mps = [0.041, 0.0793]"));
    CHECK_THROWS_WITH(read("[pathfinder.rotation]\ndps = [23.0]\n"),
                      Catch::Contains("line 1: [pathfinder.rotation] has no power_percent"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0]\nmps = [0.08]\nmsp = [1.0]\n"),
                      Catch::Contains("line 4: [pathfinder.speed] unknown key 'msp' (did you mean mps?); it reads power_percent, "
                                      "mps, fit; fix that line"));
    CHECK_THROWS_WITH(read("[pathfinder.speed]\npower_percent = [100.0]\nmps = [0.08]\nfit = 3\n"),
                      Catch::Contains("line 4") && Catch::Contains("fit must be a table ([pathfinder.speed.fit])"));
    CHECK_THROWS_WITH(read("[pathfinder]\nsped = 1\n"),
                      Catch::Contains("line 2: [pathfinder] unknown key 'sped' (did you mean speed?); it reads speed, rotation; fix that "
                                      "line, or run diddy-ctl calibrate speed and diddy-ctl calibrate rotation again"));
    CHECK_THROWS_WITH(read("[pathfinder]\nspeed = 0.08\n"),
                      Catch::Contains("line 2: [pathfinder] speed must be a table ([pathfinder.speed])" + speed_fix));
    CHECK_THROWS_WITH(read("pathfinder = 3\n"), Catch::Contains("line 1: pathfinder must be a table ([pathfinder])"));
}

TEST_CASE("a power curve is linear between its points, through 0 below the first, proportional above the last") {
    const PowerCurve speed = curve({50.0, 100.0}, {0.04, 0.08 + 0.01});
    CHECK(speed.at(0.0) == 0.0);
    CHECK(speed.at(25.0) == Approx(0.02));         // through (0, 0)
    CHECK(speed.at(50.0) == Approx(0.04));
    CHECK(speed.at(75.0) == Approx(0.065));        // half way from 0.04 to 0.09
    CHECK(speed.at(100.0) == Approx(0.09));
    CHECK(speed.at(-75.0) == Approx(-0.065));      // signed like the power
    CHECK(speed.at(-25.0) == Approx(-0.02));
    const PowerCurve below_full = curve({40.0, 80.0}, {10.0, 20.0});
    CHECK(below_full.at(100.0) == Approx(25.0));    // above the last: in proportion to the power
    CHECK(below_full.at(-120.0) == Approx(-30.0));
    const PowerCurve one = curve({100.0}, {23.0});
    CHECK(one.at(50.0) == Approx(11.5));
    CHECK(one.at(-100.0) == Approx(-23.0));
    CHECK(PowerCurve{}.at(50.0) == 0.0);
}

TEST_CASE("with_point replaces the point at its power, or inserts it in order") {
    const PowerCurve start = curve({50.0, 100.0}, {0.04, 0.08});
    const PowerCurve replaced = with_point(start, 100.0, 0.085);
    CHECK(replaced.power_percent == std::vector<double>{50.0, 100.0});
    CHECK(replaced.value == std::vector<double>{0.04, 0.085});
    const PowerCurve between = with_point(start, 75.0, 0.06);
    CHECK(between.power_percent == std::vector<double>{50.0, 75.0, 100.0});
    CHECK(between.value == std::vector<double>{0.04, 0.06, 0.08});
    const PowerCurve first = with_point(start, 25.0, 0.02);
    CHECK(first.power_percent.front() == 25.0);
    CHECK(first.value.front() == 0.02);
    const PowerCurve empty = with_point(PowerCurve{}, 100.0, 23.0);
    CHECK(empty.power_percent == std::vector<double>{100.0});
    CHECK(empty.value == std::vector<double>{23.0});
}

TEST_CASE("the rotation rate is the slope of the unwrapped bearings, across the 0/360 wrap") {
    // A right turn from 300 deg: through 360 to 0 and round past 300 again (460 deg).
    const auto right = fit_rotation_rate(turn(300.0, 23.0, 20.0));
    REQUIRE(right);
    CHECK(right->dps == Approx(23.0).epsilon(1e-9));
    CHECK(right->residual_deg < 1e-6);
    CHECK(right->turned_deg == Approx(460.0).epsilon(1e-9));
    CHECK(right->bearings == 2001);
    CHECK(right->seconds == Approx(20.0));
    // A left turn from 10 deg: down through 0 to 350 and on.
    const auto left = fit_rotation_rate(turn(10.0, -20.0, 5.0));
    REQUIRE(left);
    CHECK(left->dps == Approx(-20.0).epsilon(1e-9));
    CHECK(left->turned_deg == Approx(-100.0).epsilon(1e-9));
    // With noise of +-1 deg the slope stays within 0.01 deg/s; the residual is the noise's RMS (1/sqrt(3)).
    const auto noisy = fit_rotation_rate(turn(359.5, 22.0, 10.0, 1.0));
    REQUIRE(noisy);
    CHECK(noisy->dps == Approx(22.0).margin(0.01));
    CHECK(noisy->residual_deg == Approx(1.0 / std::sqrt(3.0)).margin(0.05));
}

TEST_CASE("the rotation fit orders the bearings by utime and refuses too few") {
    auto bearings = turn(350.0, 10.0, 3.0);
    std::reverse(bearings.begin(), bearings.end());
    const auto fit = fit_rotation_rate(bearings);
    REQUIRE(fit);
    CHECK(fit->dps == Approx(10.0).epsilon(1e-9));
    CHECK_FALSE(fit_rotation_rate({{1, 10.0}, {2, 11.0}}));
    CHECK_FALSE(fit_rotation_rate({{5, 10.0}, {5, 11.0}, {5, 12.0}}));
}

TEST_CASE("the speed from a distance, against the hand-computed drive") {
    const DriveModel thesis{0.01, 0.04};
    // 0.08 m/s for 50 s: 0.08 * 50 - 0.0064 / 0.02 + 0.0064 / 0.08 = 4 - 0.32 + 0.08 = 3.76 m
    CHECK(drive_distance(0.08, 50.0, thesis) == Approx(3.76).epsilon(1e-12));
    const auto speed = speed_for_distance(3.76, 50.0, thesis);
    REQUIRE(speed);
    CHECK(*speed == Approx(0.08).epsilon(1e-12));
    // 0.1 m/s for 10 s with A = 0.05, B = 0.2: 1 - 0.01/0.1 + 0.01/0.4 = 0.925 m
    const auto faster = speed_for_distance(0.925, 10.0, DriveModel{0.05, 0.2});
    REQUIRE(faster);
    CHECK(*faster == Approx(0.1).epsilon(1e-12));
    // Acceleration and braking alike: the two ramps cancel, v = d / T.
    const auto even = speed_for_distance(2.0, 10.0, DriveModel{0.5, 0.5});
    REQUIRE(even);
    CHECK(*even == Approx(0.2).epsilon(1e-12));
    // Braking slower than accelerating (k > 0): 0.1 * 10 - 0.01 / 0.4 + 0.01 / 0.1 = 1.075 m
    const auto coasting = speed_for_distance(1.075, 10.0, DriveModel{0.2, 0.05});
    REQUIRE(coasting);
    CHECK(*coasting == Approx(0.1).epsilon(1e-12));
}

TEST_CASE("a distance no speed explains has no speed") {
    const DriveModel thesis{0.01, 0.04};
    // In 10 s at 0.01 m/s^2 the robot reaches at most 0.1 m/s: 0.5 + 0.01 / 0.08 = 0.625 m at most.
    CHECK(longest_explained_distance(10.0, thesis) == Approx(0.625).epsilon(1e-12));
    const auto longest = speed_for_distance(0.625, 10.0, thesis);
    REQUIRE(longest);
    CHECK(*longest == Approx(0.1).epsilon(1e-9));
    CHECK_FALSE(speed_for_distance(0.63, 10.0, thesis));
    CHECK_FALSE(speed_for_distance(0.0, 10.0, thesis));
    CHECK_FALSE(speed_for_distance(-1.0, 10.0, thesis));
    CHECK_FALSE(speed_for_distance(0.5, 0.0, thesis));
    CHECK_FALSE(speed_for_distance(std::nan(""), 10.0, thesis));
    CHECK_FALSE(speed_for_distance(0.5, 10.0, DriveModel{0.0, 0.04}));
}
