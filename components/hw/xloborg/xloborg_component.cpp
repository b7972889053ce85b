// xloborg: PiBorg's XLoBorg on the robot's I2C bus. It reads the MMA8452Q accelerometer at full
// 12-bit resolution and the MAG3110 compass, and publishes what each has new as
// DIDDY_RAW_ACCEL and DIDDY_RAW_MAG (with the die temperature) in the body frame: what the
// simulator publishes in simulation, so the accelerometer and magnetometer components and
// everything after them run unchanged (the thesis's Figure 8.2).
// Config: [xloborg] in docs/configuration.md.
//
// A chip that does not answer, or answers with another WHO_AM_I, makes it FAILED with the
// address, the bus and the fix. An I/O error while running is reported in its problem and its
// DIDDY_HW_STATUS, and the chips are set up again with a doubling backoff.

#include "hw_status_publisher.hpp"
#include "xloborg_settings_from_config.hpp"

#include "i2c/counting_bus.hpp"
#include "i2c/open_bus.hpp"
#include "i2c/retry_backoff.hpp"

#include <diddy/channels.hpp>
#include <diddy/raw_accelerometer_t.hpp>
#include <diddy/raw_magnetometer_t.hpp>
#include <diddy/register_component.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <optional>
#include <stdexcept>

namespace {

using namespace diddy::hw;

class XloborgDriver final : public diddy::Component {
public:
    explicit XloborgDriver(diddy::Context& context)
        : Component(context),
          name_(context.name()),
          settings_(xloborg_settings_from_config(config())),
          retry_(settings_.retry_first_us, settings_.retry_max_us) {}

    diddy::Result on_start() override {
        try {
            bus_ = std::make_shared<CountingBus>(open_bus(settings_.bus));
        } catch (const std::runtime_error& error) {
            return diddy::Result::failure(error.what());
        }
        board_.emplace(*bus_, settings_.chips);
        status_.emplace(context(), identity());
        if (IoResult failed = board_->setup()) {
            last_error_ = failed->text();
            publish_status();
            return diddy::Result::failure(start_failure(*failed));
        }
        connected_ = true;
        context().every(std::chrono::microseconds(std::llround(1e6 / settings_.rate_hz)), [this] { tick(); });
        publish_status();
        return diddy::Result::success(fmt::format("XLoBorg on {}: MMA8452Q at {} ({} g, {:g} Hz), MAG3110 at {} ({:g} Hz), "
                                                  "read at {:g} Hz",
                                                  settings_.bus, hex_byte(settings_.chips.accel_address),
                                                  settings_.chips.accel.range_g, settings_.chips.accel.data_rate_hz,
                                                  hex_byte(settings_.chips.mag_address),
                                                  settings_.chips.mag.data_rate_hz, settings_.rate_hz));
    }

    diddy::Result on_stop() override {
        if (board_ && connected_) (void)board_->standby();
        board_.reset();
        return diddy::Result::success();
    }

private:
    diddy::hw_status_t identity() const {
        return hw_status(name_, "XLoBorg", settings_.bus,
                         hex_byte(settings_.chips.accel_address) + ", " + hex_byte(settings_.chips.mag_address));
    }

    std::string start_failure(const IoError& error) const {
        if (error.error == ENXIO || error.error == EREMOTEIO) {
            return error.text() + ": the XLoBorg does not answer; check that it sits on the Pi's GPIO header (or " +
                   "its cable), run `i2cdetect -y 1` (0x1C and 0x0E should answer), and set accel_address / " +
                   "mag_address if they differ";
        }
        return error.text();
    }

    void tick() {
        const int64_t now = context().clock().now_utime();
        if (!connected_) {
            if (retry_.due(now)) retry(now);
            publish_status();
            return;
        }
        XloborgSample sample;
        if (IoResult failed = board_->read(sample)) {
            lost(*failed, now);
            publish_status();
            return;
        }
        if (sample.accel_mps2) {
            diddy::raw_accelerometer_t raw;
            raw.utime = now;
            raw.sensor = settings_.accel_sensor;
            std::copy(sample.accel_mps2->begin(), sample.accel_mps2->end(), raw.accel_mps2);
            context().publish(context().channel(diddy::channel::raw_accelerometer), raw);
            ++samples_;
        }
        if (sample.field_ut) {
            diddy::raw_magnetometer_t raw;
            raw.utime = now;
            raw.sensor = settings_.mag_sensor;
            std::copy(sample.field_ut->begin(), sample.field_ut->end(), raw.field_ut);
            raw.temperature_c = sample.temperature_c;
            context().publish(context().channel(diddy::channel::raw_magnetometer), raw);
            ++samples_;
        }
        temperature_c_ = sample.temperature_c;
        publish_status();
    }

    void lost(const IoError& error, int64_t now) {
        connected_ = false;
        ++io_errors_;
        last_error_ = error.text();
        last_error_utime_ = now;
        retry_.failed(now);
        log().warn("{}; setting the chips up again in {} ms", last_error_, retry_.delay_us() / 1000);
        context().report_problem(fmt::format("{}; no samples, setting the chips up again every {:.1f} s", last_error_,
                                             retry_.delay_us() / 1e6));
    }

    void retry(int64_t now) {
        if (IoResult failed = board_->setup()) {
            lost(*failed, now);
            return;
        }
        connected_ = true;
        retry_.succeeded();
        ++recoveries_;
        log().info("the XLoBorg answers again: set up anew");
        context().report_problem("");
    }

    void publish_status() {
        diddy::hw_status_t status = identity();
        status.connected = connected_;
        status.last_error = last_error_;
        status.last_error_utime = last_error_utime_;
        status.io_errors = io_errors_;
        status.recoveries = recoveries_;
        status.i2c_transactions = static_cast<int64_t>(bus_->transactions());
        status.i2c_bytes = static_cast<int64_t>(bus_->bytes());
        status.samples = samples_;
        status.temperature_c = temperature_c_;
        status_->update(std::move(status), context().clock().now_utime());
    }

    const std::string name_;
    const XloborgComponentSettings settings_;
    std::shared_ptr<CountingBus> bus_;
    std::optional<Xloborg> board_;
    std::optional<HwStatusPublisher> status_;
    bool connected_ = false;
    std::string last_error_;
    int64_t last_error_utime_ = 0;
    int64_t io_errors_ = 0;
    int64_t recoveries_ = 0;
    int64_t samples_ = 0;
    double temperature_c_ = 0.0;
    RetryBackoff retry_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(XloborgDriver, "xloborg", "1.0.0")
