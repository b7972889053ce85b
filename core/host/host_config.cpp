#include "host_config.hpp"

#include <set>

namespace diddy::host {

namespace {

toml::table parse_file(const std::filesystem::path& file) {
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& error) {
        const auto& where = error.source().begin;
        throw ConfigError("cannot read config " + file.string() + " (line " + std::to_string(where.line) +
                          ", column " + std::to_string(where.column) + "): " + std::string(error.description()));
    }
}

}  // namespace

HostConfig read_host_config(const std::filesystem::path& file) {
    if (!std::filesystem::exists(file)) {
        throw ConfigError("config file " + file.string() + " does not exist; check the --config path");
    }
    const toml::table root = parse_file(file);
    HostConfig config;
    const toml::node* host_node = root.get("host");
    if (host_node == nullptr) {
        return config;
    }
    const toml::table* host_table = host_node->as_table();
    if (host_table == nullptr) {
        throw ConfigError("config " + file.string() + ": host must be a table ([host])");
    }
    static const std::set<std::string> known = {"name", "lcm_url", "load", "hook_timeout_ms", "log_level",
                                                "sim_time"};
    for (const auto& [key, value] : *host_table) {
        if (known.count(std::string(key.str())) == 0) {
            throw ConfigError("config " + file.string() + ": unknown key '" + std::string(key.str()) +
                              "' in [host]; known keys: name, lcm_url, load, hook_timeout_ms, log_level, sim_time");
        }
    }
    const Config host("host", *host_table);
    if (host.contains("name")) config.name = host.get<std::string>("name", "");
    if (host.contains("lcm_url")) config.lcm_url = host.get<std::string>("lcm_url", "");
    if (host.contains("log_level")) config.log_level = host.get<std::string>("log_level", "info");
    config.hook_timeout = std::chrono::milliseconds(host.get<int64_t>("hook_timeout_ms", 5000));
    config.sim_time = host.get<bool>("sim_time", false);
    if (const toml::node* load = host_table->get("load")) {
        const toml::array* paths = load->as_array();
        if (paths == nullptr) {
            throw ConfigError("config " + file.string() + ": [host] load must be a list of paths, e.g. "
                              "load = [\"build/components/simulator.so\"]");
        }
        for (const auto& entry : *paths) {
            auto text = entry.value<std::string>();
            if (!text) {
                throw ConfigError("config " + file.string() + ": every entry of [host] load must be a string");
            }
            config.load.push_back(*text);
        }
    }
    return config;
}

Config read_component_config(const std::optional<std::filesystem::path>& file, const std::string& instance_name) {
    if (!file) {
        return Config(instance_name, {});
    }
    const toml::table root = parse_file(*file);
    const toml::node* node = root.get(instance_name);
    if (node == nullptr) {
        return Config(instance_name, {});
    }
    const toml::table* table = node->as_table();
    if (table == nullptr) {
        throw ConfigError("config " + file->string() + ": " + instance_name + " must be a table ([" + instance_name +
                          "])");
    }
    return Config(instance_name, *table);
}

}  // namespace diddy::host
