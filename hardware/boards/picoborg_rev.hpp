#pragma once
// PiBorg's PicoBorg Reverse (the original DiddyBorg's board): motor 1 on its B commands and
// motor 2 on A (swapped against the ThunderBorg), 4-byte replies, and an EPO (emergency power
// off) loop that latches the motors off until it is reset.

#include "boards/motor_board.hpp"

namespace diddy::hw {

inline constexpr BoardCommands picoborg_rev_commands{
    .board = "PicoBorg Reverse",
    .default_address = 0x44,
    .reply_length = 4,
    .set_forward = {0, 6, 3},
    .set_reverse = {0, 7, 4},
    .get_motor = {0, 8, 5},
    .all_off = 9,
    .set_failsafe = 17,
    .get_failsafe = 18,
};

class PicoBorgRev final : public MotorBoard {
public:
    PicoBorgRev(I2cBus& bus, uint8_t address) : MotorBoard(bus, address, picoborg_rev_commands) {}

    IoResult reset_epo();
    IoResult read_epo(bool& tripped);
    // Needed when no EPO jumper or switch is fitted: the open loop would trip it at once.
    IoResult set_epo_ignore(bool ignore);
    IoResult read_drive_fault(bool& fault);
};

}  // namespace diddy::hw
