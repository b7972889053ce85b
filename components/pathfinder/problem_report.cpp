#include "problem_report.hpp"

namespace diddy::pathfinder {

std::optional<std::string> ProblemReport::update(const std::string& identity, const std::string& text,
                                                 int64_t now_utime) {
    if (text == reported_) return std::nullopt;
    if (identity == identity_ && now_utime >= reported_utime_ && now_utime - reported_utime_ < refresh_us_) {
        return std::nullopt;  // the same problem, only longer: refreshed later
    }
    // A clock that went back counts as time enough: the length is refreshed.
    refresh_us_ = identity == identity_ ? 2 * refresh_us_ : first_refresh_us_;
    identity_ = identity;
    reported_ = text;
    reported_utime_ = now_utime;
    return text;
}

}  // namespace diddy::pathfinder
