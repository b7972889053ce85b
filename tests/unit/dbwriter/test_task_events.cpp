// The dispatcher's task events in the whiteboard: each stored once, its task's row at the
// state of its newest event, and every commit the dispatcher's receipt (last_task_event_id).

#include "commit_loop_fixture.hpp"
#include "schema.hpp"

#include <catch2/catch.hpp>

using namespace diddy::dbwriter;
using Outcome = WhiteboardWriter::TaskEventOutcome;

namespace {

// A task's column, as text.
std::string task_column(CommitLoopFixture& fixture, const std::string& column, int64_t task_id) {
    return query_text(fixture.writer.handle(), "SELECT " + column + " FROM task WHERE id = " + std::to_string(task_id));
}

// Each event in its own transaction, as the commit loop would write it.
std::vector<Outcome> store(WhiteboardWriter& writer, const std::vector<diddy::task_event_t>& events) {
    std::vector<Outcome> outcomes;
    for (const auto& event : events) {
        writer.begin();
        outcomes.push_back(writer.store_task_event(event));
        writer.commit();
    }
    return outcomes;
}

}  // namespace

TEST_CASE("task events: the writer creates the task tables, also in an older writer's whiteboard") {
    CommitLoopFixture fixture;
    drop_task_tables(fixture.writer.handle());
    WhiteboardWriter again(fixture.file, Synchronous::normal);
    for (const char* table : {"task", "task_event"}) {
        CHECK(query_int(again.handle(), std::string("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name = '") +
                                            table + "'") == 1);
    }
    CHECK(query_int(again.handle(), "SELECT COUNT(*) FROM sqlite_master WHERE name = 'task_event_by_task'") == 1);
    CHECK(again.last_task_event_id() == 0);
}

TEST_CASE("task events: submitted makes the task's row and each later event brings it up to date") {
    CommitLoopFixture fixture;
    auto submitted = make_task_event(1, 7, "submitted", "queued", kStart);
    submitted.deadline_utime = kStart + 60 * kSecond;
    submitted.detail = "from the client";
    auto assigned = make_task_event(2, 7, "assigned", "assigned", kStart + kSecond);
    assigned.robot = "r1";
    assigned.detail = "the nearest robot";
    auto to_pickup = make_task_event(3, 7, "to_pickup", "to_pickup", kStart + 2 * kSecond);
    to_pickup.robot = "r1";
    to_pickup.held_s = 1.5;
    CHECK(store(fixture.writer, {submitted, assigned, to_pickup}) ==
          std::vector<Outcome>{Outcome::stored, Outcome::stored, Outcome::stored});

    CHECK(task_column(fixture, "state", 7) == "to_pickup");
    CHECK(task_column(fixture, "robot", 7) == "r1");
    CHECK(task_column(fixture, "last_event_id", 7) == "3");
    CHECK(task_column(fixture, "updated_utime", 7) == std::to_string(kStart + 2 * kSecond));
    CHECK(task_column(fixture, "detail", 7) == "");  // the newest event's
    // What only "submitted" carries stays as it said.
    CHECK(task_column(fixture, "request_id || ' ' || pickup || ' ' || dropoff", 7) == "107 A B");
    CHECK(task_column(fixture, "submitted_utime", 7) == std::to_string(kStart));
    CHECK(task_column(fixture, "deadline_utime", 7) == std::to_string(kStart + 60 * kSecond));
    CHECK(task_column(fixture, "dispatcher", 7) == "dispatcher");
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event WHERE task_id = 7") == 3);
    CHECK(query_text(fixture.writer.handle(), "SELECT timestamp FROM task_event WHERE id = 2") ==
          diddy::whiteboard::timestamp_text(kStart + kSecond, false));
    CHECK(query_text(fixture.writer.handle(), "SELECT held_s FROM task_event WHERE id = 3") == "1.5");
    CHECK(fixture.writer.last_task_event_id() == 3);
}

TEST_CASE("task events: an event in simulated time is stamped as sim time") {
    CommitLoopFixture fixture;
    auto submitted = make_task_event(1, 1, "submitted", "queued", 48'790'000);
    submitted.sim_time = true;
    store(fixture.writer, {submitted});
    CHECK(query_text(fixture.writer.handle(), "SELECT timestamp || ' ' || sim_time FROM task_event") ==
          "sim 0000:00:48.790 1");
    CHECK(task_column(fixture, "sim_time", 1) == "1");
}

TEST_CASE("task events: a resent event is stored once") {
    CommitLoopFixture fixture;
    const auto submitted = make_task_event(1, 7, "submitted", "queued", kStart);
    const auto assigned = make_task_event(2, 7, "assigned", "assigned", kStart + kSecond);
    CHECK(store(fixture.writer, {submitted, submitted, assigned, assigned}) ==
          std::vector<Outcome>{Outcome::stored, Outcome::resent, Outcome::stored, Outcome::resent});
    CHECK(fixture.count("SELECT COUNT(*) FROM task") == 1);
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event") == 2);
    CHECK(task_column(fixture, "state", 7) == "assigned");
}

TEST_CASE("task events: an event whose chain's previous is missing waits for it, so the receipt covers both") {
    CommitLoopFixture fixture;
    auto submitted = make_task_event(10, 7, "submitted", "queued", kStart);
    auto assigned = make_task_event(11, 7, "assigned", "assigned", kStart + kSecond);
    assigned.previous_event_id = 10;
    auto other = make_task_event(12, 8, "submitted", "queued", kStart + kSecond);
    other.previous_event_id = 11;
    // 11 was lost on the way: 12 is not stored, and the highest id stays 10.
    CHECK(store(fixture.writer, {submitted, other}) == std::vector<Outcome>{Outcome::stored, Outcome::early});
    CHECK(fixture.writer.last_task_event_id() == 10);
    CHECK(fixture.count("SELECT COUNT(*) FROM task") == 1);
    // The dispatcher sends both again, in order.
    CHECK(store(fixture.writer, {assigned, other}) == std::vector<Outcome>{Outcome::stored, Outcome::stored});
    CHECK(fixture.writer.last_task_event_id() == 12);
}

TEST_CASE("task events: an old event that arrives late is stored but does not move the state back") {
    CommitLoopFixture fixture;
    CHECK(store(fixture.writer, {make_task_event(1, 7, "submitted", "queued", kStart),
                                 make_task_event(3, 7, "to_pickup", "to_pickup", kStart + 2 * kSecond),
                                 make_task_event(2, 7, "assigned", "assigned", kStart + kSecond)}) ==
          std::vector<Outcome>{Outcome::stored, Outcome::stored, Outcome::stored});
    CHECK(task_column(fixture, "state || ' ' || last_event_id", 7) == "to_pickup 3");
    CHECK(task_column(fixture, "updated_utime", 7) == std::to_string(kStart + 2 * kSecond));
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event") == 3);
}

TEST_CASE("task events: an event for an unknown task is skipped and counted, and the transaction goes on") {
    CommitLoopFixture fixture;
    fixture.queue.push(make_measurement("mag", 1, kStart));
    fixture.queue.push(make_task_event(5, 42, "assigned", "assigned", kStart));  // task 42 was never submitted
    fixture.queue.push(make_task_event(0, 42, "submitted", "queued", kStart));   // ids must be positive
    fixture.queue.push(make_task_event(6, -1, "submitted", "queued", kStart));
    fixture.queue.push(make_measurement("mag", 2, kStart + 1));
    fixture.queue.close();
    fixture.run();

    CHECK(fixture.count("SELECT COUNT(*) FROM measurement") == 2);  // the same transaction's, both
    CHECK(fixture.count("SELECT COUNT(*) FROM task") == 0);
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event") == 0);
    REQUIRE(fixture.announced.size() == 1);
    CHECK(fixture.announced.back().n_measurements == 2);  // measurements only
    CHECK(fixture.announced.back().last_task_event_id == 0);
    const auto refused = fixture.refusals.snapshot();
    REQUIRE(refused.size() == 1);
    CHECK(refused.front().channel == "DIDDY_TASK_EVENT");
    CHECK(refused.front().implausible == 3);
    CHECK_THAT(refused.front().last, Catch::Contains("task event 6") && Catch::Contains("task -1"));
}

TEST_CASE("task events: the refusal of an unknown task names the task and the event") {
    CommitLoopFixture fixture;
    fixture.queue.push(make_task_event(5, 42, "assigned", "assigned", kStart));
    fixture.queue.close();
    fixture.run();
    const auto refused = fixture.refusals.snapshot();
    REQUIRE(refused.size() == 1);
    CHECK_THAT(refused.front().last, Catch::Contains("task event 5") && Catch::Contains("no task 42") &&
                                         Catch::Contains("\"submitted\""));
}

TEST_CASE("task events: every commit announces the highest task event stored, also after a restart") {
    CommitLoopFixture fixture;
    fixture.queue.push(make_task_event(1, 1, "submitted", "queued", kStart));
    fixture.queue.push(make_measurement("mag", 1, kStart + 1));
    fixture.queue.push(make_task_event(2, 1, "assigned", "assigned", kStart + 2));
    fixture.queue.close();
    fixture.run();
    REQUIRE(fixture.announced.size() == 1);
    CHECK(fixture.announced.back().last_task_event_id == 2);
    CHECK(fixture.announced.back().n_measurements == 1);
    CHECK(fixture.announced.back().utime == kStart + 1);  // the measurements' time, as before

    // A writer started again on the file goes on from what it holds.
    fixture.announced.clear();
    WhiteboardWriter restarted(fixture.file, Synchronous::normal);
    IngestQueue again;
    again.push(make_measurement("mag", 2, kStart + 3));
    again.close();
    CommitLoop(restarted, again, {}, [&](const diddy::db_commit_t& commit) { fixture.announced.push_back(commit); },
               fixture.refusals, [&] { return fixture.wall_now; })
        .run();
    REQUIRE(fixture.announced.size() == 1);
    CHECK(fixture.announced.back().last_task_event_id == 2);
    CHECK(fixture.announced.back().last_measurement_id == 2);
}

TEST_CASE("task events: a transaction of resends alone is committed and announced, the dispatcher's receipt") {
    CommitLoopFixture fixture;
    CommitLoopSettings settings;
    settings.batch = 1;
    const auto submitted = make_task_event(1, 1, "submitted", "queued", kStart);
    fixture.queue.push(submitted);
    fixture.queue.push(submitted);  // its receipt was lost: sent again
    fixture.queue.close();
    auto loop = fixture.make_loop(fixture.queue, settings);
    loop.run();
    REQUIRE(fixture.announced.size() == 2);
    CHECK(fixture.announced.back().last_task_event_id == 1);
    CHECK(fixture.announced.back().n_measurements == 0);
    CHECK(fixture.announced.back().utime == kStart);  // no measurement in it: the event's time
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event") == 1);
    const CommitLoopTotals totals = loop.totals();  // what the writer's status says
    CHECK(totals.last_task_event_id == 1);
    CHECK(totals.task_events == 1);
    CHECK(totals.measurements == 0);
    CHECK(totals.transactions == 2);
}

TEST_CASE("task events: retention deletes measurements only, never tasks or their events") {
    CommitLoopFixture fixture;
    CommitLoopSettings settings;
    settings.keep_rows = 5;
    fixture.queue.push(make_task_event(1, 1, "submitted", "queued", kStart));
    for (int64_t seq = 1; seq <= 50; ++seq) fixture.queue.push(make_measurement("mag", seq, kStart + seq));
    fixture.queue.push(make_task_event(2, 1, "delivered", "delivered", kStart + 51));
    fixture.queue.close();
    fixture.run(settings);
    CHECK(fixture.count("SELECT COUNT(*) FROM measurement") == 5);
    CHECK(fixture.count("SELECT COUNT(*) FROM task") == 1);
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event") == 2);
    // By age too, however old the events are.
    CHECK(fixture.writer.delete_oldest({0, kStart + 1000 * kSecond, 0, true}, 500) == 4);
    CHECK(fixture.count("SELECT COUNT(*) FROM task_event") == 2);
    CHECK(task_column(fixture, "state", 1) == "delivered");
}
