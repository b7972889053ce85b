#include "measurement.hpp"
#include "readings.hpp"

#include <catch2/catch.hpp>

#include <limits>

using namespace diddy::pathfinder;
using Catch::Matchers::Contains;

namespace {

const MeasurementLimits limits{};

Reading with_loads(std::vector<Load> loads) { return {42, "sensor", 7, std::move(loads)}; }

}  // namespace

TEST_CASE("measurement: a magnetometer's bearing is accepted", "[measurement]") {
    const MeasurementCheck check = check_measurement(test::magnetometer(42, 123.5), limits);
    REQUIRE(check.sample.has_value());
    CHECK(check.rejection.empty());
    CHECK(check.sample->utime == 42);
    CHECK(check.sample->bearing_deg == 123.5);
    CHECK_FALSE(check.sample->acceleration_x_mps2.has_value());
}

TEST_CASE("measurement: an accelerometer's x is accepted and y z breaking are ignored", "[measurement]") {
    const MeasurementCheck check = check_measurement(test::accelerometer(42, -0.04, 1.0), limits);
    REQUIRE(check.sample.has_value());
    CHECK(check.sample->acceleration_x_mps2 == -0.04);
    CHECK_FALSE(check.sample->bearing_deg.has_value());
    // x alone is enough.
    CHECK(check_measurement(with_loads({{"x", 0.01}}), limits).sample.has_value());
}

TEST_CASE("measurement: one with both a bearing and an x carries both", "[measurement]") {
    const MeasurementCheck check = check_measurement(with_loads({{"x", 0.01}, {"bearing", 10}}), limits);
    REQUIRE(check.sample.has_value());
    CHECK(check.sample->bearing_deg == 10);
    CHECK(check.sample->acceleration_x_mps2 == 0.01);
}

TEST_CASE("measurement: no loads is rejected", "[measurement]") {
    const MeasurementCheck check = check_measurement(with_loads({}), limits);
    CHECK_FALSE(check.sample.has_value());
    CHECK(check.rejection == "no loads");
}

TEST_CASE("measurement: an unknown description is rejected", "[measurement]") {
    const MeasurementCheck check = check_measurement(with_loads({{"bearing", 10}, {"heading", 10}}), limits);
    CHECK_FALSE(check.sample.has_value());
    CHECK_THAT(check.rejection, Contains("unknown load description 'heading'"));
    CHECK_FALSE(check_measurement(with_loads({{"X", 0.1}}), limits).sample.has_value());  // names are exact
}

TEST_CASE("measurement: a non-finite value is rejected", "[measurement]") {
    const double values[] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity(),
                             -std::numeric_limits<double>::infinity()};
    for (double value : values) {
        CAPTURE(value);
        for (const char* description : {"bearing", "x", "y", "z", "breaking"}) {
            CAPTURE(description);
            std::vector<Load> loads{{"x", 0.0}};
            if (std::string(description) == "x") loads.clear();
            loads.push_back({description, value});
            const MeasurementCheck check = check_measurement(with_loads(loads), limits);
            CHECK_FALSE(check.sample.has_value());
            CHECK_THAT(check.rejection, Contains("is not finite"));
        }
    }
}

TEST_CASE("measurement: an accelerometer measurement without x is rejected", "[measurement]") {
    const MeasurementCheck check =
        check_measurement(with_loads({{"y", 0.0}, {"z", 9.81}, {"breaking", 0.0}}), limits);
    CHECK_FALSE(check.sample.has_value());
    CHECK(check.rejection == "accelerometer measurement without an 'x' load");
    CHECK_FALSE(check_measurement(with_loads({{"bearing", 10}, {"breaking", 1}}), limits).sample.has_value());
}

TEST_CASE("measurement: a repeated description is rejected", "[measurement]") {
    const MeasurementCheck check = check_measurement(with_loads({{"bearing", 10}, {"bearing", 20}}), limits);
    CHECK_FALSE(check.sample.has_value());
    CHECK_THAT(check.rejection, Contains("'bearing' appears twice"));
}

TEST_CASE("measurement: an implausible acceleration is rejected", "[measurement]") {
    CHECK_FALSE(check_measurement(with_loads({{"x", 1e300}}), limits).sample.has_value());
    CHECK_FALSE(check_measurement(with_loads({{"x", -100.5}}), limits).sample.has_value());
    CHECK(check_measurement(with_loads({{"x", -100.0}}), limits).sample.has_value());
}

TEST_CASE("measurement: any bearing value is accepted (the estimator wraps it)", "[measurement]") {
    CHECK(check_measurement(test::magnetometer(1, -10.0), limits).sample.has_value());
    CHECK(check_measurement(test::magnetometer(1, 725.0), limits).sample.has_value());
}
