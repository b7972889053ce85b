#include "batch_run.hpp"

#include "host_config.hpp"

namespace diddy::host {

namespace {

const char* const kGotoExample = "[batch] goto = [2.5, 3.5]";
const char* const kRouteExample = "[batch] route = [[1.5, 1.0], [2.5, 3.5]]";

}  // namespace

BatchConfig read_batch_config(const std::filesystem::path& file) {
    const std::optional<std::filesystem::path> path = file;
    const Config config = read_component_config(path, "batch");
    const bool one = config.contains("goto");
    const bool several = config.contains("route");
    if (!one && !several) {
        throw ConfigError("config " + file.string() + ": a batch run takes its destination from the config: add " +
                          kGotoExample + " (one destination) or " + kRouteExample + " (waypoints in order)");
    }
    if (one && several) {
        throw ConfigError("config " + file.string() + ": [batch] has both goto and route: keep goto for one "
                          "destination or route for waypoints in order, not both");
    }
    BatchConfig batch;
    // Each names the key when it is not two finite numbers (route: which entry).
    if (one) {
        const auto point = config.get_array<2>("goto", {});
        batch.route.push_back({point[0], point[1]});
    } else {
        for (const auto& point : config.get_arrays<2>("route")) batch.route.push_back({point[0], point[1]});
    }
    const double within_s = config.get<double>("within_s", 120.0, at_least(0.001));
    batch.within = std::chrono::milliseconds(static_cast<int64_t>(within_s * 1000.0));
    if (config.contains("within_robot_s")) {
        const double robot_s = config.get<double>("within_robot_s", 0.0, above(0.0));
        batch.within_robot = std::chrono::microseconds(static_cast<int64_t>(robot_s * 1e6));
    }
    if (std::string problem = config.unknown_keys_problem(); !problem.empty()) throw ConfigError(problem);
    return batch;
}

std::string batch_refusal(const std::optional<std::filesystem::path>& file, const std::vector<LoadSpec>& loads,
                          const std::set<std::string>& isolate, bool in_host_delivery) {
    const std::string refused = "a batch run keeps every message in this host, but ";
    if (!in_host_delivery) {
        return refused + "[host] in_host_delivery = false sends them through LCM: remove it (or run without --batch)";
    }
    for (const LoadSpec& load : loads) {
        const std::string name = load.name.empty() ? load.path.stem().string() : load.name;
        const Config table = read_component_config(file, name);
        const toml::node* flag = table.table().get("isolated");
        if (isolate.count(name) > 0 || (flag != nullptr && flag->value_or(false))) {
            return refused + "the instance '" + name +
                   "' is isolated: it would run in a child host that talks to this one on the wire; remove "
                   "isolated = true from [" + name + "] (and --isolate " + name + ") for the batch run";
        }
        if (load.path.stem() != "pathfinder") continue;
        const toml::node* source = table.table().get("source");
        const std::string value = source != nullptr ? source->value_or(std::string()) : "whiteboard";
        if (value == "whiteboard") {
            return refused + "[" + name + "] source = \"whiteboard\"" + (source == nullptr ? " (its default)" : "") +
                   " reads the measurements through diddy-dbwriter, another process on the wire; set source = "
                   "\"direct\" in [" + name + "] for the batch run";
        }
    }
    return "";
}

}  // namespace diddy::host
