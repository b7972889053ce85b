#include "power_log.hpp"

#include <algorithm>

namespace diddy::pathfinder {

bool PowerLog::record(int64_t utime, const CommandedPower& power) {
    auto at = std::lower_bound(powers_.begin(), powers_.end(), utime,
                               [](const auto& entry, int64_t u) { return entry.first < u; });
    const bool changed = at == powers_.end() || at->first != utime || !(at->second == power);
    if (at != powers_.end() && at->first == utime) {
        at->second = power;
    } else {
        powers_.insert(at, {utime, power});
    }
    while (powers_.size() > max_powers) powers_.pop_front();
    return changed;
}

void PowerLog::forget_before(int64_t utime) {
    // Keep the one in effect at `utime`: the intervals that start just after it need it.
    while (powers_.size() > 1 && powers_[1].first <= utime) powers_.pop_front();
}

void PowerLog::expect(int64_t utime, const CommandedPower& power) {
    const bool known = std::binary_search(powers_.begin(), powers_.end(), std::pair{utime, CommandedPower{}},
                                          [](const auto& a, const auto& b) { return a.first < b.first; });
    if (!known) record(utime, power);
}

CommandedPower PowerLog::in_effect_at(std::optional<int64_t> utime) const {
    if (!utime) return {};
    auto after = std::upper_bound(powers_.begin(), powers_.end(), *utime,
                                  [](int64_t u, const auto& entry) { return u < entry.first; });
    if (after == powers_.begin()) return {};
    return std::prev(after)->second;
}

std::optional<std::pair<int64_t, CommandedPower>> PowerLog::newest() const {
    if (powers_.empty()) return std::nullopt;
    return powers_.back();
}

}  // namespace diddy::pathfinder
