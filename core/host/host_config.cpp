#include "host_config.hpp"

#include "diddy/robot_name.hpp"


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

std::vector<std::string> string_list(const std::filesystem::path& file, const toml::table& table, const char* key,
                                     const char* example) {
    std::vector<std::string> list;
    const toml::node* node = table.get(key);
    if (node == nullptr) {
        return list;
    }
    const toml::array* entries = node->as_array();
    if (entries == nullptr) {
        throw ConfigError("config " + file.string() + ": [host] " + key + " must be a list, e.g. " + key + " = [\"" +
                          example + "\"]");
    }
    for (const auto& entry : *entries) {
        auto text = entry.value<std::string>();
        if (!text) {
            throw ConfigError("config " + file.string() + ": every entry of [host] " + key + " must be a string");
        }
        list.push_back(*text);
    }
    return list;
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
    const Config host("host", *host_table);
    if (host.contains("name")) config.name = host.get<std::string>("name", "");
    if (host.contains("robot")) {
        config.robot = host.get<std::string>("robot", "");
        if (std::string problem = robot_name_problem(config.robot); !problem.empty()) {
            throw ConfigError("config " + file.string() + ": [host] " + problem);
        }
    }
    if (host.contains("lcm_url")) config.lcm_url = host.get<std::string>("lcm_url", "");
    if (host.contains("log_level")) {
        config.log_level = host.get_choice("log_level", "info", {"trace", "debug", "info", "warn", "error"});
    }
    config.hook_timeout = std::chrono::milliseconds(
        host.get<int64_t>("hook_timeout_ms", kDefaultHookTimeout.count(), duration_ms()));
    config.sim_time = host.get<bool>("sim_time", false);
    config.in_host_delivery = host.get<bool>("in_host_delivery", true);
    if (host.contains("shared_thread")) config.shared_thread = host.get<bool>("shared_thread", true);
    config.handoff_after = std::chrono::milliseconds(
        host.get<int64_t>("shared_thread_handoff_ms", kDefaultHandoffAfter.count(), duration_ms()));
    host.contains("load");  // read below as a list: marks them as known keys
    host.contains("component_dirs");
    host.contains("not_started");
    const std::filesystem::path folder = std::filesystem::absolute(file).parent_path();
    for (const auto& text : string_list(file, *host_table, "load", "simulator.so")) {
        config.load.push_back(parse_load_spec(text, folder));
    }
    // Checked against the loaded instances once they are installed (load_list.hpp).
    config.not_started = string_list(file, *host_table, "not_started", "mag_b");
    for (const auto& directory : string_list(file, *host_table, "component_dirs", "/opt/robot/components")) {
        if (directory.empty()) {
            throw ConfigError("config " + file.string() + ": [host] component_dirs has an empty entry; name a directory, "
                              "e.g. component_dirs = [\"/opt/robot/components\"]");
        }
        config.component_dirs.push_back(folder / directory);  // an absolute one stays as it is
    }
    if (std::string problem = host.unknown_keys_problem(); !problem.empty()) {
        throw ConfigError(problem);  // it names the file and the line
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

namespace diddy::host {

std::vector<std::string> instance_tables(const std::filesystem::path& file) {
    std::vector<std::string> names;
    for (const auto& [key, value] : parse_file(file)) {
        // [batch]: a batch run's own table (batch_run.hpp), like [host] no instance's.
        if (key.str() != "host" && key.str() != "batch" && value.is_table()) names.emplace_back(key.str());
    }
    return names;
}

}  // namespace diddy::host
