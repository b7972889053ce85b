#include "fakes/fake_picoborg_rev.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>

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

constexpr uint8_t direction_forward = 1;
constexpr uint8_t direction_reverse = 2;

void check_motor_number(int number) {
    if (number != 1 && number != 2) {
        throw std::out_of_range("PicoBorg Reverse motor " + std::to_string(number) +
                                ": the board has motors 1 and 2");
    }
}

}  // namespace

int FakePicoBorgRev::on_write(std::span<const uint8_t> bytes, int64_t now_us) {
    if (in_brownout(now_us)) return EREMOTEIO;
    advance(now_us);
    if (bytes.empty()) return 0;  // the address alone: a probe, acknowledged
    last_command_ = bytes[0];
    if (bytes.size() > 1) execute(bytes[0], bytes.subspan(1), now_us);
    return 0;
}

int FakePicoBorgRev::on_read(std::span<uint8_t> into, int64_t now_us) {
    if (in_brownout(now_us)) return EREMOTEIO;
    advance(now_us);
    std::fill(into.begin(), into.end(), uint8_t{0});
    if (last_command_ < 0) return 0;
    const auto reply = reply_to(uint8_t(last_command_));
    std::copy_n(reply.begin(), std::min(into.size(), reply.size()), into.begin());
    return 0;
}

int FakePicoBorgRev::on_write_read(std::span<const uint8_t> bytes, std::span<uint8_t> into, int64_t now_us) {
    const int written = on_write(bytes, now_us);
    if (written != 0) return written;
    std::fill(into.begin(), into.end(), uint8_t{0});
    return 0;
}

void FakePicoBorgRev::advance(int64_t now_us) {
    if (failsafe_.expires(now_us)) pwm_ = {};
    check_epo();
}

double FakePicoBorgRev::motor(int number) const {
    check_motor_number(number);
    return pwm_[number] / 255.0;
}

void FakePicoBorgRev::brownout(int64_t until_us) {
    reset();
    brownout_until_us_ = until_us;
}

void FakePicoBorgRev::set_epo_loop_closed(bool closed) {
    epo_loop_closed_ = closed;
    check_epo();
}

void FakePicoBorgRev::reset() {
    pwm_ = {};
    failsafe_.power_on();
    epo_tripped_ = false;
    epo_ignore_ = false;
    led_ = false;
    last_command_ = -1;
    check_epo();  // a board powering up with its loop open trips at once
}

void FakePicoBorgRev::check_epo() {
    if (!epo_loop_closed_ && !epo_ignore_) epo_tripped_ = true;
    if (epo_stops_motors()) pwm_ = {};
}

void FakePicoBorgRev::execute(uint8_t command, std::span<const uint8_t> values, int64_t now_us) {
    const uint8_t value = values[0];
    switch (command) {
    case set_b_forward: set_motor(1, value, now_us); break;
    case set_b_reverse: set_motor(1, -value, now_us); break;
    case set_a_forward: set_motor(2, value, now_us); break;
    case set_a_reverse: set_motor(2, -value, now_us); break;
    case set_all_forward:
    case set_all_reverse:
    case all_off: {
        const int signed_pwm = command == all_off ? 0 : command == set_all_forward ? value : -value;
        set_motor(1, signed_pwm, now_us);
        set_motor(2, signed_pwm, now_us);
        break;
    }
    case set_failsafe: failsafe_.set_enabled(value != 0, now_us); break;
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

void FakePicoBorgRev::set_motor(int number, int signed_pwm, int64_t now_us) {
    failsafe_.motor_commanded(now_us);  // the board heard from its driver, EPO or not
    if (epo_stops_motors()) return;
    pwm_[number] = signed_pwm;
}

std::array<uint8_t, FakePicoBorgRev::reply_length> FakePicoBorgRev::reply_to(uint8_t command) const {
    std::array<uint8_t, reply_length> reply{};
    reply[0] = command;
    const auto motor_state = [&](int number) {
        reply[1] = pwm_[number] < 0 ? direction_reverse : direction_forward;
        reply[2] = uint8_t(std::abs(pwm_[number]));
    };
    switch (command) {
    case get_b: motor_state(1); break;
    case get_a: motor_state(2); break;
    case get_epo: reply[1] = epo_tripped_ ? 1 : 0; break;
    case get_epo_ignore: reply[1] = epo_ignore_ ? 1 : 0; break;
    case get_drive_fault: reply[1] = drive_fault_ ? 1 : 0; break;
    case get_failsafe: reply[1] = failsafe_.enabled() ? 1 : 0; break;
    case get_led: reply[1] = led_ ? 1 : 0; break;
    case get_id: reply[1] = board_id; break;
    default: break;  // a SET command, an encoder or unknown one: the echo and zeros
    }
    return reply;
}

}  // namespace diddy::hw::fakes
