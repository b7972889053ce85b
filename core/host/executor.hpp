#pragma once
// A thread of one's own: runs posted tasks and periodic timers one at a time, in order.
// Each component gets one, so a slow or blocked component delays nobody else; the host's
// control loop runs on one too. With sim time on, a host's components' executors share one
// thread instead (shared_thread.hpp): the same queue and timers, run in turn with the others.
//
// Timers come in two kinds: by the steady clock (every), and by an outside clock that the
// owner advances (every_simulated, advance_to): sim time, which moves only when the
// simulator says so. A simulated timer's tick runs as a task in the queue, in the order in
// which the clock's advance arrived among the messages, so a lockstep run is repeatable.

#include "queued_message.hpp"
#include "shared_thread.hpp"
#include "work_in_flight.hpp"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace diddy::host {

// How long a running task (a component's hook or handler) may take to finish when its
// executor stops: the one default of [host] hook_timeout_ms.
inline constexpr std::chrono::milliseconds kDefaultHookTimeout{5000};

class Executor {
public:
    using Task = std::function<void()>;
    // Called on the executor's thread when a task throws; the executor keeps running.
    using ErrorHandler = std::function<void(const std::string& what)>;
    // Called on the posting thread when a full queue drops its oldest task, with the count so far.
    using DropHandler = std::function<void(uint64_t dropped)>;

    // Called on the watchdog's thread when this executor's work blocked the shared thread
    // for `blocked` and the executor was given a thread of its own (SharedThread). Its stop()
    // waits for the handler to return, so the handler must not wait for the executor's work.
    using HandoffHandler = std::function<void(std::chrono::milliseconds blocked)>;

    // queue_limit bounds the tasks waiting; past it the oldest is dropped and counted.
    // shared: run on that thread, in turn with its other executors (it must outlive this one);
    // null: on a thread of its own.
    explicit Executor(std::size_t queue_limit = 10000, SharedThread* shared = nullptr);
    ~Executor();
    Executor(const Executor&) = delete;
    Executor& operator=(const Executor&) = delete;

    void set_error_handler(ErrorHandler handler);
    void set_drop_handler(DropHandler handler);
    void set_handoff_handler(HandoffHandler handler);

    void start();
    // Queues a task. Ignored when the executor is not running. `hold` (a WorkInFlight token)
    // goes with the task until it has run or is dropped.
    void post(Task task, runtime::WorkInFlight::Token hold = {});
    // Queues a message for its handler, as a task would be (the same queue, limit and order),
    // without a task of its own: no allocation but the message's.
    void post(QueuedMessage::Ptr message, runtime::WorkInFlight::Token hold = {});
    // Runs tick every period, first one period from now. Dropped by stop().
    void every(std::chrono::microseconds period, Task tick);
    // Runs task once, `delay` from now (a timer, so it goes before queued tasks when due).
    // Dropped by stop().
    void after(std::chrono::microseconds delay, Task task);
    // Runs tick every period of the outside clock, first one period after the clock's time
    // when it is set (its time now, or its first advance_to()). Dropped by stop().
    void every_simulated(std::chrono::microseconds period, int64_t now_utime, Task tick);
    // The outside clock reached utime: queues a task that runs the simulated timers due by then
    // (each at most once: after a jump a timer does not burst, it keeps its phase). `hold`
    // goes with the task until it has run or is dropped (a WorkInFlight token).
    void advance_to(int64_t utime, runtime::WorkInFlight::Token hold = {});
    // The earliest utime at which a simulated timer is due (INT64_MAX: none), so that the
    // clock need not queue a task for every tick.
    int64_t next_simulated_due() const { return next_simulated_due_.load(std::memory_order_acquire); }

    // Stops taking tasks, waits up to `timeout` for the running task to finish, then drops
    // every pending task and timer. Returns false when the running task did not finish in
    // time: the thread is then left to finish on its own and nothing it uses may be freed.
    // Called again (the destructor does), it waits up to `timeout` once more for that thread.
    bool stop(std::chrono::milliseconds timeout = kDefaultHookTimeout);

    bool running() const;
    // Whether the calling thread runs this executor's work now (its own thread, or the shared one).
    bool on_executor_thread() const;
    uint64_t dropped() const;

private:
    friend class SharedThread;
    using SteadyTime = std::chrono::steady_clock::time_point;
    struct Queued {
        Task task;                   // a task, or
        QueuedMessage::Ptr message;  // a message for its handler
        runtime::WorkInFlight::Token hold;  // beside the task, so that a Task stays copyable
    };
    struct Timer {
        std::chrono::steady_clock::time_point next;
        std::chrono::microseconds period;  // 0: runs once (after())
        Task tick;
    };
    struct SimulatedTimer {
        std::optional<int64_t> next_utime;  // none until the clock has a time
        int64_t period_us;
        Task tick;
    };
    void run();  // a thread of its own
    // post()'s: queues it, or drops it when not running; a full queue drops its oldest.
    void push(Queued work);
    // every()'s and after()'s: a timer due `first_in` from now, then every period (0: once).
    void add_timer(std::chrono::microseconds first_in, std::chrono::microseconds period, Task tick);
    // With mutex_ held: the next piece of work, a due timer before a queued task. Without one,
    // `next_due` is when the earliest timer is due (SteadyTime::max(): none).
    bool take_next(SteadyTime now, Queued& work, SteadyTime& next_due);
    // Runs it without the lock, as the executor's work, and reports what it throws.
    void run_work(Queued& work);
    // For the shared thread: take_next() under the lock; nothing once stopped.
    bool take_next_shared(Queued& work, SteadyTime& next_due);
    void drop_pending();                       // once stopped: drops tasks and timers, on this thread
    // A handoff: from now on it has a thread of its own, `thread`. Returns its handoff handler.
    HandoffHandler take_thread(std::thread thread);
    // New work: wakes whichever thread runs it (`shared`: shared_, read under the lock).
    void notify(SharedThread* shared);
    void run_simulated_timers(int64_t utime);
    void update_next_simulated_due();  // with mutex_ held
    void note_work();                  // with mutex_ held, after tasks_ or timers_ changed
    // For the shared thread, without the lock: false when it has nothing to take (no task, no
    // wall-clock timer), so that its drain passes it by without taking either lock. A stale
    // true costs a visit that finds nothing, as before; it is never false with work posted
    // before the drain's pass began (note_work()).
    bool may_have_work() const { return has_work_.load(); }

    const std::size_t queue_limit_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::deque<Queued> tasks_;
    std::vector<Timer> timers_;
    std::vector<SimulatedTimer> simulated_timers_;
    std::atomic<int64_t> next_simulated_due_{INT64_MAX};
    std::atomic<bool> has_work_{false};  // !tasks_.empty() || !timers_.empty(), set under mutex_
    ErrorHandler on_error_;
    DropHandler on_drop_;
    HandoffHandler on_handoff_;
    SharedThread* shared_;  // null: a thread of its own (from the start, or since a handoff)
    // Set under mutex_; atomic so that running() takes no lock (the shared thread asks after
    // every piece of work it runs).
    std::atomic<bool> running_{false};
    bool finished_ = true;  // the thread has left run(), or the shared thread let it go
    std::condition_variable finished_changed_;
    uint64_t dropped_ = 0;
    std::thread thread_;
};

}  // namespace diddy::host
