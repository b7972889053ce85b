#include "restart_policy.hpp"

#include <algorithm>

namespace diddy::host::isolation {

std::optional<std::chrono::milliseconds> RestartPolicy::crashed(Clock::time_point now) {
    if (active_since_ && now - *active_since_ >= settings_.stable_after) {
        in_a_row_ = 0;
    }
    active_since_.reset();
    ++in_a_row_;
    if (in_a_row_ > settings_.limit) {
        return std::nullopt;
    }
    std::chrono::milliseconds delay = settings_.delay;
    for (int i = 1; i < in_a_row_ && delay < settings_.delay_max; ++i) {
        delay *= 2;
    }
    return std::min(delay, settings_.delay_max);
}

void RestartPolicy::reset() {
    in_a_row_ = 0;
    active_since_.reset();
}

}  // namespace diddy::host::isolation
