// Which simulator's clock a host follows when two publish DIDDY_CLOCK
// (host/followed_simulator.hpp): the first it believed, until that one falls silent.

#include "followed_simulator.hpp"

#include <catch2/catch.hpp>

using diddy::host::FollowedSimulator;
using Verdict = FollowedSimulator::Verdict;
using namespace std::chrono_literals;

namespace {

const FollowedSimulator::TimePoint t0{};
const std::string first = "simulator (pid 100 on box)";
const std::string second = "simulator (pid 200 on box)";

// Following `first` since t0.
FollowedSimulator following_first() {
    FollowedSimulator simulators;
    REQUIRE(simulators.offer(first, t0) == Verdict::follow);
    REQUIRE_FALSE(simulators.believed(first, t0).has_value());
    return simulators;
}

}  // namespace

TEST_CASE("followed simulator: before any tick is believed, only the first sender heard may move the time") {
    // Two clocks in turn would never give the time follower three agreeing ticks in a row.
    FollowedSimulator simulators;
    CHECK(simulators.offer(first, t0) == Verdict::follow);
    CHECK(simulators.offer(second, t0) == Verdict::ignore);
    CHECK(simulators.offer(first, t0 + 10ms) == Verdict::follow);
    CHECK_FALSE(simulators.followed().has_value());
    CHECK(simulators.judged() == first);
    CHECK_FALSE(simulators.second(t0).has_value());
    // Until the first goes silent: then the other is offered.
    CHECK(simulators.offer(second, t0 + 10ms + 3s) == Verdict::follow);
    CHECK(simulators.judged() == second);
}

TEST_CASE("followed simulator: a second simulator's ticks are ignored, and it is named with the fix") {
    FollowedSimulator simulators = following_first();
    auto now = t0;
    for (int tick = 1; tick <= 10; ++tick) {
        now += 10ms;
        CHECK(simulators.offer(first, now) == Verdict::follow);
        const Verdict verdict = simulators.offer(second, now);
        CHECK(verdict == (tick < 3 ? Verdict::ignore : Verdict::ignore_second));
    }
    CHECK(simulators.followed() == first);
    const auto heard = simulators.second(now);
    REQUIRE(heard.has_value());
    CHECK(heard->followed == first);
    CHECK(heard->ignored == second);
    CHECK(heard->ignored_ticks == 8);
    const std::string problem = FollowedSimulator::problem(*heard, "udpm://239.255.76.67:7667?ttl=0");
    CHECK_THAT(problem, Catch::StartsWith("two simulators publish DIDDY_CLOCK on udpm://239.255.76.67:7667?ttl=0: "
                                          "this host follows simulator (pid 100 on box) (heard first) and ignores "
                                          "simulator (pid 200 on box)"));
    CHECK_THAT(problem, Catch::Contains("scripts/run-simulation.sh --name two --bus 7668 --panel-port 8081"));
    CHECK_THAT(problem, Catch::Contains("LCM_DEFAULT_URL=udpm://239.255.76.67:7668?ttl=0 diddy-ctl list"));
    // On another port, the bus it suggests is the next one.
    CHECK_THAT(FollowedSimulator::problem(*heard, "udpm://239.255.76.67:17701?ttl=0"), Catch::Contains("--bus 17702"));
}

TEST_CASE("followed simulator: a stray tick or two of another sender is no second simulator") {
    FollowedSimulator simulators = following_first();
    CHECK(simulators.offer("forged", t0 + 10ms) == Verdict::ignore);
    CHECK(simulators.offer("forged", t0 + 20ms) == Verdict::ignore);
    CHECK(simulators.offer(first, t0 + 30ms) == Verdict::follow);
    CHECK_FALSE(simulators.second(t0 + 30ms).has_value());
    // Nor are strays long apart: the count starts again after a silence.
    CHECK(simulators.offer(first, t0 + 2s) == Verdict::follow);
    CHECK(simulators.offer("forged", t0 + 3s) == Verdict::ignore);
    CHECK(simulators.offer(first, t0 + 3s) == Verdict::follow);
    CHECK_FALSE(simulators.second(t0 + 3s).has_value());
}

TEST_CASE("followed simulator: when the followed one falls silent, the next one believed is followed") {
    FollowedSimulator simulators = following_first();
    for (int tick = 1; tick <= 5; ++tick) simulators.offer(second, t0 + tick * 10ms);
    REQUIRE(simulators.second(t0 + 50ms).has_value());
    // Still followed at 2 s after its last tick; silent after that.
    CHECK(simulators.offer(second, t0 + 2s) == Verdict::ignore_second);
    CHECK(simulators.offer(second, t0 + 2s + 10ms) == Verdict::follow);
    CHECK_FALSE(simulators.second(t0 + 2s + 10ms).has_value());  // the followed one is gone: no second
    CHECK(simulators.believed(second, t0 + 2s + 10ms) == first);
    CHECK(simulators.followed() == second);
    // The first one back is the second simulator now.
    for (int tick = 1; tick <= 3; ++tick) CHECK(simulators.offer(first, t0 + 2s + tick * 20ms) != Verdict::follow);
    REQUIRE(simulators.second(t0 + 2s + 60ms).has_value());
    CHECK(simulators.second(t0 + 2s + 60ms)->ignored == first);
}

TEST_CASE("followed simulator: the second one falls silent, and the problem is over") {
    FollowedSimulator simulators = following_first();
    for (int tick = 1; tick <= 5; ++tick) simulators.offer(second, t0 + tick * 10ms);
    REQUIRE(simulators.second(t0 + 1s).has_value());
    CHECK(simulators.offer(first, t0 + 3s) == Verdict::follow);
    CHECK_FALSE(simulators.second(t0 + 3s).has_value());
}

TEST_CASE("followed simulator: a flood of forged senders does not hide a second simulator") {
    FollowedSimulator simulators = following_first();
    for (int i = 0; i < 10'000; ++i) CHECK(simulators.offer("forged " + std::to_string(i), t0 + 1ms) == Verdict::ignore);
    for (int tick = 1; tick <= 3; ++tick) simulators.offer(second, t0 + tick * 10ms);
    REQUIRE(simulators.second(t0 + 30ms).has_value());
    CHECK(simulators.second(t0 + 30ms)->ignored == second);
}
