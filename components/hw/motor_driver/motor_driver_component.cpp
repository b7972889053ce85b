#include "motor_driver_component.hpp"

#include "bus_from_config.hpp"
#include "motor_settings_from_config.hpp"

#include "i2c/open_bus.hpp"

#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <stdexcept>
#include <tuple>

namespace diddy::hw {

MotorDriverComponent::MotorDriverComponent(Context& context, const BoardCommands& commands)
    : Component(context),
      commands_(commands),
      bus_name_(bus_from_config(config())),
      address_(address_from_config(config(), "address", commands.default_address)),
      settings_(motor_settings_from_config(config())) {}

std::string MotorDriverComponent::start_failure(const IoError& error) const {
    const std::string board = commands_.board;
    if (error.error == ENXIO || error.error == EREMOTEIO) {
        return "no " + board + " answers at " + hex_byte(address_) + " on " + bus_name_ + " (" + errno_text(error.error) +
               "): check its power and wiring, run `i2cdetect -y 1` to list the addresses that answer, and set "
               "address = 0x.. in [" + config().section() + "] if the board's address was changed" +
               (commands_.default_address == 0x15 ? "; a DiddyBorg with a PicoBorg Reverse loads picoborg_rev.so instead"
                                                  : "; a DiddyBorg v2 with a ThunderBorg loads thunderborg.so instead");
    }
    return error.text();
}

Result MotorDriverComponent::on_start() {
    try {
        bus_ = std::make_shared<CountingBus>(open_bus(bus_name_));
    } catch (const std::runtime_error& error) {
        return Result::failure(error.what());
    }
    board_ = make_board(*bus_, address_);
    driver_.emplace(*board_.board, *board_.extras, settings_);
    status_.emplace(context(), hw_status(context().name(), commands_.board, bus_name_, hex_byte(address_)));
    const int64_t now = context().clock().now_utime();
    if (IoResult failed = driver_->start(now)) {
        publish_status(now);
        return Result::failure(start_failure(*failed));
    }
    context().subscribe<engine_power_t>(context().channel(channel::engine_power), [this](const engine_power_t& power) {
        driver_->command(power.left, power.right, context().clock().now_utime());
    });
    context().every(std::chrono::microseconds(settings_.control_period_us), [this] { tick(); });
    publish_status(now);
    return Result::success(fmt::format("{} (ID {}), comms failsafe on, power limit {:.2f}, motor 1 {}, motor 2 {}, "
                                       "deadman {} ms",
                                       board_.board->label(), hex_byte(driver_->status().board_id),
                                       settings_.power_limit, to_string(settings_.motor1),
                                       to_string(settings_.motor2), settings_.deadman_us / 1000));
}

void MotorDriverComponent::tick() {
    const int64_t now = context().clock().now_utime();
    // The counters only: the tick runs every control period, the texts change rarely.
    const DriverStatus& after = driver_->status();
    const auto [io_errors, recoveries, board_resets, deadman_trips] =
        std::tuple{after.io_errors, after.recoveries, after.board_resets, after.deadman_trips};
    driver_->tick(now);
    if (after.io_errors > io_errors) log().warn("{}", after.last_error);
    if (after.recoveries > recoveries) log().info("{} answers again: set up anew", board_.board->label());
    if (after.board_resets > board_resets) log().warn("{}", after.last_error);
    if (after.deadman_trips > deadman_trips) {
        log().warn("deadman: no DIDDY_ENGINE_POWER for {} ms: motors off", settings_.deadman_us / 1000);
    }
    after_tick(after, now);
    publish_status(now);
}

void MotorDriverComponent::publish_status(int64_t now_us) {
    const DriverStatus& driver = driver_->status();
    hw_status_t status = hw_status(context().name(), commands_.board, bus_name_, hex_byte(address_));
    set_io_fields(status, driver, *bus_);
    status.board_resets = driver.board_resets;
    status.failsafe_on = driver.failsafe_on;
    status.motor1 = driver.motor1;
    status.motor2 = driver.motor2;
    status.deadman_tripped = driver.deadman_tripped;
    status.deadman_trips = driver.deadman_trips;
    status.battery_volts = driver.battery_volts.value_or(-1.0);
    status.faults = driver.faults;
    status_->update(std::move(status), now_us);
    const std::string problem = driver_->problem();
    if (problem != problem_) {
        problem_ = problem;
        context().report_problem(problem);
    }
}

Result MotorDriverComponent::on_stop() {
    if (!driver_) return Result::success();
    driver_->stop();
    publish_status(context().clock().now_utime());
    driver_.reset();
    board_ = {};
    return Result::success("motors off");
}

}  // namespace diddy::hw
