// WorkInFlight on its own: tokens, when_idle() and forget(), on one thread and across threads.

#include "work_in_flight.hpp"

#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <deque>
#include <functional>
#include <future>
#include <memory>
#include <thread>
#include <vector>

using diddy::runtime::WorkInFlight;
using namespace std::chrono_literals;

TEST_CASE("work in flight: when_idle with nothing in flight calls back at once on the calling thread", "[work_in_flight]") {
    WorkInFlight work;
    CHECK(work.in_flight() == 0);
    int calls = 0;
    std::thread::id called_on;
    work.when_idle(work.new_waiter(), [&] {
        ++calls;
        called_on = std::this_thread::get_id();
    });
    CHECK(calls == 1);
    CHECK(called_on == std::this_thread::get_id());
}

TEST_CASE("work in flight: when_idle with tokens in flight calls back once when the last one ends", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token first = work.begin();
    WorkInFlight::Token second = work.begin();
    CHECK(work.in_flight() == 2);
    int calls = 0;
    work.when_idle(work.new_waiter(), [&] { ++calls; });
    CHECK(calls == 0);
    first.reset();
    CHECK(work.in_flight() == 1);
    CHECK(calls == 0);
    second.reset();
    CHECK(work.in_flight() == 0);
    CHECK(calls == 1);

    // Called once: more work that comes and goes does not call it again.
    WorkInFlight::Token third = work.begin();
    third.reset();
    CHECK(calls == 1);
}

TEST_CASE("work in flight: work begun after when_idle was asked is waited for too", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token first = work.begin();
    int calls = 0;
    work.when_idle(work.new_waiter(), [&] { ++calls; });
    WorkInFlight::Token handed_on = work.begin();  // a handler publishing before its own token goes
    first.reset();
    CHECK(calls == 0);
    handed_on.reset();
    CHECK(calls == 1);
}

TEST_CASE("work in flight: every waiter's callbacks run when the work ends", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token token = work.begin();
    const auto a = work.new_waiter();
    const auto b = work.new_waiter();
    CHECK(a != b);
    std::vector<int> calls;
    work.when_idle(a, [&] { calls.push_back(1); });
    work.when_idle(b, [&] { calls.push_back(2); });
    work.when_idle(a, [&] { calls.push_back(3); });
    token.reset();
    REQUIRE(calls.size() == 3);
    CHECK(calls == std::vector<int>{1, 2, 3});
}

TEST_CASE("work in flight: a callback may ask when_idle again and is called at once", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token token = work.begin();
    const auto waiter = work.new_waiter();
    int inner = 0;
    work.when_idle(waiter, [&] { work.when_idle(waiter, [&] { ++inner; }); });
    token.reset();
    CHECK(inner == 1);
}

TEST_CASE("work in flight: the last token ending on another thread calls back on that thread", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token token = work.begin();
    std::promise<std::thread::id> called_on;
    auto called = called_on.get_future();
    std::atomic<int> calls{0};
    work.when_idle(work.new_waiter(), [&] {
        ++calls;
        called_on.set_value(std::this_thread::get_id());
    });

    std::promise<std::thread::id> ender_id;
    std::thread ender([&, token = std::move(token)]() mutable {
        ender_id.set_value(std::this_thread::get_id());
        token.reset();
    });
    const std::thread::id ender_thread = ender_id.get_future().get();
    REQUIRE(called.wait_for(2s) == std::future_status::ready);
    ender.join();
    CHECK(called.get() == ender_thread);
    CHECK(calls == 1);
    CHECK(work.in_flight() == 0);
}

TEST_CASE("work in flight: tokens ended by many threads call back once after the very last", "[work_in_flight]") {
    WorkInFlight work;
    constexpr int kThreads = 8;
    constexpr int kTokensEach = 1000;
    std::vector<std::vector<WorkInFlight::Token>> tokens(kThreads);
    for (auto& each : tokens) {
        for (int i = 0; i < kTokensEach; ++i) each.push_back(work.begin());
    }
    CHECK(work.in_flight() == std::size_t{kThreads * kTokensEach});
    std::atomic<int> calls{0};
    std::atomic<std::size_t> in_flight_when_called{12345};
    work.when_idle(work.new_waiter(), [&] {
        in_flight_when_called = work.in_flight();
        ++calls;
    });

    std::promise<void> go;
    std::shared_future<void> started = go.get_future().share();
    std::vector<std::thread> threads;
    for (auto& each : tokens) {
        threads.emplace_back([&each, started] {
            started.wait();
            for (auto& token : each) token.reset();
        });
    }
    CHECK(calls == 0);
    go.set_value();
    for (auto& thread : threads) thread.join();
    CHECK(calls == 1);
    CHECK(in_flight_when_called == 0);
    CHECK(work.in_flight() == 0);
}

TEST_CASE("work in flight: forget drops a waiter's pending callbacks and only that waiter's", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token token = work.begin();
    const auto forgotten = work.new_waiter();
    const auto kept = work.new_waiter();
    int forgotten_calls = 0;
    int kept_calls = 0;
    work.when_idle(forgotten, [&] { ++forgotten_calls; });
    work.when_idle(kept, [&] { ++kept_calls; });
    work.when_idle(forgotten, [&] { ++forgotten_calls; });
    work.forget(forgotten);
    token.reset();
    CHECK(forgotten_calls == 0);
    CHECK(kept_calls == 1);

    // A forgotten waiter may ask again: forget() is not forever.
    WorkInFlight::Token again = work.begin();
    work.when_idle(forgotten, [&] { ++forgotten_calls; });
    again.reset();
    CHECK(forgotten_calls == 1);
}

TEST_CASE("work in flight: forget waits for a callback of that waiter that is running", "[work_in_flight]") {
    WorkInFlight work;
    WorkInFlight::Token token = work.begin();
    const auto waiter = work.new_waiter();
    std::promise<void> entered;
    std::promise<void> release;
    std::shared_future<void> released = release.get_future().share();
    std::atomic<bool> callback_done{false};
    work.when_idle(waiter, [&, released] {
        entered.set_value();
        released.wait();
        callback_done = true;
    });
    std::thread ender([token = std::move(token)]() mutable { token.reset(); });
    REQUIRE(entered.get_future().wait_for(2s) == std::future_status::ready);

    auto forgot = std::async(std::launch::async, [&] {
        work.forget(waiter);
        return callback_done.load();
    });
    // While the callback runs, forget() must not return (a bounded look: it may only pass wrongly).
    CHECK(forgot.wait_for(100ms) == std::future_status::timeout);
    release.set_value();
    REQUIRE(forgot.wait_for(2s) == std::future_status::ready);
    CHECK(forgot.get());  // the callback had finished when forget() returned
    ender.join();
}

TEST_CASE("work in flight: a token moved from place to place ends once, where it last is", "[work_in_flight]") {
    WorkInFlight work;
    int calls = 0;
    WorkInFlight::Token original = work.begin();
    WorkInFlight::Token moved = std::move(original);
    CHECK_FALSE(original);
    CHECK(moved);
    std::vector<WorkInFlight::Token> queue;
    queue.push_back(std::move(moved));
    WorkInFlight::Token other = work.begin();
    other = std::move(queue.back());  // other's own work ends here; the moved one lives on
    CHECK(work.in_flight() == 1);
    work.when_idle(work.new_waiter(), [&] { ++calls; });
    original.reset();  // moved from: nothing to end
    moved = {};
    queue.clear();
    CHECK(work.in_flight() == 1);
    CHECK(calls == 0);
    other.reset();
    CHECK(work.in_flight() == 0);
    CHECK(calls == 1);
    other.reset();  // once only
    CHECK(calls == 1);
}

TEST_CASE("work in flight: a token held in a queue that is dropped unrun still ends", "[work_in_flight]") {
    WorkInFlight work;
    int calls = 0;
    {
        std::deque<WorkInFlight::Token> queue;
        queue.push_back(work.begin());
        queue.push_back(work.begin());
        work.when_idle(work.new_waiter(), [&] { ++calls; });
        CHECK(work.in_flight() == 2);
    }
    CHECK(work.in_flight() == 0);
    CHECK(calls == 1);
}

// end() takes no lock unless it reaches 0 with a waiter; forget() must still be final. One
// thread ends the work (its last end reaches 0 with the waiter's callback pending), the other
// forgets the waiter at the same time. Whichever wins: once forget() has returned, no callback
// of the waiter starts, and one that had started has finished.
TEST_CASE("work in flight: no callback after forget, with forget racing the last end on another thread",
          "[work_in_flight]") {
    int called = 0;
    int forgotten_first = 0;
    for (int round = 0; round < 2000; ++round) {
        WorkInFlight work;
        const auto waiter = work.new_waiter();
        std::atomic<bool> forget_returned{false};
        std::atomic<int> running{0};
        std::atomic<int> after_forget{0};
        std::atomic<int> calls{0};
        std::vector<WorkInFlight::Token> tokens;
        for (int i = 0; i < 3; ++i) tokens.push_back(work.begin());
        work.when_idle(waiter, [&] {
            ++running;
            if (forget_returned.load()) ++after_forget;
            for (int i = 0; i < 20; ++i) std::this_thread::yield();  // a window for forget() to pass wrongly
            ++calls;
            --running;
        });

        std::promise<void> go;
        std::shared_future<void> started = go.get_future().share();
        std::thread ender([&tokens, started] {
            started.wait();
            tokens.clear();  // the last of the three reaches 0
        });
        go.set_value();
        for (int spin = 0; spin < round % 50; ++spin) std::this_thread::yield();  // at varied points
        work.forget(waiter);
        const int running_when_forgotten = running.load();
        forget_returned = true;
        ender.join();
        CHECK(running_when_forgotten == 0);
        CHECK(after_forget.load() == 0);
        CHECK(calls.load() <= 1);
        CHECK(work.in_flight() == 0);
        called += calls.load();
        forgotten_first += calls.load() == 0 ? 1 : 0;
    }
    // Both orders happen on a machine with two cores or more; either is correct.
    UNSCOPED_INFO("the callback ran in " << called << " rounds, forget() came first in " << forgotten_first);
    SUCCEED();
}

TEST_CASE("work in flight: a token may outlive its WorkInFlight", "[work_in_flight]") {
    auto work = std::make_unique<WorkInFlight>();
    WorkInFlight::Token leaked = work->begin();  // as a wedged component's task would keep it
    WorkInFlight::Token other = work->begin();
    int calls = 0;
    work->when_idle(work->new_waiter(), [&] { ++calls; });
    work.reset();
    other.reset();
    leaked.reset();  // ends against state that is still there (run under ASan to see it)
    CHECK(calls == 1);  // as before: a waiter not forgotten is called when its work ends
    SUCCEED("no use after free");
}
