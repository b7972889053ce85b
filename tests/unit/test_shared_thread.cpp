// Executors that share one thread (shared_thread.hpp): the guarantees a thread of one's own
// gave each component, kept on one thread, and the handoff of one that blocks it.
#include "executor.hpp"
#include "shared_thread.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <future>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

using diddy::host::Executor;
using diddy::host::SharedThread;
using namespace std::chrono_literals;

namespace {

// What ran, in order, from any thread.
struct Trace {
    void add(std::string what) {
        std::lock_guard lock(mutex);
        entries.push_back(std::move(what));
    }
    std::vector<std::string> snapshot() {
        std::lock_guard lock(mutex);
        return entries;
    }
    std::mutex mutex;
    std::vector<std::string> entries;
};

// Waits on `executor`'s thread until everything posted before has run.
void drain(Executor& executor) {
    std::promise<void> done;
    executor.post([&] { done.set_value(); });
    done.get_future().wait();
}

// Whether a task posted to `executor` now runs, within a bound that only a hang reaches (the
// task owns what it sets, so a late run after a failed check touches nothing freed).
bool runs_again(Executor& executor) {
    auto done = std::make_shared<std::promise<void>>();
    auto ran = done->get_future();
    executor.post([done] { done->set_value(); });
    return ran.wait_for(std::chrono::seconds(10)) == std::future_status::ready;
}

std::thread::id thread_of(Executor& executor) {
    std::promise<std::thread::id> id;
    executor.post([&] { id.set_value(std::this_thread::get_id()); });
    return id.get_future().get();
}

}  // namespace

TEST_CASE("executors on a shared thread run their work on that one thread, each in its own order") {
    SharedThread shared;
    Executor a(10000, &shared), b(10000, &shared);
    a.start();
    b.start();
    const auto thread = thread_of(a);
    CHECK(thread != std::this_thread::get_id());
    CHECK(thread_of(b) == thread);
    std::vector<int> order_a, order_b;  // touched only on the shared thread
    for (int i = 0; i < 100; ++i) {
        a.post([&order_a, i] { order_a.push_back(i); });
        b.post([&order_b, i] { order_b.push_back(i); });
    }
    drain(a);
    drain(b);
    REQUIRE(order_a.size() == 100);
    REQUIRE(order_b.size() == 100);
    for (int i = 0; i < 100; ++i) {
        CHECK(order_a[i] == i);
        CHECK(order_b[i] == i);
    }
    CHECK(shared.handoffs() == 0);
}

TEST_CASE("the shared thread takes one piece of work from each executor in turn, in the order they started") {
    SharedThread shared;
    Executor first(10000, &shared), second(10000, &shared), third(10000, &shared);
    first.start();
    second.start();
    third.start();
    Trace trace;
    std::promise<void> done;
    // Posted from a task on the shared thread, so that all of it waits before the drain looks:
    // the order that follows is the drain's alone, not the posting's timing.
    first.post([&] {
        for (int i = 1; i <= 2; ++i) {
            third.post([&trace, i] { trace.add("third " + std::to_string(i)); });
            second.post([&trace, i] { trace.add("second " + std::to_string(i)); });
            first.post([&trace, i] { trace.add("first " + std::to_string(i)); });
        }
        third.post([&] { done.set_value(); });
    });
    done.get_future().wait();
    // The pass that ran the posting task goes on to second and third; then pass after pass.
    CHECK(trace.snapshot() == std::vector<std::string>{"second 1", "third 1", "first 1", "second 2", "third 2",
                                                       "first 2"});
}

TEST_CASE("on a shared thread an executor's due timer goes before its queued tasks") {
    SharedThread shared;
    Executor executor(10000, &shared);
    executor.start();
    Trace trace;
    std::promise<void> done;
    executor.post([&] {
        executor.after(0us, [&] { trace.add("timer"); });
        executor.post([&] { trace.add("task"); });
        executor.post([&] { done.set_value(); });
    });
    done.get_future().wait();
    CHECK(trace.snapshot() == std::vector<std::string>{"timer", "task"});
}

TEST_CASE("a periodic timer on a shared thread ticks while nothing is posted") {
    SharedThread shared;
    Executor executor(10000, &shared);
    executor.start();
    std::atomic<int> ticks{0};
    std::promise<void> three;
    executor.every(2ms, [&] {
        if (++ticks == 3) three.set_value();
    });
    CHECK(three.get_future().wait_for(10s) == std::future_status::ready);
    REQUIRE(executor.stop());
}

TEST_CASE("a task that throws on a shared thread is reported to its own executor, and the others go on") {
    SharedThread shared;
    Executor thrower(10000, &shared), other(10000, &shared);
    std::vector<std::string> errors_thrower, errors_other;  // on the shared thread
    thrower.set_error_handler([&](const std::string& what) { errors_thrower.push_back(what); });
    other.set_error_handler([&](const std::string& what) { errors_other.push_back(what); });
    thrower.start();
    other.start();
    thrower.post([] { throw std::runtime_error("bad message"); });
    std::atomic<bool> other_ran{false};
    other.post([&] { other_ran = true; });
    drain(thrower);
    drain(other);
    CHECK(errors_thrower == std::vector<std::string>{"bad message"});
    CHECK(errors_other.empty());
    CHECK(other_ran);
    CHECK(runs_again(thrower));
}

TEST_CASE("stopping one executor of a shared thread waits for its running task, drops its queue, spares the others") {
    SharedThread shared;
    Executor stopped(10000, &shared), other(10000, &shared);
    stopped.start();
    other.start();
    std::promise<void> started;
    std::atomic<bool> finished{false};
    std::atomic<int> later_ran{0};
    stopped.post([&] {
        started.set_value();
        // Until stop() has begun (it cannot finish before this task does), then a while more.
        while (stopped.running()) std::this_thread::sleep_for(1ms);
        std::this_thread::sleep_for(20ms);
        finished = true;
    });
    for (int i = 0; i < 10; ++i) stopped.post([&] { ++later_ran; });
    started.get_future().wait();
    REQUIRE(stopped.stop(10s));
    CHECK(finished);
    CHECK(later_ran == 0);
    stopped.post([&] { ++later_ran; });  // ignored once stopped
    CHECK(runs_again(other));
    CHECK(later_ran == 0);
}

TEST_CASE("an executor stopped from its own task on a shared thread drops the rest, and the others go on") {
    SharedThread shared;
    auto stopped = std::make_unique<Executor>(10000, &shared);
    Executor other(10000, &shared);
    stopped->start();
    other.start();
    std::atomic<int> later_ran{0};
    std::promise<bool> stop_result;
    stopped->post([&] { stop_result.set_value(stopped->stop()); });
    for (int i = 0; i < 10; ++i) stopped->post([&] { ++later_ran; });
    CHECK(stop_result.get_future().get());
    drain(other);  // the shared thread has gone past the stopping task
    stopped.reset();  // from this thread, as the host destroys it
    CHECK(later_ran == 0);
    CHECK(runs_again(other));
}

TEST_CASE("an executor started again on a shared thread joins it anew, last in the order") {
    SharedThread shared;
    Executor first(10000, &shared), second(10000, &shared);
    first.start();
    second.start();
    REQUIRE(first.stop());
    first.start();
    Trace trace;
    std::promise<void> done;
    second.post([&] {
        first.post([&] { trace.add("first"); });
        second.post([&] { trace.add("second"); });
        first.post([&] { done.set_value(); });
    });
    done.get_future().wait();
    // After the posting task (second's), the pass goes on to first, which now comes after it.
    CHECK(trace.snapshot() == std::vector<std::string>{"first", "second"});
}

TEST_CASE("an executor whose task blocks the shared thread gets a thread of its own, and the others go on") {
    SharedThread shared(20ms);
    Executor blocker(10000, &shared), other(10000, &shared);
    std::promise<std::chrono::milliseconds> handed_off;
    blocker.set_handoff_handler([&](std::chrono::milliseconds blocked) { handed_off.set_value(blocked); });
    blocker.start();
    other.start();
    const auto shared_thread = thread_of(other);
    std::promise<void> release;
    auto released = release.get_future().share();
    std::promise<void> blocking;
    blocker.post([&, released] {
        blocking.set_value();
        released.wait();
    });
    blocking.get_future().wait();
    // The other executor's work runs while the blocker blocks, on a new shared thread.
    auto handoff = handed_off.get_future();
    REQUIRE(handoff.wait_for(10s) == std::future_status::ready);
    CHECK(handoff.get() >= 20ms);
    CHECK(shared.handoffs() == 1);
    std::promise<void> other_ran;
    other.post([&] { other_ran.set_value(); });
    CHECK(other_ran.get_future().wait_for(10s) == std::future_status::ready);
    const auto drain_now = thread_of(other);
    CHECK(drain_now != shared_thread);
    // Released, the blocker goes on, on the thread it blocked: its own from now on.
    release.set_value();
    CHECK(thread_of(blocker) == shared_thread);
    REQUIRE(blocker.stop());
    REQUIRE(other.stop());
    CHECK(shared.safe_to_destroy());
}

TEST_CASE("stopping an executor that blocks a shared thread waits for it on its own thread once handed off") {
    SharedThread shared(20ms);
    Executor blocker(10000, &shared), other(10000, &shared);
    blocker.start();
    other.start();
    std::promise<void> release;
    auto released = release.get_future().share();
    std::promise<void> blocking;
    std::atomic<bool> finished{false};
    blocker.post([&, released] {
        blocking.set_value();
        released.wait();
        finished = true;
    });
    blocking.get_future().wait();
    std::thread releaser([&] {
        // Let the watchdog hand it off first: the other executor runs again once it has.
        std::promise<void> other_ran;
        other.post([&] { other_ran.set_value(); });
        other_ran.get_future().wait();
        release.set_value();
    });
    CHECK(blocker.stop(10s));
    CHECK(finished);
    releaser.join();
    CHECK(shared.handoffs() == 1);
    REQUIRE(other.stop());
    CHECK(shared.safe_to_destroy());
}

TEST_CASE("a task's work-in-flight token on a shared thread ends after the task has run, or when it is dropped") {
    diddy::runtime::WorkInFlight work;
    SharedThread shared;
    Executor executor(10000, &shared);
    executor.start();
    std::promise<std::size_t> in_flight_while_running;
    executor.post([&] { in_flight_while_running.set_value(work.in_flight()); }, work.begin());
    CHECK(in_flight_while_running.get_future().get() == 1);
    drain(executor);
    CHECK(work.in_flight() == 0);
    std::promise<void> stopping;
    executor.post([&] {
        stopping.set_value();
        while (executor.running()) std::this_thread::sleep_for(1ms);
    });
    executor.post([] {}, work.begin());
    stopping.get_future().wait();
    CHECK(work.in_flight() == 1);
    REQUIRE(executor.stop());
    CHECK(work.in_flight() == 0);  // dropped with the queue
}

TEST_CASE("an executor stopped during a pass of the shared thread keeps the others' turns in that pass") {
    SharedThread shared;
    Executor first(10000, &shared), second(10000, &shared), third(10000, &shared);
    first.start();
    second.start();
    third.start();
    // A task of `poster` posts to one executor, then another, then stops first: what runs after.
    const auto after_stop = [&](Executor& poster, Executor& one, std::string one_name, Executor& other,
                                std::string other_name) {
        Trace trace;
        std::atomic<int> ran{0};
        std::promise<void> done;
        std::atomic<bool> stopped{false};
        const auto record = [&](std::string name) {
            trace.add(std::move(name));
            if (++ran == 2) done.set_value();
        };
        poster.post([&] {
            one.post([&] { record(one_name); });
            other.post([&] { record(other_name); });
            stopped = first.stop();
        });
        done.get_future().wait();
        CHECK(stopped);
        return trace.snapshot();
    };
    SECTION("stopped from the task of one after it") {
        // first stands before second: the pass goes on to third, as it would have without the
        // stop, and second's next task waits for the next pass.
        CHECK(after_stop(second, second, "second", third, "third") == std::vector<std::string>{"third", "second"});
    }
    SECTION("stopped from its own task") {
        // The pass goes on to second, the next in the order, then third.
        CHECK(after_stop(first, third, "third", second, "second") == std::vector<std::string>{"second", "third"});
    }
}

TEST_CASE("an executor that leaves the shared thread during a pass makes the drain skip no other one") {
    // A leave() erases its executor from the order while the drain may be visiting the one
    // before, or that one itself: the drain must still visit the next one in that pass, or
    // the next one's queued task waits for a wake-up that need not come. The leaving one has
    // many timers, none of them due, so that its visit takes long enough for the leave to hit
    // it often; many rounds make a hit certain. Each round's timeout only bounds the hang.
    SharedThread shared;
    for (int round = 0; round < 2000; ++round) {
        auto leaving = std::make_unique<Executor>(10000, &shared);
        Executor next(10000, &shared);
        leaving->start();
        next.start();
        for (int i = 0; i < 200; ++i) leaving->every(1h, [] {});
        std::promise<void> go;
        auto going = go.get_future().share();
        std::thread stopper([&, going] {
            going.wait();
            leaving->stop();
        });
        std::promise<void> ran;
        go.set_value();
        next.post([&] { ran.set_value(); });
        const bool stranded = ran.get_future().wait_for(10s) != std::future_status::ready;
        stopper.join();
        REQUIRE_FALSE(stranded);
        REQUIRE(next.stop());
    }
}

TEST_CASE("a shared thread whose drain still runs the task of an executor that gave up stopping is unsafe to destroy") {
    // No handoff (its watchdog waits an hour): the blocked task keeps the drain. Destroying
    // the shared thread would join the drain, and so hang as long as that task runs.
    SharedThread shared(1h);
    Executor blocker(10000, &shared);
    blocker.start();
    std::promise<void> release;
    auto released = release.get_future().share();
    std::promise<void> blocking;
    blocker.post([&, released] {
        blocking.set_value();
        released.wait();
    });
    blocking.get_future().wait();
    CHECK_FALSE(blocker.stop(0ms));
    CHECK_FALSE(shared.safe_to_destroy());
    release.set_value();
    REQUIRE(blocker.stop(10s));
    CHECK(shared.safe_to_destroy());
}

TEST_CASE("an executor handed off from a shared thread stops only after its handoff handler has returned") {
    // The watchdog calls the handler unlocked, after the handoff; its owner frees what the
    // handler uses (the component) once stop() has returned. The handler here goes on until
    // stop() returns, which it must not do first, or for 200 ms: that bound can only make a build
    // with the bug pass, never fail a correct one (whose stop() waits those 200 ms).
    SharedThread shared(20ms);
    Executor blocker(10000, &shared);
    std::promise<void> entered;
    auto in_handler = entered.get_future().share();
    std::promise<void> task_ended;
    auto ended = task_ended.get_future().share();
    std::promise<void> stop_returned;
    auto stop_done = stop_returned.get_future().share();
    auto handler_returned = std::make_shared<std::atomic<bool>>(false);
    blocker.set_handoff_handler([&entered, ended, stop_done, handler_returned](std::chrono::milliseconds) {
        entered.set_value();
        ended.wait();
        stop_done.wait_for(200ms);
        *handler_returned = true;
    });
    blocker.start();
    blocker.post([&task_ended, in_handler] {
        in_handler.wait();  // blocks the shared thread until the watchdog hands it off
        task_ended.set_value();
    });
    in_handler.wait();
    REQUIRE(blocker.stop(10s));
    const bool handler_first = *handler_returned;
    stop_returned.set_value();
    CHECK(handler_first);
}
