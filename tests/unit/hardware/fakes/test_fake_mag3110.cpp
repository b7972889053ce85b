// The fake MAG3110, through the bus: identity, standby-only rate changes, the output format
// against bytes worked out by hand, the user offsets and RAW, fast read, the data-ready flags,
// the data rate and the die temperature.
#include "fake_bus_access.hpp"

#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_mag3110.hpp"

#include <catch2/catch.hpp>

#include <memory>

using namespace diddy::hw::fakes;
using namespace diddy::hw::fakes::testing;

namespace {

constexpr uint8_t address = FakeMag3110::default_address;

// Register addresses, from the data sheet.
constexpr uint8_t dr_status = 0x00;
constexpr uint8_t out_x_msb = 0x01;
constexpr uint8_t out_y_msb = 0x03;
constexpr uint8_t out_z_msb = 0x05;
constexpr uint8_t who_am_i = 0x07;
constexpr uint8_t sysmod = 0x08;
constexpr uint8_t off_x_msb = 0x09;
constexpr uint8_t die_temp = 0x0F;
constexpr uint8_t ctrl_reg1 = 0x10;
constexpr uint8_t ctrl_reg2 = 0x11;

constexpr uint8_t raw = 0x20;  // CTRL_REG2

struct Magnetometer {
    FakeI2cBus bus;
    std::shared_ptr<FakeMag3110> chip = std::make_shared<FakeMag3110>();
    Magnetometer() { bus.attach(address, chip); }

    void write(uint8_t reg, uint8_t value) { write_bytes(bus, address, {reg, value}); }
    uint8_t read(uint8_t reg) { return read_register(bus, address, reg); }
    Bytes read(uint8_t first, size_t count) { return read_registers(bus, address, first, count); }

    // Activates with `ctrl_reg1_active` from standby and lets one sample period pass.
    Bytes sample(uint8_t ctrl_reg1_active, size_t count = 7) {
        write(ctrl_reg1, 0x00);
        write(ctrl_reg1, ctrl_reg1_active);
        bus.set_time(bus.time_us() + chip->sample_period_us());
        return read(dr_status, count);
    }
};

}  // namespace

TEST_CASE("MAG3110: WHO_AM_I is 0xC4 and it powers on in standby") {
    Magnetometer magnetometer;
    CHECK(magnetometer.read(who_am_i) == 0xC4);
    CHECK(magnetometer.read(ctrl_reg1) == 0x00);
    CHECK(magnetometer.read(ctrl_reg2) == 0x00);
    CHECK(magnetometer.read(sysmod) == 0x00);
    CHECK_FALSE(magnetometer.chip->active());
}

TEST_CASE("MAG3110: CTRL_REG1's rate and mode bits change only in standby") {
    Magnetometer magnetometer;
    magnetometer.write(ctrl_reg1, 0x19);  // 10 Hz, 128x oversampling, active: PiBorg's setting
    CHECK(magnetometer.chip->active());
    CHECK(magnetometer.chip->sample_period_us() == 100'000);
    CHECK(magnetometer.read(sysmod) == 0x02);  // active, user-corrected data

    magnetometer.write(ctrl_reg1, 0x05);  // 80 Hz and FR, while active: only AC is taken
    CHECK(magnetometer.read(ctrl_reg1) == 0x19);

    magnetometer.write(ctrl_reg1, 0x00);
    CHECK_FALSE(magnetometer.chip->active());
    CHECK(magnetometer.read(ctrl_reg1) == 0x18);
    CHECK(magnetometer.read(sysmod) == 0x00);
    magnetometer.write(ctrl_reg1, 0x01);
    CHECK(magnetometer.read(ctrl_reg1) == 0x01);
    CHECK(magnetometer.chip->sample_period_us() == 12'500);
}

TEST_CASE("MAG3110: outputs are signed 16 bits big-endian at 0.1 uT per count") {
    Magnetometer magnetometer;
    magnetometer.chip->set_field_ut({25.0, -43.21, 0.0});
    // 250 = 0x00FA; -432.1 rounds to -432 = 0xFE50.
    CHECK(magnetometer.sample(0x01) == Bytes{0x0F, 0x00, 0xFA, 0xFE, 0x50, 0x00, 0x00});
}

TEST_CASE("MAG3110: outputs saturate at +-1000 uT") {
    Magnetometer magnetometer;
    magnetometer.chip->set_field_ut({1500.0, -2000.0, 999.9});
    // +10000 = 0x2710, -10000 = 0xD8F0, 9999 = 0x270F.
    CHECK(magnetometer.sample(0x01) == Bytes{0x0F, 0x27, 0x10, 0xD8, 0xF0, 0x27, 0x0F});
}

TEST_CASE("MAG3110: the user offsets are subtracted unless CTRL_REG2's RAW is set") {
    Magnetometer magnetometer;
    // X +100 counts, Y -100 counts, each shifted left by one: 200 = 0x00C8, -200 = 0xFF38.
    write_bytes(magnetometer.bus, address, {off_x_msb, 0x00, 0xC8, 0xFF, 0x38, 0x00, 0x00});
    magnetometer.chip->set_field_ut({25.0, -43.2, 0.0});

    // 250 - 100 = 150 = 0x0096; -432 + 100 = -332 = 0xFEB4.
    CHECK(magnetometer.sample(0x01) == Bytes{0x0F, 0x00, 0x96, 0xFE, 0xB4, 0x00, 0x00});
    CHECK(magnetometer.read(sysmod) == 0x02);

    magnetometer.write(ctrl_reg2, raw);
    CHECK(magnetometer.read(sysmod) == 0x01);  // active, raw data
    magnetometer.bus.set_time(magnetometer.bus.time_us() + magnetometer.chip->sample_period_us());
    CHECK(magnetometer.read(out_x_msb, 4) == Bytes{0x00, 0xFA, 0xFE, 0x50});
}

TEST_CASE("MAG3110: an offset LSB keeps no bit 0, the offsets being 15 bits shifted left") {
    Magnetometer magnetometer;
    write_bytes(magnetometer.bus, address, {off_x_msb, 0x12, 0x35});
    CHECK(magnetometer.read(off_x_msb, 2) == Bytes{0x12, 0x34});
}

TEST_CASE("MAG3110: FR reads the MSBs only, the auto-increment going on to WHO_AM_I") {
    Magnetometer magnetometer;
    magnetometer.chip->set_field_ut({25.0, -43.21, 100.0});
    // MSBs of 0x00FA, 0xFE50, 1000 = 0x03E8.
    CHECK(magnetometer.sample(0x05, 5) == Bytes{0x0F, 0x00, 0xFE, 0x03, 0xC4});
}

TEST_CASE("MAG3110: ZYXDR is set at each update and cleared once the three MSBs are read") {
    Magnetometer magnetometer;
    magnetometer.sample(0x01, 0);
    CHECK(magnetometer.read(dr_status) == 0x0F);
    magnetometer.read(out_x_msb);
    magnetometer.read(out_y_msb);
    CHECK(magnetometer.read(dr_status) == 0x0C);  // ZDR and ZYXDR left
    magnetometer.read(out_z_msb);
    CHECK(magnetometer.read(dr_status) == 0x00);

    magnetometer.bus.set_time(magnetometer.bus.time_us() + magnetometer.chip->sample_period_us());
    magnetometer.bus.set_time(magnetometer.bus.time_us() + magnetometer.chip->sample_period_us());
    CHECK(magnetometer.read(dr_status) == 0xFF);  // overwritten before it was read
}

TEST_CASE("MAG3110: outputs update at the DR_OS rate in the bus's time, and only while active") {
    Magnetometer magnetometer;
    magnetometer.bus.set_time(2'000);
    magnetometer.chip->set_field_ut({10.0, 0.0, 0.0});
    magnetometer.write(ctrl_reg1, 0x19);  // 10 Hz

    magnetometer.bus.set_time(101'999);
    CHECK(magnetometer.read(dr_status) == 0x00);
    magnetometer.bus.set_time(102'000);
    CHECK(magnetometer.read(dr_status) == 0x0F);
    CHECK(magnetometer.read(out_x_msb, 2) == Bytes{0x00, 0x64});

    magnetometer.chip->set_field_ut({-10.0, 0.0, 0.0});
    magnetometer.bus.set_time(201'999);
    CHECK(magnetometer.read(out_x_msb, 2) == Bytes{0x00, 0x64});
    magnetometer.bus.set_time(202'000);
    CHECK(magnetometer.read(out_x_msb, 6) == Bytes{0xFF, 0x9C, 0x00, 0x00, 0x00, 0x00});  // -100

    magnetometer.write(ctrl_reg1, 0x18);  // standby
    magnetometer.bus.set_time(10'000'000);
    CHECK(magnetometer.read(dr_status) == 0x00);
}

TEST_CASE("MAG3110: DR_OS gives 80 Hz / 2^(DR + OS): 80 Hz down to 0.08 Hz") {
    Magnetometer magnetometer;
    const auto period_of = [&](uint8_t ctrl_reg1_value) {
        magnetometer.write(ctrl_reg1, ctrl_reg1_value);
        return magnetometer.chip->sample_period_us();
    };
    CHECK(period_of(0x00) == 12'500);       // 80 Hz, 16x
    CHECK(period_of(0x08) == 25'000);       // 40 Hz, 32x
    CHECK(period_of(0x20) == 25'000);       // 40 Hz, 16x at the next ADC rate
    CHECK(period_of(0x98) == 1'600'000);    // DR 4, OS 3: 0.63 Hz
    CHECK(period_of(0xF8) == 12'800'000);   // DR 7, OS 3: 0.08 Hz
}

TEST_CASE("MAG3110: DIE_TEMP is the die temperature rounded, signed 8 bits, at each measurement") {
    Magnetometer magnetometer;
    magnetometer.chip->set_die_temperature_c(23.6);
    magnetometer.sample(0x01, 0);
    CHECK(magnetometer.read(die_temp) == 24);
    magnetometer.chip->set_die_temperature_c(-5.4);
    magnetometer.bus.set_time(magnetometer.bus.time_us() + magnetometer.chip->sample_period_us());
    CHECK(magnetometer.read(die_temp) == 0xFB);  // -5
}

TEST_CASE("MAG3110: TM in standby takes one measurement at once and clears itself") {
    Magnetometer magnetometer;
    magnetometer.chip->set_field_ut({0.0, 0.0, 50.0});
    magnetometer.write(ctrl_reg1, 0x02);
    CHECK(magnetometer.read(ctrl_reg1) == 0x00);
    CHECK_FALSE(magnetometer.chip->active());
    CHECK(magnetometer.read(dr_status, 7) == Bytes{0x0F, 0x00, 0x00, 0x00, 0x00, 0x01, 0xF4});  // 500
}
