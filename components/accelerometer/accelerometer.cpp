// accelerometer: turns raw accelerations (DIDDY_RAW_ACCEL) into the thesis's measurement
// on DIDDY_MEASUREMENT: loads "x", "y", "z" (m/s^2, body frame: x forward, y left, z up)
// and "breaking" (1 while the robot decelerates, else 0). It knows nothing of where the
// readings come from: the simulator, or the XLoBorg driver (MMA8452Q) on the robot.
//
// Config: [accelerometer] in docs/configuration.md (or the section of its instance name).

#include <diddy/sensor_component.hpp>

#include <diddy/channels.hpp>
#include <diddy/load_names.hpp>
#include <diddy/raw_accelerometer_t.hpp>
#include <diddy/register_component.hpp>

#include <cmath>

namespace {

class Accelerometer final : public diddy::SensorComponent {
public:
    explicit Accelerometer(diddy::Context& context)
        : SensorComponent(context),
          input_channel_(config().get<std::string>("input_channel", diddy::channel::raw_accelerometer)),
          offset_mps2_(config().get_array<3>("offset_mps2", {0.0, 0.0, 0.0})),
          breaking_below_mps2_(config().get<double>("breaking_below_mps2", -0.005, diddy::at_most(0.0))) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::raw_accelerometer_t>(input_channel_, [this](const diddy::raw_accelerometer_t& raw) {
            if (!from_input_sensor(raw.sensor)) return;  // another instance's sensor
            if (!plausible(input_channel_, raw.utime)) return;
            const double x = raw.accel_mps2[0] - offset_mps2_[0];
            const double y = raw.accel_mps2[1] - offset_mps2_[1];
            const double z = raw.accel_mps2[2] - offset_mps2_[2];
            if (!std::isfinite(x) || !std::isfinite(y) || !std::isfinite(z)) {
                reject(raw.sensor + " gave a non-finite acceleration");
                return;
            }
            const double breaking = x < breaking_below_mps2_ ? 1.0 : 0.0;
            publish_measurement(raw.utime, {{diddy::load::x, x},
                                            {diddy::load::y, y},
                                            {diddy::load::z, z},
                                            {diddy::load::breaking, breaking}});
        });
        return diddy::Result::success();
    }

private:
    const std::string input_channel_;
    const std::array<double, 3> offset_mps2_;
    const double breaking_below_mps2_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Accelerometer, "accelerometer", "1.0.0")
