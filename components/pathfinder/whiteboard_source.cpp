#include "whiteboard_source.hpp"

#include <algorithm>

namespace diddy::pathfinder {

namespace fs = std::filesystem;

WhiteboardSource::WhiteboardSource(fs::path database, std::string robot)
    : database_(fs::absolute(database).lexically_normal()), prefix_(robot.empty() ? "" : robot + "/") {}

bool WhiteboardSource::same_file(const std::string& announced_database) const {
    // The same spelling first: the usual case, and it needs no stat() of either path on every
    // commit (a file that is not there yet is the same by name, as it was before).
    if (fs::path(announced_database).lexically_normal() == database_) return true;
    std::error_code error;
    return fs::equivalent(database_, announced_database, error);
}

bool WhiteboardSource::open(std::string& why) {
    try {
        reader_ = std::make_unique<whiteboard::WhiteboardReader>(database_);
        return true;
    } catch (const whiteboard::WhiteboardError& error) {
        reader_.reset();
        why = error.what();
        return false;
    }
}

CommitOutcome WhiteboardSource::on_commit(const Commit& commit, std::chrono::steady_clock::time_point now) {
    CommitOutcome outcome;
    auto other_whiteboard = [&](const std::string& ours) {
        outcome.kind = CommitOutcome::Kind::other_whiteboard;
        outcome.message = "DIDDY_DB_COMMIT announces whiteboard " + commit.whiteboard_id + " (" + commit.database +
                          "), not this pathfinder's " + database_.string() + " (" + ours +
                          "): start diddy-dbwriter --database " + database_.string() +
                          ", or set database to the file that is written";
        return outcome;
    };
    // Both must be this pathfinder's: the file (a copy of it elsewhere has the same id) and
    // the id (a file made anew on the same path has another).
    if (!same_file(commit.database)) {
        return other_whiteboard(reader_ ? "whiteboard " + reader_->whiteboard_id() : "not read yet");
    }
    std::string why;
    if (!reader_ && !open(why)) {
        outcome.kind = CommitOutcome::Kind::unreadable;
        outcome.message = why;
        return outcome;
    }
    if (commit.whiteboard_id != reader_->whiteboard_id()) {
        // The same path with another id: the file may have been made anew (a writer on a fresh
        // file). It is looked at again at most once a second, so that forged commits cannot
        // make the pathfinder reopen the file for each of them.
        if (last_reopen_ && now - *last_reopen_ < kReopenInterval) return other_whiteboard("whiteboard " + reader_->whiteboard_id());
        last_reopen_ = now;
        if (!open(why) || commit.whiteboard_id != reader_->whiteboard_id()) {
            return other_whiteboard(reader_ ? "whiteboard " + reader_->whiteboard_id() : why);
        }
        if (cursor_) {
            // Followed from its first row: all of a file made since are this run's, including
            // those of commits not looked at.
            cursor_ = WhiteboardCursor{commit.whiteboard_id, 0};
            outcome.started = true;
        }
    }
    try {
        if (!cursor_) {
            outcome.started = true;
            if (saved_ && saved_->whiteboard_id == commit.whiteboard_id) {
                cursor_ = saved_;  // a reload: on from the row after the last one read
            } else {
                // A fresh pathfinder starts at this commit: older rows are earlier runs.
                const int64_t newest = std::min(commit.last_measurement_id, reader_->last_measurement_id());
                const int64_t backlog = std::clamp<int64_t>(commit.n_measurements, 0, kMaxFirstBacklog);
                cursor_ = WhiteboardCursor{commit.whiteboard_id, std::max<int64_t>(0, newest - backlog)};
            }
            saved_.reset();
        }
        if (commit.last_measurement_id <= cursor_->last_read_id) {
            return outcome;  // read already
        }
        const auto rows = reader_->read_between(cursor_->last_read_id, commit.last_measurement_id, kMaxRowsPerRead);
        for (const auto& row : rows) {
            // One whiteboard holds a fleet's sensors: only its own robot's, by their own names.
            const bool own = prefix_.empty() ? row.sensor.find('/') == std::string::npos : row.sensor.rfind(prefix_, 0) == 0;
            if (!own) continue;
            outcome.readings.push_back(reading_of(row));
            outcome.readings.back().sensor.erase(0, prefix_.size());
        }
        const int64_t newest_read = rows.empty() ? cursor_->last_read_id : rows.back().id;
        // A full read leaves the rest to the next commit; a short one means the commit
        // announced rows that are not there.
        if (newest_read < commit.last_measurement_id && static_cast<int64_t>(rows.size()) < kMaxRowsPerRead) {
            outcome.implausible = "DIDDY_DB_COMMIT announced measurement id " +
                                  std::to_string(commit.last_measurement_id) + ", but " + database_.string() +
                                  " holds only up to " + std::to_string(newest_read);
        }
        cursor_->last_read_id = newest_read;  // only ever to a row that is there
    } catch (const whiteboard::WhiteboardError& error) {
        reader_.reset();  // open it anew at the next commit
        outcome.kind = CommitOutcome::Kind::unreadable;
        outcome.message = error.what();
        outcome.readings.clear();
    }
    return outcome;
}

}  // namespace diddy::pathfinder
