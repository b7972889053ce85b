#include "time_follower.hpp"

#include <diddy/clock.hpp>

#include <cstdio>

namespace diddy::runtime {

namespace {

std::string seconds_text(__int128 microseconds) {
    char text[48];
    std::snprintf(text, sizeof text, "%.1f s", static_cast<double>(microseconds) / 1e6);
    return text;
}

}  // namespace

TimeFollower::Verdict TimeFollower::offer(int64_t utime) {
    if (!utime_in_range(utime)) {
        refusal_ = "utime " + std::to_string(utime) + " is beyond any clock (more than 2^53 us from 0)";
        return Verdict::implausible;
    }
    if (!now_) {
        // No time yet: the first one is believed when start_after in a row agree.
        if (continues_candidate(utime, settings_.start_after)) {
            now_ = utime;
            candidate_.reset();
            candidate_run_ = 0;
            return Verdict::accepted;
        }
        return Verdict::unchanged;
    }
    // Differences of int64 times can overflow; compare in a wider type.
    const __int128 ahead = static_cast<__int128>(utime) - static_cast<__int128>(*now_);
    if (ahead == 0) {
        return Verdict::unchanged;
    }
    if (ahead > 0 && ahead <= settings_.max_jump_us) {
        now_ = utime;
        candidate_.reset();
        candidate_run_ = 0;
        return Verdict::accepted;
    }
    if (continues_candidate(utime, settings_.adopt_after)) {
        refusal_ = "moved from " + std::to_string(*now_) + " to " + std::to_string(utime) + " after " +
                   std::to_string(settings_.adopt_after) + " times in a row that agreed with each other";
        now_ = utime;
        candidate_.reset();
        candidate_run_ = 0;
        return Verdict::adopted;
    }
    if (ahead < 0 && -ahead <= settings_.max_jump_us) {
        return Verdict::unchanged;  // late: a message of an earlier instant
    }
    refusal_ = "utime " + std::to_string(utime) + " is " + seconds_text(ahead > 0 ? ahead : -ahead) +
               (ahead > 0 ? " ahead of " : " behind ") + std::to_string(*now_) + " (more than " +
               seconds_text(settings_.max_jump_us) + ")";
    return Verdict::implausible;
}

bool TimeFollower::continues_candidate(int64_t utime, int needed) {
    if (candidate_ && utime == *candidate_) {
        return candidate_run_ >= needed;  // the same time again (two sensors of one instant)
    }
    const bool continues = candidate_ && utime > *candidate_ && utime - *candidate_ <= settings_.max_jump_us;
    candidate_run_ = continues ? candidate_run_ + 1 : 1;
    candidate_ = utime;
    return candidate_run_ >= needed;
}

}  // namespace diddy::runtime
