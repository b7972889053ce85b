// An uncalibrated compass with hard iron is told from the raw field's strength; the clean
// simulator's (the Earth's field alone) is not blamed.

#include "hard_iron_sign.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using diddy::magnetometer::FieldStrength;
using diddy::magnetometer::hard_iron_sign;

TEST_CASE("hard iron: the Earth's horizontal field alone, at any bearing, is no sign", "[hard iron]") {
    for (int bearing = 0; bearing < 360; bearing += 15) {
        const double rad = bearing * M_PI / 180.0;
        CHECK_FALSE(hard_iron_sign(13.5 * std::cos(rad), -13.5 * std::sin(rad), {}));
        // A tilted board or a little soft iron changes the strength a little.
        CHECK_FALSE(hard_iron_sign(11.0 * std::cos(rad), -16.0 * std::sin(rad), {}));
    }
}

TEST_CASE("hard iron: the simulator's xloborg draw (seed 1) is a sign, with the fix", "[hard iron]") {
    // Its hard iron (23.22, -53.04) uT plus the Earth's 13.5 uT facing east.
    const auto sign = hard_iron_sign(23.22, -53.04 - 13.5, {});
    REQUIRE(sign);
    CHECK_THAT(*sign, Catch::StartsWith("uncalibrated: no calibration_file and no offset_ut, and the raw horizontal "
                                        "field is 70.5 uT, not about 13.5 uT"));
    CHECK_THAT(*sign, Catch::Contains("diddy-ctl calibrate magnetometer"));
}

TEST_CASE("hard iron: a field that nearly cancels is a sign too, and the place's field is configurable", "[hard iron]") {
    CHECK(hard_iron_sign(2.0, -1.0, {}));
    // Near the equator the Earth's horizontal field is about 35 uT.
    CHECK_FALSE(hard_iron_sign(35.0, 0.0, FieldStrength{35.0}));
    CHECK(hard_iron_sign(35.0, 0.0, {}));
}
