#include "sim_loop.hpp"

#include <nlohmann/json.hpp>

#include <fstream>

namespace diddy::bench {

namespace {

// What diddy-host's start-up line says of each mode (apps/diddy-host/main.cpp).
const char* thread_mode_text(bool shared_thread) {
    return shared_thread ? "components share one thread" : "a thread per component";
}

}  // namespace

std::string LoopVariant::describe() const {
    return std::string(whiteboard ? "whiteboard" : "direct") + ", in-host delivery " + (in_host_delivery ? "on" : "off") +
           (shared_thread ? ", one shared thread" : ", a thread per component");
}

toml::table sim_loop_config(double rate, const std::filesystem::path& latency_report, const LoopSource& source,
                            const LoopVariant& variant) {
    toml::table config{
        {"host", toml::table{{"sim_time", true},
                             {"in_host_delivery", variant.in_host_delivery},
                             {"shared_thread", variant.shared_thread}}},
        {"simulator", toml::table{{"rate", rate},
                                  {"step_ms", kStepMs},
                                  {"start_x", kStartX},
                                  {"start_y", kStartY},
                                  {"start_bearing_deg", kStartBearingDeg},
                                  {"latency_report_path", latency_report.string()}}},
        {"pathfinder", toml::table{{"start_x", kStartX},
                                   {"start_y", kStartY},
                                   {"start_bearing_deg", kStartBearingDeg},
                                   {"source", source.source},
                                   {"estimator", source.estimator}}},
    };
    if (!source.database.empty()) config["pathfinder"].as_table()->insert("database", source.database.string());
    return config;
}

void check_thread_mode(const std::filesystem::path& host_log, bool shared_thread) {
    if (contents_of(host_log).find(thread_mode_text(shared_thread)) == std::string::npos) {
        throw BenchError(std::string("the host was to run with \"") + thread_mode_text(shared_thread) +
                         "\" but its log does not say so: see " + host_log.string());
    }
}

LoopSourceSetup prepare_loop_source(const BenchPaths& paths, const Workspace& workspace, const std::string& lcm_url,
                                    bool whiteboard, const std::string& estimator) {
    LoopSourceSetup setup;
    setup.source.estimator = estimator;
    if (whiteboard) {
        setup.source.source = "whiteboard";
        setup.source.database = workspace.file("whiteboard.db");
        setup.writer =
            std::make_unique<DbwriterProcess>(paths, setup.source.database, lcm_url, workspace.file("dbwriter.log"));
    }
    return setup;
}

HostLaunch sim_loop_launch(const BenchPaths& paths, const std::string& name, const std::string& lcm_url,
                           const std::filesystem::path& config, const std::filesystem::path& log) {
    std::vector<std::string> loads;
    for (const auto& component : kLoopComponents) {
        loads.push_back(component + "=" + paths.component(component).string());
    }
    return HostLaunch{paths.diddy_host(), name, lcm_url, config, loads, log};
}

LoopLatencyReport read_loop_latency_report(const std::filesystem::path& file) {
    std::ifstream in(file);
    if (!in) {
        throw BenchError("no latency report at " + file.string() + "; the simulator writes it at on_stop (see the "
                         "host log beside it)");
    }
    try {
        const nlohmann::json report = nlohmann::json::parse(in);
        return LoopLatencyReport{report.at("count").get<int64_t>(),         report.at("p50_us").get<double>(),
                                 report.at("p99_us").get<double>(),         report.at("max_us").get<double>(),
                                 report.at("lockstep_timeouts").get<int64_t>(),
                                 report.at("clamped_powers").get<int64_t>()};
    } catch (const nlohmann::json::exception& error) {
        throw BenchError("the latency report " + file.string() + " is not the simulator's: " + error.what());
    }
}

}  // namespace diddy::bench
