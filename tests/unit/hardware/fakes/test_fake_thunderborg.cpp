// The fake ThunderBorg, through the bus as PiBorg's ThunderBorg.py talks to it: identity, the
// motor commands, the failsafe's timing, brownout, battery, faults, limits and LEDs.
#include "fake_bus_access.hpp"

#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_thunderborg.hpp"

#include <catch2/catch.hpp>

#include <cerrno>
#include <memory>
#include <stdexcept>

using namespace diddy::hw::fakes;
using namespace diddy::hw::fakes::testing;

namespace {

constexpr uint8_t address = FakeThunderBorg::default_address;

struct ThunderBorg {
    FakeI2cBus bus;
    std::shared_ptr<FakeThunderBorg> board = std::make_shared<FakeThunderBorg>();
    ThunderBorg() { bus.attach(address, board); }

    void command(uint8_t command, uint8_t value) { write_bytes(bus, address, {command, value}); }
    Bytes reply(uint8_t command) { return board_reply(bus, address, command, 6); }
    void at_ms(int64_t ms) { bus.set_time(ms * 1'000); }
};

}  // namespace

TEST_CASE("ThunderBorg: GET_ID answers 0x99 0x15 to the command byte and a separate 6-byte read") {
    ThunderBorg thunderborg;
    CHECK(thunderborg.reply(0x99) == Bytes{0x99, 0x15, 0, 0, 0, 0});
}

TEST_CASE("ThunderBorg: a read answers with the length asked for, padded with zeros") {
    ThunderBorg thunderborg;
    CHECK(board_reply(thunderborg.bus, address, 0x99, 2) == Bytes{0x99, 0x15});
    CHECK(board_reply(thunderborg.bus, address, 0x99, 8) == Bytes{0x99, 0x15, 0, 0, 0, 0, 0, 0});
}

TEST_CASE("ThunderBorg: a read with no command before it, or a combined write-read, answers zeros") {
    ThunderBorg thunderborg;
    Bytes six(6);
    CHECK(thunderborg.bus.read(address, six) == 0);
    CHECK(six == Bytes(6, 0));
    CHECK(thunderborg.bus.write_read(address, Bytes{0x99}, six) == 0);
    CHECK(six == Bytes(6, 0));
}

TEST_CASE("ThunderBorg: a motor command is one write transaction [command, pwm]") {
    ThunderBorg thunderborg;
    thunderborg.bus.record(true);
    thunderborg.command(8, 0x7F);
    const auto log = thunderborg.bus.transactions();
    REQUIRE(log.size() == 1);
    CHECK(log[0].kind == Transaction::Kind::write);
    CHECK(log[0].written == Bytes{0x08, 0x7F});
    CHECK(thunderborg.board->motor(1) == Approx(127.0 / 255));
}

TEST_CASE("ThunderBorg: motor 1 is the A commands, motor 2 the B commands, signed pwm / 255") {
    ThunderBorg thunderborg;
    CHECK(thunderborg.board->motor(1) == 0.0);  // off at power-on
    CHECK(thunderborg.board->motor(2) == 0.0);

    thunderborg.command(8, 127);   // SET_A_FWD
    thunderborg.command(12, 191);  // SET_B_REV
    CHECK(thunderborg.board->motor(1) == Approx(127.0 / 255));
    CHECK(thunderborg.board->motor(2) == Approx(-191.0 / 255));
    CHECK(thunderborg.reply(10) == Bytes{10, 1, 127, 0, 0, 0});  // GET_A: forward, 127
    CHECK(thunderborg.reply(13) == Bytes{13, 2, 191, 0, 0, 0});  // GET_B: reverse, 191

    thunderborg.command(9, 255);  // SET_A_REV
    CHECK(thunderborg.board->motor(1) == -1.0);
    thunderborg.command(11, 255);  // SET_B_FWD
    CHECK(thunderborg.board->motor(2) == 1.0);

    thunderborg.command(18, 64);  // SET_ALL_REV
    CHECK(thunderborg.board->motor(1) == Approx(-64.0 / 255));
    CHECK(thunderborg.board->motor(2) == Approx(-64.0 / 255));
    thunderborg.command(17, 32);  // SET_ALL_FWD
    CHECK(thunderborg.board->motor(2) == Approx(32.0 / 255));
    thunderborg.command(14, 0);  // ALL_OFF
    CHECK(thunderborg.board->motor(1) == 0.0);
    CHECK(thunderborg.board->motor(2) == 0.0);
    CHECK(thunderborg.reply(10) == Bytes{10, 1, 0, 0, 0, 0});

    CHECK_THROWS_AS(thunderborg.board->motor(3), std::out_of_range);
}

TEST_CASE("ThunderBorg: the command byte alone only chooses the reply and sets nothing") {
    ThunderBorg thunderborg;
    write_bytes(thunderborg.bus, address, {8});
    CHECK(thunderborg.board->motor(1) == 0.0);
}

TEST_CASE("ThunderBorg: the failsafe turns the motors off 250 ms after the last motor command") {
    ThunderBorg thunderborg;
    CHECK(thunderborg.reply(20) == Bytes{20, 0, 0, 0, 0, 0});  // off at power-on

    thunderborg.at_ms(1'000);
    thunderborg.command(19, 1);  // SET_FAILSAFE on
    CHECK(thunderborg.reply(20)[1] == 1);
    CHECK(thunderborg.board->failsafe_enabled());
    thunderborg.command(8, 200);

    thunderborg.at_ms(1'200);
    CHECK(thunderborg.board->motor(1) == Approx(200.0 / 255));
    thunderborg.command(8, 200);  // in time: the 250 ms start again

    thunderborg.bus.set_time(1'449'999);
    CHECK(thunderborg.board->motor(1) == Approx(200.0 / 255));
    CHECK(thunderborg.board->failsafe_trips() == 0);
    thunderborg.at_ms(1'450);
    CHECK(thunderborg.board->motor(1) == 0.0);
    CHECK(thunderborg.board->failsafe_trips() == 1);

    thunderborg.at_ms(3'000);
    CHECK(thunderborg.board->failsafe_trips() == 1);  // once per timeout
    CHECK(thunderborg.board->failsafe_enabled());     // the failsafe itself stays on

    thunderborg.command(11, 100);
    CHECK(thunderborg.board->motor(2) == Approx(100.0 / 255));
    thunderborg.at_ms(3'250);
    CHECK(thunderborg.board->motor(2) == 0.0);
    CHECK(thunderborg.board->failsafe_trips() == 2);
}

TEST_CASE("ThunderBorg: a transaction's own time counts for the failsafe, before its command") {
    // Called as the bus calls it, but with no advance() between: only the write's time says
    // that 300 ms have passed. The timeout is taken first, then the late command drives again.
    FakeThunderBorg board;
    const Bytes failsafe_on{19, 1}, forward_200{8, 200}, forward_50{8, 50};
    REQUIRE(board.on_write(failsafe_on, 0) == 0);
    REQUIRE(board.on_write(forward_200, 0) == 0);
    REQUIRE(board.on_write(forward_50, 300'000) == 0);
    CHECK(board.failsafe_trips() == 1);
    CHECK(board.motor(1) == Approx(50.0 / 255));
}

TEST_CASE("ThunderBorg: with the failsafe off the motors keep their command") {
    ThunderBorg thunderborg;
    thunderborg.command(8, 200);
    thunderborg.at_ms(10'000);
    CHECK(thunderborg.board->motor(1) == Approx(200.0 / 255));
    CHECK(thunderborg.board->failsafe_trips() == 0);

    thunderborg.command(19, 1);
    thunderborg.command(19, 0);  // switched off again
    thunderborg.at_ms(20'000);
    CHECK(thunderborg.board->motor(1) == Approx(200.0 / 255));
    CHECK(thunderborg.board->failsafe_trips() == 0);
}

TEST_CASE("ThunderBorg: a brownout stops the motors, answers EREMOTEIO until it ends, and resets") {
    ThunderBorg thunderborg;
    thunderborg.at_ms(1'000);
    thunderborg.command(19, 1);
    thunderborg.command(8, 200);

    thunderborg.board->brownout(1'050'000);
    CHECK(thunderborg.board->motor(1) == 0.0);
    CHECK(thunderborg.bus.write(address, Bytes{8, 200}) == EREMOTEIO);
    Bytes six(6);
    CHECK(thunderborg.bus.read(address, six) == EREMOTEIO);
    thunderborg.bus.set_time(1'049'999);
    CHECK(thunderborg.bus.write(address, Bytes{0x99}) == EREMOTEIO);

    thunderborg.at_ms(1'050);
    CHECK(thunderborg.reply(0x99)[1] == 0x15);
    CHECK(thunderborg.reply(20)[1] == 0);  // the failsafe is off again, as at power-on
    CHECK_FALSE(thunderborg.board->failsafe_enabled());
    CHECK(thunderborg.board->motor(1) == 0.0);
}

TEST_CASE("ThunderBorg: GET_BATT_VOLT answers the 10-bit reading of 36.3 V full scale, high byte first") {
    ThunderBorg thunderborg;
    thunderborg.board->set_battery_volts(12.0);  // 12 / 36.3 * 1023 = 338.2 -> 338 = 0x152
    CHECK(thunderborg.reply(21) == Bytes{21, 0x01, 0x52, 0, 0, 0});
    thunderborg.board->set_battery_volts(40.0);  // beyond full scale: 1023
    CHECK(thunderborg.reply(21) == Bytes{21, 0x03, 0xFF, 0, 0, 0});
    thunderborg.board->set_battery_volts(-1.0);
    CHECK(thunderborg.reply(21) == Bytes{21, 0x00, 0x00, 0, 0, 0});
}

TEST_CASE("ThunderBorg: the drive fault flags of motor 1 and 2 are GET_DRIVE_A_FAULT and _B_FAULT") {
    ThunderBorg thunderborg;
    thunderborg.board->set_drive_fault(2, true);
    CHECK(thunderborg.reply(15)[1] == 0);
    CHECK(thunderborg.reply(16)[1] == 1);
    thunderborg.board->set_drive_fault(2, false);
    CHECK(thunderborg.reply(16)[1] == 0);
}

TEST_CASE("ThunderBorg: battery limits default to 7 V and 35 V, are stored, and survive a brownout") {
    ThunderBorg thunderborg;
    CHECK(thunderborg.reply(23) == Bytes{23, 49, 245, 0, 0, 0});  // int(7/36.3*255), int(35/36.3*255)
    write_bytes(thunderborg.bus, address, {22, 73, 112});        // 10.5 V and 16 V
    CHECK(thunderborg.reply(23) == Bytes{23, 73, 112, 0, 0, 0});
    thunderborg.board->brownout(0);
    CHECK(thunderborg.reply(23) == Bytes{23, 73, 112, 0, 0, 0});
}

TEST_CASE("ThunderBorg: LED colours and the battery display are accepted and read back") {
    ThunderBorg thunderborg;
    write_bytes(thunderborg.bus, address, {1, 255, 128, 0});  // SET_LED1
    CHECK(thunderborg.reply(2) == Bytes{2, 255, 128, 0, 0, 0});
    CHECK(thunderborg.reply(4) == Bytes{4, 0, 0, 0, 0, 0});
    write_bytes(thunderborg.bus, address, {5, 1, 2, 3});  // SET_LEDS: both
    CHECK(thunderborg.reply(2) == Bytes{2, 1, 2, 3, 0, 0});
    CHECK(thunderborg.reply(4) == Bytes{4, 1, 2, 3, 0, 0});
    thunderborg.command(6, 0);  // SET_LED_BATT_MON off
    CHECK(thunderborg.reply(7)[1] == 0);
}

TEST_CASE("ThunderBorg: an unknown command is acknowledged and changes nothing") {
    ThunderBorg thunderborg;
    thunderborg.command(8, 100);
    CHECK(thunderborg.bus.write(address, Bytes{0x50, 1}) == 0);
    CHECK(thunderborg.reply(0x50) == Bytes{0x50, 0, 0, 0, 0, 0});
    CHECK(thunderborg.board->motor(1) == Approx(100.0 / 255));
    CHECK_FALSE(thunderborg.board->failsafe_enabled());
}
