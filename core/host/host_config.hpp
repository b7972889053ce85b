#pragma once
// The host's TOML config file: a [host] table for the host itself, and one table per
// component instance, named after the instance. Every key, and how paths in the file are
// resolved: docs/configuration.md ([host] and Paths).

#include "component_instance.hpp"
#include "load_spec.hpp"

#include "diddy/config.hpp"

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace diddy::host {

struct HostConfig {
    std::optional<std::string> name;
    std::string robot;  // the robot its instances serve when their tables name none; "" for none
    std::optional<std::string> lcm_url;
    std::vector<LoadSpec> load;            // each with the file's folder as its base
    std::vector<std::string> not_started;  // instances of the load list left RESOLVED
    std::chrono::milliseconds hook_timeout = kDefaultHookTimeout;
    std::optional<std::string> log_level;
    bool sim_time = false;
    bool in_host_delivery = true;  // components of this host hand messages to each other directly
    std::optional<bool> shared_thread;  // its components share one thread; none: when sim_time is on
    std::chrono::milliseconds handoff_after = kDefaultHandoffAfter;
    std::vector<std::filesystem::path> component_dirs;  // absolute; empty: the host's defaults
};

// Reads and checks the [host] table. Its relative paths are relative to the file's folder, not
// to the working directory: the file works wherever the host is started from (the files a
// component's table names are its own business). Throws ConfigError naming the file, key and fix.
HostConfig read_host_config(const std::filesystem::path& file);

// The table of one instance, read anew from the file (empty when there is no file or no table).
Config read_component_config(const std::optional<std::filesystem::path>& file, const std::string& instance_name);

// The names of the file's tables other than [host] and [batch]: each should name an instance.
std::vector<std::string> instance_tables(const std::filesystem::path& file);

}  // namespace diddy::host
