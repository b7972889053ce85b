#pragma once
// The host's clock as far as this component's own queue has got. With sim time on, the
// host's clock is the newest DIDDY_CLOCK tick the host has heard, but a component's messages
// and timers wait in its queue: at 40x in lockstep a component thread held up 5 ms is 200 ms
// of simulated time behind the host's clock. A silence judged by the host's clock would then
// be one that never happened (the samples are in the queue, not yet handled). QueueClock
// follows DIDDY_CLOCK in the component's queue instead, which orders the ticks with the
// messages of the same steps; it is never ahead of the host's clock, which has checked
// every tick. With sim time off it is the host's clock.
//
//     QueueClock clock_{context};      // a member
//     clock_.start();                  // in on_start(), before the subscriptions it orders
//     clock_.now_utime();              // in any handler or timer of the component

#include <diddy/channels.hpp>
#include <diddy/context.hpp>
#include <diddy/sim_clock_t.hpp>

#include <algorithm>
#include <cstdint>
#include <optional>

namespace diddy {

class QueueClock {
public:
    explicit QueueClock(Context& context) : context_(context) {}

    void start() {
        seen_.reset();
        if (!context_.clock().simulated()) return;
        context_.subscribe<sim_clock_t>(channel::clock, [this](const sim_clock_t& tick) { seen_ = tick.utime; });
    }

    // On the component's thread only (its handlers and timers).
    int64_t now_utime() const {
        const int64_t host_now = context_.clock().now_utime();
        return seen_ ? std::min(*seen_, host_now) : host_now;
    }

private:
    Context& context_;
    std::optional<int64_t> seen_;  // the newest tick handled, in queue order
};

}  // namespace diddy
