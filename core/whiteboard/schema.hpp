#pragma once
// The whiteboard database: SQLite, with the thesis's tables and column names (docs/bus-contract.md,
// "The whiteboard database"), so that the thesis's own query (its Figure 8.44) runs
// unchanged. Only diddy-dbwriter writes it; readers open it read-only (WAL: they never
// block the writer).

#include <cstdint>
#include <string>

namespace diddy::whiteboard {

// Creates what is missing; safe on an existing whiteboard. Run by the writer only, which
// then adds the columns an older writer's file lacks (add_missing_columns).
inline constexpr const char* kSchema = R"SQL(
CREATE TABLE IF NOT EXISTS whiteboard(   -- about the file itself: key 'id' is its identity
    key TEXT PRIMARY KEY,
    value TEXT NOT NULL);
CREATE TABLE IF NOT EXISTS sensor(
    id INTEGER PRIMARY KEY,
    name TEXT UNIQUE NOT NULL);
CREATE TABLE IF NOT EXISTS measurement(
    id INTEGER PRIMARY KEY,
    sensor_id INTEGER NOT NULL REFERENCES sensor(id),
    timestamp TEXT NOT NULL,          -- utime as text: 'YYYY-MM-DD HH:MM:SS' (UTC) as the thesis had it,
                                      -- or 'sim HHHH:MM:SS.mmm' for simulated time
    utime INTEGER NOT NULL,           -- microseconds, the measurement's own
    seq INTEGER NOT NULL,             -- the sensor's own number: gaps are measurements lost on the way
    session INTEGER NOT NULL DEFAULT 0,   -- the sensor component's run that numbered it
    sim_time INTEGER NOT NULL DEFAULT 0); -- 1: utime is simulated time (DIDDY_CLOCK), 0: the wall clock
CREATE TABLE IF NOT EXISTS dataLoad(
    id INTEGER PRIMARY KEY,
    measurement_id INTEGER NOT NULL REFERENCES measurement(id),
    value REAL,
    description TEXT);
CREATE INDEX IF NOT EXISTS dataLoad_by_measurement ON dataLoad(measurement_id);
CREATE TABLE IF NOT EXISTS sensor_loss(  -- per sensor: what the writer saw of its numbering
    sensor_id INTEGER PRIMARY KEY REFERENCES sensor(id),
    last_seq INTEGER NOT NULL,        -- in its newest session
    received INTEGER NOT NULL,
    lost INTEGER NOT NULL,            -- over all its sessions
    session INTEGER NOT NULL DEFAULT 0);
CREATE TABLE IF NOT EXISTS task(         -- one transport task (docs/tasks.md): its state is its newest event's
    id INTEGER PRIMARY KEY,           -- the dispatcher's number for it
    request_id INTEGER NOT NULL,      -- the client's request that submitted it
    pickup TEXT NOT NULL,
    dropoff TEXT NOT NULL,
    deadline_utime INTEGER NOT NULL DEFAULT 0,   -- 0: none
    submitted_utime INTEGER NOT NULL,
    state TEXT NOT NULL,
    robot TEXT NOT NULL DEFAULT '',
    updated_utime INTEGER NOT NULL,
    last_event_id INTEGER NOT NULL,   -- the event its state is from: an older one arriving late never moves it back
    detail TEXT NOT NULL DEFAULT '',
    sim_time INTEGER NOT NULL DEFAULT 0,
    dispatcher TEXT NOT NULL DEFAULT '');
CREATE TABLE IF NOT EXISTS task_event(   -- every step of every task, as the dispatcher sent it
    id INTEGER PRIMARY KEY,           -- the dispatcher's event_id: a resend is stored once
    task_id INTEGER NOT NULL REFERENCES task(id),
    utime INTEGER NOT NULL,
    timestamp TEXT NOT NULL,          -- as measurement.timestamp (timestamp_text)
    sim_time INTEGER NOT NULL DEFAULT 0,
    event TEXT NOT NULL,
    state TEXT NOT NULL,              -- the task's after it
    robot TEXT NOT NULL DEFAULT '',
    held_s REAL NOT NULL DEFAULT 0,   -- its robot's wait at stop lines since the task's event before
    detail TEXT NOT NULL DEFAULT '');
CREATE INDEX IF NOT EXISTS task_event_by_task ON task_event(task_id);
)SQL";

// The columns added since the first whiteboards: (table, column, its declaration).
struct AddedColumn {
    const char* table;
    const char* column;
    const char* declaration;
};
inline constexpr AddedColumn kAddedColumns[] = {
    {"measurement", "session", "INTEGER NOT NULL DEFAULT 0"},
    {"measurement", "sim_time", "INTEGER NOT NULL DEFAULT 0"},
    {"sensor_loss", "session", "INTEGER NOT NULL DEFAULT 0"},
};

// The thesis's Figure 8.44, unchanged: the newest measurements with their loads.
inline constexpr const char* kThesisQuery =
    "select m.id AS mID, m.sensor_id AS sID, s.name AS sName, m.timestamp AS timestamp, d.id AS dID, "
    "d.measurement_id AS dmID, d.value AS value, d.description AS description "
    "from measurement m, dataLoad d, sensor s where m.id = d.measurement_id and s.id = m.sensor_id "
    "ORDER BY timestamp DESC;";

// The timestamp column for a utime in microseconds: 'YYYY-MM-DD HH:MM:SS' in UTC on the wall
// clock; with simulated time, which starts near 0 and would read as 1970, 'sim 0000:00:48.790'
// (hours, minutes, seconds of sim time), which sorts the same way.
std::string timestamp_text(int64_t utime, bool sim_time);

}  // namespace diddy::whiteboard
