#pragma once
// Which instances run isolated, and how their child hosts are watched and restarted: the
// instance's `isolated` and its [NAME.isolation] table (docs/configuration.md, "Any instance";
// docs/isolation.md says what happens at a crash). The host takes `isolated`, the isolation
// table and `robot` (the robot the instance serves) out before the component sees its table.

#include "diddy/config.hpp"

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

namespace diddy::host::isolation {

struct RestartSettings {
    int limit = 5;
    std::chrono::milliseconds delay{50};
    std::chrono::milliseconds delay_max{5000};
    std::chrono::milliseconds stable_after{10000};
};

struct IsolationSettings {
    std::chrono::milliseconds watchdog{1000};
    std::size_t memory_limit_mb = 0;
    std::chrono::milliseconds save_state_every{1000};
    RestartSettings restart;
};

// An instance's table as the host reads it: the component's part, and the host's.
struct InstanceConfig {
    Config component;      // what the component sees through context.config()
    bool isolated = false; // `isolated = true`
    std::optional<std::string> robot;  // `robot = "r1"`: the robot it serves, over [host] robot
    IsolationSettings isolation;
};

// Splits the table. Throws ConfigError naming the key and the fix for a bad or unknown
// key of the isolation table, or a robot name that cannot be one.
InstanceConfig split_instance_config(const Config& table);

}  // namespace diddy::host::isolation
