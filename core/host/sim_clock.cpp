#include "sim_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/sim_clock_t.hpp>

#include <spdlog/spdlog.h>

namespace diddy::host {

SimClock::SimClock(runtime::Bus& bus, runtime::TimeFollowerSettings plausibility)
    : bus_(bus), follower_(plausibility) {
    subscription_ = bus_.subscribe<sim_clock_t>(channel::clock, [this](const sim_clock_t& tick) { on_tick(tick.utime); });
}

SimClock::~SimClock() { bus_.unsubscribe(subscription_); }

void SimClock::on_tick(int64_t utime) {
    switch (follower_.offer(utime)) {
        case runtime::TimeFollower::Verdict::unchanged:
            return;  // the same tick again, or a late one: never backwards
        case runtime::TimeFollower::Verdict::implausible:
            bus_.count_implausible(channel::clock, follower_.refusal());
            return;
        case runtime::TimeFollower::Verdict::adopted:
            spdlog::warn("sim time on {} {}: the simulator restarted, or another one took over", channel::clock,
                         follower_.refusal());
            break;
        case runtime::TimeFollower::Verdict::accepted:
            break;
    }
    now_utime_.store(utime, std::memory_order_release);
    std::lock_guard lock(listeners_mutex_);
    for (auto& [id, listener] : listeners_) listener(utime);
}

SimClock::ListenerId SimClock::add_listener(Listener listener) {
    std::lock_guard lock(listeners_mutex_);
    const ListenerId id = next_listener_++;
    listeners_.emplace(id, std::move(listener));
    return id;
}

void SimClock::remove_listener(ListenerId id) {
    std::lock_guard lock(listeners_mutex_);
    listeners_.erase(id);
}

}  // namespace diddy::host
