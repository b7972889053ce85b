// A motor driver's safety against the fake boards, in simulated time: the deadman, the board's
// own failsafe, a missing board, a bus error mid-run, a brownout, the ramp, and stop.

#include "board_fixture.hpp"

#include <catch2/catch.hpp>

#include <cerrno>

using namespace diddy::hw;
using namespace diddy::hw::testing;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;

namespace {

constexpr int64_t ms = 1000;

// Ticks the driver every control period from `from` to `to`, moving the bus's time along.
template <class Rig>
void run(Rig& rig, int64_t from, int64_t to) {
    for (int64_t t = from; t <= to; t += rig.driver.settings().control_period_us) {
        rig.bus.set_time(t);
        rig.driver.tick(t);
    }
}

}  // namespace

TEST_CASE("the deadman turns the motors off 250 ms after the last engine power, not before") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.driver.command(100, 100, 0);
    run(rig, 20 * ms, 240 * ms);
    CHECK(rig.fake->motor(1) > 0.0);
    CHECK_FALSE(rig.driver.status().deadman_tripped);
    rig.bus.record(true);
    run(rig, 260 * ms, 260 * ms);
    CHECK(rig.fake->motor(1) == 0.0);
    CHECK(rig.fake->motor(2) == 0.0);
    CHECK(writes(rig.bus).front() == "0E 00");  // ALL_OFF
    CHECK(rig.driver.status().deadman_tripped);
    CHECK(rig.driver.status().deadman_trips == 1);
    CHECK_THAT(rig.driver.problem(), Contains("deadman"));
    // Once per silence, and the next engine power runs the motors again.
    run(rig, 280 * ms, 600 * ms);
    CHECK(rig.driver.status().deadman_trips == 1);
    rig.driver.command(100, 100, 620 * ms);
    CHECK(rig.fake->motor(1) > 0.0);
    CHECK(rig.driver.problem().empty());
}

TEST_CASE("the refresh keeps the board's failsafe from cutting in while engine power flows") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    for (int64_t t = 0; t <= 2000 * ms; t += 20 * ms) {
        rig.bus.set_time(t);
        if (t % (100 * ms) == 0) rig.driver.command(100, 100, t);  // the same power: nothing new to send
        rig.driver.tick(t);
    }
    CHECK(rig.fake->failsafe_trips() == 0);
    CHECK(rig.fake->motor(1) > 0.0);
}

TEST_CASE("when the driver's process dies, the board's failsafe stops the motors within 250 ms") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.driver.command(100, 100, 0);
    rig.bus.set_time(240 * ms);  // nobody ticks the driver any more
    CHECK(rig.fake->motor(1) > 0.0);
    rig.bus.set_time(251 * ms);
    CHECK(rig.fake->motor(1) == 0.0);
    CHECK(rig.fake->failsafe_trips() == 1);
}

TEST_CASE("a missing board fails the start with the address, the bus and the errno") {
    fakes::FakeI2cBus bus("fake:empty", EREMOTEIO);
    ThunderBorg board(bus, 0x15);
    ThunderBorgExtras extras(board);
    MotorDriver driver(board, extras, {});
    const IoResult failed = driver.start(0);
    REQUIRE(failed);
    CHECK(failed->error == EREMOTEIO);
    CHECK_THAT(failed->text(), Contains("ThunderBorg at 0x15 on fake:empty"));
    CHECK_THAT(failed->text(), Contains("errno 121"));
    CHECK_FALSE(driver.status().connected);
}

TEST_CASE("another device at the address: the ID check says so") {
    fakes::FakeI2cBus bus("fake:other");
    auto picoborg = std::make_shared<fakes::FakePicoBorgRev>();
    bus.attach(0x15, picoborg);  // answers GET_ID with the same ID but 4-byte replies: still 0x15
    ThunderBorg board(bus, 0x15);
    uint8_t id = 0;
    CHECK_FALSE(board.check_id(id));  // both boards answer 0x15: the type comes from the config
    CHECK(id == 0x15);
}

TEST_CASE("a bus error mid-run: motors off where the bus answers, reported, retried with backoff") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.driver.command(100, 100, 0);
    REQUIRE(rig.fake->motor(1) > 0.0);
    rig.bus.fail_next(1, EIO);
    rig.driver.command(-100, 100, 20 * ms);  // motor 2 reverses: its write fails; the all-off after it reaches the board
    CHECK_FALSE(rig.driver.status().connected);
    CHECK(rig.fake->motor(1) == 0.0);
    CHECK(rig.fake->motor(2) == 0.0);
    CHECK(rig.driver.status().io_errors == 1);
    CHECK_THAT(rig.driver.status().last_error, Contains("set motor 2 of the ThunderBorg at 0x15"));
    CHECK_THAT(rig.driver.status().last_error, Contains("errno 5"));
    CHECK_THAT(rig.driver.problem(), Contains("setting it up again every 0.1 s"));
    // The first retry after 100 ms finds the board and drives the latest power again.
    run(rig, 40 * ms, 80 * ms);
    CHECK_FALSE(rig.driver.status().connected);
    rig.driver.command(-100, 100, 100 * ms);
    run(rig, 120 * ms, 120 * ms);
    CHECK(rig.driver.status().connected);
    CHECK(rig.driver.status().recoveries == 1);
    CHECK(rig.fake->motor(1) > 0.0);
    CHECK(rig.driver.problem().empty());
}

TEST_CASE("the retries back off, doubling up to retry_max_ms") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.bus.attach(0x15, nullptr);  // the board is gone
    rig.driver.command(100, 100, 0);
    CHECK_THAT(rig.driver.problem(), Contains("every 0.1 s"));
    int64_t t = 0;
    for (const char* every : {"every 0.2 s", "every 0.4 s", "every 0.8 s", "every 1.6 s", "every 2.0 s", "every 2.0 s"}) {
        t += 2100 * ms;
        rig.driver.tick(t);
        CHECK_THAT(rig.driver.problem(), Contains(every));
    }
    rig.bus.attach(0x15, rig.fake);
    rig.driver.tick(t + 2100 * ms);
    CHECK(rig.driver.status().connected);
}

TEST_CASE("a brownout: the board resets with its failsafe off, is noticed and set up again") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.driver.command(100, 100, 0);
    SECTION("noticed by the failsafe check when no transaction failed") {
        rig.fake->brownout(0);  // over at once: it answers, with power-on settings
        CHECK_FALSE(rig.fake->failsafe_enabled());
        for (int64_t t = 20 * ms; t <= 1000 * ms; t += 20 * ms) {
            rig.bus.set_time(t);
            rig.driver.command(100, 100, t);
            rig.driver.tick(t);
        }
        CHECK(rig.driver.status().board_resets == 1);
        CHECK(rig.fake->failsafe_enabled());
        CHECK(rig.fake->motor(1) > 0.0);
    }
    SECTION("noticed by the I/O errors while it resets") {
        rig.fake->brownout(50 * ms);
        rig.bus.set_time(20 * ms);
        rig.driver.command(-100, 100, 20 * ms);
        CHECK_FALSE(rig.driver.status().connected);
        CHECK_THAT(rig.driver.status().last_error, Contains("errno 121"));
        for (int64_t t = 40 * ms; t <= 200 * ms; t += 20 * ms) {
            rig.bus.set_time(t);
            rig.driver.command(-100, 100, t);
            rig.driver.tick(t);
        }
        CHECK(rig.driver.status().connected);
        CHECK(rig.fake->failsafe_enabled());
        CHECK(rig.fake->motor(1) > 0.0);
    }
}

TEST_CASE("the ramp limits a reversal at full power; turning off is immediate") {
    MotorSettings settings;  // limit 0.5
    settings.slew_per_s = 2.0;
    ThunderBorgRig rig(settings);
    REQUIRE_FALSE(rig.driver.start(0));
    rig.driver.command(100, 100, 0);
    // From standstill: 0.04 per 20 ms tick, so 0.5 after 13 ticks.
    for (int64_t t = 20 * ms; t <= 280 * ms; t += 20 * ms) {
        rig.bus.set_time(t);
        rig.driver.command(100, 100, t);
        rig.driver.tick(t);
    }
    CHECK_THAT(rig.driver.status().motor1, WithinAbs(0.5, 1e-9));
    // Reverse: 1.0 of change at 2.0 per second takes 0.5 s; after 0.1 s it is 0.2 of the way.
    for (int64_t t = 300 * ms; t <= 380 * ms; t += 20 * ms) {
        rig.bus.set_time(t);
        rig.driver.command(-100, -100, t);
        rig.driver.tick(t);
    }
    CHECK_THAT(rig.driver.status().motor1, WithinAbs(0.3, 1e-9));
    rig.driver.command(0, 0, 400 * ms);
    CHECK(rig.driver.status().motor1 == 0.0);
    CHECK(rig.fake->motor(1) == 0.0);
}

TEST_CASE("stop turns the motors off and leaves the failsafe on") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.driver.command(100, 100, 0);
    rig.bus.record(true);
    rig.driver.stop();
    CHECK(writes(rig.bus) == std::vector<std::string>{"0E 00"});
    CHECK(rig.fake->motor(1) == 0.0);
    CHECK(rig.fake->failsafe_enabled());
}
