// range: one ultrasonic module's echo times (DIDDY_RAW_RANGE) as distances on
// DIDDY_MEASUREMENT, for the whiteboard and the pathfinder's costmap. One instance per module
// (range_front, range_rear, ...), so that each is a sensor of its own in the whiteboard, as the
// thesis's sensors are, and an adaptation rule can stop and start one (the rear sensor only
// while reversing). It knows nothing of where the echo times come from: the simulator's
// UltraBorg in simulation, the UltraBorg driver on the robot.
//
// Each measurement carries where the module looks from (mount_x, mount_y, mount_yaw, cone),
// so a reader of the whiteboard, or the costmap, needs no copy of this instance's config.
// Config: [range] in docs/configuration.md (the section of its instance name).

#include "echo_range.hpp"
#include "range_mount_from_config.hpp"

#include <diddy/sensor_component.hpp>

#include <diddy/channels.hpp>
#include <diddy/load_names.hpp>
#include <diddy/raw_range_t.hpp>
#include <diddy/register_component.hpp>

#include <fmt/format.h>

namespace {

using diddy::range::RangeReading;

class RangeSensor final : public diddy::SensorComponent {
public:
    explicit RangeSensor(diddy::Context& context)
        : SensorComponent(context),
          input_channel_(config().get<std::string>("input_channel", context.channel(diddy::channel::raw_range))),
          mount_(diddy::range::range_mount_from_config(config())) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::raw_range_t>(input_channel_, [this](const diddy::raw_range_t& raw) {
            // Another module's, or another board's (input_sensor names the board): another instance's.
            if (raw.module != mount_.module || !from_input_sensor(raw.board)) return;
            if (!plausible(input_channel_, raw.utime)) return;
            const auto converted = diddy::range::range_from_echo(raw.echo_us, mount_);
            if (const auto* why = std::get_if<std::string>(&converted)) {
                reject(fmt::format("{} module {}: {}", raw.board, static_cast<int>(raw.module), *why));
                return;
            }
            const auto& reading = std::get<RangeReading>(converted);
            publish_measurement(raw.utime, {{diddy::load::range, reading.range_m},
                                            {diddy::load::echo, reading.echo ? 1.0 : 0.0},
                                            {diddy::load::mount_x, mount_.x_m},
                                            {diddy::load::mount_y, mount_.y_m},
                                            {diddy::load::mount_yaw, mount_.yaw_deg},
                                            {diddy::load::cone, mount_.cone_deg}});
        });
        return diddy::Result::success(fmt::format("module {} at ({:g}, {:g}) m looking {:g} deg left of forward, "
                                                  "{:g} deg cone, {:g}-{:g} m",
                                                  mount_.module, mount_.x_m, mount_.y_m, mount_.yaw_deg,
                                                  mount_.cone_deg, mount_.min_range_m, mount_.max_range_m));
    }

private:
    const std::string input_channel_;
    const diddy::range::RangeMount mount_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(RangeSensor, "range", "1.0.0")
