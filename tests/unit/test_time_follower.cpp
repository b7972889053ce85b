// The follower that believes only plausible times from the bus (runtime/time_follower.hpp).

#include "time_follower.hpp"

#include <catch2/catch.hpp>

#include <cstdint>

using diddy::runtime::TimeFollower;
using Verdict = TimeFollower::Verdict;

namespace {

// A follower that has a time: three ticks that agree, ending at utime.
TimeFollower started_at(int64_t utime, diddy::runtime::TimeFollowerSettings settings = {}) {
    TimeFollower follower(settings);
    follower.offer(utime - 20'000);
    follower.offer(utime - 10'000);
    REQUIRE(follower.offer(utime) == Verdict::accepted);
    return follower;
}

}  // namespace

TEST_CASE("the first time is believed once three ticks agree, never a single one") {
    TimeFollower follower;
    CHECK(follower.offer(1'000'000) == Verdict::unchanged);
    CHECK_FALSE(follower.now().has_value());
    CHECK(follower.offer(1'010'000) == Verdict::unchanged);
    CHECK(follower.offer(1'010'000) == Verdict::unchanged);  // the same instant again counts once
    CHECK(follower.offer(1'020'000) == Verdict::accepted);
    CHECK(follower.now() == 1'020'000);
}

TEST_CASE("a forged first tick before the real clock starts is never believed") {
    TimeFollower follower;
    CHECK(follower.offer(4'000'000'000'000) == Verdict::unchanged);  // a stranger's, alone
    follower.offer(1'000'000);
    follower.offer(1'010'000);
    CHECK(follower.offer(1'020'000) == Verdict::accepted);
    CHECK(follower.now() == 1'020'000);
    CHECK(TimeFollower().offer(INT64_MAX) == Verdict::implausible);  // beyond any clock, even first
}

TEST_CASE("a clock that ticks forward in steps is followed") {
    TimeFollower follower = started_at(1'000'000);
    for (int64_t utime = 1'010'000; utime <= 2'000'000; utime += 10'000) {
        REQUIRE(follower.offer(utime) == Verdict::accepted);
    }
    CHECK(follower.now() == 2'000'000);
    CHECK(follower.offer(2'000'000) == Verdict::unchanged);  // the same tick again
    CHECK(follower.offer(1'990'000) == Verdict::unchanged);  // a late one never rewinds
    CHECK(follower.now() == 2'000'000);
}

TEST_CASE("one forged tick of 2^63-1 is refused and says why") {
    TimeFollower follower = started_at(1'000'000);
    CHECK(follower.offer(INT64_MAX) == Verdict::implausible);
    CHECK_THAT(follower.refusal(), Catch::Contains("beyond any clock"));
    CHECK(follower.offer(4'000'000'000'000) == Verdict::implausible);
    CHECK_THAT(follower.refusal(), Catch::Contains("ahead of 1000000"));
    CHECK(follower.now() == 1'000'000);
    CHECK(follower.offer(1'010'000) == Verdict::accepted);  // the real clock goes on
    CHECK(follower.offer(INT64_MIN) == Verdict::implausible);
    CHECK(follower.offer(-100'000'000) == Verdict::implausible);
    CHECK(follower.offer(-1) == Verdict::unchanged);  // 1 s behind: late, not impossible
    CHECK(follower.now() == 1'010'000);
}

TEST_CASE("a forged burst before the clock does not wedge it: the real one takes over after adopt_after ticks") {
    TimeFollower follower = started_at(4'000'000'000'000, {10'000'000, 100, 3});  // three forged ticks that agree
    Verdict last = Verdict::implausible;
    int64_t utime = 1'000'000;
    for (int tick = 1; tick < 100; ++tick, utime += 10'000) {
        REQUIRE(follower.offer(utime) == Verdict::implausible);
    }
    last = follower.offer(utime);
    CHECK(last == Verdict::adopted);
    CHECK(follower.now() == utime);
    CHECK(follower.offer(utime + 10'000) == Verdict::accepted);
}

TEST_CASE("a restarted simulator behind the clock is followed after adopt_after ticks") {
    TimeFollower follower = started_at(1'000'000, {10'000'000, 5, 3});
    for (int64_t utime = 1'010'000; utime <= 4'000'000; utime += 10'000) follower.offer(utime);
    // It starts again at 1 s: behind by 3 s, which alone is just late.
    CHECK(follower.offer(1'000'000) == Verdict::unchanged);
    CHECK(follower.offer(1'010'000) == Verdict::unchanged);
    CHECK(follower.offer(1'020'000) == Verdict::unchanged);
    CHECK(follower.offer(1'030'000) == Verdict::unchanged);
    CHECK(follower.offer(1'040'000) == Verdict::adopted);
    CHECK(follower.now() == 1'040'000);
}

TEST_CASE("stray old ticks between real ones are never adopted") {
    int64_t utime = 1'000'000;
    TimeFollower follower = started_at(utime, {10'000'000, 5, 3});
    for (int round = 0; round < 50; ++round) {
        CHECK(follower.offer(500'000 + round) == Verdict::unchanged);  // a stranger, late
        utime += 10'000;
        CHECK(follower.offer(utime) == Verdict::accepted);  // the real clock resets the stranger's run
    }
    CHECK(follower.now() == utime);
}
