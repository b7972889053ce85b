#include "fakes/fake_thunderborg.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <string>

namespace diddy::hw::fakes {
namespace {

// PiBorg's ThunderBorg.py command numbers.
constexpr uint8_t set_led1 = 1;
constexpr uint8_t get_led1 = 2;
constexpr uint8_t set_led2 = 3;
constexpr uint8_t get_led2 = 4;
constexpr uint8_t set_leds = 5;
constexpr uint8_t set_led_battery_monitor = 6;
constexpr uint8_t get_led_battery_monitor = 7;
constexpr uint8_t set_a_forward = 8;
constexpr uint8_t set_a_reverse = 9;
constexpr uint8_t get_a = 10;
constexpr uint8_t set_b_forward = 11;
constexpr uint8_t set_b_reverse = 12;
constexpr uint8_t get_b = 13;
constexpr uint8_t all_off = 14;
constexpr uint8_t get_drive_a_fault = 15;
constexpr uint8_t get_drive_b_fault = 16;
constexpr uint8_t set_all_forward = 17;
constexpr uint8_t set_all_reverse = 18;
constexpr uint8_t set_failsafe = 19;
constexpr uint8_t get_failsafe = 20;
constexpr uint8_t get_battery_volts = 21;
constexpr uint8_t set_battery_limits = 22;
constexpr uint8_t get_battery_limits = 23;
constexpr uint8_t get_id = 0x99;

constexpr uint8_t direction_forward = 1;
constexpr uint8_t direction_reverse = 2;

constexpr double battery_full_scale_volts = 36.3;
constexpr int battery_adc_max = 0x3FF;

void check_motor_number(int number) {
    if (number != 1 && number != 2) {
        throw std::out_of_range("ThunderBorg motor " + std::to_string(number) + ": the board has motors 1 and 2");
    }
}

}  // namespace

int FakeThunderBorg::on_write(std::span<const uint8_t> bytes, int64_t now_us) {
    if (in_brownout(now_us)) return EREMOTEIO;
    advance(now_us);
    if (bytes.empty()) return 0;  // the address alone: a probe, acknowledged
    last_command_ = bytes[0];
    if (bytes.size() > 1) execute(bytes[0], bytes.subspan(1), now_us);
    return 0;
}

int FakeThunderBorg::on_read(std::span<uint8_t> into, int64_t now_us) {
    if (in_brownout(now_us)) return EREMOTEIO;
    advance(now_us);
    std::fill(into.begin(), into.end(), uint8_t{0});
    if (last_command_ < 0) return 0;
    const auto reply = reply_to(uint8_t(last_command_));
    std::copy_n(reply.begin(), std::min(into.size(), reply.size()), into.begin());
    return 0;
}

int FakeThunderBorg::on_write_read(std::span<const uint8_t> bytes, std::span<uint8_t> into, int64_t now_us) {
    const int written = on_write(bytes, now_us);
    if (written != 0) return written;
    std::fill(into.begin(), into.end(), uint8_t{0});
    return 0;
}

void FakeThunderBorg::advance(int64_t now_us) {
    if (failsafe_.expires(now_us)) pwm_ = {};
}

double FakeThunderBorg::motor(int number) const {
    check_motor_number(number);
    return pwm_[number] / 255.0;
}

void FakeThunderBorg::brownout(int64_t until_us) {
    reset();
    brownout_until_us_ = until_us;
}

void FakeThunderBorg::set_battery_volts(double volts) { battery_volts_ = volts; }

void FakeThunderBorg::set_drive_fault(int motor_number, bool fault) {
    check_motor_number(motor_number);
    drive_fault_[motor_number] = fault;
}

void FakeThunderBorg::reset() {
    pwm_ = {};
    failsafe_.power_on();
    led_colours_ = {};
    leds_show_battery_ = true;
    last_command_ = -1;
}

void FakeThunderBorg::execute(uint8_t command, std::span<const uint8_t> values, int64_t now_us) {
    const uint8_t value = values[0];
    const auto set_colour = [&](int led) {  // red, green, blue
        if (values.size() >= 3) std::copy_n(values.begin(), 3, led_colours_[led].begin());
    };
    switch (command) {
    case set_a_forward: set_motor(1, value, now_us); break;
    case set_a_reverse: set_motor(1, -value, now_us); break;
    case set_b_forward: set_motor(2, value, now_us); break;
    case set_b_reverse: set_motor(2, -value, now_us); break;
    case set_all_forward:
    case set_all_reverse:
    case all_off: {
        const int signed_pwm = command == all_off ? 0 : command == set_all_forward ? value : -value;
        set_motor(1, signed_pwm, now_us);
        set_motor(2, signed_pwm, now_us);
        break;
    }
    case set_failsafe: failsafe_.set_enabled(value != 0, now_us); break;
    case set_led_battery_monitor: leds_show_battery_ = value != 0; break;
    case set_led1: set_colour(0); break;
    case set_led2: set_colour(1); break;
    case set_leds:
        set_colour(0);
        set_colour(1);
        break;
    case set_battery_limits:
        if (values.size() >= 2) battery_limits_ = {values[0], values[1]};
        break;
    default: break;  // GET commands carry no value; SET_I2C_ADD and unknown ones are ignored
    }
}

void FakeThunderBorg::set_motor(int number, int signed_pwm, int64_t now_us) {
    failsafe_.motor_commanded(now_us);
    pwm_[number] = signed_pwm;
}

std::array<uint8_t, FakeThunderBorg::reply_length> FakeThunderBorg::reply_to(uint8_t command) const {
    std::array<uint8_t, reply_length> reply{};
    reply[0] = command;
    const auto motor_state = [&](int number) {
        reply[1] = pwm_[number] < 0 ? direction_reverse : direction_forward;
        reply[2] = uint8_t(std::abs(pwm_[number]));
    };
    switch (command) {
    case get_a: motor_state(1); break;
    case get_b: motor_state(2); break;
    case get_drive_a_fault: reply[1] = drive_fault_[1] ? 1 : 0; break;
    case get_drive_b_fault: reply[1] = drive_fault_[2] ? 1 : 0; break;
    case get_failsafe: reply[1] = failsafe_.enabled() ? 1 : 0; break;
    case get_led_battery_monitor: reply[1] = leds_show_battery_ ? 1 : 0; break;
    case get_led1: std::copy_n(led_colours_[0].begin(), 3, reply.begin() + 1); break;
    case get_led2: std::copy_n(led_colours_[1].begin(), 3, reply.begin() + 1); break;
    case get_battery_limits:
        reply[1] = battery_limits_[0];
        reply[2] = battery_limits_[1];
        break;
    case get_battery_volts: {
        const double counts = std::round(battery_volts_ / battery_full_scale_volts * battery_adc_max);
        const int raw = std::isnan(counts) ? 0 : int(std::clamp(counts, 0.0, double(battery_adc_max)));
        reply[1] = uint8_t(raw >> 8);
        reply[2] = uint8_t(raw & 0xFF);
        break;
    }
    case get_id: reply[1] = board_id; break;
    default: break;  // a SET command or an unknown one: the echo and zeros
    }
    return reply;
}

}  // namespace diddy::hw::fakes
