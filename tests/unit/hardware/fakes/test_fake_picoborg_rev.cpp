// The fake PicoBorg Reverse, through the bus as PiBorg's PicoBorgRev.py talks to it: identity,
// the swapped motor mapping, the EPO latch, the failsafe, brownout and the drive fault.
#include "fake_bus_access.hpp"

#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_picoborg_rev.hpp"

#include <catch2/catch.hpp>

#include <cerrno>
#include <memory>

using namespace diddy::hw::fakes;
using namespace diddy::hw::fakes::testing;

namespace {

constexpr uint8_t address = FakePicoBorgRev::default_address;

struct PicoBorgRev {
    FakeI2cBus bus;
    std::shared_ptr<FakePicoBorgRev> board = std::make_shared<FakePicoBorgRev>();
    PicoBorgRev() { bus.attach(address, board); }

    void command(uint8_t command, uint8_t value) { write_bytes(bus, address, {command, value}); }
    Bytes reply(uint8_t command) { return board_reply(bus, address, command, 4); }
    void at_ms(int64_t ms) { bus.set_time(ms * 1'000); }
};

}  // namespace

TEST_CASE("PicoBorg Reverse: GET_ID answers 0x99 0x15 in a separate 4-byte read") {
    PicoBorgRev picoborg;
    CHECK(picoborg.reply(0x99) == Bytes{0x99, 0x15, 0, 0});
}

TEST_CASE("PicoBorg Reverse: a read with no command before it, or a combined write-read, answers zeros") {
    PicoBorgRev picoborg;
    Bytes four(4);
    CHECK(picoborg.bus.read(address, four) == 0);
    CHECK(four == Bytes(4, 0));
    CHECK(picoborg.bus.write_read(address, Bytes{0x99}, four) == 0);
    CHECK(four == Bytes(4, 0));
}

TEST_CASE("PicoBorg Reverse: motor 1 is the B commands and motor 2 the A commands") {
    PicoBorgRev picoborg;
    picoborg.command(6, 127);  // SET_B_FWD
    picoborg.command(4, 64);   // SET_A_REV
    CHECK(picoborg.board->motor(1) == Approx(127.0 / 255));
    CHECK(picoborg.board->motor(2) == Approx(-64.0 / 255));
    CHECK(picoborg.reply(8) == Bytes{8, 1, 127, 0});  // GET_B: forward, 127
    CHECK(picoborg.reply(5) == Bytes{5, 2, 64, 0});   // GET_A: reverse, 64

    picoborg.command(7, 255);  // SET_B_REV
    picoborg.command(3, 255);  // SET_A_FWD
    CHECK(picoborg.board->motor(1) == -1.0);
    CHECK(picoborg.board->motor(2) == 1.0);

    picoborg.command(16, 10);  // SET_ALL_REV
    CHECK(picoborg.board->motor(1) == Approx(-10.0 / 255));
    CHECK(picoborg.board->motor(2) == Approx(-10.0 / 255));
    picoborg.command(15, 20);  // SET_ALL_FWD
    CHECK(picoborg.board->motor(1) == Approx(20.0 / 255));
    picoborg.command(9, 0);  // ALL_OFF
    CHECK(picoborg.board->motor(1) == 0.0);
    CHECK(picoborg.board->motor(2) == 0.0);
}

TEST_CASE("PicoBorg Reverse: an open EPO loop latches, forces the motors off and holds them until RESET_EPO") {
    PicoBorgRev picoborg;
    picoborg.command(6, 200);
    CHECK(picoborg.reply(11)[1] == 0);  // GET_EPO: not tripped

    picoborg.board->set_epo_loop_closed(false);
    CHECK(picoborg.board->epo_tripped());
    CHECK(picoborg.board->motor(1) == 0.0);
    CHECK(picoborg.reply(11)[1] == 1);

    CHECK(picoborg.bus.write(address, Bytes{6, 200}) == 0);  // acknowledged...
    CHECK(picoborg.board->motor(1) == 0.0);                  // ...and without effect

    picoborg.command(10, 0);  // RESET_EPO with the loop still open: it stays tripped
    CHECK(picoborg.board->epo_tripped());

    picoborg.board->set_epo_loop_closed(true);
    CHECK(picoborg.board->epo_tripped());  // latched: closing the loop is not enough
    picoborg.command(6, 200);
    CHECK(picoborg.board->motor(1) == 0.0);

    picoborg.command(10, 0);
    CHECK_FALSE(picoborg.board->epo_tripped());
    CHECK(picoborg.reply(11)[1] == 0);
    picoborg.command(6, 200);
    CHECK(picoborg.board->motor(1) == Approx(200.0 / 255));
}

TEST_CASE("PicoBorg Reverse: with EPO ignore on, an open loop does not stop the motors") {
    PicoBorgRev picoborg;
    picoborg.command(12, 1);  // SET_EPO_IGNORE
    CHECK(picoborg.reply(13)[1] == 1);
    picoborg.board->set_epo_loop_closed(false);  // no jumper fitted
    picoborg.command(6, 100);
    CHECK_FALSE(picoborg.board->epo_tripped());
    CHECK(picoborg.board->motor(1) == Approx(100.0 / 255));

    picoborg.command(12, 0);  // ignore off with the loop open: trips at once
    CHECK(picoborg.board->epo_tripped());
    CHECK(picoborg.board->motor(1) == 0.0);
    CHECK(picoborg.reply(13)[1] == 0);
}

TEST_CASE("PicoBorg Reverse: the failsafe turns the motors off 250 ms after the last motor command") {
    PicoBorgRev picoborg;
    CHECK(picoborg.reply(18)[1] == 0);  // off at power-on
    picoborg.at_ms(500);
    picoborg.command(17, 1);  // SET_FAILSAFE on
    CHECK(picoborg.reply(18)[1] == 1);
    picoborg.command(3, 90);

    picoborg.at_ms(700);
    picoborg.command(3, 90);
    picoborg.bus.set_time(949'999);
    CHECK(picoborg.board->motor(2) == Approx(90.0 / 255));
    picoborg.at_ms(950);
    CHECK(picoborg.board->motor(2) == 0.0);
    CHECK(picoborg.board->failsafe_trips() == 1);
    picoborg.at_ms(5'000);
    CHECK(picoborg.board->failsafe_trips() == 1);
}

TEST_CASE("PicoBorg Reverse: with the failsafe off the motors keep their command") {
    PicoBorgRev picoborg;
    picoborg.command(3, 90);
    picoborg.at_ms(10'000);
    CHECK(picoborg.board->motor(2) == Approx(90.0 / 255));
    CHECK(picoborg.board->failsafe_trips() == 0);
}

TEST_CASE("PicoBorg Reverse: a brownout answers EREMOTEIO until it ends and resets the settings") {
    PicoBorgRev picoborg;
    picoborg.command(17, 1);
    picoborg.command(12, 1);
    picoborg.command(1, 1);  // SET_LED
    picoborg.command(6, 200);

    picoborg.board->brownout(20'000);
    CHECK(picoborg.board->motor(1) == 0.0);
    CHECK(picoborg.bus.write(address, Bytes{0x99}) == EREMOTEIO);
    Bytes four(4);
    CHECK(picoborg.bus.read(address, four) == EREMOTEIO);

    picoborg.at_ms(20);
    CHECK(picoborg.reply(18)[1] == 0);  // failsafe off
    CHECK(picoborg.reply(13)[1] == 0);  // EPO ignore off
    CHECK(picoborg.reply(2)[1] == 0);   // LED off
    CHECK_FALSE(picoborg.board->failsafe_enabled());
}

TEST_CASE("PicoBorg Reverse: GET_DRIVE_FAULT reports the drive fault flag") {
    PicoBorgRev picoborg;
    CHECK(picoborg.reply(14)[1] == 0);
    picoborg.board->set_drive_fault(true);
    CHECK(picoborg.reply(14) == Bytes{14, 1, 0, 0});
}

TEST_CASE("PicoBorg Reverse: encoder and unknown commands are acknowledged and change nothing") {
    PicoBorgRev picoborg;
    picoborg.command(6, 50);
    CHECK(picoborg.bus.write(address, Bytes{19, 1}) == 0);       // SET_ENC_MODE
    CHECK(picoborg.bus.write(address, Bytes{23, 0, 100}) == 0);  // MOVE_B_FWD 100 ticks
    CHECK(picoborg.bus.write(address, Bytes{0x60, 7}) == 0);
    CHECK(picoborg.reply(20) == Bytes{20, 0, 0, 0});
    CHECK(picoborg.board->motor(1) == Approx(50.0 / 255));
}
