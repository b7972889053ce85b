#pragma once
// The engine powers the robot published (DIDDY_ENGINE_POWER), by the utime of the physical
// state each answered: the robot drives with a power from that utime until the next one. The
// fused estimator predicts each interval between groups with the power in effect at its start,
// also when it filters again from a late sample, so the powers of the last moments are kept.

#include "motor_model.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace diddy::pathfinder {

class PowerLog {
public:
    // However far the powers run ahead of the estimate (a replay whose measurements come through
    // a lagging whiteboard, a robot heard while no sensor is), no more than this many are kept:
    // 100 s of them at 100 Hz. The oldest go first.
    static constexpr std::size_t max_powers = 10'000;

    // A power out of utime order (a late message) is put in its place; one for the same utime
    // replaces it. True when that changed what was known for `utime`.
    bool record(int64_t utime, const CommandedPower& power);
    // The power expected for `utime` until the robot's arrives: never replaces one that has.
    void expect(int64_t utime, const CommandedPower& power);
    // Forgets every power but the one in effect at `utime`: the estimator predicts no interval
    // before it again. Forgetting by the estimate's progress, not by the newest power, keeps the
    // powers that arrived long before their measurements.
    void forget_before(int64_t utime);
    // The power in effect at `utime`: the newest at or before it; none known yet (or no utime) = off.
    CommandedPower in_effect_at(std::optional<int64_t> utime) const;
    std::optional<std::pair<int64_t, CommandedPower>> newest() const;
    std::size_t size() const { return powers_.size(); }
    void clear() { powers_.clear(); }

private:
    std::deque<std::pair<int64_t, CommandedPower>> powers_;  // by utime
};

}  // namespace diddy::pathfinder
