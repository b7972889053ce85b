#include "task_reader.hpp"

#include <sqlite3.h>

namespace diddy::whiteboard {

namespace {

// The columns of StoredTask, in its order, from a task row `t`.
constexpr const char* kTaskColumns =
    "SELECT t.id, t.request_id, t.pickup, t.dropoff, t.submitted_utime, t.deadline_utime, t.updated_utime, t.state, "
    "t.robot, t.detail, (SELECT COALESCE(SUM(e.held_s), 0) FROM task_event e WHERE e.task_id = t.id), t.last_event_id ";
constexpr const char* kFinished = "('delivered', 'cancelled')";

std::string open_tasks_sql() {
    return kTaskColumns + std::string("FROM task t WHERE t.state NOT IN ") + kFinished + " ORDER BY t.id";
}

// The ?1 finished tasks whose last events are the newest (those that finished last), by id.
std::string finished_tasks_sql() {
    return kTaskColumns + std::string("FROM (SELECT * FROM task WHERE state IN ") + kFinished +
           " ORDER BY last_event_id DESC LIMIT ?1) t ORDER BY t.id";
}

constexpr const char* kCounts =
    "SELECT COUNT(*), COALESCE(SUM(state = 'delivered'), 0), "
    "COALESCE(SUM(state = 'delivered' AND deadline_utime > 0 AND updated_utime > deadline_utime), 0), "
    "COALESCE(SUM(state = 'cancelled'), 0) FROM task";

// A prepared statement that is finalized however the read ends.
class Statement {
public:
    Statement(sqlite3* database, const char* sql) { status_ = sqlite3_prepare_v2(database, sql, -1, &statement_, nullptr); }
    ~Statement() { sqlite3_finalize(statement_); }
    Statement(const Statement&) = delete;
    Statement& operator=(const Statement&) = delete;
    bool prepared() const { return status_ == SQLITE_OK; }
    sqlite3_stmt* get() const { return statement_; }

private:
    sqlite3_stmt* statement_ = nullptr;
    int status_ = SQLITE_OK;
};

std::string text(sqlite3_stmt* statement, int column) {
    const auto* value = reinterpret_cast<const char*>(sqlite3_column_text(statement, column));
    return value != nullptr ? value : "";
}

// kTaskColumns are StoredTask's fields, in their order.
StoredTask task_of(sqlite3_stmt* row) {
    const auto integer = [row](int column) { return sqlite3_column_int64(row, column); };
    return {integer(0), integer(1), text(row, 2),  text(row, 3), integer(4),  integer(5),
            integer(6), text(row, 7), text(row, 8), text(row, 9), sqlite3_column_double(row, 10), integer(11)};
}

// Ends the read transaction whatever happens in it: the writer may checkpoint past it then.
class ReadTransaction {
public:
    explicit ReadTransaction(sqlite3* database) : database_(database) {
        began_ = sqlite3_exec(database_, "BEGIN", nullptr, nullptr, nullptr) == SQLITE_OK;
    }
    ~ReadTransaction() {
        if (began_) sqlite3_exec(database_, "COMMIT", nullptr, nullptr, nullptr);
    }
    ReadTransaction(const ReadTransaction&) = delete;
    ReadTransaction& operator=(const ReadTransaction&) = delete;
    bool began() const { return began_; }

private:
    sqlite3* database_;
    bool began_ = false;
};

}  // namespace

TaskReader::TaskReader(const std::filesystem::path& file)
    // WhiteboardReader refuses, with the fix, a file that is missing or no whiteboard.
    : file_(file), whiteboard_id_(WhiteboardReader(file).whiteboard_id()) {
    sqlite3* opened = nullptr;
    const int status = sqlite3_open_v2(file_.c_str(), &opened, SQLITE_OPEN_READONLY, nullptr);
    database_.reset(opened);  // closed also when the open failed
    if (status != SQLITE_OK) {
        throw WhiteboardError("cannot open whiteboard " + file_.string() + " read-only: " + sqlite3_errstr(status));
    }
    sqlite3_busy_timeout(opened, 1000);
}

void TaskReader::Close::operator()(sqlite3* database) const { sqlite3_close(database); }

[[noreturn]] void TaskReader::fail(const std::string& doing) {
    throw WhiteboardError("reading " + doing + " from whiteboard " + file_.string() + " failed: " +
                          sqlite3_errmsg(database_.get()));
}

bool TaskReader::has_task_tables() {
    return read_int("SELECT COUNT(*) FROM sqlite_master WHERE type = 'table' AND name IN ('task', 'task_event')") == 2;
}

int64_t TaskReader::read_int(const char* sql) {
    Statement statement(database_.get(), sql);
    if (!statement.prepared() || sqlite3_step(statement.get()) != SQLITE_ROW) fail("the tasks");
    return sqlite3_column_int64(statement.get(), 0);
}

void TaskReader::read_tasks(const std::string& sql, int64_t limit, std::vector<StoredTask>& into) {
    Statement statement(database_.get(), sql.c_str());
    if (!statement.prepared()) fail("the tasks");
    if (sqlite3_bind_parameter_count(statement.get()) > 0) sqlite3_bind_int64(statement.get(), 1, limit);
    int status;
    while ((status = sqlite3_step(statement.get())) == SQLITE_ROW) into.push_back(task_of(statement.get()));
    if (status != SQLITE_DONE) fail("the tasks");
}

void TaskReader::read_requests(StoredTasks& tasks) {
    Statement statement(database_.get(), "SELECT request_id, id FROM task ORDER BY id");
    if (!statement.prepared()) fail("the tasks' requests");
    int status;
    while ((status = sqlite3_step(statement.get())) == SQLITE_ROW) {
        tasks.task_of_request[sqlite3_column_int64(statement.get(), 0)] = sqlite3_column_int64(statement.get(), 1);
    }
    if (status != SQLITE_DONE) fail("the tasks' requests");
}

void TaskReader::read_counts(StoredTasks& tasks) {
    Statement statement(database_.get(), kCounts);
    if (!statement.prepared() || sqlite3_step(statement.get()) != SQLITE_ROW) fail("the task counts");
    tasks.submitted = sqlite3_column_int64(statement.get(), 0);
    tasks.delivered = sqlite3_column_int64(statement.get(), 1);
    tasks.late = sqlite3_column_int64(statement.get(), 2);
    tasks.cancelled = sqlite3_column_int64(statement.get(), 3);
}

StoredTasks TaskReader::read(std::size_t newest_finished) {
    StoredTasks tasks;
    // One snapshot: a commit between two of the reads must not show a task in neither list.
    ReadTransaction transaction(database_.get());
    if (!transaction.began()) fail("the tasks");
    if (!has_task_tables()) return tasks;  // an older writer's file: no tasks yet
    read_tasks(open_tasks_sql(), 0, tasks.open);
    read_tasks(finished_tasks_sql(), static_cast<int64_t>(newest_finished), tasks.finished);
    read_requests(tasks);
    read_counts(tasks);
    tasks.last_task_id = read_int("SELECT COALESCE(MAX(id), 0) FROM task");
    tasks.last_event_id = read_int("SELECT COALESCE(MAX(id), 0) FROM task_event");
    return tasks;
}

}  // namespace diddy::whiteboard
