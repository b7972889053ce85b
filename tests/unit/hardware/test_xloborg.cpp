// The XLoBorg driver against the fake MMA8452Q and MAG3110: identity checks, the configuration
// written in standby, and raw counts to SI units against hand-computed values.

#include "boards/xloborg.hpp"
#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_mag3110.hpp"
#include "fakes/fake_mma8452q.hpp"

#include <catch2/catch.hpp>

#include <cerrno>

using namespace diddy::hw;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

constexpr double g = 9.80665;

struct XloborgRig {
    explicit XloborgRig(XloborgSettings settings = {}) : board(bus, settings) {
        bus.attach(0x1C, accel);
        bus.attach(0x0E, mag);
    }
    fakes::FakeI2cBus bus{"fake:test"};
    std::shared_ptr<fakes::FakeMma8452q> accel = std::make_shared<fakes::FakeMma8452q>();
    std::shared_ptr<fakes::FakeMag3110> mag = std::make_shared<fakes::FakeMag3110>();
    Xloborg board;

    XloborgSample sample_at(int64_t t) {
        bus.set_time(t);
        XloborgSample sample;
        REQUIRE_FALSE(board.read(sample));
        return sample;
    }
};

}  // namespace

TEST_CASE("MMA8452Q counts: 12 bits, left-justified, two's complement") {
    CHECK(mma8452q_counts(0x40, 0x00) == 1024);  // +1 g at 2 g
    CHECK(mma8452q_counts(0xC0, 0x00) == -1024);
    CHECK(mma8452q_counts(0x7F, 0xF0) == 2047);
    CHECK(mma8452q_counts(0x80, 0x00) == -2048);
    CHECK(mma8452q_counts(0x00, 0x10) == 1);
    CHECK(mma8452q_counts(0xFF, 0xF0) == -1);
    CHECK_THAT(mma8452q_mps2(1024, 2), WithinAbs(g, 1e-12));
    CHECK_THAT(mma8452q_mps2(1, 2), WithinAbs(g / 1024, 1e-12));   // about 9.6 mm/s^2: 1 mg
    CHECK_THAT(mma8452q_mps2(256, 8), WithinAbs(g, 1e-12));
    CHECK_THAT(mma8452q_mps2(-512, 4), WithinAbs(-g, 1e-12));
}

TEST_CASE("settings the chips do not have are refused with what they allow") {
    Mma8452qSettings accel;
    accel.range_g = 3;
    CHECK_THAT(invalid(accel), Contains("expected 2, 4 or 8"));
    accel = {};
    accel.data_rate_hz = 60;
    CHECK_THAT(invalid(accel), Contains("800, 400, 200, 100, 50, 12.5, 6.25, 1.56"));
    Mag3110Settings mag;
    mag.data_rate_hz = 80;
    mag.oversampling = 128;
    CHECK_THAT(invalid(mag), Contains("runs at 10, 5, 2.5"));
    mag.oversampling = 16;
    CHECK(invalid(mag).empty());
}

TEST_CASE("setup checks both WHO_AM_I registers and configures in standby") {
    XloborgRig rig;
    REQUIRE_FALSE(rig.board.setup());
    CHECK(rig.accel->active());
    CHECK(rig.mag->active());
    CHECK(rig.accel->register_value(0x0E) == 0x00);        // 2 g
    CHECK(rig.accel->register_value(0x2B) == 0x02);        // high resolution
    CHECK(rig.accel->register_value(0x2A) == (3 << 3 | 1));  // 100 Hz, 12 bits (no F_READ), active
    CHECK(rig.mag->register_value(0x11) == 0xA0);          // auto reset, raw
    CHECK(rig.mag->register_value(0x10) == 0x01);          // 80 Hz at 16 times, active
}

TEST_CASE("a missing chip, or another chip at its address, fails the setup with the address") {
    SECTION("no compass") {
        XloborgRig rig;
        rig.bus.attach(0x0E, nullptr);
        const IoResult failed = rig.board.setup();
        REQUIRE(failed);
        CHECK(failed->error == ENXIO);
        CHECK_THAT(failed->text(), Contains("MAG3110 magnetometer at 0x0E on fake:test"));
    }
    SECTION("a compass where the accelerometer should be") {
        XloborgRig rig;
        rig.bus.attach(0x1C, std::make_shared<fakes::FakeMag3110>());
        const IoResult failed = rig.board.setup();
        REQUIRE(failed);
        CHECK(failed->error == EPROTO);
        CHECK_THAT(failed->text(), Contains("WHO_AM_I of the MMA8452Q accelerometer at 0x1C"));
        CHECK_THAT(failed->text(), Contains("not 0x2A"));
    }
}

TEST_CASE("samples in SI units, full 12-bit resolution, in the body frame") {
    XloborgRig rig;
    REQUIRE_FALSE(rig.board.setup());
    rig.accel->set_acceleration_mps2({0.05, -0.5 * g, g});
    rig.mag->set_field_ut({12.3, -45.6, -50.0});
    rig.mag->set_die_temperature_c(23.0);
    const XloborgSample sample = rig.sample_at(100'000);
    REQUIRE(sample.accel_mps2);
    REQUIRE(sample.field_ut);
    // 0.05 m/s^2 is 5.2 counts of 1 mg: 5 counts, the resolution the 8-bit read would round to 0.
    CHECK_THAT((*sample.accel_mps2)[0], WithinAbs(5 * g / 1024, 1e-12));
    CHECK_THAT((*sample.accel_mps2)[1], WithinAbs(-512 * g / 1024, 1e-12));
    CHECK_THAT((*sample.accel_mps2)[2], WithinAbs(g, 1e-12));
    CHECK_THAT((*sample.field_ut)[0], WithinAbs(12.3, 1e-9));
    CHECK_THAT((*sample.field_ut)[1], WithinAbs(-45.6, 1e-9));
    CHECK_THAT((*sample.field_ut)[2], WithinAbs(-50.0, 1e-9));
    CHECK(sample.temperature_c == 23.0);
}

TEST_CASE("the axis map turns the chips' axes into the body frame") {
    std::string why;
    const auto map = parse_axis_map({"-y", "+x", "+z"}, why);
    REQUIRE(map);
    const auto body = map->apply({1.0, 2.0, 3.0});
    CHECK(body == std::array<double, 3>{-2.0, 1.0, 3.0});
    CHECK_FALSE(parse_axis_map({"+x", "+x", "+z"}, why));
    CHECK_THAT(why, Contains("named twice"));
    CHECK_FALSE(parse_axis_map({"x", "+y", "+z"}, why));

    XloborgSettings settings;
    settings.accel_axes = *map;
    settings.temperature_offset_c = 1.5;
    XloborgRig rig(settings);
    REQUIRE_FALSE(rig.board.setup());
    rig.accel->set_acceleration_mps2({g, 0.0, 0.0});
    rig.mag->set_die_temperature_c(20.0);
    const XloborgSample sample = rig.sample_at(100'000);
    REQUIRE(sample.accel_mps2);
    CHECK_THAT((*sample.accel_mps2)[1], WithinAbs(g, 1e-12));
    CHECK(sample.temperature_c == 21.5);
}

TEST_CASE("no new data, no sample: a read faster than the chips convert publishes nothing twice") {
    XloborgRig rig;
    REQUIRE_FALSE(rig.board.setup());
    const XloborgSample first = rig.sample_at(100'000);
    CHECK(first.accel_mps2);
    const XloborgSample again = rig.sample_at(100'000);
    CHECK_FALSE(again.accel_mps2);
    CHECK_FALSE(again.field_ut);
}
