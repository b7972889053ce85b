#include "whiteboard_bench.hpp"

#include "bench_message.hpp"
#include "bench_setup.hpp"

#include <sqlite3.h>

#include <fstream>
#include <map>
#include <sstream>

namespace diddy::bench {

namespace {

// A read-only connection; throws BenchError naming the file.
class ReadOnly {
public:
    explicit ReadOnly(const std::filesystem::path& file) : file_(file) {
        if (sqlite3_open_v2(file.c_str(), &database_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
            fail("open");
        }
        sqlite3_busy_timeout(database_, 2000);
    }
    ~ReadOnly() { sqlite3_close(database_); }

    // Calls row(statement) for every row of `sql`.
    template <class Row>
    void each(const char* sql, Row row) {
        sqlite3_stmt* statement = nullptr;
        if (sqlite3_prepare_v2(database_, sql, -1, &statement, nullptr) != SQLITE_OK) fail("query");
        int status;
        while ((status = sqlite3_step(statement)) == SQLITE_ROW) row(statement);
        sqlite3_finalize(statement);
        if (status != SQLITE_DONE) fail("read");
    }
    int64_t single(const char* sql) {
        int64_t value = 0;
        each(sql, [&](sqlite3_stmt* statement) { value = sqlite3_column_int64(statement, 0); });
        return value;
    }

private:
    [[noreturn]] void fail(const std::string& doing) {
        throw BenchError("cannot " + doing + " the whiteboard " + file_.string() + ": " +
                         (database_ ? sqlite3_errmsg(database_) : "no connection"));
    }
    std::filesystem::path file_;
    sqlite3* database_ = nullptr;
};

}  // namespace

diddy::measurement_t make_whiteboard_measurement(int64_t seq) {
    diddy::measurement_t message = make_bench_message(seq);
    message.sensor = kWhiteboardSensor;
    message.loads = {{"x", 0.01 * static_cast<double>(seq)}, {"y", -0.02}, {"z", 9.81}};
    message.n_loads = kLoadsPerMeasurement;
    message.utime = monotonic_microseconds();
    return message;
}

int64_t newest_measurement_id(const std::filesystem::path& database) {
    if (!std::filesystem::exists(database)) return 0;
    return ReadOnly(database).single("SELECT COALESCE(MAX(id), 0) FROM measurement");
}

int64_t distinct_seqs(const std::filesystem::path& database) {
    return ReadOnly(database).single("SELECT COUNT(DISTINCT seq) FROM measurement");
}

std::vector<StoredRow> stored_rows(const std::filesystem::path& database) {
    std::vector<StoredRow> rows;
    ReadOnly(database).each("SELECT id, seq, utime FROM measurement ORDER BY id", [&](sqlite3_stmt* statement) {
        rows.push_back({sqlite3_column_int64(statement, 0), sqlite3_column_int64(statement, 1),
                        sqlite3_column_int64(statement, 2)});
    });
    return rows;
}

UdpCounters udp_counters() {
    std::ifstream snmp("/proc/net/snmp");
    std::string line;
    std::vector<std::string> names, values;
    while (std::getline(snmp, line)) {
        if (line.rfind("Udp: ", 0) != 0) continue;
        std::istringstream words(line.substr(5));
        std::vector<std::string>& into = names.empty() ? names : values;
        for (std::string word; words >> word;) into.push_back(word);
    }
    std::map<std::string, int64_t> counters;
    for (std::size_t i = 0; i < names.size() && i < values.size(); ++i) counters[names[i]] = std::stoll(values[i]);
    return UdpCounters{counters["RcvbufErrors"], counters["SndbufErrors"]};
}

}  // namespace diddy::bench
