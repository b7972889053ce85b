#include "commit_loop_fixture.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

using namespace diddy::dbwriter;
using Fixture = CommitLoopFixture;

TEST_CASE("the commit loop writes everything queued and announces the last id") {
    Fixture fixture;
    for (int64_t seq = 1; seq <= 25; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    fixture.queue.close();
    fixture.run();
    CHECK(fixture.count("SELECT COUNT(DISTINCT seq) FROM measurement") == 25);
    REQUIRE(fixture.announced.size() == 1);  // all were queued: one transaction
    CHECK(fixture.announced.back().n_measurements == 25);
    CHECK(fixture.announced.back().last_measurement_id == fixture.count("SELECT MAX(id) FROM measurement"));
    CHECK(fixture.announced.back().utime == kStart + 25);
    CHECK(fixture.announced.back().lost_total == 0);
}

TEST_CASE("group commit puts at most batch measurements in one transaction") {
    Fixture fixture;
    for (int64_t seq = 1; seq <= 25; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    fixture.queue.close();
    CommitLoopSettings settings;
    settings.batch = 10;
    fixture.run(settings);
    REQUIRE(fixture.announced.size() == 3);
    CHECK(fixture.announced[0].n_measurements == 10);
    CHECK(fixture.announced[1].n_measurements == 10);
    CHECK(fixture.announced[2].n_measurements == 5);
    CHECK(fixture.announced[2].last_measurement_id == 25);
}

TEST_CASE("gaps are counted in sensor_loss and lost_total and a restart is not") {
    Fixture fixture;
    for (int64_t seq : {1, 2, 3, 7, 8, 10}) fixture.queue.push(make_measurement("mag", seq, kStart + seq));  // 4 lost
    for (int64_t seq : {1, 2}) fixture.queue.push(make_measurement("mag", seq, kStart + 100 + seq));      // restart
    for (int64_t seq : {50, 51}) fixture.queue.push(make_measurement("accel", seq, kStart + seq));        // no loss
    fixture.queue.close();
    fixture.run();
    REQUIRE_FALSE(fixture.announced.empty());
    CHECK(fixture.announced.back().lost_total == 4);  // 4, 5, 6 and 9
    CHECK(fixture.count("SELECT lost FROM sensor_loss WHERE sensor_id = (SELECT id FROM sensor WHERE name = 'mag')") == 4);
}

TEST_CASE("sensor_loss rows follow each sensor's numbering") {
    Fixture fixture;
    for (int64_t seq : {1, 2, 3, 7, 8, 10, 1, 2}) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    for (int64_t seq : {50, 51}) fixture.queue.push(make_measurement("accel", seq, kStart + seq));
    fixture.queue.close();
    fixture.run();
    const std::string mag = "(SELECT id FROM sensor WHERE name = 'mag')";
    const std::string accel = "(SELECT id FROM sensor WHERE name = 'accel')";
    CHECK(fixture.count("SELECT last_seq FROM sensor_loss WHERE sensor_id = " + mag) == 2);
    CHECK(fixture.count("SELECT received FROM sensor_loss WHERE sensor_id = " + mag) == 8);
    CHECK(fixture.count("SELECT lost FROM sensor_loss WHERE sensor_id = " + accel) == 0);
    CHECK(fixture.count("SELECT last_seq FROM sensor_loss WHERE sensor_id = " + accel) == 51);
}

TEST_CASE("a restarted writer continues sensor_loss and the ids") {
    Fixture fixture;
    for (int64_t seq = 1; seq <= 5; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    fixture.queue.close();
    fixture.run();
    IngestQueue again;
    for (int64_t seq = 9; seq <= 10; ++seq) again.push(make_measurement("mag", seq, kStart + seq));  // 6..8 lost meanwhile
    again.close();
    fixture.announced.clear();
    fixture.make_loop(again).run();
    const auto& announced = fixture.announced;
    REQUIRE(announced.size() == 1);
    CHECK(announced.back().last_measurement_id == 7);
    CHECK(announced.back().lost_total == 3);
    CHECK(query_text(fixture.writer.handle(), "SELECT received || ' ' || lost FROM sensor_loss") == "7 3");
}

TEST_CASE("with a pulse the loop commits what arrived in each pulse") {
    Fixture fixture;
    CommitLoopSettings settings;
    settings.pulse_ms = 50;
    std::mutex mutex;
    std::condition_variable changed;
    std::vector<diddy::db_commit_t> commits;
    std::chrono::steady_clock::time_point first_commit_at;
    bool second_group_queued = false;
    // The first announcement holds the loop until the test has queued the second group and
    // closed the queue: so no pulse can fall between those pushes, whatever the machine's pace.
    CommitLoop loop(
        fixture.writer, fixture.queue, settings,
        [&](const diddy::db_commit_t& commit) {
            std::unique_lock lock(mutex);
            if (commits.empty()) first_commit_at = std::chrono::steady_clock::now();
            commits.push_back(commit);
            changed.notify_all();
            changed.wait(lock, [&] { return second_group_queued; });
        },
        fixture.refusals, [&] { return fixture.wall_now; });

    for (int64_t seq = 1; seq <= 5; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    const auto began = std::chrono::steady_clock::now();
    std::thread writer([&] { loop.run(); });
    bool first_committed = false;
    {
        std::unique_lock lock(mutex);  // the timeout only bounds a hang
        first_committed = changed.wait_for(lock, std::chrono::seconds(10), [&] { return !commits.empty(); });
    }
    for (int64_t seq = 6; seq <= 20; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    fixture.queue.close();
    {
        std::lock_guard lock(mutex);
        second_group_queued = true;
    }
    changed.notify_all();
    writer.join();

    REQUIRE(first_committed);
    REQUIRE(commits.size() == 2);
    CHECK(commits[0].n_measurements == 5);  // all that arrived before the first pulse, in one
    CHECK(first_commit_at - began >= std::chrono::milliseconds(50));  // it waited for the pulse
    CHECK(commits[1].n_measurements == 15);  // all that arrived during the first commit, in the next
    CHECK(commits[1].last_measurement_id == 20);
    CHECK(fixture.count("SELECT COUNT(DISTINCT seq) FROM measurement") == 20);
}

TEST_CASE("retention keeps the newest rows while ingest goes on") {
    Fixture fixture;
    CommitLoopSettings settings;
    settings.batch = 100;
    settings.keep_rows = 150;
    settings.retention_batch = 100;
    for (int64_t seq = 1; seq <= 1000; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    fixture.queue.close();
    fixture.run(settings);
    CHECK(fixture.count("SELECT COUNT(DISTINCT seq) FROM measurement") == 150);  // 10 commits, each followed by a step
    CHECK(fixture.count("SELECT MAX(seq) FROM measurement") == 1000);
    CHECK(fixture.count("SELECT COUNT(*) FROM dataLoad") == 300);
}

TEST_CASE("the loop checkpoints the WAL itself when the queue is empty and no commit does it inline") {
    Fixture fixture;
    std::vector<int> wal_pages_at_announce;
    std::atomic<int64_t> committed{0};
    CommitLoop loop(
        fixture.writer, fixture.queue, CommitLoopSettings{},
        [&](const diddy::db_commit_t& commit) {
            wal_pages_at_announce.push_back(fixture.writer.wal_pages());
            committed = commit.last_measurement_id;
        },
        fixture.refusals, [] { return kStart; });
    std::thread writer_thread([&] { loop.run(); });
    // A sensor's pace: 50 at a time, each lot committed (and the checkpoint, if due, under
    // way) before the next arrives.
    for (int64_t lot = 0; lot < 800; ++lot) {
        for (int64_t i = 1; i <= 50; ++i) fixture.queue.push(make_measurement("mag", lot * 50 + i, kStart + lot * 50 + i));
        while (committed < (lot + 1) * 50) std::this_thread::yield();
    }
    fixture.queue.close();
    writer_thread.join();
    REQUIRE(wal_pages_at_announce.size() >= 800);  // a lot may be split over two commits
    // Without SQLite's automatic checkpoint the WAL grows until the loop's own checkpoint:
    // it reaches 1000 pages (none inside a commit), then starts again from 0.
    const int most = *std::max_element(wal_pages_at_announce.begin(), wal_pages_at_announce.end());
    CHECK(most >= 1000);
    CHECK(most < 10000);  // the bound under load: never far past it
    bool restarted = false;
    for (std::size_t i = 1; i < wal_pages_at_announce.size(); ++i) {
        restarted = restarted || wal_pages_at_announce[i] < wal_pages_at_announce[i - 1];
    }
    CHECK(restarted);
    CHECK(query_int(fixture.writer.handle(), "SELECT COUNT(*) FROM measurement") == 40000);
}

TEST_CASE("every commit names its whiteboard: the id stored in the file, and the file") {
    Fixture fixture;
    fixture.queue.push(make_measurement("mag", 1, kStart));
    fixture.queue.close();
    fixture.run();
    REQUIRE(fixture.announced.size() == 1);
    CHECK(fixture.announced.back().whiteboard_id.size() == 16);
    CHECK(fixture.announced.back().whiteboard_id ==
          query_text(fixture.writer.handle(), "SELECT value FROM whiteboard WHERE key = 'id'"));
    CHECK(fixture.announced.back().database == fixture.file.string());
}

TEST_CASE("retention by age counts from the wall clock for wall-clock measurements") {
    Fixture fixture;
    CommitLoopSettings settings;
    settings.keep_seconds = 10;
    fixture.wall_now = kStart + 100 * 1'000'000;  // 100 s after the first measurement
    for (int64_t seq = 1; seq <= 100; ++seq) {
        fixture.queue.push(make_measurement("mag", seq, kStart + seq * 1'000'000));  // one a second
    }
    fixture.queue.close();
    fixture.run(settings);
    // Kept: the last 10 s (91..100), and the newest row always.
    CHECK(fixture.count("SELECT MIN(seq) FROM measurement") == 90);
    CHECK(fixture.count("SELECT MAX(seq) FROM measurement") == 100);
}

TEST_CASE("one measurement stamped far in the future cannot make retention delete the real ones") {
    Fixture fixture;
    CommitLoopSettings settings;
    settings.keep_seconds = 60;
    for (int64_t seq = 1; seq <= 50; ++seq) {
        auto measurement = make_measurement("mag", seq, 1'000'000 + seq * 10'000);  // sim time, 10 ms apart
        measurement.sim_time = true;
        fixture.queue.push(measurement);
        if (seq == 25) {
            auto forged = make_measurement("stranger", 1, INT64_MAX - 1);
            forged.sim_time = true;
            fixture.queue.push(forged);
        }
    }
    fixture.queue.close();
    fixture.run(settings);
    CHECK(fixture.count("SELECT COUNT(*) FROM measurement WHERE sensor_id = (SELECT id FROM sensor WHERE name = 'mag')") ==
          50);
    const auto refused = fixture.refusals.snapshot();
    REQUIRE(refused.size() == 1);
    CHECK(refused.front().implausible == 1);
    CHECK_THAT(refused.front().last, Catch::Contains("beyond any clock"));
}

TEST_CASE("retention judges each row by its own clock: wall-clock rows are never aged by sim time") {
    Fixture fixture;
    CommitLoopSettings settings;
    settings.keep_seconds = 60;
    fixture.wall_now = kStart + 10 * 1'000'000;
    for (int64_t seq = 1; seq <= 20; ++seq) fixture.queue.push(make_measurement("wall", seq, kStart + seq));
    // A stranger's measurements in simulated time, far "ahead" of the wall rows' numbers.
    for (int64_t seq = 1; seq <= 20; ++seq) {
        auto simulated = make_measurement("sim", seq, 1'000'000 + seq * 10'000'000);  // 10 s apart
        simulated.sim_time = true;
        fixture.queue.push(simulated);
    }
    fixture.queue.close();
    fixture.run(settings);
    // Every wall row is within 60 s of the wall clock: all stay. Sim rows older than the
    // newest sim time (201 s) minus 60 s go, but not the newest of them.
    CHECK(fixture.count("SELECT COUNT(*) FROM measurement WHERE sim_time = 0") == 20);
    CHECK(fixture.count("SELECT MIN(seq) FROM measurement WHERE sim_time = 1") == 14);  // 141 s: not older than 201 - 60
}

TEST_CASE("a commit's utime is its own transaction's newest, not the newest ever") {
    Fixture fixture;
    CommitLoopSettings settings;
    settings.batch = 1;
    fixture.queue.push(make_measurement("mag", 1, 9'000'000'000'000));  // one forged, far ahead
    fixture.queue.push(make_measurement("mag", 2, kStart + 2));
    fixture.queue.close();
    fixture.run(settings);
    REQUIRE(fixture.announced.size() == 2);
    CHECK(fixture.announced.back().utime == kStart + 2);
}

TEST_CASE("sim-time timestamps read as sim time, not as 1970") {
    Fixture fixture;
    auto measurement = make_measurement("mag", 1, 48'790'000);
    measurement.sim_time = true;
    fixture.queue.push(measurement);
    fixture.queue.close();
    fixture.run();
    CHECK(query_text(fixture.writer.handle(), "SELECT timestamp FROM measurement") == "sim 0000:00:48.790");
    CHECK(fixture.count("SELECT sim_time FROM measurement") == 1);
}

TEST_CASE("two runs with the same sensor names on one bus are no loss") {
    Fixture fixture;
    for (int64_t i = 1; i <= 100; ++i) {
        auto live = make_measurement("magnetometer", 40'000 + i, kStart + i);
        live.session = 1;
        auto replayed = make_measurement("magnetometer", i, kStart + i);
        replayed.session = 2;
        fixture.queue.push(live);
        fixture.queue.push(replayed);
    }
    fixture.queue.close();
    fixture.run();
    CHECK(fixture.announced.back().lost_total == 0);
}
