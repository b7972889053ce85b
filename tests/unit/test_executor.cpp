#include "executor.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

using diddy::host::Executor;
using namespace std::chrono_literals;

namespace {

// Holds an executor's thread in a task from construction until release() (or its end), so that
// what is posted meanwhile waits in the queue.
class Blocked {
public:
    explicit Blocked(Executor& executor) {
        std::promise<void> running;
        executor.post([&running, released = released_] {
            running.set_value();
            released.wait();
        });
        running.get_future().wait();
    }
    ~Blocked() { release(); }
    Blocked(const Blocked&) = delete;
    Blocked& operator=(const Blocked&) = delete;
    void release() {
        if (released_.wait_for(0s) != std::future_status::ready) release_.set_value();
    }

private:
    std::promise<void> release_;
    std::shared_future<void> released_ = release_.get_future().share();
};

}  // namespace

TEST_CASE("an executor runs its tasks in order and one at a time and on its own thread") {
    Executor executor;
    executor.start();
    std::vector<int> order;
    std::promise<std::thread::id> ran_on;
    for (int i = 0; i < 100; ++i) {
        executor.post([&order, i] { order.push_back(i); });
    }
    executor.post([&] { ran_on.set_value(std::this_thread::get_id()); });
    CHECK(ran_on.get_future().get() != std::this_thread::get_id());
    REQUIRE(executor.stop());
    REQUIRE(order.size() == 100);
    for (int i = 0; i < 100; ++i) CHECK(order[i] == i);
}

TEST_CASE("stop() waits for the running task and drops the pending ones") {
    Executor executor;
    executor.start();
    std::atomic<bool> first_finished{false};
    std::atomic<int> later_ran{0};
    std::promise<void> first_started;
    executor.post([&] {
        first_started.set_value();
        // Runs until stop() has begun, so the later tasks are still pending when it does;
        // then takes a while more, which a stop() that did not wait would not see out.
        while (executor.running()) std::this_thread::sleep_for(1ms);
        std::this_thread::sleep_for(100ms);
        first_finished = true;
    });
    for (int i = 0; i < 10; ++i) executor.post([&] { ++later_ran; });
    first_started.get_future().wait();
    REQUIRE(executor.stop(10s));
    CHECK(first_finished);
    CHECK(later_ran == 0);
    executor.post([&] { ++later_ran; });  // ignored once stopped
    CHECK(later_ran == 0);
}

TEST_CASE("stop() gives up on a task that does not finish in time and and says so") {
    auto executor = std::make_unique<Executor>();
    executor->start();
    auto release = std::make_shared<std::promise<void>>();
    auto released = release->get_future().share();
    std::promise<void> started;
    executor->post([released, &started] {
        started.set_value();
        released.wait();
        std::this_thread::sleep_for(50ms);  // most likely still here when the destructor stops again
    });
    started.get_future().wait();
    CHECK_FALSE(executor->stop(50ms));
    release->set_value();
    // The destructor stops again: it waits for the detached thread to leave, and neither
    // joins nor detaches it a second time (which would terminate).
    executor.reset();
}

TEST_CASE("an executor stopped from its own task can be destroyed from another thread") {
    auto executor = std::make_unique<Executor>();
    executor->start();
    std::promise<bool> stopped;
    executor->post([&] {
        stopped.set_value(executor->stop());
        std::this_thread::sleep_for(50ms);  // most likely still here when the destructor stops again
    });
    CHECK(stopped.get_future().get());
    executor.reset();  // its thread was detached by the first stop(); this one waits for it
}

TEST_CASE("a timer ticks periodically and stops with the executor") {
    Executor executor;
    executor.start();
    std::atomic<int> ticks{0};
    const auto began = std::chrono::steady_clock::now();
    executor.every(10ms, [&] { ++ticks; });
    // Waits for the ticks, however slow the machine; the deadline only bounds a hang.
    const auto deadline = began + 10s;
    while (ticks < 5 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
    REQUIRE(executor.stop());
    const auto elapsed = std::chrono::steady_clock::now() - began;
    const int seen = ticks;
    CHECK(seen >= 5);
    // Tick k runs no earlier than k periods after every(): never more ticks than periods passed.
    CHECK(seen <= elapsed / 10ms);
    std::this_thread::sleep_for(50ms);
    CHECK(ticks == seen);
}

TEST_CASE("a task that throws is reported and the executor keeps going") {
    Executor executor;
    std::promise<std::string> reported;
    executor.set_error_handler([&](const std::string& what) { reported.set_value(what); });
    executor.start();
    std::promise<void> after;
    executor.post([] { throw std::runtime_error("boom"); });
    executor.post([&] { after.set_value(); });
    CHECK(reported.get_future().get() == "boom");
    CHECK(after.get_future().wait_for(1s) == std::future_status::ready);
}

TEST_CASE("a full queue drops its oldest task and counts it") {
    Executor executor(3);
    executor.start();
    Blocked blocked(executor);
    std::atomic<int> ran{0};
    for (int i = 0; i < 5; ++i) executor.post([&] { ++ran; });
    CHECK(executor.dropped() == 2);
    std::promise<void> done;
    executor.post([&] { done.set_value(); });  // the queue is still full: one more is dropped
    CHECK(executor.dropped() == 3);
    blocked.release();
    done.get_future().wait();
    CHECK(ran == 2);  // of the five, the last two
}

TEST_CASE("a due timer runs even while tasks keep arriving") {
    Executor executor;
    executor.start();
    std::atomic<int> ticks{0};
    std::atomic<bool> flooding{true};
    executor.every(5ms, [&] { ++ticks; });
    std::function<void()> busy = [&] {
        std::this_thread::sleep_for(1ms);
        if (flooding) executor.post(busy);  // the queue never empties
    };
    executor.post(busy);
    executor.post(busy);
    // The two keep a task queued at all times: starved, the timer would never tick. The
    // deadline only bounds a hang.
    const auto deadline = std::chrono::steady_clock::now() + 10s;
    while (ticks < 5 && std::chrono::steady_clock::now() < deadline) std::this_thread::sleep_for(1ms);
    flooding = false;
    REQUIRE(executor.stop());
    CHECK(ticks >= 5);
}

TEST_CASE("a dropped task is reported to the drop handler") {
    Executor executor(1);
    std::atomic<uint64_t> reported{0};
    executor.set_drop_handler([&](uint64_t dropped) { reported = dropped; });
    executor.start();
    Blocked blocked(executor);
    executor.post([] {});
    executor.post([] {});
    CHECK(reported == 1);
}

TEST_CASE("a simulated timer follows the clock it is given: every 25 steps of 10 ms for 250 ms") {
    Executor executor;
    executor.start();
    std::mutex mutex;
    std::vector<int64_t> fired;
    std::atomic<int64_t> now{1'000'000};
    executor.every_simulated(250ms, now, [&] {
        std::lock_guard lock(mutex);
        fired.push_back(now);
    });
    CHECK(executor.next_simulated_due() == 1'250'000);
    for (int step = 1; step <= 100; ++step) {
        now = 1'000'000 + step * 10'000;
        executor.advance_to(now);
        // Each advance runs before the next: wait for it as the bus would pace a lockstep run.
        std::promise<void> done;
        executor.post([&] { done.set_value(); });
        done.get_future().wait();
    }
    REQUIRE(executor.stop());
    CHECK(fired == std::vector<int64_t>{1'250'000, 1'500'000, 1'750'000, 2'000'000});
}

TEST_CASE("a simulated timer waits while the clock stands still, skips what a jump missed, and follows it back") {
    Executor executor;
    executor.start();
    std::atomic<int> ticks{0};
    executor.every_simulated(100ms, 0, [&] { ++ticks; });  // no time yet: counts from the first advance
    CHECK(executor.next_simulated_due() == INT64_MIN);   // so the clock must tell it
    auto advance = [&](int64_t utime) {
        executor.advance_to(utime);
        std::promise<void> done;
        executor.post([&] { done.set_value(); });
        done.get_future().wait();
    };
    advance(5'000'000);
    for (int i = 0; i < 10; ++i) advance(5'000'000);  // a paused simulation
    CHECK(ticks == 0);
    advance(5'100'000);
    CHECK(ticks == 1);
    advance(9'000'000);  // a jump of 39 periods: one tick, not 39
    CHECK(ticks == 2);
    CHECK(executor.next_simulated_due() == 9'100'000);
    advance(1'000'000);  // a restarted simulator: the timer counts from there
    advance(1'100'000);
    CHECK(ticks == 3);
    REQUIRE(executor.stop());
}

// The work-in-flight token a task is posted with (every queued message's) ends after the task
// has run, on the executor's thread, or when the task is dropped unrun.
TEST_CASE("a task's work-in-flight token ends after the task has run, or when it is dropped") {
    diddy::runtime::WorkInFlight work;
    Executor executor(1);
    executor.start();
    std::promise<void> release;
    auto released = release.get_future().share();
    std::promise<void> blocking;
    std::atomic<std::size_t> in_flight_while_running{0};
    executor.post(
        [&] {
            in_flight_while_running = work.in_flight();
            blocking.set_value();
            released.wait();
        },
        work.begin());
    blocking.get_future().wait();
    CHECK(in_flight_while_running == 1);  // its own token, while it runs
    executor.post([] {}, work.begin());   // queued
    CHECK(work.in_flight() == 2);
    executor.post([] {}, work.begin());   // the queue holds one: the one before is dropped, its token ends
    CHECK(executor.dropped() == 1);
    CHECK(work.in_flight() == 2);

    std::promise<std::thread::id> idle_on;
    work.when_idle(work.new_waiter(), [&] { idle_on.set_value(std::this_thread::get_id()); });
    release.set_value();
    auto idle = idle_on.get_future();
    REQUIRE(idle.wait_for(5s) == std::future_status::ready);
    CHECK(idle.get() != std::this_thread::get_id());  // the last ended on the executor's thread
    CHECK(work.in_flight() == 0);
    executor.stop();
}

// A message is queued as a task would be (ComponentInstance::subscribe_raw posts every one this
// way): in order among the tasks, under the same limit, its token and bytes given back when its
// handler has run or when it is dropped unrun.
TEST_CASE("an executor delivers a queued message in order with its tasks, and a dropped one gives back its bytes") {
    diddy::runtime::WorkInFlight work;
    auto queued = std::make_shared<std::atomic<std::size_t>>(0);
    std::vector<std::string> order;  // on the executor's thread only
    auto subscription = std::make_shared<const diddy::host::QueuedMessage::Subscription>(
        diddy::host::QueuedMessage::Subscription{"DIDDY_MEASUREMENT",
                                                 [&](const diddy::RawMessage& message) {
                                                     order.push_back(message.channel + " " +
                                                                     std::string(static_cast<const char*>(message.data),
                                                                                 message.size));
                                                 },
                                                 queued});
    using diddy::host::QueuedMessage;
    Executor executor(2);
    executor.start();
    Blocked blocked(executor);
    executor.post(QueuedMessage::copy(subscription, "first", 5), work.begin());
    executor.post([&] { order.push_back("a task"); });
    CHECK(queued->load() == 5);
    CHECK(work.in_flight() == 1);
    executor.post(QueuedMessage::copy(subscription, "third", 5), work.begin());  // the first is dropped
    CHECK(executor.dropped() == 1);
    CHECK(queued->load() == 5);
    CHECK(work.in_flight() == 1);

    std::promise<void> done;
    executor.post([&] { done.set_value(); });  // the queue holds two: the task before is dropped
    blocked.release();
    REQUIRE(done.get_future().wait_for(5s) == std::future_status::ready);
    CHECK(order == std::vector<std::string>{"DIDDY_MEASUREMENT third"});
    CHECK(queued->load() == 0);
    CHECK(work.in_flight() == 0);
    executor.stop();
}
