#include "work_in_flight.hpp"

#include <algorithm>

namespace diddy::runtime {

WorkInFlight::Token WorkInFlight::begin() {
    {
        std::lock_guard lock(state_->mutex);
        ++state_->in_flight;
    }
    // No object: the deleter is the point (it runs when the last copy goes, also for null).
    return Token(nullptr, [state = state_](void*) { state->end(); });
}

void WorkInFlight::State::end() {
    std::lock_guard callbacks(callbacks_mutex);
    std::vector<Waiter> ready;
    {
        std::lock_guard lock(mutex);
        if (--in_flight == 0) ready.swap(waiters);
    }
    for (Waiter& waiter : ready) waiter.then();
}

WorkInFlight::WaiterId WorkInFlight::new_waiter() {
    std::lock_guard lock(state_->mutex);
    return state_->next_waiter++;
}

void WorkInFlight::when_idle(WaiterId waiter, std::function<void()> then) {
    std::lock_guard callbacks(state_->callbacks_mutex);
    {
        std::lock_guard lock(state_->mutex);
        if (state_->in_flight != 0) {
            state_->waiters.push_back({waiter, std::move(then)});
            return;
        }
    }
    then();
}

void WorkInFlight::forget(WaiterId waiter) {
    std::lock_guard callbacks(state_->callbacks_mutex);
    std::lock_guard lock(state_->mutex);
    auto& waiters = state_->waiters;
    waiters.erase(std::remove_if(waiters.begin(), waiters.end(), [&](const Waiter& w) { return w.id == waiter; }),
                  waiters.end());
}

std::size_t WorkInFlight::in_flight() const {
    std::lock_guard lock(state_->mutex);
    return state_->in_flight;
}

}  // namespace diddy::runtime
