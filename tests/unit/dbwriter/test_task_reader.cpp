// whiteboard::TaskReader on files diddy-dbwriter's own writer made: what a dispatcher that
// starts again reads back.

#include "commit_loop_fixture.hpp"
#include "task_reader.hpp"

#include <catch2/catch.hpp>

#include <vector>

using namespace diddy::dbwriter;
using diddy::whiteboard::StoredTask;
using diddy::whiteboard::TaskReader;
using diddy::whiteboard::WhiteboardError;

namespace {

std::vector<int64_t> ids_of(const std::vector<StoredTask>& tasks) {
    std::vector<int64_t> ids;
    for (const auto& task : tasks) ids.push_back(task.id);
    return ids;
}

diddy::task_event_t with(diddy::task_event_t event, const std::string& robot, double held_s = 0.0,
                         int64_t deadline_utime = 0) {
    event.robot = robot;
    event.held_s = held_s;
    event.deadline_utime = deadline_utime;
    return event;
}

// Six tasks, each at another stage, in one transaction.
void write_six_tasks(WhiteboardWriter& writer) {
    const std::vector<diddy::task_event_t> events{
        with(make_task_event(1, 1, "submitted", "queued", kStart), "", 0.0, kStart + 10 * kSecond),
        with(make_task_event(2, 1, "assigned", "assigned", kStart + kSecond), "r1"),
        with(make_task_event(3, 2, "submitted", "queued", kStart), "", 0.0, kStart + kSecond),
        make_task_event(4, 3, "submitted", "queued", kStart),
        with(make_task_event(5, 1, "delivered", "delivered", kStart + 5 * kSecond), "r1", 1.0),  // in time
        with(make_task_event(6, 2, "delivered", "delivered", kStart + 20 * kSecond), "r1"),       // late
        make_task_event(7, 3, "cancelled", "cancelled", kStart + 2 * kSecond),
        make_task_event(8, 4, "submitted", "queued", kStart + 3 * kSecond),
        with(make_task_event(9, 4, "assigned", "assigned", kStart + 4 * kSecond), "r2", 2.0),
        with(make_task_event(10, 4, "to_pickup", "to_pickup", kStart + 6 * kSecond), "r2", 0.5),
        make_task_event(11, 5, "submitted", "queued", kStart + 7 * kSecond),
        make_task_event(12, 6, "submitted", "queued", kStart + 8 * kSecond),
        make_task_event(13, 6, "cancelled", "cancelled", kStart + 8 * kSecond),
    };
    writer.begin();
    for (const auto& event : events) REQUIRE(writer.store_task_event(event) == WhiteboardWriter::TaskEventOutcome::stored);
    writer.commit();
}

}  // namespace

TEST_CASE("task reader: open and finished tasks, their numbers and the counts") {
    CommitLoopFixture fixture;  // its writer, on a fresh file
    write_six_tasks(fixture.writer);

    TaskReader reader(fixture.file);
    CHECK(reader.whiteboard_id() == fixture.writer.whiteboard_id());
    const auto tasks = reader.read();
    CHECK(ids_of(tasks.open) == std::vector<int64_t>{4, 5});
    CHECK(ids_of(tasks.finished) == std::vector<int64_t>{1, 2, 3, 6});
    CHECK(tasks.last_task_id == 6);
    CHECK(tasks.last_event_id == 13);
    CHECK(tasks.submitted == 6);
    CHECK(tasks.delivered == 2);
    CHECK(tasks.late == 1);  // task 2
    CHECK(tasks.cancelled == 2);
    CHECK(tasks.task_of_request == std::map<int64_t, int64_t>{{101, 1}, {102, 2}, {103, 3}, {104, 4}, {105, 5}, {106, 6}});

    REQUIRE(tasks.open.size() == 2);
    const StoredTask& moving = tasks.open.front();
    CHECK(moving.request_id == 104);
    CHECK(moving.pickup == "A");
    CHECK(moving.dropoff == "B");
    CHECK(moving.state == "to_pickup");
    CHECK(moving.robot == "r2");
    CHECK(moving.submitted_utime == kStart + 3 * kSecond);
    CHECK(moving.updated_utime == kStart + 6 * kSecond);
    CHECK(moving.deadline_utime == 0);
    CHECK(moving.held_s == Approx(2.5));  // over its events
    CHECK(moving.last_event_id == 10);
    const StoredTask& delivered = tasks.finished.front();
    CHECK(delivered.state == "delivered");
    CHECK(delivered.deadline_utime == kStart + 10 * kSecond);
    CHECK(delivered.held_s == Approx(1.0));
}

TEST_CASE("task reader: only the newest finished tasks, those that finished last") {
    CommitLoopFixture fixture;  // its writer, on a fresh file
    write_six_tasks(fixture.writer);
    const auto tasks = TaskReader(fixture.file).read(2);
    CHECK(ids_of(tasks.finished) == std::vector<int64_t>{3, 6});  // events 7 and 13, the last two
    CHECK(ids_of(tasks.open) == std::vector<int64_t>{4, 5});       // all of them, always
    CHECK(tasks.submitted == 6);                                   // counts over the whole file
    CHECK(tasks.task_of_request.size() == 6);
}

TEST_CASE("task reader: a whiteboard without task tables holds no tasks") {
    CommitLoopFixture fixture;  // its writer, on a fresh file
    fixture.queue.push(make_measurement("mag", 1, kStart));
    fixture.queue.close();
    fixture.run();
    drop_task_tables(fixture.writer.handle());

    TaskReader reader(fixture.file);
    const auto tasks = reader.read();
    CHECK(tasks.open.empty());
    CHECK(tasks.finished.empty());
    CHECK(tasks.task_of_request.empty());
    CHECK(tasks.last_task_id == 0);
    CHECK(tasks.last_event_id == 0);
    CHECK(tasks.submitted == 0);
    CHECK(reader.whiteboard_id() == fixture.writer.whiteboard_id());
}

TEST_CASE("task reader: an empty whiteboard holds no tasks either") {
    CommitLoopFixture fixture;  // its writer, on a fresh file
    const auto tasks = TaskReader(fixture.file).read();
    CHECK(tasks.open.empty());
    CHECK(tasks.last_event_id == 0);
}

TEST_CASE("task reader: a missing file or one that is no whiteboard is refused with the file and the fix") {
    TemporaryDirectory directory;
    const auto missing = directory.path / "missing.db";
    CHECK_THROWS_AS(TaskReader(missing), WhiteboardError);
    CHECK_THROWS_WITH(TaskReader(missing), Catch::Contains(missing.string()) && Catch::Contains("diddy-dbwriter"));
    const auto text = directory.path / "notes.txt";
    write_text_file(text);
    CHECK_THROWS_WITH(TaskReader(text), Catch::Contains(text.string()) && Catch::Contains("not a diddy whiteboard"));
}
