#include "loss_tracker.hpp"

#include <catch2/catch.hpp>

using diddy::dbwriter::LossTracker;

namespace {
constexpr int64_t kSession = 7;  // one sensor component's run
}  // namespace

TEST_CASE("a sensor's first seq is where counting starts") {
    LossTracker tracker;
    const auto first = tracker.observe("mag", kSession, 500);
    CHECK(first.lost == 0);
    CHECK_FALSE(first.restarted);
    CHECK(tracker.find("mag")->last_seq == 500);
    CHECK(tracker.find("mag")->received == 1);
    CHECK(tracker.lost_total() == 0);
}

TEST_CASE("consecutive seqs are no loss and a gap counts what is missing") {
    LossTracker tracker;
    for (int64_t seq = 1; seq <= 5; ++seq) CHECK(tracker.observe("mag", kSession, seq).lost == 0);
    CHECK(tracker.observe("mag", kSession, 9).lost == 3);   // 6, 7, 8
    CHECK(tracker.observe("mag", kSession, 10).lost == 0);
    CHECK(tracker.observe("mag", kSession, 12).lost == 1);  // 11
    CHECK(tracker.find("mag")->lost == 4);
    CHECK(tracker.find("mag")->received == 8);
    CHECK(tracker.find("mag")->last_seq == 12);
    CHECK(tracker.lost_total() == 4);
}

TEST_CASE("sensors are counted apart") {
    LossTracker tracker;
    tracker.observe("mag", kSession, 1);
    tracker.observe("accel", kSession, 100);
    CHECK(tracker.observe("mag", kSession, 3).lost == 1);
    CHECK(tracker.observe("accel", kSession, 101).lost == 0);
    CHECK(tracker.find("mag")->lost == 1);
    CHECK(tracker.find("accel")->lost == 0);
    CHECK(tracker.lost_total() == 1);
}

TEST_CASE("a seq that goes back is a restart and not loss") {
    LossTracker tracker;
    for (int64_t seq = 1; seq <= 1000; ++seq) tracker.observe("mag", kSession, seq);
    const auto restart = tracker.observe("mag", kSession, 1);
    CHECK(restart.restarted);
    CHECK(restart.previous_seq == 1000);
    CHECK(restart.lost == 0);
    CHECK(tracker.observe("mag", kSession, 2).lost == 0);   // counting continues from the restart
    CHECK(tracker.observe("mag", kSession, 5).lost == 2);
    CHECK(tracker.observe("mag", kSession, 5).restarted);   // a repeated seq is no loss either
    CHECK(tracker.lost_total() == 2);
    CHECK(tracker.find("mag")->received == 1004);
}

TEST_CASE("resuming from a stored sensor_loss row sees the gap since and keeps the totals") {
    LossTracker tracker;
    tracker.resume("mag", {40, 40, 2, kSession});
    CHECK(tracker.observe("mag", kSession, 45).lost == 4);
    CHECK(tracker.find("mag")->lost == 6);
    CHECK(tracker.find("mag")->received == 41);
    CHECK(tracker.lost_total() == 4);  // only what this writer saw
}

TEST_CASE("two runs on one bus with the same sensor names are counted apart: no loss from either") {
    // The replay recipe run beside a live robot: both publish "magnetometer", far apart in seq.
    LossTracker tracker;
    constexpr int64_t live = 11, replay = 22;
    for (int64_t i = 0; i < 1000; ++i) {
        CHECK(tracker.observe("magnetometer", live, 42'000 + i).lost == 0);
        CHECK(tracker.observe("magnetometer", replay, 1 + i).lost == 0);
    }
    CHECK(tracker.lost_total() == 0);
    CHECK(tracker.find("magnetometer")->received == 2000);
    CHECK(tracker.observe("magnetometer", live, 43'005).lost == 5);  // a real gap in one run still counts
    CHECK(tracker.lost_total() == 5);
}

TEST_CASE("a new session starts its own numbering and says so") {
    LossTracker tracker;
    CHECK(tracker.observe("mag", 1, 1).new_session);
    CHECK_FALSE(tracker.observe("mag", 1, 2).new_session);
    const auto restarted = tracker.observe("mag", 2, 900);
    CHECK(restarted.new_session);
    CHECK(restarted.lost == 0);
    CHECK(tracker.find("mag")->session == 2);
    CHECK(tracker.find("mag")->last_seq == 900);
}

TEST_CASE("a flood of made-up sessions keeps only the newest few per sensor") {
    LossTracker tracker;
    tracker.observe("mag", 1, 1);
    for (int64_t session = 100; session < 100 + 2 * static_cast<int64_t>(LossTracker::kSessionsPerSensor); ++session) {
        tracker.observe("mag", session, 5);
    }
    CHECK(tracker.observe("mag", 1, 50).new_session);  // forgotten: counted anew, not as 48 lost
    CHECK(tracker.lost_total() == 0);
}

TEST_CASE("a forged seq far ahead, or near the ends of int64, is a restart, never a million losses") {
    LossTracker tracker;
    tracker.observe("mag", kSession, 10);
    CHECK(tracker.observe("mag", kSession, INT64_MAX).restarted);
    CHECK(tracker.observe("mag", kSession, INT64_MIN).restarted);
    CHECK(tracker.observe("mag", kSession, INT64_MIN + 5).lost == 4);
    CHECK(tracker.observe("mag", kSession, 10 + LossTracker::kMaxGap * 2).restarted);
    CHECK(tracker.lost_total() == 4);
}

TEST_CASE("made-up sensor names beyond the bound push out the longest unheard") {
    LossTracker tracker;
    tracker.observe("real", kSession, 1);
    for (std::size_t i = 0; i < LossTracker::kMaxSensors * 2; ++i) {
        tracker.observe("made-up-" + std::to_string(i), kSession, 1);
        if (i % 100 == 0) tracker.observe("real", kSession, static_cast<int64_t>(i / 100 + 2));
    }
    CHECK(tracker.find("real") != nullptr);  // heard often: kept
    CHECK(tracker.find("made-up-0") == nullptr);
}
