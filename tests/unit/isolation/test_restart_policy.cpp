// When a crashed isolated instance is restarted (core/host/isolation/restart_policy.hpp),
// and how a child's end reads (describe_exit).

#include "isolation/child_process.hpp"
#include "isolation/restart_policy.hpp"

#include <catch2/catch.hpp>

#include <csignal>

using namespace diddy::host::isolation;
using namespace std::chrono_literals;
using Clock = RestartPolicy::Clock;

namespace {

RestartSettings settings(int limit, std::chrono::milliseconds delay, std::chrono::milliseconds delay_max,
                         std::chrono::milliseconds stable_after = 10s) {
    RestartSettings restart;
    restart.limit = limit;
    restart.delay = delay;
    restart.delay_max = delay_max;
    restart.stable_after = stable_after;
    return restart;
}

}  // namespace

TEST_CASE("restart policy: the delay doubles with every crash in a row up to restart_delay_max_ms") {
    RestartPolicy policy(settings(10, 50ms, 500ms));
    auto now = Clock::now();
    std::vector<long> delays;
    for (int i = 0; i < 7; ++i) {
        policy.started(now);
        now += 10ms;  // a short run: the row goes on
        const auto delay = policy.crashed(now);
        REQUIRE(delay);
        delays.push_back(static_cast<long>(delay->count()));
    }
    CHECK(delays == std::vector<long>{50, 100, 200, 400, 500, 500, 500});
    CHECK(policy.in_a_row() == 7);
}

TEST_CASE("restart policy: the defaults are 50 ms doubling to 5 s and 5 restarts") {
    RestartPolicy policy;
    CHECK(policy.settings().limit == 5);
    CHECK(policy.settings().delay == 50ms);
    CHECK(policy.settings().delay_max == 5000ms);
    CHECK(policy.settings().stable_after == 10000ms);
    const auto now = Clock::now();
    CHECK(policy.crashed(now) == 50ms);
    CHECK(policy.crashed(now) == 100ms);
}

TEST_CASE("restart policy: past restart_limit crashes in a row there is no restart") {
    RestartPolicy policy(settings(3, 50ms, 5000ms));
    const auto now = Clock::now();
    CHECK(policy.crashed(now) == 50ms);
    CHECK(policy.crashed(now) == 100ms);
    CHECK(policy.crashed(now) == 200ms);
    CHECK_FALSE(policy.crashed(now).has_value());
    CHECK_FALSE(policy.crashed(now).has_value());

    RestartPolicy never(settings(0, 50ms, 5000ms));
    CHECK_FALSE(never.crashed(now).has_value());
}

TEST_CASE("restart policy: a run longer than stable_after ends the row") {
    RestartPolicy policy(settings(2, 50ms, 5000ms, 1000ms));
    auto now = Clock::now();
    CHECK(policy.crashed(now) == 50ms);
    policy.started(now);
    now += 999ms;  // not quite stable
    CHECK(policy.crashed(now) == 100ms);
    policy.started(now);
    now += 1000ms;  // stable: this crash is the first of a new row
    CHECK(policy.crashed(now) == 50ms);
    CHECK(policy.in_a_row() == 1);
    CHECK(policy.crashed(now) == 100ms);  // no run in between: the row goes on
    CHECK_FALSE(policy.crashed(now).has_value());
}

TEST_CASE("restart policy: reset() ends the row and restarts() counts the life") {
    RestartPolicy policy(settings(2, 50ms, 5000ms));
    const auto now = Clock::now();
    CHECK(policy.crashed(now) == 50ms);
    policy.restarted();
    CHECK(policy.crashed(now) == 100ms);
    policy.restarted();
    CHECK_FALSE(policy.crashed(now).has_value());
    policy.reset();  // a user's start
    CHECK(policy.in_a_row() == 0);
    CHECK(policy.crashed(now) == 50ms);
    CHECK(policy.restarts() == 2);  // not reset: it counts the restarts in the instance's life
}

TEST_CASE("describe_exit: a signal by number and name and an exit code and 127 as a program that did not run") {
    // Wait statuses as Linux makes them: the signal in the low 7 bits, an exit code in the next 8.
    const std::string segv = describe_exit(SIGSEGV);
    CHECK_THAT(segv, Catch::StartsWith("was killed by signal 11 (SIGSEGV: "));
    CHECK_THAT(describe_exit(SIGABRT), Catch::Contains("signal 6 (SIGABRT"));
    CHECK_THAT(describe_exit(SIGKILL), Catch::Contains("signal 9 (SIGKILL"));
    CHECK(describe_exit(3 << 8) == "exited with code 3");
    CHECK(describe_exit(0) == "exited with code 0");
    CHECK(describe_exit(127 << 8) == "exited with code 127 (its program could not be run)");
}
