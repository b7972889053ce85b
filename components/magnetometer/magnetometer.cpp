// magnetometer: turns raw field readings (DIDDY_RAW_MAG) into the thesis's bearing
// measurement on DIDDY_MEASUREMENT. It knows nothing of where the readings come from:
// the simulator in simulation, the XLoBorg driver (MAG3110) on the robot.
//
// Config: [magnetometer] in docs/configuration.md (or the section of its instance name), with
// the calibration file it reads (docs/calibration.md). A raw field far from horizontal_field_ut
// with no calibration is hard iron: said once (hard_iron_sign.hpp).
//
// Bearing: field_bearing.hpp (magnetometer_logic), the conversion the benchmarks' in-process
// loops share.

#include <diddy/sensor_component.hpp>

#include <diddy/channels.hpp>
#include <diddy/load_names.hpp>
#include <diddy/raw_magnetometer_t.hpp>
#include <diddy/register_component.hpp>

#include "calibration_file.hpp"
#include "field_bearing.hpp"
#include "hard_iron_sign.hpp"
#include "magnetometer_calibration.hpp"

#include <fmt/format.h>

#include <atomic>
#include <filesystem>

namespace {

using diddy::calibration::MagnetometerCalibration;

class Magnetometer final : public diddy::SensorComponent {
public:
    explicit Magnetometer(diddy::Context& context)
        : SensorComponent(context),
          input_channel_(config().get<std::string>("input_channel", context.channel(diddy::channel::raw_magnetometer))),
          calibration_(read_calibration()),
          declination_deg_(config().get<double>("declination_deg", 0.0, diddy::between(-180.0, 180.0))) {
        expected_field_.horizontal_field_ut =
            config().get<double>("horizontal_field_ut", expected_field_.horizontal_field_ut, diddy::above(0.0));
    }

    diddy::Result on_start() override {
        context().subscribe<diddy::raw_magnetometer_t>(input_channel_, [this](const diddy::raw_magnetometer_t& raw) {
            if (!from_input_sensor(raw.sensor)) return;  // another instance's sensor
            if (!plausible(input_channel_, raw.utime)) return;
            // Nothing configured: the first raw field that shows hard iron says so, once.
            if (!calibration_configured_ && uncalibrated_.empty()) {
                if (auto sign = diddy::magnetometer::hard_iron_sign(raw.field_ut[0], raw.field_ut[1], expected_field_)) {
                    uncalibrated_ = *sign;
                    log().warn("{}", uncalibrated_);
                }
            }
            // Shown from the first sample on: a problem reported before the host has it ACTIVE is lost.
            if (!uncalibrated_.empty() && !uncalibrated_shown_) {
                context().report_problem(uncalibrated_);
                uncalibrated_shown_ = true;
            }
            const auto bearing =
                diddy::magnetometer::field_bearing_deg(calibration_, raw.field_ut[0], raw.field_ut[1], declination_deg_);
            if (!bearing) {
                const auto [x, y] = diddy::calibration::calibrated_horizontal(calibration_, raw.field_ut[0], raw.field_ut[1]);
                reject(fmt::format("{} gave no usable horizontal field ({}, {}) uT", raw.sensor, x, y));
                return;
            }
            publish_measurement(raw.utime, {{diddy::load::bearing, *bearing}});
        });
        return diddy::Result::success();
    }

    diddy::Result on_stop() override {
        uncalibrated_shown_ = false;  // the host clears the problem at stop; the next start shows it again
        return diddy::Result::success();
    }

private:
    // offset_ut from the config, or offset and scale from the calibration file: never both,
    // since it could not be told which counts (and a stale offset_ut would silently win or lose).
    MagnetometerCalibration read_calibration() {
        const auto file = config().get<std::string>("calibration_file", "");
        MagnetometerCalibration calibration;
        if (file.empty()) {
            calibration_configured_ = config().contains("offset_ut");
            calibration.offset_ut = config().get_array<3>("offset_ut", {0.0, 0.0, 0.0});
            return calibration;
        }
        calibration_configured_ = true;  // a file that is missing says so itself (below)
        if (config().contains("offset_ut")) {
            throw diddy::ConfigError("config [" + context().name() + "]: set offset_ut or calibration_file, not both: "
                                     "the file's offsets take the place of offset_ut; remove offset_ut from the "
                                     "host's config file (diddy-ctl calibrate magnetometer writes the file)");
        }
        const std::filesystem::path path = std::filesystem::absolute(file);
        std::optional<MagnetometerCalibration> found;
        std::string missing;
        try {
            const auto root = diddy::calibration::read_calibration_file(path);
            if (root) found = diddy::calibration::magnetometer_calibration(*root, context().name(), path);
            missing = root ? "no [" + context().name() + "] table in the calibration file " + path.string()
                           : "no calibration file " + path.string();
        } catch (const diddy::calibration::CalibrationFileError& error) {
            throw diddy::ConfigError(error.what());
        }
        if (!found) {
            uncalibrated_ = "uncalibrated: " + missing + " (the bearing may be off by tens of degrees); "
                            "`diddy-ctl calibrate magnetometer` makes it";
            log().warn("{}", uncalibrated_);
            return calibration;
        }
        const std::string input_sensor = config().get<std::string>("input_sensor", "");
        if (!input_sensor.empty() && !found->sensor.empty() && found->sensor != input_sensor) {
            throw diddy::ConfigError("calibration file " + path.string() + ": [" + context().name() +
                                     "] was made with sensor '" + found->sensor + "', but input_sensor = '" +
                                     input_sensor + "'; calibrate this sensor (diddy-ctl calibrate magnetometer "
                                     "--sensor " + input_sensor + ")");
        }
        log().info("calibration from {}: offset_ut [{:g}, {:g}, {:g}], scale [{:g}, {:g}, {:g}]", path.string(),
                   found->offset_ut[0], found->offset_ut[1], found->offset_ut[2], found->scale[0], found->scale[1],
                   found->scale[2]);
        return *found;
    }

    const std::string input_channel_;
    std::string uncalibrated_;  // the problem to show, "" when calibrated (before calibration_: it sets it)
    bool calibration_configured_ = false;  // calibration_file or offset_ut (before calibration_: it sets it)
    diddy::magnetometer::FieldStrength expected_field_;
    std::atomic<bool> uncalibrated_shown_ = false;  // set by the handler, cleared at stop
    const MagnetometerCalibration calibration_;
    const double declination_deg_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Magnetometer, "magnetometer", "1.0.0")
