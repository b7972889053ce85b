#pragma once
// The component both motor boards' drivers are: DIDDY_ENGINE_POWER in, the board's motors out,
// through hardware/motor_control/motor_driver.hpp, with DIDDY_HW_STATUS and the component's
// problem saying what the board is doing. A board's component only makes its board and its
// extras (thunderborg_component.cpp, picoborg_rev_component.cpp).
//
// Motors go off on stop, on reload and on the host's shutdown (the host stops every component,
// also one that failed), and a board it cannot find makes the component FAILED with the
// address, the bus and the fix.

#include "hw_status_publisher.hpp"
#include "motor_control/motor_driver.hpp"

#include "i2c/counting_bus.hpp"

#include <diddy/component.hpp>

#include <memory>
#include <optional>

namespace diddy::hw {

class MotorDriverComponent : public Component {
public:
    Result on_start() override;
    Result on_stop() override;

protected:
    MotorDriverComponent(Context& context, const BoardCommands& commands);

    struct Board {
        std::unique_ptr<MotorBoard> board;
        std::unique_ptr<BoardExtras> extras;
    };
    virtual Board make_board(I2cBus& bus, uint8_t address) = 0;
    // After each tick: what a board has beyond the status (the ThunderBorg's DIDDY_BATTERY).
    virtual void after_tick(const DriverStatus& /*status*/, int64_t /*now_us*/) {}
    const MotorSettings& settings() const { return settings_; }

private:
    void tick();
    void publish_status(int64_t now_us);
    std::string start_failure(const IoError& error) const;

    const BoardCommands& commands_;
    const std::string bus_name_;
    const uint8_t address_;
    const MotorSettings settings_;

    std::shared_ptr<CountingBus> bus_;
    Board board_;
    std::optional<MotorDriver> driver_;
    std::optional<HwStatusPublisher> status_;
    std::string problem_;
};

}  // namespace diddy::hw
