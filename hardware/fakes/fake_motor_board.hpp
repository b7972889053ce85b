#pragma once
// What the two fake motor boards (ThunderBorg, PicoBorg Reverse) share, as the boards do:
// two motor outputs, a comms failsafe that turns both off when no motor command came for
// 250 ms, the GET_ID answer 0x15, and a brownout that resets the board.
//
// Both speak PiBorg's command protocol: a write [command, value...] is one command; a write of
// the command byte alone only chooses what the next read answers; a read answers the last
// command written, byte 0 echoing it, padded with zeros to the length asked for.
//
// The fake world reads the outputs to move the robot; tests read them to check a driver.

#include "fakes/fake_i2c_device.hpp"

#include <cstdint>

namespace diddy::hw::fakes {

// The boards' comms failsafe: while it is on, the board turns its motors off when no motor
// command (set a motor, set all, all off) came for timeout_us. The time counts from the last
// motor command or from switching the failsafe on, whichever came later, and each timeout
// counts as one trip, whether the motors were running or not.
class CommsFailsafe {
public:
    static constexpr int64_t timeout_us = 250'000;

    void set_enabled(bool on, int64_t now_us) {
        if (on && !enabled_) {
            last_command_us_ = now_us;
            expired_ = false;
        }
        enabled_ = on;
    }
    bool enabled() const { return enabled_; }
    void motor_commanded(int64_t now_us) {
        last_command_us_ = now_us;
        expired_ = false;
    }
    // True once per timeout, when it has passed by now_us: the motors must go off.
    bool expires(int64_t now_us) {
        if (!enabled_ || expired_ || now_us - last_command_us_ < timeout_us) return false;
        expired_ = true;
        ++trips_;
        return true;
    }
    int trips() const { return trips_; }
    // Off, as at power-on. The trips stay counted: they are the test's record, not the board's.
    void power_on() {
        enabled_ = false;
        expired_ = false;
    }

private:
    bool enabled_ = false;
    bool expired_ = false;
    int64_t last_command_us_ = 0;
    int trips_ = 0;
};

class FakeMotorBoard : public FakeI2cDevice {
public:
    static constexpr int64_t failsafe_timeout_us = CommsFailsafe::timeout_us;
    static constexpr uint8_t board_id = 0x15;  // GET_ID's byte 1, on both boards

    // Motor 1 and motor 2 as the board drives them: -1 (full reverse) .. 1 (full forward),
    // pwm / 255. 0 when off (all off, failsafe, EPO, brownout). Another number throws
    // std::out_of_range.
    virtual double motor(int number) const = 0;
    virtual bool failsafe_enabled() const = 0;
    // A 5 V dip: motors off, every setting back to its power-on value (failsafe off), and no
    // transaction acknowledged (EREMOTEIO) until `until_us` of the bus's time.
    virtual void brownout(int64_t until_us) = 0;
    // How many times the failsafe has timed out (and turned the motors off).
    virtual int failsafe_trips() const = 0;
};

}  // namespace diddy::hw::fakes
