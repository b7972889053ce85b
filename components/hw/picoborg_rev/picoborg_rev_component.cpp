// picoborg_rev: drives an original DiddyBorg's motors through PiBorg's PicoBorg Reverse. It
// resets the board's EPO when it sets the board up and reports a tripped EPO in its status.
// Config: [picoborg_rev] in docs/configuration.md (the motor driver's keys, and epo_ignore).

#include "motor_driver_component.hpp"

#include "boards/picoborg_rev.hpp"
#include "motor_control/picoborg_rev_extras.hpp"

#include <diddy/register_component.hpp>

namespace {

class PicoBorgRevDriver final : public diddy::hw::MotorDriverComponent {
public:
    explicit PicoBorgRevDriver(diddy::Context& context)
        : MotorDriverComponent(context, diddy::hw::picoborg_rev_commands),
          epo_ignore_(config().get<bool>("epo_ignore", false)) {}

private:
    Board make_board(diddy::hw::I2cBus& bus, uint8_t address) override {
        auto board = std::make_unique<diddy::hw::PicoBorgRev>(bus, address);
        auto extras = std::make_unique<diddy::hw::PicoBorgRevExtras>(*board, epo_ignore_);
        return {std::move(board), std::move(extras)};
    }

    const bool epo_ignore_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(PicoBorgRevDriver, "picoborg_rev", "1.0.0")
