// A test component that publishes a burst as fast as it can: `count` ticks (engine_power_t,
// `right` counting up from 0 as int16_t, as the sequence counter expects) on TEST_TICK, all
// from one handler, 100 ms after it starts (so that its peers listen already), then nothing.
//
// Config ([burst_sender]): count = 10000

#include <diddy/engine_power_t.hpp>
#include <diddy/register_component.hpp>

#include <chrono>
#include <cstdint>

namespace {

class BurstSender final : public diddy::Component {
public:
    explicit BurstSender(diddy::Context& context)
        : Component(context), count_(config().get<int64_t>("count", 10000)) {}

    diddy::Result on_start() override {
        context().every_wall_clock(std::chrono::milliseconds(100), [this] {
            if (sent_) return;
            sent_ = true;
            diddy::engine_power_t tick{};
            for (int64_t i = 0; i < count_; ++i) {
                tick.utime = i;
                tick.right = static_cast<int16_t>(i);
                context().publish("TEST_TICK", tick);
            }
            log().info("sent a burst of {} ticks", count_);
        });
        return diddy::Result::success();
    }

private:
    const int64_t count_;
    bool sent_ = false;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(BurstSender, "burst_sender", "1.0.0")
