#include "stale_watch.hpp"

namespace diddy::pathfinder {

bool StaleWatch::too_old(int64_t now_utime) const {
    return newest_utime_ && now_utime - *newest_utime_ > stale_after_us_;
}

int64_t StaleWatch::silence_us(int64_t now_utime) const {
    return newest_utime_ ? now_utime - *newest_utime_ : 0;
}

StaleWatch::Change StaleWatch::observe(int64_t measurement_utime, int64_t now_utime) {
    if (!newest_utime_ || measurement_utime > *newest_utime_) {
        newest_utime_ = measurement_utime;
    }
    // Fresh again only when the data is recent, not merely when a late message trickles in.
    if (stale_ && !too_old(now_utime)) {
        stale_ = false;
        return Change::became_fresh;
    }
    return Change::none;
}

StaleWatch::Change StaleWatch::check(int64_t now_utime) {
    const bool old = too_old(now_utime);
    if (old && !stale_) {
        stale_ = true;
        return Change::became_stale;
    }
    if (!old && stale_) {
        stale_ = false;
        return Change::became_fresh;
    }
    return Change::none;
}

}  // namespace diddy::pathfinder
