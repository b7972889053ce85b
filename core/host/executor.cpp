#include "executor.hpp"

#include <algorithm>
#include <exception>

namespace diddy::host {

namespace {
// The executor whose work this thread runs now: its own thread's, or the shared thread's turn.
thread_local const Executor* running_here = nullptr;

struct RunningHere {
    explicit RunningHere(const Executor* executor) : before(running_here) { running_here = executor; }
    ~RunningHere() { running_here = before; }
    const Executor* before;
};
}  // namespace

Executor::Executor(std::size_t queue_limit, SharedThread* shared) : queue_limit_(queue_limit), shared_(shared) {}

Executor::~Executor() { stop(); }

void Executor::set_error_handler(ErrorHandler handler) {
    std::lock_guard lock(mutex_);
    on_error_ = std::move(handler);
}

void Executor::set_drop_handler(DropHandler handler) {
    std::lock_guard lock(mutex_);
    on_drop_ = std::move(handler);
}

void Executor::set_handoff_handler(HandoffHandler handler) {
    std::lock_guard lock(mutex_);
    on_handoff_ = std::move(handler);
}

bool Executor::on_executor_thread() const { return running_here == this; }

void Executor::start() {
    SharedThread* shared = nullptr;
    {
        std::lock_guard lock(mutex_);
        if (running_ || !finished_) {
            return;
        }
        running_ = true;
        finished_ = false;
        shared = shared_;
        if (shared == nullptr) thread_ = std::thread([this] { run(); });
    }
    if (shared != nullptr) shared->join(this);
}

void Executor::notify(SharedThread* shared) {
    if (shared != nullptr) {
        shared->wake();
    } else {
        wake_.notify_one();
    }
}

void Executor::post(Task task, runtime::WorkInFlight::Token hold) {
    push({std::move(task), nullptr, std::move(hold)});
}

void Executor::post(QueuedMessage::Ptr message, runtime::WorkInFlight::Token hold) {
    push({nullptr, std::move(message), std::move(hold)});
}

void Executor::push(Queued work) {
    uint64_t dropped_now = 0;
    DropHandler on_drop;
    SharedThread* shared = nullptr;
    Queued oldest;  // destroyed after the lock: what it holds may call back (a token's end)
    {
        std::lock_guard lock(mutex_);
        if (!running_) {
            return;  // work goes here, after the lock
        }
        if (tasks_.size() >= queue_limit_) {
            oldest = std::move(tasks_.front());
            tasks_.pop_front();
            dropped_now = ++dropped_;
            on_drop = on_drop_;
        }
        tasks_.push_back(std::move(work));
        note_work();
        shared = shared_;
    }
    notify(shared);
    if (dropped_now != 0 && on_drop) {
        on_drop(dropped_now);
    }
}

void Executor::every(std::chrono::microseconds period, Task tick) {
    period = std::max(period, std::chrono::microseconds(1));
    add_timer(period, period, std::move(tick));
}

void Executor::after(std::chrono::microseconds delay, Task task) {
    add_timer(delay, std::chrono::microseconds(0), std::move(task));
}

void Executor::add_timer(std::chrono::microseconds first_in, std::chrono::microseconds period, Task tick) {
    SharedThread* shared = nullptr;
    {
        std::lock_guard lock(mutex_);
        if (!running_) {
            return;
        }
        timers_.push_back({std::chrono::steady_clock::now() + first_in, period, std::move(tick)});
        note_work();
        shared = shared_;
    }
    notify(shared);
}

void Executor::every_simulated(std::chrono::microseconds period, int64_t now_utime, Task tick) {
    std::lock_guard lock(mutex_);
    if (!running_) {
        return;
    }
    const int64_t period_us = std::max<int64_t>(period.count(), 1);
    std::optional<int64_t> next;
    if (now_utime > 0) next = now_utime + period_us;  // 0: the clock has no time yet
    simulated_timers_.push_back({next, period_us, std::move(tick)});
    update_next_simulated_due();
}

void Executor::advance_to(int64_t utime, runtime::WorkInFlight::Token hold) {
    post([this, utime] { run_simulated_timers(utime); }, std::move(hold));
}

void Executor::note_work() {
    // Sequentially consistent, as SharedThread's pending_: a drain that began its pass (cleared
    // pending_) before a post's wake() set it sees this store, so it cannot skip the new work
    // and then sleep.
    has_work_.store(!tasks_.empty() || !timers_.empty());
}

void Executor::update_next_simulated_due() {
    int64_t due = INT64_MAX;
    for (const SimulatedTimer& timer : simulated_timers_) {
        due = std::min(due, timer.next_utime.value_or(INT64_MIN));
    }
    next_simulated_due_.store(due, std::memory_order_release);
}

void Executor::run_simulated_timers(int64_t utime) {
    // On the executor's thread. Ticks run without the lock (a tick may add timers); the
    // list only grows while running, so indexes stay valid.
    std::unique_lock lock(mutex_);
    for (std::size_t i = 0; i < simulated_timers_.size() && running_; ++i) {
        SimulatedTimer& timer = simulated_timers_[i];
        // No time yet, or the clock went back (a restarted simulator): count from now.
        if (!timer.next_utime || *timer.next_utime - timer.period_us > utime) {
            timer.next_utime = utime + timer.period_us;
            continue;
        }
        if (*timer.next_utime > utime) {
            continue;
        }
        // Keep the phase; after a jump skip the missed ticks instead of bursting.
        const int64_t missed = (utime - *timer.next_utime) / timer.period_us;
        timer.next_utime = *timer.next_utime + (missed + 1) * timer.period_us;
        Task tick = timer.tick;
        update_next_simulated_due();
        lock.unlock();
        tick();
        lock.lock();
    }
    update_next_simulated_due();
}

bool Executor::stop(std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    if (finished_) {
        return true;
    }
    running_ = false;
    if (SharedThread* shared = shared_) {
        lock.unlock();
        switch (shared->leave(this, timeout)) {
            case SharedThread::Left::left:
                drop_pending();
                lock.lock();
                finished_ = true;
                finished_changed_.notify_all();
                return true;
            case SharedThread::Left::from_inside:
                return true;  // the shared thread drops the rest after this task
            case SharedThread::Left::timed_out:
                return false;  // its task still runs there: nothing it uses may be freed
            case SharedThread::Left::handed_off:
                lock.lock();  // it has a thread of its own now: stop that, as below
                break;
        }
    }
    wake_.notify_all();
    // A second stop() (the destructor's, after one that gave up or ran on this thread) finds
    // the thread detached already: it waits for finished_ as the first did, and must neither
    // join nor detach it again (std::system_error, which in the destructor terminates).
    if (on_executor_thread()) {
        // Stopping from inside a task: the thread leaves run() after this task.
        if (thread_.joinable()) thread_.detach();
        return true;
    }
    if (!finished_changed_.wait_for(lock, timeout, [this] { return finished_; })) {
        if (thread_.joinable()) thread_.detach();
        return false;
    }
    lock.unlock();
    if (thread_.joinable()) thread_.join();
    return true;
}

bool Executor::running() const { return running_.load(); }

uint64_t Executor::dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
}

bool Executor::take_next(SteadyTime now, Queued& work, SteadyTime& next_due) {
    auto due = std::min_element(timers_.begin(), timers_.end(),
                                [](const Timer& a, const Timer& b) { return a.next < b.next; });
    if (due != timers_.end() && due->next <= now) {
        // A due timer goes before queued messages, so a busy queue never starves it.
        if (due->period.count() == 0) {  // once
            work.task = std::move(due->tick);
            timers_.erase(due);
            note_work();
        } else {
            // Keep the phase; after a long stall skip the missed ticks instead of bursting.
            due->next += due->period;
            if (due->next < now) {
                due->next = now + due->period;
            }
            work.task = due->tick;
        }
        return true;
    }
    if (!tasks_.empty()) {
        work = std::move(tasks_.front());
        tasks_.pop_front();
        note_work();
        return true;
    }
    next_due = due != timers_.end() ? due->next : SteadyTime::max();
    return false;
}

bool Executor::take_next_shared(Queued& work, SteadyTime& next_due) {
    std::lock_guard lock(mutex_);
    next_due = SteadyTime::max();
    if (!running_) return false;
    // The clock is read only for an executor with timers: most have simulated ones only.
    const SteadyTime now = timers_.empty() ? SteadyTime::min() : std::chrono::steady_clock::now();
    return take_next(now, work, next_due);
}

void Executor::run_work(Queued& work) {
    {
        RunningHere here(this);
        try {
            if (work.message) {
                work.message->deliver();
            } else {
                work.task();
            }
        } catch (const std::exception& error) {
            if (on_error_) on_error_(error.what());
        } catch (...) {
            if (on_error_) on_error_("an exception that is not a std::exception");
        }
    }
    work.task = nullptr;     // destroy the task's captures before taking the lock
    work.message.reset();    // and the message (its bytes leave the queue's count)
    work.hold.reset();       // then its work is done: a token's end may call back
}

Executor::HandoffHandler Executor::take_thread(std::thread thread) {
    std::lock_guard lock(mutex_);
    shared_ = nullptr;
    thread_ = std::move(thread);
    return on_handoff_;
}

void Executor::drop_pending() {
    std::deque<Queued> pending;
    std::vector<Timer> timers;
    std::vector<SimulatedTimer> simulated_timers;
    {
        std::lock_guard lock(mutex_);
        pending.swap(tasks_);
        timers.swap(timers_);
        simulated_timers.swap(simulated_timers_);
        next_simulated_due_.store(INT64_MAX, std::memory_order_release);
        note_work();
    }
    // Destroyed without the lock: a task's token may call back and post here.
}

void Executor::run() {
    RunningHere here(this);
    std::unique_lock lock(mutex_);
    while (running_) {
        Queued work;
        SteadyTime next_due;
        if (!take_next(std::chrono::steady_clock::now(), work, next_due)) {
            if (next_due == SteadyTime::max()) {
                wake_.wait(lock);
            } else {
                wake_.wait_until(lock, next_due);
            }
            continue;
        }
        lock.unlock();
        run_work(work);
        lock.lock();
    }
    // Drop what is left here, on this thread, so that nothing of it outlives stop().
    lock.unlock();
    drop_pending();
    lock.lock();
    finished_ = true;
    finished_changed_.notify_all();
}

}  // namespace diddy::host
