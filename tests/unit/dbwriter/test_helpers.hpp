#pragma once
// Measurements, task events and SQL helpers for the dbwriter's unit tests.

#include <diddy/measurement_t.hpp>
#include <diddy/task_event_t.hpp>

#include <sqlite3.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

inline diddy::measurement_t make_measurement(const std::string& sensor, int64_t seq, int64_t utime) {
    diddy::measurement_t measurement{};
    measurement.utime = utime;
    measurement.sensor = sensor;
    measurement.seq = seq;
    measurement.loads = {{"x", static_cast<double>(seq)}, {"y", static_cast<double>(-seq)}};
    measurement.n_loads = 2;
    return measurement;
}

// A dispatcher's event `event_id` of task `task_id`: `event` leads to `state`. A "submitted"
// one carries its request (request_id = 100 + task_id), from station A to station B.
inline diddy::task_event_t make_task_event(int64_t event_id, int64_t task_id, const std::string& event,
                                           const std::string& state, int64_t utime) {
    diddy::task_event_t made{};
    made.utime = utime;
    made.dispatcher = "dispatcher";
    made.event_id = event_id;
    made.task_id = task_id;
    made.event = event;
    made.state = state;
    if (event == "submitted") {
        made.request_id = 100 + task_id;
        made.pickup = "A";
        made.dropoff = "B";
    }
    return made;
}

// The first column of the first row of `sql`, as text ("" when no row).
inline std::string query_text(sqlite3* database, const std::string& sql) {
    sqlite3_stmt* statement = nullptr;
    if (sqlite3_prepare_v2(database, sql.c_str(), -1, &statement, nullptr) != SQLITE_OK) {
        return std::string("prepare failed: ") + sqlite3_errmsg(database);
    }
    std::string text;
    if (sqlite3_step(statement) == SQLITE_ROW && sqlite3_column_text(statement, 0)) {
        text = reinterpret_cast<const char*>(sqlite3_column_text(statement, 0));
    }
    sqlite3_finalize(statement);
    return text;
}

inline int64_t query_int(sqlite3* database, const std::string& sql) { return std::stoll("0" + query_text(database, sql)); }

// A whiteboard as a writer from before the task tables left it.
inline void drop_task_tables(sqlite3* database) {
    for (const char* sql : {"DROP INDEX task_event_by_task", "DROP TABLE task_event", "DROP TABLE task"}) {
        sqlite3_exec(database, sql, nullptr, nullptr, nullptr);
    }
}

// A file of text, larger than SQLite's header: what a wrong --database may name.
inline void write_text_file(const std::filesystem::path& file) {
    std::ofstream text(file);
    for (int i = 0; i < 200; ++i) text << "this is a text file, not a database\n";
}
