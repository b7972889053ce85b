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

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <vector>

namespace diddy::runtime {

class WorkInFlight {
public:
    // The work is done when the last copy of its token is gone.
    using Token = std::shared_ptr<void>;
    using WaiterId = uint64_t;

    WorkInFlight() = default;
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
        // Held while callbacks run, so that forget() waits for them; recursive, because a
        // callback's task queue may drop a task whose token ends here again.
        std::recursive_mutex callbacks_mutex;
        mutable std::mutex mutex;
        std::size_t in_flight = 0;
        std::vector<Waiter> waiters;
        WaiterId next_waiter = 1;
    };
    const std::shared_ptr<State> state_ = std::make_shared<State>();
};

}  // namespace diddy::runtime
