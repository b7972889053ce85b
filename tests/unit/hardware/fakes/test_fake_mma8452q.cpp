// The fake MMA8452Q, through the bus: identity, standby-only configuration, the output format
// against bytes worked out by hand, fast read, the data-ready flags and the data rate.
#include "fake_bus_access.hpp"

#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_mma8452q.hpp"

#include <catch2/catch.hpp>

#include <memory>

using namespace diddy::hw::fakes;
using namespace diddy::hw::fakes::testing;

namespace {

constexpr uint8_t address = FakeMma8452q::default_address;
constexpr double g = FakeMma8452q::standard_gravity_mps2;

// Register addresses, from the data sheet.
constexpr uint8_t status = 0x00;
constexpr uint8_t out_x_msb = 0x01;
constexpr uint8_t out_y_msb = 0x03;
constexpr uint8_t out_z_msb = 0x05;
constexpr uint8_t sysmod = 0x0B;
constexpr uint8_t who_am_i = 0x0D;
constexpr uint8_t xyz_data_cfg = 0x0E;
constexpr uint8_t ctrl_reg1 = 0x2A;
constexpr uint8_t ctrl_reg2 = 0x2B;

struct Accelerometer {
    FakeI2cBus bus;
    std::shared_ptr<FakeMma8452q> chip = std::make_shared<FakeMma8452q>();
    Accelerometer() { bus.attach(address, chip); }

    void write(uint8_t reg, uint8_t value) { write_bytes(bus, address, {reg, value}); }
    uint8_t read(uint8_t reg) { return read_register(bus, address, reg); }
    Bytes read(uint8_t first, size_t count) { return read_registers(bus, address, first, count); }

    // Configures in standby, activates, and lets one sample period pass.
    Bytes sample(uint8_t range, uint8_t ctrl_reg1_active, size_t count = 7) {
        write(ctrl_reg1, 0x00);
        write(xyz_data_cfg, range);
        write(ctrl_reg1, ctrl_reg1_active);
        bus.set_time(bus.time_us() + chip->sample_period_us());
        return read(status, count);
    }
};

}  // namespace

TEST_CASE("MMA8452Q: WHO_AM_I is 0x2A and it powers on in standby with the reset values") {
    Accelerometer accelerometer;
    CHECK(accelerometer.read(who_am_i) == 0x2A);
    CHECK(accelerometer.read(ctrl_reg1) == 0x00);
    CHECK(accelerometer.read(xyz_data_cfg) == 0x00);
    CHECK(accelerometer.read(sysmod) == 0x00);
    CHECK(accelerometer.read(0x11) == 0x80);  // PL_CFG
    CHECK_FALSE(accelerometer.chip->active());
}

TEST_CASE("MMA8452Q: configuration is taken in standby only, and while active only ACTIVE changes") {
    Accelerometer accelerometer;
    accelerometer.write(xyz_data_cfg, 0x02);
    CHECK(accelerometer.read(xyz_data_cfg) == 0x02);

    accelerometer.write(ctrl_reg1, 0x19);  // 100 Hz, active
    CHECK(accelerometer.chip->active());
    CHECK(accelerometer.read(sysmod) == 0x01);

    accelerometer.write(xyz_data_cfg, 0x01);  // acknowledged and ignored
    CHECK(accelerometer.read(xyz_data_cfg) == 0x02);
    accelerometer.write(ctrl_reg1, 0x03);  // another rate, F_READ: ignored, ACTIVE stays
    CHECK(accelerometer.read(ctrl_reg1) == 0x19);

    accelerometer.write(ctrl_reg1, 0x00);
    CHECK_FALSE(accelerometer.chip->active());
    CHECK(accelerometer.read(ctrl_reg1) == 0x18);  // only ACTIVE cleared; the rate stays
    CHECK(accelerometer.read(sysmod) == 0x00);
    accelerometer.write(xyz_data_cfg, 0x01);
    CHECK(accelerometer.read(xyz_data_cfg) == 0x01);
}

TEST_CASE("MMA8452Q: read-only registers ignore writes") {
    Accelerometer accelerometer;
    accelerometer.write(who_am_i, 0x55);
    accelerometer.write(out_x_msb, 0x55);
    CHECK(accelerometer.read(who_am_i) == 0x2A);
    CHECK(accelerometer.read(out_x_msb) == 0x00);
}

TEST_CASE("MMA8452Q: a write goes on to the next registers") {
    Accelerometer accelerometer;
    write_bytes(accelerometer.bus, address, {0x2F, 5, 6, 7});  // OFF_X, OFF_Y, OFF_Z
    CHECK(accelerometer.read(0x2F, 3) == Bytes{5, 6, 7});
}

TEST_CASE("MMA8452Q: at 2 g, 1 g is 0x40 0x00 and -0.5 g is 0xE0 0x00, 12 bits left-justified") {
    Accelerometer accelerometer;
    accelerometer.chip->set_acceleration_mps2({1.0 * g, -0.5 * g, 0.0});
    // STATUS 0x0F: ZYXDR and XDR, YDR, ZDR; 1024 counts = 0x400 -> 0x4000; -512 = 0xE00 -> 0xE000.
    CHECK(accelerometer.sample(0x00, 0x01) == Bytes{0x0F, 0x40, 0x00, 0xE0, 0x00, 0x00, 0x00});
}

TEST_CASE("MMA8452Q: outputs round to the nearest count") {
    Accelerometer accelerometer;
    // 307.6 counts -> 308 = 0x134 -> 0x13 0x40; -307.4 counts -> -307 = 0xECD -> 0xEC 0xD0.
    accelerometer.chip->set_acceleration_mps2({307.6 / 1024 * g, -307.4 / 1024 * g, 0.0});
    CHECK(accelerometer.sample(0x00, 0x01) == Bytes{0x0F, 0x13, 0x40, 0xEC, 0xD0, 0x00, 0x00});
}

TEST_CASE("MMA8452Q: 4 g and 8 g ranges have 512 and 256 counts per g") {
    Accelerometer accelerometer;
    accelerometer.chip->set_acceleration_mps2({1.0 * g, -1.0 * g, 0.0});
    // 512 = 0x200 -> 0x2000; -512 -> 0xE000.
    CHECK(accelerometer.sample(0x01, 0x01) == Bytes{0x0F, 0x20, 0x00, 0xE0, 0x00, 0x00, 0x00});
    // 256 = 0x100 -> 0x1000; -256 = 0xF00 -> 0xF000.
    CHECK(accelerometer.sample(0x02, 0x01) == Bytes{0x0F, 0x10, 0x00, 0xF0, 0x00, 0x00, 0x00});
}

TEST_CASE("MMA8452Q: outputs saturate at the range's ends") {
    Accelerometer accelerometer;
    accelerometer.chip->set_acceleration_mps2({3.0 * g, -3.0 * g, 2.0 * g});
    // +2047 = 0x7FF -> 0x7FF0; -2048 = 0x800 -> 0x8000; 2 g is 2048 counts, saturated to 2047.
    CHECK(accelerometer.sample(0x00, 0x01) == Bytes{0x0F, 0x7F, 0xF0, 0x80, 0x00, 0x7F, 0xF0});
}

TEST_CASE("MMA8452Q: F_READ reads the 8-bit MSBs only, skipping the LSBs, then wraps to STATUS") {
    Accelerometer accelerometer;
    accelerometer.chip->set_acceleration_mps2({1.0 * g, -0.5 * g, 0.25 * g});
    // 0x4000, 0xE000, 256 counts = 0x1000: MSBs 0x40, 0xE0, 0x10 (64 counts per g); the fifth
    // byte is STATUS again, its flags cleared by the MSB reads.
    CHECK(accelerometer.sample(0x00, 0x03, 5) == Bytes{0x0F, 0x40, 0xE0, 0x10, 0x00});
}

TEST_CASE("MMA8452Q: without F_READ the read goes from OUT_Z_LSB back to STATUS") {
    Accelerometer accelerometer;
    accelerometer.chip->set_acceleration_mps2({0.0, 0.0, 1.0 * g});
    const Bytes eight = accelerometer.sample(0x00, 0x01, 8);
    CHECK(eight == Bytes{0x0F, 0x00, 0x00, 0x00, 0x00, 0x40, 0x00, 0x00});
}

TEST_CASE("MMA8452Q: ZYXDR is set at each update and cleared once the three MSBs are read") {
    Accelerometer accelerometer;
    accelerometer.sample(0x00, 0x01, 0);  // one update, nothing read yet
    CHECK(accelerometer.read(status) == 0x0F);
    accelerometer.read(out_x_msb);
    CHECK(accelerometer.read(status) == 0x0E);  // XDR cleared, ZYXDR still set
    accelerometer.read(out_y_msb);
    accelerometer.read(out_z_msb);
    CHECK(accelerometer.read(status) == 0x00);
}

TEST_CASE("MMA8452Q: an update before the last one was read sets the overwrite flags") {
    Accelerometer accelerometer;
    accelerometer.sample(0x00, 0x01, 0);
    accelerometer.bus.set_time(accelerometer.bus.time_us() + accelerometer.chip->sample_period_us());
    CHECK(accelerometer.read(status) == 0xFF);
    accelerometer.read(out_x_msb, 6);
    CHECK(accelerometer.read(status) == 0x00);
}

TEST_CASE("MMA8452Q: outputs update at the data rate in the bus's time, and only while active") {
    Accelerometer accelerometer;
    accelerometer.bus.set_time(1'000);
    accelerometer.chip->set_acceleration_mps2({1.0 * g, 0.0, 0.0});
    accelerometer.write(ctrl_reg1, 0x19);  // DR 3: 100 Hz
    REQUIRE(accelerometer.chip->sample_period_us() == 10'000);

    accelerometer.bus.set_time(10'999);
    CHECK(accelerometer.read(status) == 0x00);
    accelerometer.bus.set_time(11'000);
    CHECK(accelerometer.read(status) == 0x0F);
    CHECK(accelerometer.read(out_x_msb, 6) == Bytes{0x40, 0x00, 0x00, 0x00, 0x00, 0x00});

    accelerometer.chip->set_acceleration_mps2({-1.0 * g, 0.0, 0.0});
    accelerometer.bus.set_time(20'999);
    CHECK(accelerometer.read(status) == 0x00);
    CHECK(accelerometer.read(out_x_msb) == 0x40);  // the old sample until the next update
    accelerometer.bus.set_time(21'000);
    CHECK(accelerometer.read(out_x_msb, 6) == Bytes{0xC0, 0x00, 0x00, 0x00, 0x00, 0x00});  // -1024 -> 0xC000

    accelerometer.write(ctrl_reg1, 0x18);  // standby
    accelerometer.chip->set_acceleration_mps2({0.0, 0.0, 0.0});
    accelerometer.bus.set_time(1'000'000);
    CHECK(accelerometer.read(status) == 0x00);
    CHECK(accelerometer.read(out_x_msb) == 0xC0);  // kept through standby
}

TEST_CASE("MMA8452Q: the data rates of CTRL_REG1 bits 5:3 are 800 Hz down to 1.56 Hz") {
    Accelerometer accelerometer;
    const int64_t periods_us[8] = {1'250, 2'500, 5'000, 10'000, 20'000, 80'000, 160'000, 640'000};
    for (uint8_t rate = 0; rate < 8; ++rate) {
        accelerometer.write(ctrl_reg1, uint8_t(rate << 3));
        CHECK(accelerometer.chip->sample_period_us() == periods_us[rate]);
    }
}

TEST_CASE("MMA8452Q: CTRL_REG2's RST restores the reset values, even while active") {
    Accelerometer accelerometer;
    accelerometer.write(xyz_data_cfg, 0x02);
    accelerometer.write(ctrl_reg1, 0x01);
    accelerometer.write(ctrl_reg2, 0x40);
    CHECK_FALSE(accelerometer.chip->active());
    CHECK(accelerometer.read(ctrl_reg1) == 0x00);
    CHECK(accelerometer.read(ctrl_reg2) == 0x00);
    CHECK(accelerometer.read(xyz_data_cfg) == 0x00);
    CHECK(accelerometer.read(who_am_i) == 0x2A);
}
