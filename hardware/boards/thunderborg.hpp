#pragma once
// PiBorg's ThunderBorg (the DiddyBorg v2's board): motor 1 on its A commands, motor 2 on B,
// 6-byte replies, and a battery monitor.

#include "boards/motor_board.hpp"

namespace diddy::hw {

inline constexpr BoardCommands thunderborg_commands{
    .board = "ThunderBorg",
    .default_address = 0x15,
    .reply_length = 6,
    .set_forward = {0, 8, 11},
    .set_reverse = {0, 9, 12},
    .get_motor = {0, 10, 13},
    .all_off = 14,
    .set_failsafe = 19,
    .get_failsafe = 20,
};

class ThunderBorg final : public MotorBoard {
public:
    ThunderBorg(I2cBus& bus, uint8_t address) : MotorBoard(bus, address, thunderborg_commands) {}

    // GET_BATT_VOLT: a 10-bit reading of 36.3 V full scale.
    IoResult read_battery_volts(double& volts);
    // GET_DRIVE_A_FAULT / GET_DRIVE_B_FAULT for motor 1 / 2.
    IoResult read_drive_fault(int motor, bool& fault);
};

// volts = ((b1 << 8) + b2) / 1023 * 36.3
double thunderborg_battery_volts(uint8_t high, uint8_t low);

}  // namespace diddy::hw
