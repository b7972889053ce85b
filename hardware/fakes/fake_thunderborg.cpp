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

constexpr double battery_full_scale_volts = 36.3;
constexpr int battery_adc_max = 0x3FF;

}  // namespace

void FakeThunderBorg::set_drive_fault(int motor_number, bool fault) {
    check_motor_number(motor_number);
    drive_fault_[motor_number] = fault;
}

void FakeThunderBorg::reset_settings() {
    // The battery limits stay: the board keeps them in EEPROM.
    led_colours_ = {};
    leds_show_battery_ = true;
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
    case set_all_forward: set_both(value, now_us); break;
    case set_all_reverse: set_both(-value, now_us); break;
    case all_off: set_both(0, now_us); break;
    case set_failsafe: enable_failsafe(value != 0, now_us); break;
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

void FakeThunderBorg::reply_to(uint8_t command, std::span<uint8_t> reply) const {
    switch (command) {
    case get_a: motor_reply(1, reply); break;
    case get_b: motor_reply(2, reply); break;
    case get_drive_a_fault: reply[1] = drive_fault_[1] ? 1 : 0; break;
    case get_drive_b_fault: reply[1] = drive_fault_[2] ? 1 : 0; break;
    case get_failsafe: reply[1] = failsafe_enabled() ? 1 : 0; break;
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
}

}  // namespace diddy::hw::fakes
