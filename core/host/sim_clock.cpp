#include "sim_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/refusals.hpp>
#include <diddy/sim_clock_t.hpp>

#include <spdlog/spdlog.h>

namespace diddy::host {

SimClock::SimClock(runtime::Bus& bus, runtime::TimeFollowerSettings plausibility, FollowedSimulatorSettings simulators)
    : bus_(bus), follower_(plausibility), simulators_(simulators) {
    subscription_ = bus_.subscribe<sim_clock_t>(channel::clock,
                                                [this](const sim_clock_t& tick) { on_tick(tick.sender, tick.utime); });
}

SimClock::~SimClock() { bus_.unsubscribe(subscription_); }

void SimClock::on_tick(const std::string& sender, int64_t utime) {
    std::unique_lock state(state_mutex_);
    if (!believe(sender, utime)) return;
    now_utime_.store(utime, std::memory_order_release);
    // The listeners hear the advances in the order they were believed, one call at a time.
    std::lock_guard lock(listeners_mutex_);
    state.unlock();
    for (auto& [id, listener] : listeners_) listener(utime);
}

bool SimClock::believe(const std::string& sender, int64_t utime) {
    const auto wall = std::chrono::steady_clock::now();
    const auto verdict = simulators_.offer(sender, wall);
    if (verdict != FollowedSimulator::Verdict::follow) {
        bus_.count_implausible(channel::clock, "a tick of " + printable(sender, 120) + ", not of " +
                                                   printable(simulators_.judged(), 120) +
                                                   ", the simulator this host follows");
        const auto second = simulators_.second(wall);
        if (verdict == FollowedSimulator::Verdict::ignore_second && second && worth_logging(second->ignored_ticks)) {
            spdlog::warn("{} ({} ticks of another simulator ignored so far)",
                         FollowedSimulator::problem(*second, bus_.url()), second->ignored_ticks);
        }
        return false;
    }
    switch (follower_.offer(utime)) {
        case runtime::TimeFollower::Verdict::unchanged:
            return false;  // the same tick again, or a late one: never backwards
        case runtime::TimeFollower::Verdict::implausible:
            bus_.count_implausible(channel::clock, follower_.refusal());
            return false;
        case runtime::TimeFollower::Verdict::adopted:
            spdlog::warn("sim time on {} {}: the simulator restarted, or another one took over", channel::clock,
                         follower_.refusal());
            break;
        case runtime::TimeFollower::Verdict::accepted:
            break;
    }
    if (auto before = simulators_.believed(sender, wall)) {
        spdlog::warn("sim time on {}: following {} now; {} went silent", channel::clock, printable(sender, 120),
                     printable(*before, 120));
    }
    return true;
}

std::string SimClock::problem() const {
    std::lock_guard state(state_mutex_);
    const auto second = simulators_.second(std::chrono::steady_clock::now());
    return second ? FollowedSimulator::problem(*second, bus_.url()) : std::string();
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
