// ultraborg: PiBorg's UltraBorg on the robot's I2C bus. It reads the fitted HC-SR04 modules in
// turn, each once per cycle, raw or as the board filters them, and publishes each echo time as
// one raw_range_t on DIDDY_RAW_RANGE (what the simulator publishes in simulation, so the range
// component and everything after it run unchanged), and its DIDDY_HW_STATUS.
// Config: [ultraborg] in docs/configuration.md.
//
// A board that does not answer, or answers another ID, makes it FAILED with the address, the
// bus and the fix. An I/O error while running is reported in its problem and its
// DIDDY_HW_STATUS, and the ID is checked again with a doubling backoff.

#include "hw_status_publisher.hpp"
#include "ultraborg_poller.hpp"
#include "ultraborg_settings_from_config.hpp"

#include "i2c/counting_bus.hpp"
#include "i2c/open_bus.hpp"

#include <diddy/channels.hpp>
#include <diddy/raw_range_t.hpp>
#include <diddy/register_component.hpp>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <cerrno>
#include <optional>
#include <stdexcept>

namespace {

using namespace diddy::hw;

class UltraborgDriver final : public diddy::Component {
public:
    explicit UltraborgDriver(diddy::Context& context)
        : Component(context), name_(context.name()), settings_(ultraborg_settings_from_config(config())) {}

    diddy::Result on_start() override {
        try {
            bus_ = std::make_shared<CountingBus>(open_bus(settings_.bus));
        } catch (const std::runtime_error& error) {
            return diddy::Result::failure(error.what());
        }
        board_.emplace(*bus_, settings_.address);
        poller_.emplace(*board_, settings_.poll);
        status_.emplace(context(), identity());
        const int64_t now = context().clock().now_utime();
        if (IoResult failed = poller_->start(now)) {
            publish_status(now);
            return diddy::Result::failure(start_failure(*failed));
        }
        context().every(std::chrono::microseconds(poller_->tick_us()), [this] { tick(); });
        publish_status(now);
        return diddy::Result::success(fmt::format("{} (ID {}): modules {} read {} every {} ms", board_->label(),
                                                  hex_byte(poller_->status().board_id),
                                                  fmt::join(settings_.poll.modules, ", "),
                                                  settings_.poll.filtered ? "filtered" : "raw",
                                                  settings_.poll.cycle_us / 1000));
    }

    diddy::Result on_stop() override {
        poller_.reset();
        board_.reset();
        return diddy::Result::success();
    }

private:
    diddy::hw_status_t identity() const {
        return hw_status(name_, "UltraBorg", settings_.bus, hex_byte(settings_.address));
    }

    std::string start_failure(const IoError& error) const {
        if (error.error == ENXIO || error.error == EREMOTEIO) {
            return "no UltraBorg answers at " + hex_byte(settings_.address) + " on " + settings_.bus + " (" +
                   errno_text(error.error) + "): check its cable to the Pi's I2C pins (or the board before it in "
                   "the chain) and its power, run `i2cdetect -y 1` to list the addresses that answer, and set "
                   "address = 0x.. in [" + config().section() + "] if the board's address was changed";
        }
        return error.text();
    }

    void tick() {
        const int64_t now = context().clock().now_utime();
        const UltraborgStatus& status = poller_->status();
        const int64_t io_errors = status.io_errors;
        const int64_t recoveries = status.recoveries;
        if (std::optional<UltraborgReading> reading = poller_->tick(now)) {
            diddy::raw_range_t raw;
            raw.utime = reading->utime;
            raw.board = settings_.poll.board;
            raw.module = static_cast<int8_t>(reading->module);
            raw.echo_us = reading->echo_us;
            raw.filtered = reading->filtered;
            context().publish(context().channel(diddy::channel::raw_range), raw);
        }
        if (status.io_errors > io_errors) log().warn("{}", status.last_error);
        if (status.recoveries > recoveries) log().info("{} answers again", board_->label());
        publish_status(now);
    }

    void publish_status(int64_t now) {
        const UltraborgStatus& poller = poller_->status();
        diddy::hw_status_t status = identity();
        set_io_fields(status, poller, *bus_);
        status.samples = poller.readings;
        status_->update(std::move(status), now);
        const std::string problem = poller_->problem();
        if (problem != problem_) {
            problem_ = problem;
            context().report_problem(problem);
        }
    }

    const std::string name_;
    const UltraborgComponentSettings settings_;
    std::shared_ptr<CountingBus> bus_;
    std::optional<Ultraborg> board_;
    std::optional<UltraborgPoller> poller_;
    std::optional<HwStatusPublisher> status_;
    std::string problem_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(UltraborgDriver, "ultraborg", "1.0.0")
