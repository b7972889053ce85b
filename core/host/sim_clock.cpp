#include "sim_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/sim_clock_t.hpp>

namespace diddy::host {

SimClock::SimClock(Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe(channel::clock, [this](const std::string&, const void* data, std::size_t size) {
        diddy::sim_clock_t tick;
        if (tick.decode(data, 0, static_cast<int>(size)) < 0) return;
        // Never backwards: a late tick from an earlier step must not rewind time.
        int64_t known = now_utime_.load(std::memory_order_relaxed);
        while (tick.utime > known && !now_utime_.compare_exchange_weak(known, tick.utime, std::memory_order_release)) {
        }
    });
}

SimClock::~SimClock() { bus_.unsubscribe(subscription_); }

}  // namespace diddy::host
