#pragma once
// The whiteboard as the pathfinder's source of measurements (the thesis's design, 7.3.1):
// after each DIDDY_DB_COMMIT of its own whiteboard, the rows committed since the last read,
// oldest first, over a read-only connection.
//
// Its own: a commit carries the whiteboard's path and id (stored in the file), and only
// commits naming this pathfinder's file with that file's id are followed, so a second writer
// on the bus (a replay, even of a copy of this file; another robot) is never mistaken for
// this one. Plausible: the cursor only ever moves to rows actually read, so a commit
// announcing an id the file does not hold is counted and cannot make the pathfinder wait
// for a row that never comes.

#include "reading.hpp"
#include "saved_state.hpp"

#include "whiteboard_reader.hpp"

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace diddy::pathfinder {

// What a db_commit_t says, without LCM.
struct Commit {
    int64_t last_measurement_id = 0;
    int32_t n_measurements = 0;
    std::string whiteboard_id;
    std::string database;
};

struct CommitOutcome {
    enum class Kind {
        read,              // readings holds what was committed since the last read (maybe nothing new)
        other_whiteboard,  // the commit is another whiteboard's: ignored
        unreadable,        // the file cannot be read (yet): it is opened anew at the next commit
    };
    Kind kind = Kind::read;
    std::vector<Reading> readings;
    std::string message;      // why, for other_whiteboard and unreadable
    std::string implausible;  // set when the commit announced rows the file does not hold
    bool started = false;     // this commit began the reading (or resumed a saved cursor)
};

class WhiteboardSource {
public:
    // The most rows a fresh pathfinder reads from before its first commit: its own run's.
    static constexpr int64_t kMaxFirstBacklog = 10000;
    // The most rows one commit reads (the rest follow at the next): a pathfinder far behind,
    // or resuming an old cursor, never holds the whole file in memory at once.
    static constexpr int64_t kMaxRowsPerRead = 10000;
    // How often a commit announcing another id for this file makes it look at the file again.
    static constexpr std::chrono::seconds kReopenInterval{1};

    // robot: the robot whose rows it reads. diddy-dbwriter stores a named robot's sensor as
    // ROBOT/SENSOR; the robot with no name ("") reads the rows whose sensor has no '/'.
    explicit WhiteboardSource(std::filesystem::path database, std::string robot = "");

    CommitOutcome on_commit(const Commit& commit,
                            std::chrono::steady_clock::time_point now = std::chrono::steady_clock::now());

    const std::filesystem::path& database() const { return database_; }
    // Whether a writer announcing this file and id (its status) writes this pathfinder's
    // whiteboard: the same file however spelled, and its id once the file was read.
    bool is_this_whiteboard(const std::string& announced_database, const std::string& whiteboard_id) const {
        return same_file(announced_database) && (!reader_ || reader_->whiteboard_id() == whiteboard_id);
    }
    // Set once a commit of its own whiteboard was read.
    std::optional<WhiteboardCursor> cursor() const { return cursor_; }
    // Continue where a reloaded pathfinder stopped, if the commits are of that whiteboard.
    void restore(const WhiteboardCursor& cursor) { saved_ = cursor; }

private:
    bool same_file(const std::string& announced_database) const;
    bool open(std::string& why);

    std::filesystem::path database_;  // absolute
    std::string prefix_;              // "r1/" of its robot's sensors; "" for the robot with no name
    std::unique_ptr<whiteboard::WhiteboardReader> reader_;
    std::optional<WhiteboardCursor> cursor_;
    std::optional<WhiteboardCursor> saved_;  // from a reload, until the first commit
    std::optional<std::chrono::steady_clock::time_point> last_reopen_;
};

}  // namespace diddy::pathfinder
