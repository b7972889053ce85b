#include "whiteboard_reader.hpp"

#include <sqlite3.h>

namespace diddy::whiteboard {

namespace {

constexpr const char* kNewerMeasurements =
    "SELECT m.id, m.utime, s.name, m.seq, d.description, d.value "
    "FROM measurement m JOIN sensor s ON s.id = m.sensor_id LEFT JOIN dataLoad d ON d.measurement_id = m.id "
    "WHERE m.id IN (SELECT id FROM measurement WHERE id > ?1 AND id <= ?2 ORDER BY id LIMIT ?3) "
    "ORDER BY m.id, d.id";

}  // namespace

WhiteboardReader::WhiteboardReader(const std::filesystem::path& file) : file_(file) {
    if (!std::filesystem::exists(file_)) {
        throw WhiteboardError("whiteboard " + file_.string() +
                              " does not exist (yet): is diddy-dbwriter running with --database " + file_.string() + "?");
    }
    if (sqlite3_open_v2(file_.c_str(), &database_, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
        const std::string why = database_ ? sqlite3_errmsg(database_) : "out of memory";
        sqlite3_close(database_);
        database_ = nullptr;
        throw WhiteboardError("cannot open whiteboard " + file_.string() + " read-only: " + why);
    }
    sqlite3_busy_timeout(database_, 1000);
    sqlite3_stmt* identity = nullptr;
    if (sqlite3_prepare_v2(database_, kNewerMeasurements, -1, &newer_, nullptr) != SQLITE_OK ||
        sqlite3_prepare_v2(database_, "SELECT COALESCE(MAX(id), 0) FROM measurement", -1, &last_id_, nullptr) !=
            SQLITE_OK ||
        sqlite3_prepare_v2(database_, "SELECT value FROM whiteboard WHERE key = 'id'", -1, &identity, nullptr) !=
            SQLITE_OK) {
        const std::string why = sqlite3_errmsg(database_);
        sqlite3_finalize(identity);
        close();
        throw WhiteboardError("whiteboard " + file_.string() + " is not a diddy whiteboard (" + why +
                              "); give the file diddy-dbwriter writes");
    }
    if (sqlite3_step(identity) == SQLITE_ROW) {
        const auto* text = reinterpret_cast<const char*>(sqlite3_column_text(identity, 0));
        whiteboard_id_ = text != nullptr ? text : "";
    }
    sqlite3_finalize(identity);
}

WhiteboardReader::~WhiteboardReader() { close(); }

void WhiteboardReader::close() {
    sqlite3_finalize(newer_);
    sqlite3_finalize(last_id_);
    sqlite3_close(database_);
    newer_ = last_id_ = nullptr;
    database_ = nullptr;
}

int64_t WhiteboardReader::last_measurement_id() {
    sqlite3_reset(last_id_);
    const int status = sqlite3_step(last_id_);
    const int64_t id = status == SQLITE_ROW ? sqlite3_column_int64(last_id_, 0) : 0;
    sqlite3_reset(last_id_);  // end the read transaction
    if (status != SQLITE_ROW) {
        throw WhiteboardError("reading whiteboard " + file_.string() + " failed: " + sqlite3_errmsg(database_));
    }
    return id;
}

std::vector<StoredMeasurement> WhiteboardReader::read_between(int64_t after_id, int64_t up_to_id, int64_t max_rows) {
    std::vector<StoredMeasurement> measurements;
    sqlite3_reset(newer_);
    sqlite3_bind_int64(newer_, 1, after_id);
    sqlite3_bind_int64(newer_, 2, up_to_id);
    sqlite3_bind_int64(newer_, 3, max_rows);
    int status;
    while ((status = sqlite3_step(newer_)) == SQLITE_ROW) {
        const int64_t id = sqlite3_column_int64(newer_, 0);
        if (measurements.empty() || measurements.back().id != id) {
            const auto* sensor = reinterpret_cast<const char*>(sqlite3_column_text(newer_, 2));
            measurements.push_back({id, sqlite3_column_int64(newer_, 1), sensor ? sensor : "",
                                    sqlite3_column_int64(newer_, 3), {}});
        }
        if (sqlite3_column_type(newer_, 4) == SQLITE_NULL) continue;  // a measurement without loads
        const auto* description = reinterpret_cast<const char*>(sqlite3_column_text(newer_, 4));
        measurements.back().loads.push_back({description ? description : "", sqlite3_column_double(newer_, 5)});
    }
    if (status != SQLITE_DONE) {
        throw WhiteboardError("reading whiteboard " + file_.string() + " failed: " + sqlite3_errmsg(database_));
    }
    sqlite3_reset(newer_);  // end the read transaction: the writer may checkpoint past it
    return measurements;
}

}  // namespace diddy::whiteboard
