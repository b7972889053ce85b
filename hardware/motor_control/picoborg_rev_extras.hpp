#pragma once
// The PicoBorg Reverse's EPO: ignored or not by config, reset when the board is set up (the
// DiddyBorg's scripts do), and reported when it trips (the motors stay off until it is reset:
// restart or reload the driver, which sets the board up again).

#include "boards/picoborg_rev.hpp"
#include "motor_control/board_extras.hpp"

namespace diddy::hw {

class PicoBorgRevExtras final : public BoardExtras {
public:
    PicoBorgRevExtras(PicoBorgRev& board, bool epo_ignore) : board_(board), epo_ignore_(epo_ignore) {}
    IoResult setup(DriverStatus& status) override;
    IoResult check(DriverStatus& status) override;

private:
    PicoBorgRev& board_;
    const bool epo_ignore_;
};

}  // namespace diddy::hw
