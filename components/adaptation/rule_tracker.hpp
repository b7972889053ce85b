#pragma once
// One rule's life (or one match's, for a "*" rule): armed until its condition holds, holding
// until it has held for the rule's hold time (the debounce), then it fires; fired until its
// clear condition holds for clear_for_ms (or, without one, until the condition stops
// holding), then it clears; cooling down until cooldown_ms after the fire; limited while
// max_fires fires lie within the last per_s. So a condition that flaps fires at most once per
// hold plus cooldown, and one that never clears fires once.
//
// Every time is the adaptation's clock (sim time in a simulation), and a fire is stamped
// with the moment its hold ended, not the moment it was noticed: in lockstep the same config
// fires at the same simulated step, every run.

#include "rules.hpp"

#include <cstdint>
#include <deque>
#include <optional>
#include <string>

namespace diddy::adaptation {

enum class RuleState { armed, holding, fired, cooling, limited };
const char* rule_state_name(RuleState state);

struct Transition {
    enum class Kind { none, fire, clear, limit_reached };
    Kind kind = Kind::none;
    int64_t utime = 0;  // when it happened: the end of the hold
};

class RuleTracker {
public:
    explicit RuleTracker(const Rule& rule) : rule_(&rule) {}

    // holds: since when `when` holds (nullopt: it does not); clears: the same for clear_when
    // (ignored for a rule without one).
    Transition update(std::optional<int64_t> holds, std::optional<int64_t> clears, int64_t now_utime);

    RuleState state() const { return state_; }
    int64_t state_since() const { return state_since_; }
    int fired() const { return fired_; }

private:
    void enter(RuleState state, int64_t utime);
    bool limit_reached(int64_t utime);

    const Rule* rule_;
    RuleState state_ = RuleState::armed;
    int64_t state_since_ = 0;
    std::optional<int64_t> holding_since_;
    std::optional<int64_t> clearing_since_;
    int64_t fired_at_ = 0;
    int fired_ = 0;
    std::deque<int64_t> recent_fires_;  // within the window, for max_fires
};

}  // namespace diddy::adaptation
