// magnetometer: turns raw field readings (DIDDY_RAW_MAG) into the thesis's bearing
// measurement on DIDDY_MEASUREMENT. It knows nothing of where the readings come from:
// the simulator in simulation, the XLoBorg driver (MAG3110) on the robot.
//
// Config ([magnetometer], or the section of its instance name):
//   input_channel = "DIDDY_RAW_MAG"
//   input_sensor = ""                the raw samples it takes, by their `sensor` (the simulator's
//                                    magnetometers = [...] names, "xloborg_mag3110"); "" takes all.
//                                    Others are another instance's: ignored, not counted as rejected
//   sensor = "<instance name>"       the name measurements carry (the whiteboard's sensor.name)
//   offset_ut = [0.0, 0.0, 0.0]      hard-iron calibration, subtracted from the field (body frame)
//   declination_deg = 0.0            added to the magnetic bearing, -180..180
//   max_ahead_ms = 1000              a raw sample stamped further ahead of the clock is refused
//   max_behind_ms = 10000            and one stamped further behind
//
// Bearing: compass convention (0 north, 90 east, clockwise) from the horizontal field in the
// body frame (x forward, y left): atan2(y, x). No tilt compensation: the robot drives on the flat.

#include <diddy/sensor_component.hpp>

#include <diddy/bearing.hpp>
#include <diddy/channels.hpp>
#include <diddy/load_names.hpp>
#include <diddy/raw_magnetometer_t.hpp>
#include <diddy/register_component.hpp>

#include <fmt/format.h>

#include <cmath>
#include <numbers>

namespace {

class Magnetometer final : public diddy::SensorComponent {
public:
    explicit Magnetometer(diddy::Context& context)
        : SensorComponent(context),
          input_channel_(config().get<std::string>("input_channel", diddy::channel::raw_magnetometer)),
          offset_ut_(config().get_array<3>("offset_ut", {0.0, 0.0, 0.0})),
          declination_deg_(config().get<double>("declination_deg", 0.0, diddy::between(-180.0, 180.0))) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::raw_magnetometer_t>(input_channel_, [this](const diddy::raw_magnetometer_t& raw) {
            if (!from_input_sensor(raw.sensor)) return;  // another instance's sensor
            if (!plausible(input_channel_, raw.utime)) return;
            const double x = raw.field_ut[0] - offset_ut_[0];
            const double y = raw.field_ut[1] - offset_ut_[1];
            if (!std::isfinite(x) || !std::isfinite(y) || (x == 0.0 && y == 0.0)) {
                reject(fmt::format("{} gave no usable horizontal field ({}, {}) uT", raw.sensor, x, y));
                return;
            }
            const double bearing = diddy::wrap_bearing_deg(std::atan2(y, x) * 180.0 / std::numbers::pi + declination_deg_);
            publish_measurement(raw.utime, {{diddy::load::bearing, bearing}});
        });
        return diddy::Result::success();
    }

private:
    const std::string input_channel_;
    const std::array<double, 3> offset_ut_;
    const double declination_deg_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Magnetometer, "magnetometer", "1.0.0")
