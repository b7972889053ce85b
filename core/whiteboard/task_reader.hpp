#pragma once
// Reads the transport tasks back from the whiteboard (tables task and task_event, written by
// diddy-dbwriter from the dispatcher's task_event_t), for a dispatcher that starts again: its
// open tasks, the last finished ones, and the numbers it goes on from. Read-only, like
// WhiteboardReader: the writer is never blocked.

#include "whiteboard_reader.hpp"  // WhiteboardError

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

struct sqlite3;

namespace diddy::whiteboard {

// One task row (docs/tasks.md for its states).
struct StoredTask {
    int64_t id = 0;
    int64_t request_id = 0;
    std::string pickup, dropoff;
    int64_t submitted_utime = 0, deadline_utime = 0, updated_utime = 0;
    std::string state, robot, detail;
    double held_s = 0.0;          // the sum of its events' held_s
    int64_t last_event_id = 0;
};

struct StoredTasks {
    std::vector<StoredTask> open;       // every task whose state is not delivered or cancelled, by id
    std::vector<StoredTask> finished;   // the newest `newest_finished` finished ones (by their last event), by id
    std::map<int64_t, int64_t> task_of_request;  // request_id -> task id, of every task
    int64_t last_task_id = 0;           // MAX(task.id), 0 none
    int64_t last_event_id = 0;          // MAX(task_event.id), 0 none
    int64_t submitted = 0, delivered = 0, late = 0, cancelled = 0;  // counts over the whole file;
        // late: delivered with deadline_utime > 0 and updated_utime > deadline_utime
};

class TaskReader {
public:
    // Opens `file` read-only. Throws WhiteboardError naming the file and the fix when it
    // cannot (no such file yet: is diddy-dbwriter running with the same --database?).
    explicit TaskReader(const std::filesystem::path& file);

    // All of it from one snapshot of the file. A whiteboard an older diddy-dbwriter made has
    // no task tables: it holds no tasks, so the result is empty. Throws WhiteboardError when
    // the file cannot be read.
    StoredTasks read(std::size_t newest_finished = 20);
    // As WhiteboardReader's: the id diddy-dbwriter announces in every db_commit_t.
    const std::string& whiteboard_id() const { return whiteboard_id_; }

    const std::filesystem::path& file() const { return file_; }

private:
    bool has_task_tables();
    void read_tasks(const std::string& sql, int64_t limit, std::vector<StoredTask>& into);
    void read_requests(StoredTasks& tasks);
    void read_counts(StoredTasks& tasks);
    int64_t read_int(const char* sql);
    [[noreturn]] void fail(const std::string& doing);

    struct Close {
        void operator()(sqlite3* database) const;
    };

    std::filesystem::path file_;
    std::string whiteboard_id_;
    std::unique_ptr<sqlite3, Close> database_;
};

}  // namespace diddy::whiteboard
