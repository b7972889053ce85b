#pragma once
// The whiteboard database: SQLite, with the thesis's tables and column names (bus contract,
// "The whiteboard database"), so that the thesis's own query (its Figure 8.44) runs
// unchanged. Only diddy-dbwriter writes it; readers open it read-only (WAL: they never
// block the writer).

#include <cstdint>
#include <string>

namespace diddy::whiteboard {

// Creates what is missing; safe on an existing whiteboard. Run by the writer only.
inline constexpr const char* kSchema = R"SQL(
CREATE TABLE IF NOT EXISTS sensor(
    id INTEGER PRIMARY KEY,
    name TEXT UNIQUE NOT NULL);
CREATE TABLE IF NOT EXISTS measurement(
    id INTEGER PRIMARY KEY,
    sensor_id INTEGER NOT NULL REFERENCES sensor(id),
    timestamp TEXT NOT NULL,          -- 'YYYY-MM-DD HH:MM:SS' (UTC) of utime, as the thesis had it
    utime INTEGER NOT NULL,           -- microseconds, the measurement's own (sim time with sim time on)
    seq INTEGER NOT NULL);            -- the sensor's own number: gaps are measurements lost on the way
CREATE TABLE IF NOT EXISTS dataLoad(
    id INTEGER PRIMARY KEY,
    measurement_id INTEGER NOT NULL REFERENCES measurement(id),
    value REAL,
    description TEXT);
CREATE INDEX IF NOT EXISTS dataLoad_by_measurement ON dataLoad(measurement_id);
CREATE TABLE IF NOT EXISTS sensor_loss(  -- per sensor: what the writer saw of its numbering
    sensor_id INTEGER PRIMARY KEY REFERENCES sensor(id),
    last_seq INTEGER NOT NULL,
    received INTEGER NOT NULL,
    lost INTEGER NOT NULL);
)SQL";

// The thesis's Figure 8.44, unchanged: the newest measurements with their loads.
inline constexpr const char* kThesisQuery =
    "select m.id AS mID, m.sensor_id AS sID, s.name AS sName, m.timestamp AS timestamp, d.id AS dID, "
    "d.measurement_id AS dmID, d.value AS value, d.description AS description "
    "from measurement m, dataLoad d, sensor s where m.id = d.measurement_id and s.id = m.sensor_id "
    "ORDER BY timestamp DESC;";

// 'YYYY-MM-DD HH:MM:SS' in UTC for a utime in microseconds.
std::string timestamp_text(int64_t utime);

}  // namespace diddy::whiteboard
