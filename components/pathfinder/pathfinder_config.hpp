#pragma once
// The pathfinder component's settings, read from its config table with the thesis's
// defaults; a wrong type or a value out of range throws diddy::ConfigError naming the key,
// the value and what it should be. Every key is asked for, so the host refuses a table with
// a key the pathfinder does not know (a typo like destinaton_margin_m).

#include "pathfinder.hpp"

#include <diddy/config.hpp>

#include <cstdint>
#include <string>

namespace diddy::pathfinder {

struct ComponentSettings {
    PathfinderSettings logic;
    int64_t stale_check_period_ms = 50;
    std::string measurement_channel;
    std::string command_channel;
    std::string physical_state_channel;
    std::string commit_channel;
    bool whiteboard = true;  // source = "whiteboard"; else "direct"
    std::string database;
    std::string motor_model;  // where the fused estimator's motor model comes from, for the log
};

// robot: the robot it serves (Context::robot()), whose channels are the defaults of the *_channel keys.
ComponentSettings settings_from_config(const diddy::Config& config, const std::string& robot = "");

}  // namespace diddy::pathfinder
