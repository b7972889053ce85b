#include "relocalise.hpp"

#include <algorithm>

namespace diddy::pathfinder {

RelocaliseWatch::Streak& RelocaliseWatch::streak_of(const std::string& sensor) {
    const auto found = std::find_if(streaks_.begin(), streaks_.end(), [&](const Streak& s) { return s.sensor == sensor; });
    if (found != streaks_.end()) return *found;
    return streaks_.emplace_back(Streak{sensor});
}

double RelocaliseWatch::observe(RangeFix fix, const std::string& sensor, double position_variance_m2,
                                const RelocaliseSettings& settings) {
    if (fix != RangeFix::used && fix != RangeFix::refused && fix != RangeFix::contradicts) return 0.0;  // says nothing
    Streak& streak = streak_of(sensor);
    if (fix == RangeFix::used) {
        streak = Streak{sensor};
    } else {
        ++streak.refusals;
        if (fix == RangeFix::contradicts) ++streak.further;
    }
    const auto refused_long = [&](const Streak& s) {
        return settings.after_refusals > 0 && s.refusals >= settings.after_refusals;
    };
    const auto sensors = std::count_if(streaks_.begin(), streaks_.end(), refused_long);
    const bool contradicted = std::any_of(streaks_.begin(), streaks_.end(), [&](const Streak& s) {
        return refused_long(s) && 2 * s.further >= s.refusals;
    });
    lost_ = sensors >= 2 && contradicted;
    if (!lost_ || !refused_long(streak)) return 0.0;
    const double limit = settings.limit_m * settings.limit_m;
    return std::clamp(limit - position_variance_m2, 0.0, settings.step_m * settings.step_m);
}

}  // namespace diddy::pathfinder
