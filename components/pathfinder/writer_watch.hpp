#pragma once
// What the pathfinder knows of the diddy-dbwriter that writes its whiteboard (source =
// "whiteboard"): is it there, and so, when nothing new is committed, is it the writer that is
// missing or the sensors that feed it? The writer announces itself on DIDDY_DBWRITER_STATUS
// once a second (and once more, `stopping`, as it exits) and on DIDDY_DB_COMMIT after every
// commit of measurements. It is alive when it has been heard since the last commit that
// brought measurements (a status, or a commit of none), and recently: then the commits have
// stopped because no measurement comes. Not heard since: it is gone (killed, crashed, never
// started), whatever its last status said. Its heartbeat is by the wall clock, and is judged
// by it; the grace at start, before "no writer announced" is said, is by the pathfinder's
// clock, like its other judgements.

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::pathfinder {

enum class WriterState {
    alive,        // heard since the last measurements it committed: the sensors are silent
    gone,         // heard before, not since its last measurements
    stopped,      // its last status said it was exiting
    never_heard,  // no status and no commit of this whiteboard yet
};

struct WriterFacts {
    WriterState state = WriterState::never_heard;
    int64_t unheard_us = 0;  // wall clock since it was last heard (gone, stopped)
};

class WriterWatch {
public:
    static constexpr int64_t kStatusIntervalUs = 1'000'000;  // dbwriter_status_t: 1 Hz
    // An interval and as much again: a running writer has been heard within it.
    static constexpr int64_t kGraceUs = 2 * kStatusIntervalUs;

    // wall_us: a steady wall clock in microseconds; clock_utime: the pathfinder's clock.
    // The grace starts at the first tick of the clock (sim time: before the first, it reads 0).
    void clock_seen(int64_t clock_utime) {
        if (!started_utime_ && clock_utime > 0) started_utime_ = clock_utime;
    }
    void on_status(bool stopping, int64_t wall_us);
    // A commit of this pathfinder's whiteboard; brought_rows: it held measurements not read before.
    void on_commit(bool brought_rows, int64_t wall_us);

    WriterFacts facts(int64_t wall_us) const;
    // Whether a writer that runs would have been heard by now (the pathfinder's clock).
    bool grace_over(int64_t clock_utime) const {
        return started_utime_ && clock_utime - *started_utime_ > kGraceUs;
    }
    bool committed() const { return committed_; }

private:
    std::optional<int64_t> started_utime_;
    std::optional<int64_t> heard_wall_us_;  // the last status or commit
    bool heard_since_rows_ = false;         // since the last commit that brought measurements
    bool stopping_ = false;
    bool committed_ = false;  // a commit with measurements was read
};

// What the status says of the writer before its first commit was read: nothing within the
// grace, then that no writer announced itself, or that one runs but has committed nothing.
std::string before_first_commit_problem(const WriterWatch& watch, int64_t clock_utime, int64_t wall_us,
                                        const std::string& database, const std::string& commit_channel);

}  // namespace diddy::pathfinder
