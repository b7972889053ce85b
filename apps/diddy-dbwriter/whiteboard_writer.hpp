#pragma once
// Writes the whiteboard (core/whiteboard/schema.hpp): opens or creates the file, WAL,
// foreign keys on, and prepared statements for everything the commit loop writes. Every
// write happens inside begin() ... commit(): a reader, or a restart after a crash, sees
// whole transactions or nothing.

#include "loss_tracker.hpp"

#include <diddy/measurement_t.hpp>
#include <diddy/task_event_t.hpp>

#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>

struct sqlite3;
struct sqlite3_stmt;

namespace diddy::dbwriter {

class WriterError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class Synchronous { normal, full };

class WhiteboardWriter {
public:
    // Throws WriterError with the file and the fix: read-only, not a SQLite database, corrupt.
    WhiteboardWriter(const std::filesystem::path& file, Synchronous synchronous);
    ~WhiteboardWriter();
    WhiteboardWriter(const WhiteboardWriter&) = delete;
    WhiteboardWriter& operator=(const WhiteboardWriter&) = delete;

    void begin();
    // Inserts the measurement and its loads; registers its sensor on first sight. Returns the id.
    int64_t insert(const measurement_t& measurement);
    void save_loss(const std::string& sensor, const SensorLoss& loss);

    // A task event into task_event, and its task's row brought up to date (docs/tasks.md):
    // "submitted" makes the row; a newer event than the row's last_event_id sets its state.
    // What could not be stored is not written at all, so that the transaction goes on.
    enum class TaskEventOutcome {
        stored,
        resent,        // its event_id is stored already: nothing changes
        early,         // the event before it (previous_event_id) is not stored yet: it comes again
        unknown_task,  // no task row for its task_id: its "submitted" never came
        bad_id,        // event_id or task_id not positive
    };
    TaskEventOutcome store_task_event(const task_event_t& event);
    // Throws WriterError (after rolling back) when the commit fails, e.g. SQLITE_FULL; what
    // was committed before stays.
    void commit();
    void rollback();
    bool in_transaction() const { return in_transaction_; }

    // What earlier writers stored in sensor_loss, by sensor name.
    std::map<std::string, SensorLoss> stored_losses();
    int64_t last_measurement_id();  // highest measurement.id committed, 0 if none
    int64_t last_task_event_id();   // highest task_event.id committed, 0 if none

    // Retention: deletes up to `limit` of the oldest measurements (and their loads) that are
    // beyond the newest `keep_rows` (0 = no limit) and older than their clock's cut-off: a
    // wall-clock row older than `wall_cutoff`, a simulated-time row older than `sim_cutoff`
    // (0 = no cut-off for that clock; both 0 = by count only). In a transaction of its own.
    // Returns how many it deleted. Tasks and their events are never deleted: a dispatcher
    // started again reads its tasks back from them.
    struct Retention {
        int64_t keep_rows = 0;
        int64_t wall_cutoff = 0;
        int64_t sim_cutoff = 0;
        bool by_age = false;  // keep_seconds is set: a row with no cut-off for its clock stays
    };
    int delete_oldest(const Retention& retention, int limit);

    // Pages written to the WAL since it was last checkpointed whole.
    int wal_pages() const { return wal_pages_; }
    // Copies the WAL into the database as far as readers allow (a passive checkpoint).
    void checkpoint();

    const std::filesystem::path& file() const { return file_; }
    // The whiteboard's identity (table whiteboard, key 'id'): made when the file is, kept for good.
    const std::string& whiteboard_id() const { return whiteboard_id_; }
    sqlite3* handle() { return database_; }  // for tests

private:
    void add_missing_columns();  // of a whiteboard an older writer made
    void close();                // its statements and the connection
    std::string read_or_make_id();
    int64_t sensor_id(const std::string& name);
    void insert_task(const task_event_t& submitted);
    std::optional<int64_t> task_last_event_id(int64_t task_id);  // none: no such task
    bool task_event_stored(int64_t event_id);
    bool insert_task_event(const task_event_t& event);            // false: stored already
    void update_task(const task_event_t& event);
    int64_t max_id(const char* table);
    void execute(const char* sql, const char* doing);
    sqlite3_stmt* prepare(const char* sql);
    [[noreturn]] void fail(const std::string& doing, int status);
    static int on_wal_commit(void* self, sqlite3* database, const char* name, int pages_in_wal);

    std::filesystem::path file_;
    std::string whiteboard_id_;
    sqlite3* database_ = nullptr;
    sqlite3_stmt* insert_sensor_ = nullptr;
    sqlite3_stmt* select_sensor_ = nullptr;
    sqlite3_stmt* insert_measurement_ = nullptr;
    sqlite3_stmt* insert_load_ = nullptr;
    sqlite3_stmt* save_loss_ = nullptr;
    sqlite3_stmt* insert_task_ = nullptr;
    sqlite3_stmt* select_task_ = nullptr;
    sqlite3_stmt* select_task_event_ = nullptr;
    sqlite3_stmt* insert_task_event_ = nullptr;
    sqlite3_stmt* update_task_ = nullptr;
    std::map<std::string, int64_t> sensor_ids_;
    bool in_transaction_ = false;
    int wal_pages_ = 0;
};

}  // namespace diddy::dbwriter
