// accelerometer: turns raw accelerations (DIDDY_RAW_ACCEL) into the thesis's measurement
// on DIDDY_MEASUREMENT: loads "x", "y", "z" (m/s^2, body frame: x forward, y left, z up)
// and "breaking" (1 while the robot decelerates, else 0). It knows nothing of where the
// readings come from: the simulator, or the XLoBorg driver (MMA8452Q) on the robot.
//
// Config: [accelerometer] in docs/configuration.md (or the section of its instance name).
// The conversion lives in accelerometer_logic (acceleration.hpp); this file is the bus.

#include <diddy/sensor_component.hpp>

#include <diddy/channels.hpp>
#include <diddy/load_names.hpp>
#include <diddy/raw_accelerometer_t.hpp>
#include <diddy/register_component.hpp>

#include "acceleration.hpp"

namespace {

class Accelerometer final : public diddy::SensorComponent {
public:
    explicit Accelerometer(diddy::Context& context)
        : SensorComponent(context),
          input_channel_(
              config().get<std::string>("input_channel", context.channel(diddy::channel::raw_accelerometer))),
          settings_(settings_from_config()) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::raw_accelerometer_t>(input_channel_, [this](const diddy::raw_accelerometer_t& raw) {
            if (!from_input_sensor(raw.sensor)) return;  // another instance's sensor
            if (!plausible(input_channel_, raw.utime)) return;
            const auto acceleration = diddy::accelerometer::acceleration_of(raw.accel_mps2, settings_);
            if (!acceleration) {
                reject(raw.sensor + " gave a non-finite acceleration");
                return;
            }
            publish_measurement(raw.utime, {{diddy::load::x, acceleration->x},
                                            {diddy::load::y, acceleration->y},
                                            {diddy::load::z, acceleration->z},
                                            {diddy::load::breaking, acceleration->breaking}});
        });
        return diddy::Result::success();
    }

private:
    diddy::accelerometer::AccelerometerSettings settings_from_config() {
        const diddy::accelerometer::AccelerometerSettings defaults;
        diddy::accelerometer::AccelerometerSettings settings;
        settings.offset_mps2 = config().get_array<3>("offset_mps2", defaults.offset_mps2);
        settings.breaking_below_mps2 =
            config().get<double>("breaking_below_mps2", defaults.breaking_below_mps2, diddy::at_most(0.0));
        return settings;
    }

    const std::string input_channel_;
    const diddy::accelerometer::AccelerometerSettings settings_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Accelerometer, "accelerometer", "1.0.0")
