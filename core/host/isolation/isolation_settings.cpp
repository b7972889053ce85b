#include "isolation_settings.hpp"

#include "diddy/robot_name.hpp"

namespace diddy::host::isolation {
namespace {

std::chrono::milliseconds milliseconds(const Config& table, const char* key, std::chrono::milliseconds fallback,
                                       Range range) {
    return std::chrono::milliseconds(table.get<int64_t>(key, fallback.count(), range));
}

}  // namespace

InstanceConfig split_instance_config(const Config& whole) {
    InstanceConfig split;
    const toml::table& component = whole.table();
    const std::string& section = whole.section();
    if (const toml::node* flag = component.get("isolated")) {
        if (!flag->is_boolean()) {
            throw ConfigError("config [" + section + "]: isolated must be true or false, e.g. isolated = true");
        }
        split.isolated = flag->value_or(false);
    }
    if (const toml::node* node = component.get("isolation")) {
        const toml::table* table = node->as_table();
        if (table == nullptr) {
            throw ConfigError("config [" + section + "]: isolation must be a table ([" + section +
                              ".isolation]) of watchdog_ms, memory_limit_mb, restart_limit, restart_delay_ms, "
                              "restart_delay_max_ms, stable_after_ms, save_state_ms");
        }
        const Config keys = whole.child("isolation", section + ".isolation");
        IsolationSettings& settings = split.isolation;
        settings.watchdog = milliseconds(keys, "watchdog_ms", settings.watchdog, at_least(0));
        if (settings.watchdog.count() > 0 && settings.watchdog.count() < 20) {
            throw ConfigError("config [" + section + ".isolation]: watchdog_ms = " +
                              std::to_string(settings.watchdog.count()) +
                              " would take a busy machine's scheduling delays for hangs; use 0 (no watchdog) or at "
                              "least 20");
        }
        const auto limit_mb = keys.get<int64_t>("memory_limit_mb", 0, at_least(0));
        if (limit_mb > 0 && limit_mb < 64) {
            throw ConfigError("config [" + section + ".isolation]: memory_limit_mb = " + std::to_string(limit_mb) +
                              " leaves a child host too little to start (it limits the address space, libraries "
                              "and thread stacks included); use 0 (no limit) or at least 64");
        }
        settings.memory_limit_mb = static_cast<std::size_t>(limit_mb);
        settings.save_state_every = milliseconds(keys, "save_state_ms", settings.save_state_every, at_least(0));
        settings.restart.limit = static_cast<int>(keys.get<int64_t>("restart_limit", settings.restart.limit, at_least(0)));
        settings.restart.delay = milliseconds(keys, "restart_delay_ms", settings.restart.delay, at_least(0));
        settings.restart.delay_max = milliseconds(keys, "restart_delay_max_ms", settings.restart.delay_max, at_least(0));
        settings.restart.stable_after = milliseconds(keys, "stable_after_ms", settings.restart.stable_after, at_least(0));
        if (settings.restart.delay_max < settings.restart.delay) {
            throw ConfigError("config [" + section + ".isolation]: restart_delay_max_ms (" +
                              std::to_string(settings.restart.delay_max.count()) + ") is below restart_delay_ms (" +
                              std::to_string(settings.restart.delay.count()) + "); raise it or lower restart_delay_ms");
        }
        if (std::string problem = keys.unknown_keys_problem(); !problem.empty()) {
            throw ConfigError(problem);
        }
    }
    if (const toml::node* node = component.get("robot")) {
        const std::optional<std::string> robot = node->value<std::string>();
        if (!robot) {
            const std::string hint =
                node->is_array() ? " (a simulated world's robots are [[" + section + ".robots]] tables)" : "";
            throw ConfigError("config [" + section + "]: robot must be a name in quotes, e.g. robot = \"r1\"" + hint);
        }
        if (std::string problem = robot_name_problem(*robot); !problem.empty()) {
            throw ConfigError("config [" + section + "]: " + problem);
        }
        split.robot = *robot;
    }
    split.component = whole.without({"isolated", "isolation", "robot"});
    return split;
}

}  // namespace diddy::host::isolation
