#include "calibration_file.hpp"
#include "magnetometer_calibration.hpp"

#include <catch2/catch.hpp>

#include <sstream>

using namespace diddy::calibration;

namespace {

const std::filesystem::path kPath = "/robot/calibration.toml";

toml::table parsed(const std::string& text) { return toml::parse(text, kPath.string()); }

std::optional<MagnetometerCalibration> read(const std::string& text) {
    return magnetometer_calibration(parsed(text), "magnetometer", kPath);
}

}  // namespace

TEST_CASE("the table diddy-ctl writes reads back as the calibration, rounded to 1 nT and 1e-4") {
    MagnetometerCalibration written;
    written.offset_ut = {12.00349, -6.99951, 0.25};
    written.scale = {1.000049, 0.99996, 1.0};
    written.sensor = "sim_mag";
    toml::table root{{"magnetometer", magnetometer_table(written, toml::table{{"samples", 1234}})}};
    std::ostringstream text;
    text << root;  // through the text, as in the file
    const auto calibration = read(text.str());
    REQUIRE(calibration);
    CHECK(calibration->offset_ut[0] == Approx(12.003).margin(1e-12));
    CHECK(calibration->offset_ut[1] == Approx(-7.0).margin(1e-12));
    CHECK(calibration->offset_ut[2] == Approx(0.25).margin(1e-12));
    CHECK(calibration->scale[0] == Approx(1.0).margin(1e-12));
    CHECK(calibration->scale[1] == Approx(1.0).margin(1e-12));
    CHECK(calibration->sensor == "sim_mag");
}

TEST_CASE("a file without the instance's table has no calibration for it") {
    CHECK_FALSE(read("[mag_b]\noffset_ut = [1.0, 2.0, 3.0]\n"));
}

TEST_CASE("scale is optional, integers count as numbers, and the fit table holds anything") {
    const auto calibration = read("[magnetometer]\noffset_ut = [12, -7, 0]\n[magnetometer.fit]\nwhatever = 1\n");
    REQUIRE(calibration);
    CHECK(calibration->offset_ut == std::array<double, 3>{12.0, -7.0, 0.0});
    CHECK(calibration->scale == std::array<double, 3>{1.0, 1.0, 1.0});
    CHECK(calibration->sensor.empty());
}

TEST_CASE("a malformed table names the file, the line, the key and the fix") {
    const std::string fix = "fix that line, or run diddy-ctl calibrate magnetometer again";
    CHECK_THROWS_WITH(read("[magnetometer]\n\noffset_ut = [12.0, -7.0]\n"),
                      Catch::Contains("calibration file /robot/calibration.toml line 3: [magnetometer] offset_ut: "
                                      "expected a list of 3 finite numbers") &&
                          Catch::Contains(fix));
    CHECK_THROWS_WITH(read("[magnetometer]\noffset_ut = [12.0, -7.0, nan]\n"), Catch::Contains("line 2") && Catch::Contains("finite"));
    CHECK_THROWS_WITH(read("[magnetometer]\noffset_ut = [1, 2, 3]\nscale = [1.0, 0.0, 1.0]\n"),
                      Catch::Contains("line 3") && Catch::Contains("a scale of 0 is not a magnetometer's (from 0.2 to 5)"));
    CHECK_THROWS_WITH(read("[magnetometer]\noffset_ut = [1, 2, 3]\nofset = 2\n"),
                      Catch::Contains("line 3: [magnetometer] unknown key 'ofset'; it reads offset_ut, scale, fit; " + fix));
    CHECK_THROWS_WITH(read("[magnetometer]\noffset_ut = [1, 2, 3]\nscales = [1, 1, 1]\n"),
                      Catch::Contains("line 3: [magnetometer] unknown key 'scales' (did you mean scale?)"));
    CHECK_THROWS_WITH(read("[magnetometer]\nscale = [1, 1, 1]\n"), Catch::Contains("line 1") && Catch::Contains("has no offset_ut"));
    CHECK_THROWS_WITH(read("magnetometer = 3\n"), Catch::Contains("line 1: magnetometer must be a table"));
    CHECK_THROWS_WITH(read("[magnetometer]\noffset_ut = [1, 2, 3]\nfit = 2\n"), Catch::Contains("fit must be a table"));
    CHECK_THROWS_WITH(read("[magnetometer]\noffset_ut = [1, 2, 3]\n[magnetometer.fit]\nsensor = 7\n"),
                      Catch::Contains("line 4") && Catch::Contains("fit.sensor: expected a string"));
}

TEST_CASE("the calibrated field is the offset taken off, then the scale applied") {
    MagnetometerCalibration calibration;
    calibration.offset_ut = {12.0, -7.0, 0.0};
    calibration.scale = {0.5, 2.0, 1.0};
    const PlanePoint field = calibrated_horizontal(calibration, 14.0, -6.0);
    CHECK(field.x == 1.0);
    CHECK(field.y == 2.0);
}
