#pragma once
// What one kind of board has beyond two motors and a failsafe: set up with the board, and
// checked every check period (the ThunderBorg's battery and drive faults, the PicoBorg
// Reverse's EPO). Each reports what it found into the driver's status.

#include "boards/motor_board.hpp"
#include "motor_control/driver_status.hpp"

namespace diddy::hw {

class BoardExtras {
public:
    virtual ~BoardExtras() = default;
    virtual IoResult setup(DriverStatus& /*status*/) { return std::nullopt; }
    virtual IoResult check(DriverStatus& /*status*/) { return std::nullopt; }
};

}  // namespace diddy::hw
