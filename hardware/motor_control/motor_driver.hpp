#pragma once
// What a motor driver decides, free of the bus and of the host's clock (every call takes the
// time), so unit tests run it against the fake boards in simulated time:
//   - the engine power (percent per side) becomes the two outputs through the wiring, the
//     power limit and the ramp;
//   - a deadman turns the motors off when no engine power came for deadman_us, and the
//     board's own comms failsafe, enabled and read back at start, turns them off when this
//     process dies;
//   - an I/O error turns the motors off where the bus still answers, is reported, and is
//     retried with a doubling backoff by setting the board up again from scratch;
//   - a board found with its failsafe off has reset (a brownout) and is set up again.

#include "boards/motor_board.hpp"
#include "motor_control/board_extras.hpp"
#include "motor_control/driver_status.hpp"
#include "motor_control/motor_settings.hpp"
#include "motor_control/power_ramp.hpp"
#include "i2c/retry_backoff.hpp"

#include <cstdint>
#include <string>

namespace diddy::hw {

class MotorDriver {
public:
    MotorDriver(MotorBoard& board, BoardExtras& extras, MotorSettings settings);

    // ID check, all off, failsafe on and read back, the extras. On failure the motors are off
    // where the bus answers, and the error says what and the fix.
    IoResult start(int64_t now_us);
    // An engine power, percent per side (-100..100), at now_us: feeds the deadman.
    void command(double left_percent, double right_percent, int64_t now_us);
    // Every control period: deadman, ramp, refresh, checks, retries.
    void tick(int64_t now_us);
    // Motors off (stop, reload, shutdown, failure); the failsafe stays on.
    void stop();

    const DriverStatus& status() const { return status_; }
    // One line for the component's problem: "" when all is well.
    std::string problem() const;
    const MotorSettings& settings() const { return settings_; }
    MotorBoard& board() { return board_; }

private:
    IoResult setup();
    void apply(int64_t now_us, bool force);
    void lost(const IoError& error, int64_t now_us);
    void try_again(int64_t now_us);
    void check(int64_t now_us);

    MotorBoard& board_;
    BoardExtras& extras_;
    const MotorSettings settings_;
    const PowerRamp ramp_;
    DriverStatus status_;

    double target1_ = 0.0, target2_ = 0.0;   // what the engine power asks, limited
    int64_t last_command_us_ = -1;           // -1: none yet
    int64_t last_sent_us_ = -1;
    int64_t last_ramp_us_ = -1;
    int64_t next_check_us_ = 0;
    RetryBackoff retry_;
};

}  // namespace diddy::hw
