#include "loss_tracker.hpp"

#include <catch2/catch.hpp>

using diddy::dbwriter::LossTracker;

TEST_CASE("a sensor's first seq is where counting starts") {
    LossTracker tracker;
    const auto first = tracker.observe("mag", 500);
    CHECK(first.lost == 0);
    CHECK_FALSE(first.restarted);
    CHECK(tracker.find("mag")->last_seq == 500);
    CHECK(tracker.find("mag")->received == 1);
    CHECK(tracker.lost_total() == 0);
}

TEST_CASE("consecutive seqs are no loss and a gap counts what is missing") {
    LossTracker tracker;
    for (int64_t seq = 1; seq <= 5; ++seq) CHECK(tracker.observe("mag", seq).lost == 0);
    CHECK(tracker.observe("mag", 9).lost == 3);   // 6, 7, 8
    CHECK(tracker.observe("mag", 10).lost == 0);
    CHECK(tracker.observe("mag", 12).lost == 1);  // 11
    CHECK(tracker.find("mag")->lost == 4);
    CHECK(tracker.find("mag")->received == 8);
    CHECK(tracker.find("mag")->last_seq == 12);
    CHECK(tracker.lost_total() == 4);
}

TEST_CASE("sensors are counted apart") {
    LossTracker tracker;
    tracker.observe("mag", 1);
    tracker.observe("accel", 100);
    CHECK(tracker.observe("mag", 3).lost == 1);
    CHECK(tracker.observe("accel", 101).lost == 0);
    CHECK(tracker.find("mag")->lost == 1);
    CHECK(tracker.find("accel")->lost == 0);
    CHECK(tracker.lost_total() == 1);
}

TEST_CASE("a seq that goes back is a restart and not loss") {
    LossTracker tracker;
    for (int64_t seq = 1; seq <= 1000; ++seq) tracker.observe("mag", seq);
    const auto restart = tracker.observe("mag", 1);
    CHECK(restart.restarted);
    CHECK(restart.previous_seq == 1000);
    CHECK(restart.lost == 0);
    CHECK(tracker.observe("mag", 2).lost == 0);   // counting continues from the restart
    CHECK(tracker.observe("mag", 5).lost == 2);
    CHECK(tracker.observe("mag", 5).restarted);   // a repeated seq is no loss either
    CHECK(tracker.lost_total() == 2);
    CHECK(tracker.find("mag")->received == 1004);
}

TEST_CASE("resuming from a stored sensor_loss row sees the gap since and keeps the totals") {
    LossTracker tracker;
    tracker.resume("mag", {40, 40, 2});
    CHECK(tracker.observe("mag", 45).lost == 4);
    CHECK(tracker.find("mag")->lost == 6);
    CHECK(tracker.find("mag")->received == 41);
    CHECK(tracker.lost_total() == 4);  // only what this writer saw
}
