#pragma once
// Reads the whiteboard the way the pathfinder needs it: the measurements committed since
// the last read, in id order, over a read-only connection (the writer is never blocked).

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace diddy::whiteboard {

class WhiteboardError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct StoredLoad {
    std::string description;
    double value = 0.0;
};

// One measurement row with its loads: the same fields as measurement_t.
struct StoredMeasurement {
    int64_t id = 0;
    int64_t utime = 0;
    std::string sensor;
    int64_t seq = 0;
    std::vector<StoredLoad> loads;  // in dataLoad id order
};

class WhiteboardReader {
public:
    // Opens `file` read-only. Throws WhiteboardError naming the file and the fix when it
    // cannot (no such file yet: is diddy-dbwriter running with the same --database?).
    explicit WhiteboardReader(const std::filesystem::path& file);
    ~WhiteboardReader();
    WhiteboardReader(const WhiteboardReader&) = delete;
    WhiteboardReader& operator=(const WhiteboardReader&) = delete;

    // Measurements with after_id < id <= up_to_id, oldest first: the first `max_rows` of
    // them, so that one read never holds the whole file in memory.
    std::vector<StoredMeasurement> read_between(int64_t after_id, int64_t up_to_id, int64_t max_rows);
    // The highest measurement id committed, 0 when there is none.
    int64_t last_measurement_id();
    // The whiteboard's identity, which diddy-dbwriter announces in every db_commit_t.
    const std::string& whiteboard_id() const { return whiteboard_id_; }

    const std::filesystem::path& file() const { return file_; }

private:
    void close();

    std::filesystem::path file_;
    sqlite3* database_ = nullptr;
    sqlite3_stmt* newer_ = nullptr;
    sqlite3_stmt* last_id_ = nullptr;
    std::string whiteboard_id_;
};

}  // namespace diddy::whiteboard
