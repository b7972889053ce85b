// robot: the movement state the pathfinder decides, as engine power (thesis Figure 8.51):
//   FORWARD (100, 100), BREAKING (0, 0), ROTATE_LEFT (-100, 100), ROTATE_RIGHT (100, -100),
//   STOPPED (0, 0); REVERSE (-100, -100), the safety layer's back-off. Every engine_power_t carries the utime of the physical state it came from
// (a causal timestamp), which is what lets the simulator run in lockstep.
//
// A limit on DIDDY_POWER_LIMIT (power_limit_t, e.g. from an adaptation rule when the battery
// runs low) caps the scale further until another limit lifts it (percent = 100).
//
// Config: [robot] in docs/configuration.md. The mapping lives in robot_logic
// (engine_power_for.hpp); this file is the bus.

#include "engine_power_for.hpp"

#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/physical_state_t.hpp>
#include <diddy/power_limit_t.hpp>
#include <diddy/refusals.hpp>
#include <diddy/register_component.hpp>

#include <cmath>

namespace {

using diddy::physical_state_t;

class Robot final : public diddy::Component {
public:
    explicit Robot(diddy::Context& context)
        : Component(context),
          power_percent_(
              config().get<double>("power_percent", diddy::robot::default_power_percent, diddy::between(0.0, 100.0))) {}

    diddy::Result on_start() override {
        context().subscribe<physical_state_t>(
            context().channel(diddy::channel::physical_state), [this](const physical_state_t& state) {
            const auto scaled = diddy::robot::engine_power_for(state.movement_state, power_percent_, limit_percent_);
            if (!scaled.known_state && diddy::worth_logging(++unknown_states_)) {
                log().warn("unknown movement state {}: engines off; {} so far", state.movement_state, unknown_states_);
            }
            diddy::engine_power_t power;
            power.utime = state.utime;
            power.left = scaled.left;
            power.right = scaled.right;
            context().publish(context().channel(diddy::channel::engine_power), power);
        });
        context().subscribe<diddy::power_limit_t>(
            context().channel(diddy::channel::power_limit), [this](const diddy::power_limit_t& limit) {
            if (!std::isfinite(limit.percent) || limit.percent < 0.0 || limit.percent > 100.0) {
                context().report_implausible(context().channel(diddy::channel::power_limit),
                                             "a power limit of " + std::to_string(limit.percent) + " % (0..100)");
                return;
            }
            if (limit.percent != limit_percent_) {
                log().info("power limited to {:g} % by {} (power_percent {:g})", limit.percent, diddy::printable(limit.source),
                           power_percent_);
            }
            limit_percent_ = limit.percent;
        });
        return diddy::Result::success();
    }

    std::optional<std::string> save_state() override { return std::to_string(limit_percent_); }
    diddy::Result restore_state(const std::string& saved) override {
        try {
            const double percent = std::stod(saved);
            if (percent >= 0.0 && percent <= 100.0) {
                limit_percent_ = percent;
                return diddy::Result::success();
            }
        } catch (const std::exception&) {
        }
        return diddy::Result::failure("cannot restore the power limit from '" + saved + "' (expected 0..100)");
    }

private:
    const double power_percent_;
    double limit_percent_ = 100.0;  // from DIDDY_POWER_LIMIT
    uint64_t unknown_states_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Robot, "robot", "1.0.0")
