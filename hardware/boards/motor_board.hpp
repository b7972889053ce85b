#pragma once
// A PiBorg motor board (ThunderBorg, PicoBorg Reverse) as PiBorg's current libraries talk to
// it: every write is one transaction [command, value...]; a read is a write of the command
// byte alone and then a separate read of the board's reply length, whose byte 0 must echo
// the command (tried up to 3 times, as PiBorg does since its 2017 fix for kernels after 4.4,
// on which the combined read answered zeros).
//
// The boards differ in their command numbers (BoardCommands), the reply length and what they
// have beyond the motors (the ThunderBorg's battery monitor, the PicoBorg Reverse's EPO).

#include "i2c/io_error.hpp"

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace diddy::hw {

struct BoardCommands {
    const char* board;            // "ThunderBorg"
    uint8_t default_address;
    std::size_t reply_length;     // 6 or 4
    uint8_t set_forward[3];       // [motor]: index 1 and 2
    uint8_t set_reverse[3];
    uint8_t get_motor[3];
    uint8_t all_off;
    uint8_t set_failsafe;
    uint8_t get_failsafe;
    uint8_t get_id = 0x99;
};

inline constexpr uint8_t piborg_board_id = 0x15;  // what GET_ID answers on both boards
inline constexpr int pwm_max = 255;

// pwm = int(255 * |power|), truncated and clamped to 255, as PiBorg's libraries compute it:
// 0.5 gives 127 (0x7F), -0.75 gives 191 (0xBF) in reverse.
int pwm_for(double power);

class MotorBoard {
public:
    MotorBoard(I2cBus& bus, uint8_t address, const BoardCommands& commands);
    virtual ~MotorBoard() = default;

    // GET_ID; EPROTO when the reply is not the PiBorg ID 0x15.
    IoResult check_id(uint8_t& id);
    // power -1..1 on motor 1 or 2: SET_FWD or SET_REV with pwm_for(power).
    IoResult set_motor(int motor, double power);
    IoResult all_off();
    IoResult set_failsafe(bool on);
    IoResult read_failsafe(bool& on);
    // What the board says it drives: -1..1.
    IoResult read_motor(int motor, double& power);

    const BoardCommands& commands() const { return commands_; }
    const std::string& label() const { return label_; }  // "ThunderBorg at 0x15 on /dev/i2c-1"
    uint8_t address() const { return address_; }
    I2cBus& bus() { return bus_; }

protected:
    IoResult send(std::span<const uint8_t> bytes, const char* step);
    // write [command], then read the reply; reply[0] is checked to echo the command.
    IoResult query(uint8_t command, std::vector<uint8_t>& reply, const char* step);

private:
    I2cBus& bus_;
    const uint8_t address_;
    const BoardCommands& commands_;
    const std::string label_;
};

}  // namespace diddy::hw
