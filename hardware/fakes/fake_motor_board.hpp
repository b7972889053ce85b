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

#include <diddy/motor_deadman.hpp>

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>

namespace diddy::hw::fakes {

// The boards' comms failsafe: while it is on, the board turns its motors off when no motor
// command (set a motor, set all, all off) came for timeout_us. The time counts from the last
// motor command or from switching the failsafe on, whichever came later, and each timeout
// counts as one trip, whether the motors were running or not.
class CommsFailsafe {
public:
    static constexpr int64_t timeout_us = motor_deadman_ms * 1000;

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

// PiBorg's protocol and what both boards have, once: the transactions, the two signed
// outputs, the failsafe, the brownout and the GET_ID answer. A board adds its command numbers
// (execute, reply_to) and what it has beyond the motors.
class FakeMotorBoard : public FakeI2cDevice {
public:
    static constexpr int64_t failsafe_timeout_us = CommsFailsafe::timeout_us;
    static constexpr uint8_t board_id = 0x15;  // GET_ID's byte 1, on both boards

    int on_write(std::span<const uint8_t> bytes, int64_t now_us) final;
    int on_read(std::span<uint8_t> into, int64_t now_us) final;
    // The read of a combined write-read answers zeros, as the boards did for PiBorg's old
    // smbus reads on kernels after 4.4.
    int on_write_read(std::span<const uint8_t> bytes, std::span<uint8_t> into, int64_t now_us) final;
    void advance(int64_t now_us) override;

    // Motor 1 and motor 2 as the board drives them: -1 (full reverse) .. 1 (full forward),
    // pwm / 255. 0 when off (all off, failsafe, EPO, brownout). Another number throws
    // std::out_of_range.
    double motor(int number) const;
    bool failsafe_enabled() const { return failsafe_.enabled(); }
    // A 5 V dip: motors off, every setting back to its power-on value (failsafe off), and no
    // transaction acknowledged (EREMOTEIO) until `until_us` of the bus's time.
    void brownout(int64_t until_us);
    // How many times the failsafe has timed out (and turned the motors off).
    int failsafe_trips() const { return failsafe_.trips(); }

protected:
    FakeMotorBoard(const char* board, std::size_t reply_length) : board_(board), reply_length_(reply_length) {}

    // A write of a command with its values (at least one).
    virtual void execute(uint8_t command, std::span<const uint8_t> values, int64_t now_us) = 0;
    // Bytes 1.. of the reply to `command` (byte 0, the echo, and zeros are already there).
    virtual void reply_to(uint8_t command, std::span<uint8_t> reply) const = 0;
    // The board's own settings back to their power-on values (the outputs, the failsafe and
    // the last command are reset already).
    virtual void reset_settings() = 0;
    // While true, a motor command is heard (it feeds the failsafe) but drives nothing: the EPO.
    virtual bool motors_held_off() const { return false; }

    // motor 1 or 2 at -255..255.
    void set_motor(int number, int signed_pwm, int64_t now_us);
    // SET_ALL_FWD, SET_ALL_REV or ALL_OFF: both motors at once.
    void set_both(int signed_pwm, int64_t now_us);
    // GET_A / GET_B's reply: byte 1 the direction (1 forward, 2 reverse), byte 2 the pwm.
    void motor_reply(int number, std::span<uint8_t> reply) const;
    void check_motor_number(int number) const;
    void stop_motors() { pwm_ = {}; }
    void enable_failsafe(bool on, int64_t now_us) { failsafe_.set_enabled(on, now_us); }

private:
    bool in_brownout(int64_t now_us) const { return now_us < brownout_until_us_; }
    void reset();

    const char* board_;
    const std::size_t reply_length_;
    std::array<int, 3> pwm_{};  // [1], [2]: signed, -255..255
    CommsFailsafe failsafe_;
    int64_t brownout_until_us_ = 0;
    int last_command_ = -1;  // the command a following read answers
};

}  // namespace diddy::hw::fakes
