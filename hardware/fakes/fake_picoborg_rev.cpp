#include "fakes/fake_picoborg_rev.hpp"


namespace diddy::hw::fakes {
namespace {

// PiBorg's PicoBorgRev.py command numbers.
constexpr uint8_t set_led = 1;
constexpr uint8_t get_led = 2;
constexpr uint8_t set_a_forward = 3;  // motor 2
constexpr uint8_t set_a_reverse = 4;
constexpr uint8_t get_a = 5;
constexpr uint8_t set_b_forward = 6;  // motor 1
constexpr uint8_t set_b_reverse = 7;
constexpr uint8_t get_b = 8;
constexpr uint8_t all_off = 9;
constexpr uint8_t reset_epo = 10;
constexpr uint8_t get_epo = 11;
constexpr uint8_t set_epo_ignore = 12;
constexpr uint8_t get_epo_ignore = 13;
constexpr uint8_t get_drive_fault = 14;
constexpr uint8_t set_all_forward = 15;
constexpr uint8_t set_all_reverse = 16;
constexpr uint8_t set_failsafe = 17;
constexpr uint8_t get_failsafe = 18;
constexpr uint8_t get_id = 0x99;

}  // namespace

void FakePicoBorgRev::advance(int64_t now_us) {
    FakeMotorBoard::advance(now_us);
    check_epo();
}

void FakePicoBorgRev::set_epo_loop_closed(bool closed) {
    epo_loop_closed_ = closed;
    check_epo();
}

void FakePicoBorgRev::reset_settings() {
    epo_tripped_ = false;
    epo_ignore_ = false;
    led_ = false;
    check_epo();  // a board powering up with its loop open trips at once
}

void FakePicoBorgRev::check_epo() {
    if (!epo_loop_closed_ && !epo_ignore_) epo_tripped_ = true;
    if (motors_held_off()) stop_motors();
}

void FakePicoBorgRev::execute(uint8_t command, std::span<const uint8_t> values, int64_t now_us) {
    const uint8_t value = values[0];
    switch (command) {
    case set_b_forward: set_motor(1, value, now_us); break;
    case set_b_reverse: set_motor(1, -value, now_us); break;
    case set_a_forward: set_motor(2, value, now_us); break;
    case set_a_reverse: set_motor(2, -value, now_us); break;
    case set_all_forward: set_both(value, now_us); break;
    case set_all_reverse: set_both(-value, now_us); break;
    case all_off: set_both(0, now_us); break;
    case set_failsafe: enable_failsafe(value != 0, now_us); break;
    case reset_epo:
        if (epo_loop_closed_ || epo_ignore_) epo_tripped_ = false;
        check_epo();
        break;
    case set_epo_ignore:
        epo_ignore_ = value != 0;
        check_epo();
        break;
    case set_led: led_ = value != 0; break;
    default: break;  // GET commands carry no value; encoder, SET_I2C_ADD and unknown ones are ignored
    }
}

void FakePicoBorgRev::reply_to(uint8_t command, std::span<uint8_t> reply) const {
    switch (command) {
    case get_b: motor_reply(1, reply); break;
    case get_a: motor_reply(2, reply); break;
    case get_epo: reply[1] = epo_tripped_ ? 1 : 0; break;
    case get_epo_ignore: reply[1] = epo_ignore_ ? 1 : 0; break;
    case get_drive_fault: reply[1] = drive_fault_ ? 1 : 0; break;
    case get_failsafe: reply[1] = failsafe_enabled() ? 1 : 0; break;
    case get_led: reply[1] = led_ ? 1 : 0; break;
    case get_id: reply[1] = board_id; break;
    default: break;  // a SET command, an encoder or unknown one: the echo and zeros
    }
}

}  // namespace diddy::hw::fakes
