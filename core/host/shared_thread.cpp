#include "shared_thread.hpp"

#include "executor.hpp"

#include <algorithm>

namespace diddy::host {

SharedThread::SharedThread(std::chrono::milliseconds handoff_after)
    : handoff_after_(std::max(handoff_after, std::chrono::milliseconds(1))) {
    drain_ = std::thread([this] { drain(0); });
    watchdog_ = std::thread([this] { watch(); });
}

SharedThread::~SharedThread() {
    {
        std::lock_guard lock(mutex_);
        stopping_ = true;
    }
    work_.notify_all();
    stop_watching_.notify_all();
    watchdog_.join();
    drain_.join();
}

bool SharedThread::safe_to_destroy() {
    std::lock_guard lock(mutex_);
    // Once every executor has stopped, current_ is set only while the drain still runs the work
    // of one whose stop() gave up before the watchdog handed it off (a hook timeout shorter than
    // handoff_after): the destructor would join the drain, and so wait as long as that work runs.
    return threads_out_ == 0 && current_ == nullptr;
}

bool SharedThread::erase_from_order(Executor* executor) {
    const auto member = std::find(executors_.begin(), executors_.end(), executor);
    if (member == executors_.end()) return false;
    // One before the drain's place in its pass (or the one it visits now) moves the rest up by
    // one: the place must follow, or the pass skips the next executor, and that one's queued
    // work then waits for a wake-up that need not come (a lockstep step would stall).
    if (static_cast<std::size_t>(member - executors_.begin()) < next_) --next_;
    executors_.erase(member);
    return true;
}

void SharedThread::join(Executor* executor) {
    {
        std::lock_guard lock(mutex_);
        executors_.push_back(executor);
    }
    wake();  // it may have work already (its start hook)
}

SharedThread::Left SharedThread::leave(Executor* executor, std::chrono::milliseconds timeout) {
    std::unique_lock lock(mutex_);
    erase_from_order(executor);
    const auto running_here = [&] {
        return current_ == executor || std::find(stale_.begin(), stale_.end(), executor) != stale_.end();
    };
    if (running_here() && executor->on_executor_thread()) return Left::from_inside;
    const bool done = current_done_.wait_for(lock, timeout, [&] { return !running_here(); });
    {
        // Its own lock after ours, as hand_off() takes them.
        std::lock_guard own(executor->mutex_);
        if (executor->shared_ == nullptr) return Left::handed_off;
    }
    return done ? Left::left : Left::timed_out;
}

void SharedThread::wake() {
    pending_.store(true);
    if (sleeping_.load()) {
        std::lock_guard lock(mutex_);  // the drain is asleep, or about to check pending_ under it
        work_.notify_one();
    }
}

void SharedThread::drain(uint64_t generation) {
    std::unique_lock lock(mutex_);
    const auto superseded = [&] { return generation != generation_; };
    while (!stopping_ && !superseded()) {
        pending_.store(false);
        bool worked = false;
        auto earliest = std::chrono::steady_clock::time_point::max();
        for (next_ = 0; next_ < executors_.size() && !stopping_;) {
            Executor* executor = executors_[next_++];
            // Most visits find an empty queue (a step's work is in one or two executors at a
            // time): those cost neither lock (Executor::may_have_work()).
            if (!executor->may_have_work()) continue;
            current_ = executor;
            ++visits_;  // no clock read per visit: the watchdog tells a blocked one by its count
            lock.unlock();
            Executor::Queued work;
            Executor::SteadyTime due;
            if (executor->take_next_shared(work, due)) {
                executor->run_work(work);
                worked = true;
                if (!executor->running()) executor->drop_pending();  // stopped from its own task
            }
            earliest = std::min(earliest, due);
            lock.lock();
            if (superseded()) {
                // The watchdog gave this thread away while the work ran (hand_off()).
                --threads_out_;
                current_done_.notify_all();
                const auto stale = std::find(stale_.begin(), stale_.end(), executor);
                if (stale != stale_.end()) {
                    stale_.erase(stale);  // it had stopped already: this thread just ends
                    return;
                }
                // The watchdog calls its handoff handler unlocked: until that has returned, its
                // stop() must not finish (finished_ is set in run()), or its owner could free what
                // the handler uses while it runs.
                current_done_.wait(lock, [&] { return telling_ != executor; });
                lock.unlock();
                executor->run();  // it is this thread's executor now, until it stops
                return;
            }
            current_ = nullptr;
            current_done_.notify_all();
        }
        if (worked) continue;
        sleeping_.store(true);
        const auto woken = [&] { return pending_.load() || stopping_ || superseded(); };
        if (earliest == std::chrono::steady_clock::time_point::max()) {
            work_.wait(lock, woken);
        } else {
            work_.wait_until(lock, earliest, woken);
        }
        sleeping_.store(false);
    }
}

void SharedThread::watch() {
    std::unique_lock lock(mutex_);
    const auto every = std::max(handoff_after_ / 2, std::chrono::milliseconds(1));
    // The visit seen running at the last look, and since when: the same one still running a
    // look later has run for that long at least (up to `every` more).
    uint64_t seen_visit = 0;
    auto seen_since = std::chrono::steady_clock::now();
    while (!stopping_) {
        stop_watching_.wait_for(lock, every);
        if (stopping_ || current_ == nullptr) continue;
        const auto now = std::chrono::steady_clock::now();
        if (visits_ != seen_visit) {
            seen_visit = visits_;
            seen_since = now;
            continue;
        }
        const auto blocked = now - seen_since;
        if (blocked < handoff_after_) continue;
        Executor::HandoffHandler told = hand_off();
        if (told) {
            lock.unlock();
            told(std::chrono::duration_cast<std::chrono::milliseconds>(blocked));
            told = nullptr;
            lock.lock();
            telling_ = nullptr;  // the thread handed off may go on to run() (drain())
            current_done_.notify_all();
        }
    }
}

Executor::HandoffHandler SharedThread::hand_off() {
    Executor* blocked = current_;
    current_ = nullptr;
    ++generation_;
    ++threads_out_;
    handoffs_.fetch_add(1, std::memory_order_relaxed);
    Executor::HandoffHandler told;
    if (erase_from_order(blocked)) {
        told = blocked->take_thread(std::move(drain_));  // its own lock after ours
        if (told) telling_ = blocked;
    } else {
        stale_.push_back(blocked);  // stopping already: its stop() waits for the work to end
        drain_.detach();
    }
    drain_ = std::thread([this, generation = generation_] { drain(generation); });
    current_done_.notify_all();
    return told;
}

}  // namespace diddy::host
