#include "rule_tracker.hpp"

namespace diddy::adaptation {

const char* rule_state_name(RuleState state) {
    switch (state) {
        case RuleState::armed: return "armed";
        case RuleState::holding: return "holding";
        case RuleState::fired: return "fired";
        case RuleState::cooling: return "cooling";
        case RuleState::limited: return "limited";
    }
    return "?";
}

void RuleTracker::enter(RuleState state, int64_t utime) {
    state_ = state;
    state_since_ = utime;
}

bool RuleTracker::limit_reached(int64_t utime) {
    if (rule_->max_fires == 0) return false;
    while (!recent_fires_.empty() && recent_fires_.front() + rule_->window_us <= utime) recent_fires_.pop_front();
    return static_cast<int>(recent_fires_.size()) >= rule_->max_fires;
}

Transition RuleTracker::update(std::optional<int64_t> holds, std::optional<int64_t> clears, int64_t now_utime) {
    if (state_ == RuleState::cooling && now_utime >= fired_at_ + rule_->cooldown_us) {
        enter(RuleState::armed, fired_at_ + rule_->cooldown_us);
    }
    if (state_ == RuleState::limited && !limit_reached(now_utime)) {
        enter(RuleState::armed, now_utime);
    }
    switch (state_) {
        case RuleState::armed:
        case RuleState::holding: {
            if (!holds) {
                holding_since_.reset();
                if (state_ == RuleState::holding) enter(RuleState::armed, now_utime);
                return {};
            }
            // The hold counts from when it began to hold, or from when the rule could fire again.
            if (!holding_since_) holding_since_ = std::max(*holds, state_since_);
            if (state_ == RuleState::armed) enter(RuleState::holding, *holding_since_);
            const int64_t due = *holding_since_ + rule_->hold_us;
            if (now_utime < due) return {};
            if (limit_reached(due)) {
                enter(RuleState::limited, due);
                holding_since_.reset();
                return {Transition::Kind::limit_reached, due};
            }
            recent_fires_.push_back(due);
            ++fired_;
            fired_at_ = due;
            holding_since_.reset();
            clearing_since_.reset();
            enter(RuleState::fired, due);
            return {Transition::Kind::fire, due};
        }
        case RuleState::fired: {
            // Without clear_when it clears once `when` has stopped holding (for clear_for_ms).
            const bool clearing = rule_->clear_when ? clears.has_value() : !holds.has_value();
            if (!clearing) {
                clearing_since_.reset();
                return {};
            }
            if (!clearing_since_) {
                clearing_since_ = rule_->clear_when ? std::max(*clears, fired_at_) : now_utime;
            }
            const int64_t due = *clearing_since_ + rule_->clear_hold_us;
            if (now_utime < due) return {};
            clearing_since_.reset();
            if (due >= fired_at_ + rule_->cooldown_us) {
                enter(RuleState::armed, due);
            } else {
                enter(RuleState::cooling, due);
            }
            return {Transition::Kind::clear, due};
        }
        case RuleState::cooling:
        case RuleState::limited: return {};
    }
    return {};
}

}  // namespace diddy::adaptation
