#pragma once
// One thread for every component of a host: with sim time on, the executors of the host's
// components run their work here, in a fixed order, instead of each on a thread of its own.
// A lockstep step (simulator -> sensors -> pathfinder -> robot -> simulator) is then a chain of
// calls on one thread, with no thread wake-up between components, and its order is the
// same in every run by construction.
//
// The drain: pass after pass over the executors in the order they started, one piece of work
// from each (its due timer before its queued messages, as on a thread of its own), until a
// pass finds nothing; then it sleeps until a post or the earliest wall-clock timer.
//
// What each component keeps (docs/in-host-delivery.md, "One thread in sim time"): one
// callback at a time, its timers before its messages, stop and reload at any moment (stop()
// waits for the work of its own executor, as before), its exceptions reported to it. What a
// thread of its own gave for free, that a blocked component delays nobody else, the watchdog
// gives back: a piece of work that runs longer than `handoff_after` keeps the thread it blocks,
// which becomes that executor's own from then on, and a new thread drains the others.

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace diddy::host {

class Executor;

// How long one piece of work may hold the shared thread before its executor is moved to a
// thread of its own: the default of [host] shared_thread_handoff_ms.
inline constexpr std::chrono::milliseconds kDefaultHandoffAfter{50};

class SharedThread {
public:
    explicit SharedThread(std::chrono::milliseconds handoff_after = kDefaultHandoffAfter);
    // Every executor must have stopped (the host stops its components first).
    ~SharedThread();
    SharedThread(const SharedThread&) = delete;
    SharedThread& operator=(const SharedThread&) = delete;

    // Executors handed to a thread of their own so far.
    uint64_t handoffs() const { return handoffs_.load(std::memory_order_relaxed); }
    // False while a thread it gave away still runs the work that blocked it (that thread comes
    // back here when the work ends), or while its drain still runs the work of an executor whose
    // stop() gave up: the owner must then leak this object, not free it (as the host leaks a
    // library whose code still runs).
    bool safe_to_destroy();

private:
    friend class Executor;
    enum class Left {
        left,        // it is out; no work of it runs or will run here
        from_inside, // called from its own work: out, and that work finishes after the call
        timed_out,   // its work still runs here after the timeout
        handed_off,  // it has a thread of its own now: stop it as such
    };

    // Executor::start(): it goes last in the order.
    void join(Executor* executor);
    // Executor::stop(): out of the order; waits up to `timeout` for its running work.
    Left leave(Executor* executor, std::chrono::milliseconds timeout);
    // New work for one of the executors (a post, a timer).
    void wake();

    // With mutex_ held: takes it out of the order, keeping the drain's place. False: not in it.
    bool erase_from_order(Executor* executor);
    void drain(uint64_t generation);
    void watch();
    // With mutex_ held: the running work has blocked the drain for too long. Its executor
    // keeps this thread as its own (when it is stopping, the thread ends after the work) and
    // a new thread drains the rest. Returns the executor's handoff handler, to call unlocked.
    std::function<void(std::chrono::milliseconds)> hand_off();

    const std::chrono::milliseconds handoff_after_;
    std::mutex mutex_;
    std::vector<Executor*> executors_;  // in the order they joined: the drain's order
    std::size_t next_ = 0;             // the drain's place in a pass: the next one it visits
    Executor* current_ = nullptr;      // whose work the drain runs now
    uint64_t visits_ = 0;              // the drain's visits to an executor, counted
    std::condition_variable current_done_;  // current_ changed
    uint64_t generation_ = 0;          // which drain thread is the drain; a handoff starts the next
    std::thread drain_;
    std::condition_variable work_;     // the drain sleeps on it
    std::atomic<bool> pending_{false}; // work posted since the drain's last pass began
    std::atomic<bool> sleeping_{false};
    bool stopping_ = false;
    std::condition_variable stop_watching_;
    std::thread watchdog_;
    std::vector<Executor*> stale_;     // stopping when handed off: their work still runs
    int threads_out_ = 0;              // threads given away whose blocking work has not ended
    Executor* telling_ = nullptr;      // handed off; the watchdog calls its handoff handler now
    std::atomic<uint64_t> handoffs_{0};
};

}  // namespace diddy::host
