#pragma once
// Follows a time that arrives from the bus (the simulator's clock ticks, the utimes of
// measurements) and refuses what cannot be true, so that one stranger's packet cannot move
// it for good: a time more than max_jump away from the current one is implausible. A time
// behind the current one by less is late: ignored, not counted (messages of one instant
// arrive in any order).
//
// The first time is believed only once `start_after` times in a row agree with each other,
// so one forged packet before the real stream begins cannot set it; no time beyond
// diddy::kMaxUtime is ever believed. When the stream really moved (a simulator restarted,
// another run began), the next `adopt_after` times that are not accepted agree with each
// other (each ahead of the one before by at most max_jump) with none accepted in between:
// then the follower goes there. Forged times can thus hold it only while they keep coming,
// and a burst of them moves it only until the real stream has spoken `adopt_after` times.

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::runtime {

struct TimeFollowerSettings {
    int64_t max_jump_us = 10'000'000;  // 10 s: a step of the simulator is 10 ms
    int adopt_after = 100;             // 1 s of a 100 Hz clock
    int start_after = 3;               // 20 ms of it, before the first time is believed
};

class TimeFollower {
public:
    enum class Verdict {
        accepted,     // now() is this time
        unchanged,    // the same time again, or a late one (behind by at most max_jump)
        implausible,  // refused: too far from now(); `refusal()` says why
        adopted,      // refused ones agreed long enough: now() moved there
    };

    explicit TimeFollower(TimeFollowerSettings settings = {}) : settings_(settings) {}

    Verdict offer(int64_t utime);

    // None until the first times agreed.
    std::optional<int64_t> now() const { return now_; }
    // Why the last implausible time was refused, or what the last adoption did.
    const std::string& refusal() const { return refusal_; }

private:
    // Extends (or restarts) the run of times that are not accepted; true once it is `needed` long.
    bool continues_candidate(int64_t utime, int needed);

    TimeFollowerSettings settings_;
    std::optional<int64_t> now_;
    std::optional<int64_t> candidate_;  // the newest refused time of a run that agrees with itself
    int candidate_run_ = 0;
    std::string refusal_;
};

}  // namespace diddy::runtime
