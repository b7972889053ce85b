#pragma once
// Notices when the sensors fall silent: once a measurement has arrived, the data is stale
// when the clock is more than stale_after past the newest measurement's utime. The clock
// is the host's (the simulator's with sim time on), so a paused simulation is not stale.

#include <cstdint>
#include <optional>

namespace diddy::pathfinder {

class StaleWatch {
public:
    enum class Change { none, became_stale, became_fresh };

    explicit StaleWatch(int64_t stale_after_us) : stale_after_us_(stale_after_us) {}

    // A usable measurement with this utime arrived; now_utime is the clock now.
    Change observe(int64_t measurement_utime, int64_t now_utime);
    // The periodic check.
    Change check(int64_t now_utime);

    bool stale() const { return stale_; }
    // How long since the newest measurement, in microseconds (0 before any).
    int64_t silence_us(int64_t now_utime) const;
    std::optional<int64_t> newest_utime() const { return newest_utime_; }

    void restore(std::optional<int64_t> newest_utime) { newest_utime_ = newest_utime; }

private:
    bool too_old(int64_t now_utime) const;

    int64_t stale_after_us_;
    std::optional<int64_t> newest_utime_;
    bool stale_ = false;
};

}  // namespace diddy::pathfinder
