// A test component with behaviour you can see on the bus: for every command_t on
// TEST_PING it answers an engine_power_t on TEST_PONG with left = ECHO_BEHAVIOUR (a
// compile-time number, so two builds behave differently) and right = how many pings it
// has answered in its life, reloads included (it hands that count across a reload).
// Serving a robot (`robot = "r1"`, or [host] robot), it pings and pongs on TEST_PING/r1 and
// TEST_PONG/r1, as a component does on its robot's channels.
// A CANCEL ping reports a problem through report_problem(); an APPEND ping clears it.
// Config: `throw_on_x` (number): a ping with that x makes the handler throw.
//         `greeting` (string): read in the constructor, so a wrong type fails construction.
//         `tick_ms` (integer, 0 = none): a timer by the host's clock (sim time with sim time
//         on); each tick publishes an engine_power_t on TEST_TICK with utime = the clock's
//         time and right = the tick's number.

#include <diddy/command_t.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/register_component.hpp>

#include <stdexcept>
#include <string>

#ifndef ECHO_BEHAVIOUR
#define ECHO_BEHAVIOUR 1
#define ECHO_VERSION "1.1"
#endif

namespace {

class Echo final : public diddy::Component {
public:
    explicit Echo(diddy::Context& context)
        : Component(context),
          greeting_(config().get<std::string>("greeting", "hello")),
          throw_on_x_(config().get<double>("throw_on_x", -1.0)),
          tick_ms_(config().get<int64_t>("tick_ms", 0, diddy::at_least(0))) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::command_t>(context().channel("TEST_PING"), [this](const diddy::command_t& ping) {
            // A CANCEL ping reports a problem, an APPEND ping clears it: the status shows it meanwhile.
            if (ping.action == diddy::command_t::CANCEL) context().report_problem("asked to worry");
            if (ping.action == diddy::command_t::APPEND) context().report_problem("");
            if (ping.x == throw_on_x_) {
                throw std::runtime_error("ping with x = " + std::to_string(ping.x) + " is not welcome");
            }
            diddy::engine_power_t pong;
            pong.utime = ping.utime;
            pong.left = ECHO_BEHAVIOUR;
            pong.right = static_cast<int16_t>(++answered_);
            context().publish(context().channel("TEST_PONG"), pong);
        });
        if (tick_ms_ > 0) {
            context().every(std::chrono::milliseconds(tick_ms_), [this] {
                diddy::engine_power_t tick;
                tick.utime = context().clock().now_utime();
                tick.left = ECHO_BEHAVIOUR;
                tick.right = static_cast<int16_t>(++ticks_);
                context().publish("TEST_TICK", tick);
            });
        }
        return diddy::Result::success();
    }

    std::optional<std::string> save_state() override { return std::to_string(answered_); }
    diddy::Result restore_state(const std::string& saved) override {
        answered_ = std::stoi(saved);
        return diddy::Result::success();
    }

private:
    std::string greeting_;
    double throw_on_x_;
    int64_t tick_ms_;
    int answered_ = 0;
    int ticks_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(Echo, "echo", ECHO_VERSION)
