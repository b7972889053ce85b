#pragma once
// When a crashed isolated instance is restarted: after a delay that doubles with every
// crash in a row (50, 100, 200 ms ... up to a maximum), and not at all past the limit of
// crashes in a row. A run that stayed ACTIVE for `stable_after` ends the row, so a
// component that crashes once a day is restarted at once every time, and one that crashes
// at every start is given up on after a few tries instead of spinning.

#include "isolation_settings.hpp"

#include <chrono>
#include <optional>

namespace diddy::host::isolation {

class RestartPolicy {
public:
    using Clock = std::chrono::steady_clock;

    explicit RestartPolicy(RestartSettings settings = {}) : settings_(settings) {}
    void set_settings(RestartSettings settings) { settings_ = settings; }
    const RestartSettings& settings() const { return settings_; }

    // It became ACTIVE at `when`.
    void started(Clock::time_point when) { active_since_ = when; }
    // It crashed at `now`: the delay before the next restart, or none when the limit is reached.
    std::optional<std::chrono::milliseconds> crashed(Clock::time_point now);
    // A user started or reloaded it: the row of crashes is over.
    void reset();

    int in_a_row() const { return in_a_row_; }
    int restarts() const { return restarts_; }  // in its life, for its status
    void restarted() { ++restarts_; }

private:
    RestartSettings settings_;
    std::optional<Clock::time_point> active_since_;
    int in_a_row_ = 0;
    int restarts_ = 0;
};

}  // namespace diddy::host::isolation
