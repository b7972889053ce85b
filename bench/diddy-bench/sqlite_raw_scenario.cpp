#include "sqlite_raw_scenario.hpp"

#include "schema.hpp"

#include <sqlite3.h>

#include <chrono>
#include <string>
#include <vector>

namespace diddy::bench {

namespace {

class Database {
public:
    explicit Database(const std::filesystem::path& file) : file_(file) {
        if (sqlite3_open(file.c_str(), &database_) != SQLITE_OK) fail("open");
    }
    ~Database() {
        for (auto* statement : statements_) sqlite3_finalize(statement);
        sqlite3_close(database_);
    }
    void execute(const char* sql) {
        if (sqlite3_exec(database_, sql, nullptr, nullptr, nullptr) != SQLITE_OK) fail(sql);
    }
    sqlite3_stmt* prepare(const char* sql) {
        sqlite3_stmt* statement = nullptr;
        if (sqlite3_prepare_v3(database_, sql, -1, SQLITE_PREPARE_PERSISTENT, &statement, nullptr) != SQLITE_OK) {
            fail(sql);
        }
        statements_.push_back(statement);
        return statement;
    }
    void step(sqlite3_stmt* statement) {
        if (sqlite3_step(statement) != SQLITE_DONE) fail("insert");
        sqlite3_reset(statement);
    }
    int64_t last_id() { return sqlite3_last_insert_rowid(database_); }

private:
    [[noreturn]] void fail(const std::string& doing) {
        throw BenchError("raw SQLite on " + file_.string() + ": " + doing + ": " + sqlite3_errmsg(database_));
    }
    std::filesystem::path file_;
    sqlite3* database_ = nullptr;
    std::vector<sqlite3_stmt*> statements_;
};

}  // namespace

IngestRate measure_raw_sqlite(const BenchPaths& paths, const BenchOptions& options) {
    const Workspace workspace(paths, "sqlite_raw");
    Database database(workspace.file("raw.db"));
    database.execute("PRAGMA journal_mode=WAL");
    database.execute("PRAGMA synchronous=NORMAL");
    database.execute("PRAGMA foreign_keys=ON");
    database.execute(whiteboard::kSchema);
    database.execute("INSERT INTO sensor(id, name) VALUES(1, 'bench')");
    sqlite3_stmt* insert_measurement =
        database.prepare("INSERT INTO measurement(sensor_id, timestamp, utime, seq, session, sim_time) VALUES(1, ?1, ?2, ?3, 0, 0)");
    sqlite3_stmt* insert_load = database.prepare("INSERT INTO dataLoad(measurement_id, value, description) VALUES(?1, ?2, ?3)");

    const int64_t count = options.wb_measurements;
    std::vector<diddy::measurement_t> rows;
    std::vector<std::string> timestamps;
    rows.reserve(static_cast<std::size_t>(count));
    timestamps.reserve(static_cast<std::size_t>(count));
    for (int64_t seq = 0; seq < count; ++seq) {
        rows.push_back(make_whiteboard_measurement(seq));
        timestamps.push_back(whiteboard::timestamp_text(rows.back().utime, rows.back().sim_time));
    }

    const auto began = std::chrono::steady_clock::now();
    for (int64_t i = 0; i < count; ++i) {
        if (i % kRawTransaction == 0) database.execute("BEGIN");
        const auto& row = rows[static_cast<std::size_t>(i)];
        const auto& timestamp = timestamps[static_cast<std::size_t>(i)];
        sqlite3_bind_text(insert_measurement, 1, timestamp.c_str(), static_cast<int>(timestamp.size()), SQLITE_STATIC);
        sqlite3_bind_int64(insert_measurement, 2, row.utime);
        sqlite3_bind_int64(insert_measurement, 3, row.seq);
        database.step(insert_measurement);
        const int64_t id = database.last_id();
        for (const auto& load : row.loads) {
            sqlite3_bind_int64(insert_load, 1, id);
            sqlite3_bind_double(insert_load, 2, load.value);
            sqlite3_bind_text(insert_load, 3, load.description.c_str(), static_cast<int>(load.description.size()),
                              SQLITE_STATIC);
            database.step(insert_load);
        }
        if ((i + 1) % kRawTransaction == 0 || i + 1 == count) database.execute("COMMIT");
    }
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return IngestRate{count, seconds, 0};
}

}  // namespace diddy::bench
