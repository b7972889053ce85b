#pragma once
// Which instances run isolated, and how their child hosts are watched and restarted.
// In the host's config file, beside what the component itself reads:
//
//     [motor_driver]
//     isolated = true              # run it in a child host the host supervises
//     pwm_hz = 100                 # the component's own keys, as before
//
//     [motor_driver.isolation]     # all optional; these are the defaults
//     watchdog_ms = 1000           # its thread must answer within this, else it is hung (0: no watchdog)
//     memory_limit_mb = 0          # address space of its child host (0: no limit)
//     restart_limit = 5            # crashes in a row it is restarted after; then it stays FAILED
//     restart_delay_ms = 50        # before the first restart; doubles with every crash in a row
//     restart_delay_max_ms = 5000
//     stable_after_ms = 10000      # ACTIVE this long, and a crash counts as the first in a row
//     save_state_ms = 1000         # how often its state is saved for a restart (0: never while it runs)
//
// The host takes `isolated` and the isolation table out before the component sees its table.

#include "diddy/config.hpp"

#include <chrono>
#include <cstddef>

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
    IsolationSettings isolation;
};

// Splits the table. Throws ConfigError naming the key and the fix for a bad or unknown
// key of the isolation table.
InstanceConfig split_instance_config(const Config& table);

}  // namespace diddy::host::isolation
