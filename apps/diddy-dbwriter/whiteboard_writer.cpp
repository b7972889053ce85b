#include "whiteboard_writer.hpp"

#include "schema.hpp"

#include <sqlite3.h>

#include <cstdio>
#include <cstring>
#include <diddy/random_id.hpp>

namespace diddy::dbwriter {

namespace {

// SQLite's message, with the result code's name when that says more.
std::string describe(const std::string& message, int status) {
    const std::string name = sqlite3_errstr(status);
    return message == name ? message : message + " (" + name + ")";
}

// What to do about a failure, by SQLite's primary result code.
std::string remedy(int status) {
    switch (status & 0xff) {
    case SQLITE_NOTADB:
        return "it is not a SQLite database: give another --database, or move the file away";
    case SQLITE_CORRUPT:
        return "the database is corrupt: move it away (or restore a copy) and start again";
    case SQLITE_READONLY:
    case SQLITE_CANTOPEN:
    case SQLITE_PERM:
        return "make the file and its directory writable, or give another --database";
    case SQLITE_FULL:
        return "the disk is full: free space and restart; what was committed before is intact";
    case SQLITE_IOERR:
        return "the disk failed: check it; what was committed before is intact";
    case SQLITE_BUSY:
    case SQLITE_LOCKED:
        return "another process holds a write lock on it: only diddy-dbwriter may write the whiteboard";
    default:
        return "see the SQLite message";
    }
}

// Each parameter by its type: an LCM boolean (int8_t) must be made a bool first, or it
// matches none of them.
void bind(sqlite3_stmt* statement, int index, int64_t value) { sqlite3_bind_int64(statement, index, value); }
void bind(sqlite3_stmt* statement, int index, bool value) { sqlite3_bind_int(statement, index, value ? 1 : 0); }
void bind(sqlite3_stmt* statement, int index, double value) { sqlite3_bind_double(statement, index, value); }
void bind(sqlite3_stmt* statement, int index, const std::string& text) {
    // SQLITE_TRANSIENT: SQLite copies the text, which need not outlive the call.
    sqlite3_bind_text(statement, index, text.c_str(), static_cast<int>(text.size()), SQLITE_TRANSIENT);
}

// Binds `values` to ?1, ?2, ... in order, runs the statement once and resets it. Returns
// sqlite3_step's status.
template <class... Values>
int run(sqlite3_stmt* statement, const Values&... values) {
    int index = 0;
    (bind(statement, ++index, values), ...);
    const int status = sqlite3_step(statement);
    sqlite3_reset(statement);
    return status;
}

}  // namespace

[[noreturn]] void WhiteboardWriter::fail(const std::string& doing, int status) {
    const std::string message = database_ ? sqlite3_errmsg(database_) : sqlite3_errstr(status);
    throw WriterError("cannot " + doing + " whiteboard " + file_.string() + ": " + describe(message, status) + ": " +
                      remedy(status));
}

void WhiteboardWriter::execute(const char* sql, const char* doing) {
    const int status = sqlite3_exec(database_, sql, nullptr, nullptr, nullptr);
    if (status != SQLITE_OK) fail(doing, sqlite3_extended_errcode(database_));
}

sqlite3_stmt* WhiteboardWriter::prepare(const char* sql) {
    sqlite3_stmt* statement = nullptr;
    const int status = sqlite3_prepare_v3(database_, sql, -1, SQLITE_PREPARE_PERSISTENT, &statement, nullptr);
    if (status != SQLITE_OK) fail(std::string("prepare '") + sql + "' on", status);
    return statement;
}

WhiteboardWriter::WhiteboardWriter(const std::filesystem::path& file, Synchronous synchronous) : file_(file) {
    try {
        const int status = sqlite3_open_v2(file_.c_str(), &database_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr);
        if (status != SQLITE_OK) fail("open", status);
        sqlite3_extended_result_codes(database_, 1);
        sqlite3_busy_timeout(database_, 5000);

        // The first read of the file: a file that is no database fails here.
        sqlite3_stmt* journal = prepare("PRAGMA journal_mode=WAL");
        const int stepped = sqlite3_step(journal);
        const std::string mode = stepped == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(journal, 0)) : "";
        sqlite3_finalize(journal);
        if (stepped != SQLITE_ROW) fail("open", sqlite3_extended_errcode(database_));
        if (sqlite3_db_readonly(database_, "main") == 1) fail("write", SQLITE_READONLY);
        if (mode != "wal") {
            throw WriterError("cannot switch whiteboard " + file_.string() + " to WAL (journal_mode is " + mode +
                              "): make the file and its directory writable, or give another --database");
        }
        execute(synchronous == Synchronous::full ? "PRAGMA synchronous=FULL" : "PRAGMA synchronous=NORMAL",
                "configure");
        execute("PRAGMA foreign_keys=ON", "configure");
        // Our hook replaces SQLite's automatic checkpoint, which would run (an fdatasync)
        // inside a COMMIT, before that commit is announced: CommitLoop checkpoints instead,
        // after announcing, when the queue is empty.
        sqlite3_wal_hook(database_, &WhiteboardWriter::on_wal_commit, this);

        sqlite3_stmt* check = prepare("PRAGMA quick_check");
        const int checked = sqlite3_step(check);
        const std::string verdict = checked == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(check, 0)) : "";
        sqlite3_finalize(check);
        if (checked != SQLITE_ROW) fail("check", sqlite3_extended_errcode(database_));
        if (verdict != "ok") {
            throw WriterError("whiteboard " + file_.string() + " is corrupt (quick_check: " + verdict +
                              "): move it away (or restore a copy) and start again");
        }

        execute(whiteboard::kSchema, "create the tables of");
        add_missing_columns();
        whiteboard_id_ = read_or_make_id();
        insert_sensor_ = prepare("INSERT OR IGNORE INTO sensor(name) VALUES(?1)");
        select_sensor_ = prepare("SELECT id FROM sensor WHERE name = ?1");
        insert_measurement_ = prepare(
            "INSERT INTO measurement(sensor_id, timestamp, utime, seq, session, sim_time) VALUES(?1, ?2, ?3, ?4, ?5, ?6)");
        insert_load_ = prepare("INSERT INTO dataLoad(measurement_id, value, description) VALUES(?1, ?2, ?3)");
        save_loss_ = prepare(
            "INSERT INTO sensor_loss(sensor_id, last_seq, received, lost, session) VALUES(?1, ?2, ?3, ?4, ?5) "
            "ON CONFLICT(sensor_id) DO UPDATE SET last_seq = excluded.last_seq, received = excluded.received, "
            "lost = excluded.lost, session = excluded.session");
        insert_task_ = prepare(
            "INSERT OR IGNORE INTO task(id, request_id, pickup, dropoff, deadline_utime, submitted_utime, state, robot, "
            "updated_utime, last_event_id, detail, sim_time, dispatcher) "
            "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?6, ?9, ?10, ?11, ?12)");
        select_task_ = prepare("SELECT last_event_id FROM task WHERE id = ?1");
        select_task_event_ = prepare("SELECT 1 FROM task_event WHERE id = ?1");
        insert_task_event_ = prepare(
            "INSERT OR IGNORE INTO task_event(id, task_id, utime, timestamp, sim_time, event, state, robot, held_s, detail) "
            "VALUES(?1, ?2, ?3, ?4, ?5, ?6, ?7, ?8, ?9, ?10)");
        update_task_ = prepare(
            "UPDATE task SET state = ?2, robot = ?3, updated_utime = ?4, detail = ?5, last_event_id = ?6 "
            "WHERE id = ?1");
    } catch (...) {
        close();
        throw;
    }
}

WhiteboardWriter::~WhiteboardWriter() {
    if (in_transaction_) rollback();
    close();
}

void WhiteboardWriter::close() {
    for (auto* statement : {insert_sensor_, select_sensor_, insert_measurement_, insert_load_, save_loss_, insert_task_,
                            select_task_, select_task_event_, insert_task_event_, update_task_}) {
        sqlite3_finalize(statement);
    }
    sqlite3_close(database_);
    database_ = nullptr;
}

void WhiteboardWriter::add_missing_columns() {
    for (const auto& added : whiteboard::kAddedColumns) {
        sqlite3_stmt* columns = prepare(("PRAGMA table_info(" + std::string(added.table) + ")").c_str());
        bool present = false;
        while (sqlite3_step(columns) == SQLITE_ROW) {
            const auto* name = reinterpret_cast<const char*>(sqlite3_column_text(columns, 1));
            present = present || (name != nullptr && std::strcmp(name, added.column) == 0);
        }
        sqlite3_finalize(columns);
        if (!present) {
            const std::string alter =
                "ALTER TABLE " + std::string(added.table) + " ADD COLUMN " + added.column + " " + added.declaration;
            execute(alter.c_str(), "add a column to");
        }
    }
}

std::string WhiteboardWriter::read_or_make_id() {
    // 63 random bits in hex: the file's identity for as long as it lives.
    char made[17];
    std::snprintf(made, sizeof made, "%016llx", static_cast<unsigned long long>(random_id()));
    sqlite3_stmt* insert = prepare("INSERT OR IGNORE INTO whiteboard(key, value) VALUES('id', ?1)");
    sqlite3_bind_text(insert, 1, made, -1, SQLITE_TRANSIENT);
    const int inserted = sqlite3_step(insert);
    sqlite3_finalize(insert);
    if (inserted != SQLITE_DONE) fail("give an id to", sqlite3_extended_errcode(database_));
    sqlite3_stmt* select = prepare("SELECT value FROM whiteboard WHERE key = 'id'");
    const int selected = sqlite3_step(select);
    const std::string id =
        selected == SQLITE_ROW ? reinterpret_cast<const char*>(sqlite3_column_text(select, 0)) : std::string();
    sqlite3_finalize(select);
    if (selected != SQLITE_ROW) fail("read the id of", sqlite3_extended_errcode(database_));
    return id;
}

void WhiteboardWriter::begin() {
    execute("BEGIN IMMEDIATE", "begin a transaction on");
    in_transaction_ = true;
}

void WhiteboardWriter::commit() {
    const int status = sqlite3_exec(database_, "COMMIT", nullptr, nullptr, nullptr);
    if (status != SQLITE_OK) {
        const int code = sqlite3_extended_errcode(database_);
        const std::string message = sqlite3_errmsg(database_);
        rollback();
        throw WriterError("cannot commit to whiteboard " + file_.string() + ": " + describe(message, code) + ": " +
                          remedy(code));
    }
    in_transaction_ = false;
}

void WhiteboardWriter::rollback() {
    if (!sqlite3_get_autocommit(database_)) sqlite3_exec(database_, "ROLLBACK", nullptr, nullptr, nullptr);
    in_transaction_ = false;
    sensor_ids_.clear();  // sensors registered in the lost transaction are gone
}

int64_t WhiteboardWriter::sensor_id(const std::string& name) {
    if (auto known = sensor_ids_.find(name); known != sensor_ids_.end()) return known->second;
    if (sensor_ids_.size() >= 4096) sensor_ids_.clear();  // made-up names: the table knows them all anyway
    sqlite3_bind_text(insert_sensor_, 1, name.c_str(), static_cast<int>(name.size()), SQLITE_TRANSIENT);
    int status = sqlite3_step(insert_sensor_);
    sqlite3_reset(insert_sensor_);
    if (status != SQLITE_DONE) fail("register sensor '" + name + "' in", sqlite3_extended_errcode(database_));
    sqlite3_bind_text(select_sensor_, 1, name.c_str(), static_cast<int>(name.size()), SQLITE_TRANSIENT);
    status = sqlite3_step(select_sensor_);
    const int64_t id = status == SQLITE_ROW ? sqlite3_column_int64(select_sensor_, 0) : 0;
    sqlite3_reset(select_sensor_);
    if (status != SQLITE_ROW) fail("find sensor '" + name + "' in", sqlite3_extended_errcode(database_));
    sensor_ids_.emplace(name, id);
    return id;
}

int64_t WhiteboardWriter::insert(const measurement_t& measurement) {
    const int64_t sensor = sensor_id(measurement.sensor);
    const std::string timestamp = whiteboard::timestamp_text(measurement.utime, measurement.sim_time);
    sqlite3_bind_int64(insert_measurement_, 1, sensor);
    sqlite3_bind_text(insert_measurement_, 2, timestamp.c_str(), static_cast<int>(timestamp.size()), SQLITE_TRANSIENT);
    sqlite3_bind_int64(insert_measurement_, 3, measurement.utime);
    sqlite3_bind_int64(insert_measurement_, 4, measurement.seq);
    sqlite3_bind_int64(insert_measurement_, 5, measurement.session);
    sqlite3_bind_int(insert_measurement_, 6, measurement.sim_time ? 1 : 0);
    int status = sqlite3_step(insert_measurement_);
    sqlite3_reset(insert_measurement_);
    if (status != SQLITE_DONE) fail("insert a measurement into", sqlite3_extended_errcode(database_));
    const int64_t id = sqlite3_last_insert_rowid(database_);
    for (const auto& load : measurement.loads) {
        sqlite3_bind_int64(insert_load_, 1, id);
        sqlite3_bind_double(insert_load_, 2, load.value);
        sqlite3_bind_text(insert_load_, 3, load.description.c_str(), static_cast<int>(load.description.size()),
                          SQLITE_TRANSIENT);
        status = sqlite3_step(insert_load_);
        sqlite3_reset(insert_load_);
        if (status != SQLITE_DONE) fail("insert a dataLoad into", sqlite3_extended_errcode(database_));
    }
    return id;
}

void WhiteboardWriter::save_loss(const std::string& sensor, const SensorLoss& loss) {
    sqlite3_bind_int64(save_loss_, 1, sensor_id(sensor));
    sqlite3_bind_int64(save_loss_, 2, loss.last_seq);
    sqlite3_bind_int64(save_loss_, 3, loss.received);
    sqlite3_bind_int64(save_loss_, 4, loss.lost);
    sqlite3_bind_int64(save_loss_, 5, loss.session);
    const int status = sqlite3_step(save_loss_);
    sqlite3_reset(save_loss_);
    if (status != SQLITE_DONE) fail("update sensor_loss in", sqlite3_extended_errcode(database_));
}

std::map<std::string, SensorLoss> WhiteboardWriter::stored_losses() {
    std::map<std::string, SensorLoss> losses;
    sqlite3_stmt* select = prepare(
        "SELECT s.name, l.last_seq, l.received, l.lost, l.session FROM sensor_loss l JOIN sensor s ON s.id = l.sensor_id");
    int status;
    while ((status = sqlite3_step(select)) == SQLITE_ROW) {
        losses[reinterpret_cast<const char*>(sqlite3_column_text(select, 0))] = {
            sqlite3_column_int64(select, 1), sqlite3_column_int64(select, 2), sqlite3_column_int64(select, 3),
            sqlite3_column_int64(select, 4)};
    }
    sqlite3_finalize(select);
    if (status != SQLITE_DONE) fail("read sensor_loss from", sqlite3_extended_errcode(database_));
    return losses;
}

int64_t WhiteboardWriter::max_id(const char* table) {
    sqlite3_stmt* select = prepare(("SELECT COALESCE(MAX(id), 0) FROM " + std::string(table)).c_str());
    const int status = sqlite3_step(select);
    const int64_t id = status == SQLITE_ROW ? sqlite3_column_int64(select, 0) : 0;
    sqlite3_finalize(select);
    if (status != SQLITE_ROW) fail(std::string("read the last ") + table + " id of", sqlite3_extended_errcode(database_));
    return id;
}

int64_t WhiteboardWriter::last_measurement_id() { return max_id("measurement"); }

int64_t WhiteboardWriter::last_task_event_id() { return max_id("task_event"); }

void WhiteboardWriter::insert_task(const task_event_t& submitted) {
    // Its utime is both submitted_utime and updated_utime (?6).
    const int status = run(insert_task_, submitted.task_id, submitted.request_id, submitted.pickup, submitted.dropoff,
                           submitted.deadline_utime, submitted.utime, submitted.state, submitted.robot,
                           submitted.event_id, submitted.detail, submitted.sim_time != 0, submitted.dispatcher);
    if (status != SQLITE_DONE) {
        fail("insert task " + std::to_string(submitted.task_id) + " into", sqlite3_extended_errcode(database_));
    }
}

std::optional<int64_t> WhiteboardWriter::task_last_event_id(int64_t task_id) {
    bind(select_task_, 1, task_id);
    const int status = sqlite3_step(select_task_);
    const std::optional<int64_t> last =
        status == SQLITE_ROW ? std::optional<int64_t>(sqlite3_column_int64(select_task_, 0)) : std::nullopt;
    sqlite3_reset(select_task_);
    if (status != SQLITE_ROW && status != SQLITE_DONE) {
        fail("find task " + std::to_string(task_id) + " in", sqlite3_extended_errcode(database_));
    }
    return last;
}

bool WhiteboardWriter::task_event_stored(int64_t event_id) {
    bind(select_task_event_, 1, event_id);
    const int status = sqlite3_step(select_task_event_);
    sqlite3_reset(select_task_event_);
    if (status != SQLITE_ROW && status != SQLITE_DONE) {
        fail("find task event " + std::to_string(event_id) + " in", sqlite3_extended_errcode(database_));
    }
    return status == SQLITE_ROW;
}

bool WhiteboardWriter::insert_task_event(const task_event_t& event) {
    const int status = run(insert_task_event_, event.event_id, event.task_id, event.utime,
                           whiteboard::timestamp_text(event.utime, event.sim_time), event.sim_time != 0, event.event,
                           event.state, event.robot, event.held_s, event.detail);
    if (status != SQLITE_DONE) {
        fail("insert task event " + std::to_string(event.event_id) + " into", sqlite3_extended_errcode(database_));
    }
    return sqlite3_changes(database_) > 0;  // 0: OR IGNORE found its id there
}

void WhiteboardWriter::update_task(const task_event_t& event) {
    const int status =
        run(update_task_, event.task_id, event.state, event.robot, event.utime, event.detail, event.event_id);
    if (status != SQLITE_DONE) {
        fail("update task " + std::to_string(event.task_id) + " in", sqlite3_extended_errcode(database_));
    }
}

WhiteboardWriter::TaskEventOutcome WhiteboardWriter::store_task_event(const task_event_t& event) {
    if (event.event_id <= 0 || event.task_id <= 0) return TaskEventOutcome::bad_id;
    // In the chain's order only: so "the highest id stored" covers every event before it.
    if (event.previous_event_id > 0 && !task_event_stored(event.previous_event_id)) return TaskEventOutcome::early;
    if (event.event == "submitted") insert_task(event);  // a resent one finds its row there
    // Looked up first: the foreign key would fail the statement, and an error here must not
    // cost the transaction its measurements.
    const std::optional<int64_t> last_event_id = task_last_event_id(event.task_id);
    if (!last_event_id) return TaskEventOutcome::unknown_task;
    if (!insert_task_event(event)) return TaskEventOutcome::resent;
    // Only forward: an older event that arrives late is kept but does not set the state.
    if (event.event_id > *last_event_id) update_task(event);
    return TaskEventOutcome::stored;
}

int WhiteboardWriter::delete_oldest(const Retention& retention, int limit) {
    if (retention.keep_rows <= 0 && !retention.by_age) return 0;
    // Only the oldest `limit` rows are looked at, so one call costs little however big the
    // table is; the newest row always stays, so ids keep growing (readers count on it). Each
    // row's age is judged by its own clock: a wall-clock time and a simulated one say nothing
    // of each other.
    static constexpr const char* kDoomed =
        "SELECT id FROM (SELECT id, utime, sim_time FROM measurement ORDER BY id LIMIT ?1) "
        "WHERE id < (SELECT MAX(id) FROM measurement) "
        "AND (?2 <= 0 OR id <= (SELECT MAX(id) FROM measurement) - ?2) "
        "AND (?5 = 0 OR (sim_time = 0 AND ?3 > 0 AND utime < ?3) OR (sim_time <> 0 AND ?4 > 0 AND utime < ?4))";
    const std::string delete_loads = std::string("DELETE FROM dataLoad WHERE measurement_id IN (") + kDoomed + ")";
    const std::string delete_measurements = std::string("DELETE FROM measurement WHERE id IN (") + kDoomed + ")";
    begin();
    int deleted = 0;
    try {
        for (const std::string* sql : {&delete_loads, &delete_measurements}) {
            sqlite3_stmt* statement = prepare(sql->c_str());
            sqlite3_bind_int(statement, 1, limit);
            sqlite3_bind_int64(statement, 2, retention.keep_rows);
            sqlite3_bind_int64(statement, 3, retention.wall_cutoff);
            sqlite3_bind_int64(statement, 4, retention.sim_cutoff);
            sqlite3_bind_int(statement, 5, retention.by_age ? 1 : 0);
            const int status = sqlite3_step(statement);
            sqlite3_finalize(statement);
            if (status != SQLITE_DONE) fail("delete old measurements from", sqlite3_extended_errcode(database_));
            deleted = sqlite3_changes(database_);
        }
        commit();
    } catch (...) {
        if (in_transaction_) rollback();
        throw;
    }
    return deleted;
}

int WhiteboardWriter::on_wal_commit(void* self, sqlite3*, const char*, int pages_in_wal) {
    static_cast<WhiteboardWriter*>(self)->wal_pages_ = pages_in_wal;
    return SQLITE_OK;
}

void WhiteboardWriter::checkpoint() {
    // PASSIVE: copies what no reader still needs and never waits for one.
    int pages_in_wal = 0, pages_copied = 0;
    if (sqlite3_wal_checkpoint_v2(database_, nullptr, SQLITE_CHECKPOINT_PASSIVE, &pages_in_wal, &pages_copied) ==
            SQLITE_OK &&
        pages_copied == pages_in_wal) {
        wal_pages_ = 0;
    }
}

}  // namespace diddy::dbwriter
