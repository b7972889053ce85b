#pragma once
// The answers to the last route commands, by request_id: diddy-ctl sends a command once more
// when no answer came (UDP may lose either), and a resent APPEND must not queue its waypoint
// twice. A resend gets the first answer again, and changes nothing.

#include "route.hpp"

#include <cstddef>
#include <cstdint>
#include <deque>
#include <optional>
#include <utility>

namespace diddy::pathfinder {

class AnsweredCommands {
public:
    static constexpr std::size_t kRemembered = 64;

    // The answer given to request_id, when it was one of the last kRemembered (0 = none kept).
    std::optional<CommandOutcome> find(int64_t request_id) const {
        if (request_id == 0) return std::nullopt;
        for (const auto& [id, outcome] : answers_) {
            if (id == request_id) return outcome;
        }
        return std::nullopt;
    }

    void remember(int64_t request_id, const CommandOutcome& outcome) {
        if (request_id == 0) return;
        answers_.emplace_back(request_id, outcome);
        if (answers_.size() > kRemembered) answers_.pop_front();
    }

private:
    std::deque<std::pair<int64_t, CommandOutcome>> answers_;
};

}  // namespace diddy::pathfinder
