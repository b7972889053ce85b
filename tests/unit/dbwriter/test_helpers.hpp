#pragma once
// Measurements and SQL helpers for the dbwriter's unit tests.

#include <diddy/measurement_t.hpp>

#include <sqlite3.h>

#include <cstdint>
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
