#include "motor_control/motor_driver.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>

namespace diddy::hw {
namespace {

constexpr int failsafe_attempts = 5;  // as PiBorg's own joystick script tries

double limited(double percent, double limit) {
    if (!std::isfinite(percent)) return 0.0;
    return std::clamp(percent / 100.0, -1.0, 1.0) * limit;
}

}  // namespace

MotorDriver::MotorDriver(MotorBoard& board, BoardExtras& extras, MotorSettings settings)
    : board_(board), extras_(extras), settings_(settings), ramp_(settings.slew_per_s),
      retry_(settings.retry_first_us, settings.retry_max_us) {}

IoResult MotorDriver::setup() {
    uint8_t id = 0;
    if (auto failed = board_.check_id(id)) return failed;
    status_.board_id = id;
    if (auto failed = board_.all_off()) return failed;
    status_.motor1 = status_.motor2 = 0.0;
    // The board's own watchdog: with it on the board stops the motors 250 ms after the last
    // command, so they stop also when this process, the host or the Pi dies.
    bool on = false;
    for (int attempt = 0; attempt < failsafe_attempts && !on; ++attempt) {
        if (auto failed = board_.set_failsafe(true)) return failed;
        if (auto failed = board_.read_failsafe(on)) return failed;
    }
    status_.failsafe_on = on;
    if (!on) {
        return IoError{EPROTO, "the comms failsafe of the " + board_.label() + " reads off after " +
                                   std::to_string(failsafe_attempts) + " attempts to enable it"};
    }
    if (auto failed = extras_.setup(status_)) return failed;
    status_.connected = true;
    return std::nullopt;
}

IoResult MotorDriver::start(int64_t now_us) {
    if (IoResult failed = setup()) {
        (void)board_.all_off();  // where the bus still answers
        status_.connected = false;
        return failed;
    }
    next_check_us_ = now_us + settings_.check_period_us;
    last_ramp_us_ = now_us;
    return std::nullopt;
}

void MotorDriver::command(double left_percent, double right_percent, int64_t now_us) {
    const double left = limited(left_percent, settings_.power_limit);
    const double right = limited(right_percent, settings_.power_limit);
    target1_ = output_for(settings_.motor1, left, right);
    target2_ = output_for(settings_.motor2, left, right);
    last_command_us_ = now_us;
    status_.deadman_tripped = false;
    if (status_.connected) apply(now_us, false);
}

void MotorDriver::tick(int64_t now_us) {
    if (!status_.connected) {
        if (retry_.due(now_us)) try_again(now_us);
        return;
    }
    if (last_command_us_ >= 0 && !status_.deadman_tripped && now_us - last_command_us_ >= settings_.deadman_us) {
        status_.deadman_tripped = true;
        ++status_.deadman_trips;
        target1_ = target2_ = 0.0;
        if (auto failed = board_.all_off()) {
            lost(*failed, now_us);
            return;
        }
        status_.motor1 = status_.motor2 = 0.0;
        last_sent_us_ = now_us;
    }
    if (now_us >= next_check_us_) {
        check(now_us);
        if (!status_.connected) return;
    }
    apply(now_us, last_sent_us_ < 0 || now_us - last_sent_us_ >= settings_.refresh_us);
}

void MotorDriver::apply(int64_t now_us, bool force) {
    const double dt_s = last_ramp_us_ < 0 ? 0.0 : static_cast<double>(now_us - last_ramp_us_) / 1e6;
    last_ramp_us_ = now_us;
    const double next1 = ramp_.step(status_.motor1, target1_, dt_s);
    const double next2 = ramp_.step(status_.motor2, target2_, dt_s);
    // Compared as the board sees them: a change below one pwm step is no change.
    const bool change1 = force || pwm_for(next1) != pwm_for(status_.motor1) || (next1 < 0) != (status_.motor1 < 0);
    const bool change2 = force || pwm_for(next2) != pwm_for(status_.motor2) || (next2 < 0) != (status_.motor2 < 0);
    if (change1) {
        if (auto failed = board_.set_motor(1, next1)) return lost(*failed, now_us);
        last_sent_us_ = now_us;
    }
    status_.motor1 = next1;
    if (change2) {
        if (auto failed = board_.set_motor(2, next2)) return lost(*failed, now_us);
        last_sent_us_ = now_us;
    }
    status_.motor2 = next2;
}

void MotorDriver::check(int64_t now_us) {
    next_check_us_ = now_us + settings_.check_period_us;
    bool on = false;
    if (auto failed = board_.read_failsafe(on)) return lost(*failed, now_us);
    if (!on) {
        // The board came back from a reset with its power-on settings: set it up again.
        ++status_.board_resets;
        status_.failsafe_on = false;
        status_.last_error = "the " + board_.label() + " reset (its failsafe was off): set up again";
        status_.last_error_utime = now_us;
        if (auto failed = setup()) return lost(*failed, now_us);
        apply(now_us, true);
        return;
    }
    if (auto failed = extras_.check(status_)) lost(*failed, now_us);
}

void MotorDriver::lost(const IoError& error, int64_t now_us) {
    (void)board_.all_off();  // where the bus still answers
    status_.connected = false;
    status_.motor1 = status_.motor2 = 0.0;
    ++status_.io_errors;
    status_.last_error = error.text();
    status_.last_error_utime = now_us;
    retry_.failed(now_us);
}

void MotorDriver::try_again(int64_t now_us) {
    if (IoResult failed = setup()) {
        status_.connected = false;
        lost(*failed, now_us);
        return;
    }
    ++status_.recoveries;
    retry_.succeeded();
    next_check_us_ = now_us + settings_.check_period_us;
    if (last_command_us_ >= 0 && now_us - last_command_us_ >= settings_.deadman_us) {
        target1_ = target2_ = 0.0;
    }
    apply(now_us, true);
}

void MotorDriver::stop() {
    target1_ = target2_ = 0.0;
    last_command_us_ = -1;
    if (auto failed = board_.all_off()) {
        status_.last_error = failed->text();
        ++status_.io_errors;
    }
    status_.motor1 = status_.motor2 = 0.0;
}

std::string MotorDriver::problem() const {
    if (!status_.connected) {
        const double retry_s = static_cast<double>(retry_.delay_us()) / 1e6;
        char text[64];
        std::snprintf(text, sizeof text, "; motors off, setting it up again every %.1f s", retry_s);
        return status_.last_error + text;
    }
    if (status_.deadman_tripped) {
        return "deadman: no DIDDY_ENGINE_POWER for " + std::to_string(settings_.deadman_us / 1000) +
               " ms: motors off until the next";
    }
    return status_.faults;
}

}  // namespace diddy::hw
