#include "work_in_flight.hpp"

#include <algorithm>

namespace diddy::runtime {

WorkInFlight::WorkInFlight() : state_(new State) {}

WorkInFlight::~WorkInFlight() { state_->release(); }

WorkInFlight::Token WorkInFlight::begin() {
    // Relaxed: a token is handed to another thread with the message it goes with, through a
    // queue's lock, which orders it.
    state_->owners.fetch_add(1, std::memory_order_relaxed);
    state_->in_flight.fetch_add(1, std::memory_order_relaxed);
    return Token(state_);
}

WorkInFlight::Token& WorkInFlight::Token::operator=(Token&& other) noexcept {
    if (this != &other) {
        reset();
        state_ = other.state_;
        other.state_ = nullptr;
    }
    return *this;
}

void WorkInFlight::Token::reset() {
    State* state = state_;
    if (state == nullptr) return;
    state_ = nullptr;
    state->end();
    state->release();  // after end(): the state is there while end() runs
}

void WorkInFlight::State::end() {
    // Sequentially consistent, with when_idle()'s store of `waiting` and load of the count:
    // of an end() that reaches 0 and a when_idle() that adds a waiter at that moment, at
    // least one sees the other, and calls back.
    if (in_flight.fetch_sub(1) == 1 && waiting.load() != 0) call_back_if_idle();
}

void WorkInFlight::State::call_back_if_idle() {
    std::lock_guard callbacks(callbacks_mutex);
    std::vector<Waiter> ready;
    {
        std::lock_guard lock(mutex);
        // New work may have begun since the count reached 0: its end calls back then.
        if (in_flight.load() != 0) return;
        ready.swap(waiters);
        waiting.store(0);
    }
    for (Waiter& waiter : ready) waiter.then();
    ready.clear();
    // The list's room back, for the next waiter: a lockstep simulator waits once a step, and
    // would otherwise cost an allocation each time.
    std::lock_guard lock(mutex);
    if (waiters.empty()) waiters.swap(ready);
}

void WorkInFlight::State::release() {
    if (owners.fetch_sub(1, std::memory_order_acq_rel) == 1) delete this;
}

WorkInFlight::WaiterId WorkInFlight::new_waiter() {
    std::lock_guard lock(state_->mutex);
    return state_->next_waiter++;
}

void WorkInFlight::when_idle(WaiterId waiter, std::function<void()> then) {
    {
        std::lock_guard lock(state_->mutex);
        state_->waiters.push_back({waiter, std::move(then)});
        state_->waiting.store(state_->waiters.size());
    }
    // Idle now (or the last end() has passed already): call back here, with whatever else waits.
    if (state_->in_flight.load() == 0) state_->call_back_if_idle();
}

void WorkInFlight::forget(WaiterId waiter) {
    // Waits for callbacks that are running (they run under this lock); none of this waiter's
    // runs after: a later call_back_if_idle() finds them gone.
    std::lock_guard callbacks(state_->callbacks_mutex);
    std::lock_guard lock(state_->mutex);
    auto& waiters = state_->waiters;
    waiters.erase(std::remove_if(waiters.begin(), waiters.end(), [&](const Waiter& w) { return w.id == waiter; }),
                  waiters.end());
    state_->waiting.store(waiters.size());
}

std::size_t WorkInFlight::in_flight() const { return state_->in_flight.load(); }

}  // namespace diddy::runtime
