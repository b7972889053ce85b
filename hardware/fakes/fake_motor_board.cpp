#include "fakes/fake_motor_board.hpp"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace diddy::hw::fakes {
namespace {

constexpr uint8_t direction_forward = 1;
constexpr uint8_t direction_reverse = 2;

}  // namespace

int FakeMotorBoard::on_write(std::span<const uint8_t> bytes, int64_t now_us) {
    if (in_brownout(now_us)) return EREMOTEIO;
    advance(now_us);
    if (bytes.empty()) return 0;  // the address alone: a probe, acknowledged
    last_command_ = bytes[0];
    if (bytes.size() > 1) execute(bytes[0], bytes.subspan(1), now_us);
    return 0;
}

int FakeMotorBoard::on_read(std::span<uint8_t> into, int64_t now_us) {
    if (in_brownout(now_us)) return EREMOTEIO;
    advance(now_us);
    std::fill(into.begin(), into.end(), uint8_t{0});
    if (last_command_ < 0) return 0;
    std::vector<uint8_t> reply(reply_length_, 0);
    reply[0] = static_cast<uint8_t>(last_command_);
    reply_to(reply[0], reply);
    std::copy_n(reply.begin(), std::min(into.size(), reply.size()), into.begin());
    return 0;
}

int FakeMotorBoard::on_write_read(std::span<const uint8_t> bytes, std::span<uint8_t> into, int64_t now_us) {
    const int written = on_write(bytes, now_us);
    if (written != 0) return written;
    std::fill(into.begin(), into.end(), uint8_t{0});
    return 0;
}

void FakeMotorBoard::advance(int64_t now_us) {
    if (failsafe_.expires(now_us)) stop_motors();
}

double FakeMotorBoard::motor(int number) const {
    check_motor_number(number);
    return pwm_[number] / 255.0;
}

void FakeMotorBoard::brownout(int64_t until_us) {
    reset();
    brownout_until_us_ = until_us;
}

void FakeMotorBoard::reset() {
    stop_motors();
    failsafe_.power_on();
    last_command_ = -1;
    reset_settings();
}

void FakeMotorBoard::set_motor(int number, int signed_pwm, int64_t now_us) {
    failsafe_.motor_commanded(now_us);  // the board heard from its driver, EPO or not
    if (motors_held_off()) return;
    pwm_[number] = signed_pwm;
}

void FakeMotorBoard::set_both(int signed_pwm, int64_t now_us) {
    set_motor(1, signed_pwm, now_us);
    set_motor(2, signed_pwm, now_us);
}

void FakeMotorBoard::motor_reply(int number, std::span<uint8_t> reply) const {
    reply[1] = pwm_[number] < 0 ? direction_reverse : direction_forward;
    reply[2] = static_cast<uint8_t>(std::abs(pwm_[number]));
}

void FakeMotorBoard::check_motor_number(int number) const {
    if (number != 1 && number != 2) {
        throw std::out_of_range(std::string(board_) + " motor " + std::to_string(number) +
                                ": the board has motors 1 and 2");
    }
}

}  // namespace diddy::hw::fakes
