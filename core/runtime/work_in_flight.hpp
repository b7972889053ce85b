#pragma once
// The messages delivered in this process whose handlers have not finished yet, and a call
// back when there are none: what a lockstep step waits for ("settled").
//
// Whoever queues a delivered message takes a token and keeps it with the message until its
// handler has run (or it was dropped); a handler that publishes hands its messages on, with
// their tokens, before its own token goes. So the count reaches 0 only when everything a
// publish started in this process, handler after handler, is done. Work in other processes
// (an isolated instance, another host, diddy-dbwriter) is not seen here.
// Safe from any thread; a token may outlive its WorkInFlight (a wedged component's leaked task).
//
// Every delivery begins and ends a token, so that is two atomic counts and no lock, no
// allocation: the lock is taken only where callbacks may run, when the count reaches 0 while
// a waiter waits (and by when_idle() and forget()). docs/in-host-delivery.md says why that
// keeps forget()'s promise.

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <mutex>
#include <vector>

namespace diddy::runtime {

class WorkInFlight {
    struct State;

public:
    // One piece of work, done when the token is gone (or reset()). Move-only: one token, one
    // count; it keeps the count's state alive, so it may outlive its WorkInFlight.
    class Token {
    public:
        Token() = default;
        Token(Token&& other) noexcept : state_(other.state_) { other.state_ = nullptr; }
        Token& operator=(Token&& other) noexcept;
        Token(const Token&) = delete;
        Token& operator=(const Token&) = delete;
        ~Token() { reset(); }
        void reset();
        explicit operator bool() const { return state_ != nullptr; }

    private:
        friend class WorkInFlight;
        explicit Token(State* state) : state_(state) {}
        State* state_ = nullptr;
    };
    using WaiterId = uint64_t;

    WorkInFlight();
    ~WorkInFlight();
    WorkInFlight(const WorkInFlight&) = delete;
    WorkInFlight& operator=(const WorkInFlight&) = delete;

    Token begin();

    // A name for one waiter's callbacks, so that they can be forgotten together.
    WaiterId new_waiter();
    // Calls `then` once no work is in flight: here and now when none is, else on the thread
    // that finishes the last of it. `then` must be quick (queue a task) and must not wait.
    void when_idle(WaiterId waiter, std::function<void()> then);
    // After it returns, no callback of `waiter` runs or will run.
    void forget(WaiterId waiter);

    std::size_t in_flight() const;

private:
    struct Waiter {
        WaiterId id;
        std::function<void()> then;
    };
    struct State {
        void end();
        // Runs the waiters' callbacks if the count is 0 (under the locks).
        void call_back_if_idle();
        void release();  // one owner fewer (the WorkInFlight or a token); the last frees it

        std::atomic<std::size_t> in_flight{0};
        // The WorkInFlight and every token: the state lives until the last of them is gone.
        std::atomic<std::size_t> owners{1};
        // waiters.size(), readable without the lock: end() takes no lock when nobody waits.
        std::atomic<std::size_t> waiting{0};
        // Held while callbacks run, so that forget() waits for them; recursive, because a
        // callback's task queue may drop a task whose token ends here again.
        std::recursive_mutex callbacks_mutex;
        std::mutex mutex;  // waiters, next_waiter
        std::vector<Waiter> waiters;
        WaiterId next_waiter = 1;
    };
    State* const state_;
};

}  // namespace diddy::runtime
