// accelerometer: turns raw accelerations (DIDDY_RAW_ACCEL) into the thesis's measurement
// on DIDDY_MEASUREMENT: loads "x", "y", "z" (m/s^2, body frame: x forward, y left, z up)
// and "breaking" (1 while the robot decelerates, else 0). It knows nothing of where the
// readings come from: the simulator, or the XLoBorg driver (MMA8452Q) on the robot.
//
// Config ([accelerometer], or the section of its instance name):
//   input_channel = "DIDDY_RAW_ACCEL"
//   sensor = "<instance name>"
//   offset_mps2 = [0.0, 0.0, 0.0]     calibration, subtracted from the reading
//   breaking_below_mps2 = -0.005      "breaking" is 1 when x is below this

#include "common/measurement_sequence.hpp"

#include <diddy/channels.hpp>
#include <diddy/raw_accelerometer_t.hpp>
#include <diddy/register_component.hpp>

#include <cmath>

namespace {

class Accelerometer final : public diddy::Component {
public:
    explicit Accelerometer(diddy::Context& context)
        : Component(context),
          input_channel_(config().get<std::string>("input_channel", diddy::channel::raw_accelerometer)),
          offset_mps2_(config().get_array<3>("offset_mps2", {0.0, 0.0, 0.0})),
          breaking_below_mps2_(config().get<double>("breaking_below_mps2", -0.005)),
          measurements_(config().get<std::string>("sensor", context.name())) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::raw_accelerometer_t>(input_channel_, [this](const diddy::raw_accelerometer_t& raw) {
            const double x = raw.accel_mps2[0] - offset_mps2_[0];
            const double y = raw.accel_mps2[1] - offset_mps2_[1];
            const double z = raw.accel_mps2[2] - offset_mps2_[2];
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
                if (++rejected_ == 1 || rejected_ % 1000 == 0) {
                    log().warn("rejected a non-finite reading from {}; {} so far", raw.sensor, rejected_);
                }
                return;
            }
            const double breaking = x < breaking_below_mps2_ ? 1.0 : 0.0;
            context().publish(diddy::channel::measurement,
                              measurements_.next(raw.utime, {{"x", x}, {"y", y}, {"z", z}, {"breaking", breaking}}));
        });
        return diddy::Result::success();
    }

    std::optional<std::string> save_state() override { return std::to_string(measurements_.last_seq()); }
    diddy::Result restore_state(const std::string& saved) override {
        measurements_.resume_after(std::stoll(saved));
        return diddy::Result::success();
    }

private:
    const std::string input_channel_;
    const std::array<double, 3> offset_mps2_;
    const double breaking_below_mps2_;
    diddy::components::MeasurementSequence measurements_;
    uint64_t rejected_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Accelerometer, "accelerometer", "1.0.0")
