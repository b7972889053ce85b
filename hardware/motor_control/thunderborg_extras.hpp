#pragma once
// The ThunderBorg's battery monitor and drive-fault flags, read every check period.

#include "boards/thunderborg.hpp"
#include "motor_control/board_extras.hpp"

namespace diddy::hw {

class ThunderBorgExtras final : public BoardExtras {
public:
    explicit ThunderBorgExtras(ThunderBorg& board) : board_(board) {}
    IoResult setup(DriverStatus& status) override { return check(status); }
    IoResult check(DriverStatus& status) override;

private:
    ThunderBorg& board_;
};

}  // namespace diddy::hw
