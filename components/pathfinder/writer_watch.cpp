#include "writer_watch.hpp"

namespace diddy::pathfinder {

void WriterWatch::on_status(bool stopping, int64_t wall_us) {
    heard_wall_us_ = wall_us;
    stopping_ = stopping;
    heard_since_rows_ = !stopping;
}

void WriterWatch::on_commit(bool brought_rows, int64_t wall_us) {
    heard_wall_us_ = wall_us;
    stopping_ = false;
    committed_ = committed_ || brought_rows;
    // A commit of measurements is the last sign of them; one of none says the writer runs.
    heard_since_rows_ = !brought_rows;
}

WriterFacts WriterWatch::facts(int64_t wall_us) const {
    if (!heard_wall_us_) return {WriterState::never_heard, 0};
    const int64_t unheard = wall_us - *heard_wall_us_;
    if (stopping_) return {WriterState::stopped, unheard};
    if (heard_since_rows_ && unheard <= kGraceUs) return {WriterState::alive, unheard};
    return {WriterState::gone, unheard};
}

std::string before_first_commit_problem(const WriterWatch& watch, int64_t clock_utime, int64_t wall_us,
                                        const std::string& database, const std::string& commit_channel) {
    if (watch.committed() || !watch.grace_over(clock_utime)) return "";
    if (watch.facts(wall_us).state == WriterState::alive) {
        return "diddy-dbwriter on " + database + " runs but has committed no measurement yet: none has reached it; "
               "are the sensors running (diddy-ctl list: the magnetometer, the accelerometer and what feeds them)?";
    }
    return "no diddy-dbwriter announced " + commit_channel + " on this bus yet: start it (diddy-dbwriter --database " +
           database + "), or set source = \"direct\"";
}

}  // namespace diddy::pathfinder
