// thunderborg: drives a DiddyBorg v2's motors through PiBorg's ThunderBorg and publishes its
// battery voltage on DIDDY_BATTERY.
// Config: [thunderborg] in docs/configuration.md (the motor driver's keys, and battery_source).

#include "motor_driver_component.hpp"

#include "boards/thunderborg.hpp"
#include "motor_control/thunderborg_extras.hpp"

#include <diddy/battery_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/register_component.hpp>

namespace {

class ThunderBorgDriver final : public diddy::hw::MotorDriverComponent {
public:
    explicit ThunderBorgDriver(diddy::Context& context)
        : MotorDriverComponent(context, diddy::hw::thunderborg_commands),
          battery_source_(config().get<std::string>("battery_source", "thunderborg")) {}

private:
    Board make_board(diddy::hw::I2cBus& bus, uint8_t address) override {
        auto board = std::make_unique<diddy::hw::ThunderBorg>(bus, address);
        auto extras = std::make_unique<diddy::hw::ThunderBorgExtras>(*board);
        return {std::move(board), std::move(extras)};
    }

    void after_tick(const diddy::hw::DriverStatus& status, int64_t now_us) override {
        // As often as the extras read it: every check period.
        if (!status.battery_volts || (last_published_us_ >= 0 && now_us - last_published_us_ < settings().check_period_us &&
                                      now_us >= last_published_us_)) {
            return;
        }
        last_published_us_ = now_us;
        diddy::battery_t battery;
        battery.utime = now_us;
        battery.source = battery_source_;
        battery.volts = *status.battery_volts;
        context().publish(context().channel(diddy::channel::battery), battery);
    }

    const std::string battery_source_;
    int64_t last_published_us_ = -1;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(ThunderBorgDriver, "thunderborg", "1.0.0")
