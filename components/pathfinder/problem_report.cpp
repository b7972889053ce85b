#include "problem_report.hpp"

#include <cctype>

namespace diddy::pathfinder {

std::string problem_identity(const std::string& text) {
    std::string identity;
    identity.reserve(text.size());
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto digit = [&](std::size_t at) { return at < text.size() && std::isdigit(static_cast<unsigned char>(text[at])); };
        if (!digit(i)) {
            identity += text[i];
            continue;
        }
        // A number: its digits, and a point between digits.
        while (digit(i + 1) || (text[i + 1] == '.' && digit(i + 2))) ++i;
        identity += '#';
    }
    return identity;
}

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
