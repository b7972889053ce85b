#include "batch_run.hpp"

#include "host_config.hpp"

namespace diddy::host {

namespace {

const char* const kGotoExample = "[batch] goto = [2.5, 3.5]";

}  // namespace

BatchConfig read_batch_config(const std::filesystem::path& file) {
    const std::optional<std::filesystem::path> path = file;
    const Config config = read_component_config(path, "batch");
    if (!config.contains("goto")) {
        throw ConfigError("config " + file.string() + ": a batch run takes its destination from the config: add " +
                          kGotoExample);
    }
    // Names the key when it is not two finite numbers.
    const auto point = config.get_array<2>("goto", {});
    BatchConfig batch;
    batch.goto_x = point[0];
    batch.goto_y = point[1];
    const double within_s = config.get<double>("within_s", 120.0, at_least(0.001));
    batch.within = std::chrono::milliseconds(static_cast<int64_t>(within_s * 1000.0));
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
