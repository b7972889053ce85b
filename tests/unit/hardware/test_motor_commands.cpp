// The bytes a motor driver sends for each movement state of the thesis's Figure 8.51 and for
// fractional powers, on both boards, against the fake boards.

#include "board_fixture.hpp"

#include <catch2/catch.hpp>

using namespace diddy::hw;
using namespace diddy::hw::testing;
using Catch::Matchers::WithinAbs;
using Strings = std::vector<std::string>;

namespace {

// The writes one engine power makes, after a start.
template <class Rig>
Strings after_command(Rig& rig, double left, double right) {
    rig.bus.record(true);
    rig.bus.clear_transactions();
    rig.driver.command(left, right, 1'000);
    return writes(rig.bus);
}

}  // namespace

TEST_CASE("pwm is 255 times the power, truncated and clamped, as PiBorg's libraries compute it") {
    CHECK(pwm_for(0.5) == 0x7F);
    CHECK(pwm_for(-0.75) == 0xBF);
    CHECK(pwm_for(1.0) == 255);
    CHECK(pwm_for(1.7) == 255);
    CHECK(pwm_for(0.003) == 0);
    CHECK(pwm_for(std::nan("")) == 0);
}

TEST_CASE("the ThunderBorg start: ID, all off, failsafe on and read back, battery and faults") {
    ThunderBorgRig rig;
    rig.bus.record(true);
    REQUIRE_FALSE(rig.driver.start(0));
    CHECK(writes(rig.bus) == Strings{"99", "0E 00", "13 01", "14", "15", "0F", "10"});
    CHECK(rig.fake->failsafe_enabled());
    CHECK(rig.driver.status().connected);
    CHECK(rig.driver.status().board_id == 0x15);
    CHECK(rig.driver.status().failsafe_on);
    // Each read is a write of the command, then a separate read of 6 bytes echoing it.
    const auto transactions = rig.bus.transactions();
    REQUIRE(transactions.size() >= 2);
    CHECK(transactions[1].kind == diddy::hw::fakes::Transaction::Kind::read);
    CHECK(transactions[1].read.size() == 6);
    CHECK(transactions[1].read[0] == 0x99);
    CHECK(transactions[1].read[1] == 0x15);
}

TEST_CASE("the thesis's movement states on the ThunderBorg, DiddyBorg wiring, power limit 0.5") {
    ThunderBorgRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    // Motor 1 (A: 8 fwd, 9 rev) drives the right side, motor 2 (B: 11 fwd, 12 rev) minus the left.
    SECTION("FORWARD (100, 100)") {
        CHECK(after_command(rig, 100, 100) == Strings{"08 7F", "0C 7F"});
        CHECK_THAT(rig.fake->motor(1), WithinAbs(127 / 255.0, 1e-12));
        CHECK_THAT(rig.fake->motor(2), WithinAbs(-127 / 255.0, 1e-12));
    }
    SECTION("ROTATE_LEFT (-100, 100)") { CHECK(after_command(rig, -100, 100) == Strings{"08 7F", "0B 7F"}); }
    SECTION("ROTATE_RIGHT (100, -100)") { CHECK(after_command(rig, 100, -100) == Strings{"09 7F", "0C 7F"}); }
    SECTION("BREAKING and STOPPED (0, 0) after FORWARD") {
        after_command(rig, 100, 100);
        CHECK(after_command(rig, 0, 0) == Strings{"08 00", "0B 00"});
        CHECK(rig.fake->motor(1) == 0.0);
        CHECK(rig.fake->motor(2) == 0.0);
    }
    SECTION("the same power again sends nothing: the refresh keeps the failsafe fed") {
        after_command(rig, 100, 100);
        CHECK(after_command(rig, 100, 100).empty());
    }
}

TEST_CASE("fractional powers and the power limit") {
    MotorSettings settings = unramped();
    settings.power_limit = 1.0;
    ThunderBorgRig rig(settings);
    REQUIRE_FALSE(rig.driver.start(0));
    // left 0.30 -> motor 2 = -0.30: pwm int(76.5) = 76 (0x4C) reverse; right -0.75 -> 191 (0xBF) reverse.
    CHECK(after_command(rig, 30, -75) == Strings{"09 BF", "0C 4C"});

    MotorSettings quarter = unramped();
    quarter.power_limit = 0.25;
    ThunderBorgRig limited(quarter);
    REQUIRE_FALSE(limited.driver.start(0));
    CHECK(after_command(limited, 100, 100) == Strings{"08 3F", "0C 3F"});
    // Beyond -100..100 is full power, never more.
    CHECK(after_command(limited, 300, -300) == Strings{"09 3F"});
}

TEST_CASE("the side wiring comes from config: motor 1 the left side, motor 2 the right inverted") {
    MotorSettings settings = unramped();
    settings.motor1 = *parse_wiring("left");
    settings.motor2 = *parse_wiring("-right");
    ThunderBorgRig rig(settings);
    REQUIRE_FALSE(rig.driver.start(0));
    CHECK(after_command(rig, 100, 0) == Strings{"08 7F"});
    CHECK(after_command(rig, 0, 100) == Strings{"08 00", "0C 7F"});
    CHECK_FALSE(parse_wiring("up"));
}

TEST_CASE("the PicoBorg Reverse: motor 1 on its B commands, motor 2 on A, EPO reset at start") {
    PicoBorgRevRig rig;
    rig.bus.record(true);
    REQUIRE_FALSE(rig.driver.start(0));
    // ID, all off (9), failsafe (17, 18), EPO ignore (12), reset EPO (10), EPO (11), drive fault (14)
    CHECK(writes(rig.bus) == Strings{"99", "09 00", "11 01", "12", "0C 00", "0A 00", "0B", "0E"});
    CHECK(rig.bus.transactions()[1].read.size() == 4);
    SECTION("FORWARD") { CHECK(after_command(rig, 100, 100) == Strings{"06 7F", "04 7F"}); }
    SECTION("ROTATE_LEFT") { CHECK(after_command(rig, -100, 100) == Strings{"06 7F", "03 7F"}); }
    SECTION("ROTATE_RIGHT") { CHECK(after_command(rig, 100, -100) == Strings{"07 7F", "04 7F"}); }
}

TEST_CASE("a tripped EPO is reported, and the next set-up resets it") {
    PicoBorgRevRig rig;
    REQUIRE_FALSE(rig.driver.start(0));
    rig.fake->set_epo_loop_closed(false);
    rig.driver.command(100, 100, 10'000);
    rig.driver.tick(1'000'000);  // the check period
    CHECK(rig.driver.status().faults.find("EPO tripped") != std::string::npos);
    CHECK(rig.fake->motor(1) == 0.0);
    rig.fake->set_epo_loop_closed(true);
    PicoBorgRevRig again;
    again.fake->set_epo_loop_closed(false);
    again.fake->set_epo_loop_closed(true);
    REQUIRE_FALSE(again.driver.start(0));
    CHECK_FALSE(again.fake->epo_tripped());
}
