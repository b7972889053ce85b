// A rule's life: the hold (debounce), the clear with its own hold (hysteresis), the
// cooldown and the limit; a flapping condition fires at most once per hold plus cooldown.

#include "rule_tracker.hpp"

#include <catch2/catch.hpp>

using namespace diddy::adaptation;

namespace {

constexpr int64_t kMs = 1000;

Rule rule_with(int64_t hold_ms, int64_t cooldown_ms = 0) {
    Rule rule;  // unnamed: the tracker never reads the name
    rule.hold_us = hold_ms * kMs;
    rule.cooldown_us = cooldown_ms * kMs;
    return rule;
}

}  // namespace

TEST_CASE("rule tracker: fires once the condition has held for the hold time, stamped with its end", "[tracker]") {
    const Rule rule = rule_with(300);
    RuleTracker tracker(rule);
    CHECK(tracker.update(std::nullopt, std::nullopt, 0).kind == Transition::Kind::none);
    CHECK(tracker.update(100 * kMs, std::nullopt, 150 * kMs).kind == Transition::Kind::none);
    CHECK(tracker.state() == RuleState::holding);
    CHECK(tracker.update(100 * kMs, std::nullopt, 399 * kMs).kind == Transition::Kind::none);
    const Transition fire = tracker.update(100 * kMs, std::nullopt, 420 * kMs);  // noticed late
    CHECK(fire.kind == Transition::Kind::fire);
    CHECK(fire.utime == 400 * kMs);  // but stamped when the hold ended
    CHECK(tracker.fired() == 1);
    // Fired: it does not fire again while the condition goes on holding.
    CHECK(tracker.update(100 * kMs, std::nullopt, 5000 * kMs).kind == Transition::Kind::none);
    CHECK(tracker.state() == RuleState::fired);
}

TEST_CASE("rule tracker: a condition that stops holding during the hold does not fire", "[tracker]") {
    const Rule rule = rule_with(300);
    RuleTracker tracker(rule);
    tracker.update(0, std::nullopt, 0);
    CHECK(tracker.update(std::nullopt, std::nullopt, 200 * kMs).kind == Transition::Kind::none);
    CHECK(tracker.state() == RuleState::armed);
    tracker.update(250 * kMs, std::nullopt, 250 * kMs);
    CHECK(tracker.update(250 * kMs, std::nullopt, 549 * kMs).kind == Transition::Kind::none);  // the hold starts anew
    CHECK(tracker.update(250 * kMs, std::nullopt, 550 * kMs).kind == Transition::Kind::fire);
}

TEST_CASE("rule tracker: clear_when with its own hold is the hysteresis", "[tracker]") {
    Rule rule = rule_with(0);
    rule.clear_when = Condition{};
    rule.clear_hold_us = 2000 * kMs;
    RuleTracker tracker(rule);
    CHECK(tracker.update(0, std::nullopt, 0).kind == Transition::Kind::fire);
    // `when` stops holding, but the clear condition does not hold yet: still fired.
    CHECK(tracker.update(std::nullopt, std::nullopt, 1000 * kMs).kind == Transition::Kind::none);
    CHECK(tracker.state() == RuleState::fired);
    CHECK(tracker.update(std::nullopt, 1500 * kMs, 3000 * kMs).kind == Transition::Kind::none);
    const Transition clear = tracker.update(std::nullopt, 1500 * kMs, 3600 * kMs);
    CHECK(clear.kind == Transition::Kind::clear);
    CHECK(clear.utime == 3500 * kMs);
    CHECK(tracker.state() == RuleState::armed);
}

TEST_CASE("rule tracker: a flapping condition fires at most once per hold plus cooldown", "[tracker]") {
    const Rule rule = rule_with(100, 1000);
    RuleTracker tracker(rule);
    std::vector<int64_t> fires;
    // The condition holds for 150 ms, then not for 50 ms, over and over, for 10 s; checked every 10 ms.
    std::optional<int64_t> since;
    for (int64_t now = 0; now <= 10'000 * kMs; now += 10 * kMs) {
        const bool holds = (now / kMs) % 200 < 150;
        if (holds && !since) since = now;
        if (!holds) since.reset();
        const Transition transition = tracker.update(since, std::nullopt, now);
        if (transition.kind == Transition::Kind::fire) fires.push_back(transition.utime);
    }
    REQUIRE(fires.size() >= 2);
    for (std::size_t i = 1; i < fires.size(); ++i) {
        CHECK(fires[i] - fires[i - 1] >= (100 + 1000) * kMs);
    }
    CHECK(fires.size() <= 10'000 / 1100 + 1);
}

TEST_CASE("rule tracker: max_fires per window, then limited until the window has passed", "[tracker]") {
    Rule rule = rule_with(0);
    rule.max_fires = 3;
    rule.window_us = 60'000 * kMs;
    RuleTracker tracker(rule);
    int fires = 0;
    int limits = 0;
    for (int64_t second = 0; second < 20; ++second) {
        const int64_t now = second * 1000 * kMs;
        // It holds at every even second and not at the odd ones: it clears and holds again.
        const auto holds = second % 2 == 0 ? std::optional<int64_t>(now) : std::nullopt;
        const auto kind = tracker.update(holds, std::nullopt, now).kind;
        fires += kind == Transition::Kind::fire;
        limits += kind == Transition::Kind::limit_reached;
    }
    CHECK(fires == 3);
    CHECK(limits == 1);  // said once, not at every try
    CHECK(tracker.state() == RuleState::limited);
    // A minute after the first fire, it is armed again.
    tracker.update(std::nullopt, std::nullopt, 61'000 * kMs);
    CHECK(tracker.state() == RuleState::armed);
    CHECK(tracker.update(61'000 * kMs, std::nullopt, 61'000 * kMs).kind == Transition::Kind::fire);
}
