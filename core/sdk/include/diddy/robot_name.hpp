#pragma once
// Robot names, and the channels they make (docs/bus-contract.md, "Robots"). A robot's own
// channels carry its name after a slash, DIDDY_ENGINE_POWER/r1; the robot with no name uses
// the bare channel, so one robot configured as before behaves exactly as before.

#include <algorithm>
#include <cctype>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace diddy {

// LCM refuses channel names over 63 bytes. The longest per-robot base, DIDDY_ADAPTATION_STATUS,
// has 23; with the slash and 32 characters of name it stays within them.
inline constexpr std::size_t kMaxRobotNameLength = 32;

// Why `name` cannot name a robot, or "" when it can: 1 to 32 letters, digits, _ and -, beginning
// with a letter. No dot: it would split a TOML key, and it is a pattern character in LCM's
// channel filters (lcm-logger -c, lcm-logplayer -e).
inline std::string robot_name_problem(std::string_view name) {
    const std::string quoted = "robot name '" + std::string(name) + "'";
    if (name.empty()) return "a robot name may not be empty; name it like r1 (or leave robot out for an unnamed robot)";
    if (name.size() > kMaxRobotNameLength) {
        return quoted + " has " + std::to_string(name.size()) + " characters, at most " +
               std::to_string(kMaxRobotNameLength) + " fit in a channel name; shorten it";
    }
    const bool allowed = std::all_of(name.begin(), name.end(), [](char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-';
    });
    if (!allowed) return quoted + " has a character other than letters, digits, _ and -; name it like r1 or shelf_2";
    if (!std::isalpha(static_cast<unsigned char>(name.front()))) {
        return quoted + " must begin with a letter, e.g. r" + std::string(name);
    }
    return "";
}

}  // namespace diddy

namespace diddy::channel {

// The channel of a per-robot `base` for `robot`: "DIDDY_ENGINE_POWER/r1", or the base itself for
// the robot with no name ("").
inline std::string for_robot(std::string_view base, std::string_view robot) {
    std::string channel(base);
    if (!robot.empty()) {
        channel += '/';
        channel += robot;
    }
    return channel;
}

// Whose `channel` is of the family `base`: "r1" for "DIDDY_MEASUREMENT/r1", "" for
// "DIDDY_MEASUREMENT" itself, nullopt for a channel of another family or a bad name.
inline std::optional<std::string> robot_of(std::string_view channel, std::string_view base) {
    if (channel.substr(0, base.size()) != base) return std::nullopt;
    if (channel.size() == base.size()) return std::string();
    if (channel[base.size()] != '/') return std::nullopt;
    const std::string_view robot = channel.substr(base.size() + 1);
    if (!robot_name_problem(robot).empty()) return std::nullopt;
    return std::string(robot);
}

}  // namespace diddy::channel
