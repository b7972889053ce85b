// diddy-host: loads components and runs their life-cycle while it runs.
//
//   diddy-host --load build/components/*.so
//   diddy-host --config robot.toml --name bars --load mag_b=build/components/magnetometer.so

#include "bus.hpp"
#include "host_config.hpp"
#include "host_service.hpp"
#include "load_spec.hpp"
#include "termination_signals.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace diddy::host;

namespace {

std::string default_host_name() {
    char hostname[256] = {};
    gethostname(hostname, sizeof hostname - 1);
    return std::string(hostname) + "-" + std::to_string(getpid());
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-host: loads diddy components (.so) and runs their life-cycle; "
                 "diddy-ctl changes them while the host runs"};
    std::vector<std::string> loads;
    std::optional<std::string> config_path, name, lcm_url, log_level;
    app.add_option("--load", loads,
                   "component libraries to install and start, as PATH or NAME=PATH (NAME: the instance name, "
                   "also its config section; default: the component's own name)")
        ->expected(1, -1);
    app.add_option("--config", config_path, "TOML config: a [host] table, and one table per instance");
    app.add_option("--name", name, "this host's name, unique on the bus (default: hostname-pid)");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error (default: info)");
    bool sim_time = false;
    app.add_flag("--sim-time", sim_time, "components take their time from the simulator (DIDDY_CLOCK)");
    CLI11_PARSE(app, argc, argv);

    HostConfig host_config;
    try {
        if (config_path) {
            host_config = read_host_config(*config_path);
        }
    } catch (const std::exception& error) {
        std::cerr << "diddy-host: " << error.what() << "\n";
        return 2;
    }
    spdlog::set_default_logger(spdlog::stderr_color_mt("host"));
    spdlog::set_level(spdlog::level::from_str(log_level.value_or(host_config.log_level.value_or("info"))));

    const sigset_t termination_signals = block_termination_signals();

    std::unique_ptr<Bus> bus;
    try {
        bus = std::make_unique<Bus>(lcm_url.value_or(host_config.lcm_url.value_or("")));
    } catch (const BusError& error) {
        std::cerr << "diddy-host: " << error.what() << "\n";
        return 1;
    }

    HostServiceSettings settings;
    settings.name = name.value_or(host_config.name.value_or(default_host_name()));
    // Every component's logger shares these sinks: lines read "[host-name/component] ...".
    spdlog::set_pattern("%H:%M:%S.%e %^%-5l%$ [" + settings.name + "/%n] %v");
    settings.components.private_directory =
        fs::temp_directory_path() / ("diddy-host." + std::to_string(getpid()));
    settings.components.instance.hook_timeout = host_config.hook_timeout;
    settings.sim_time = sim_time || host_config.sim_time;
    std::optional<fs::path> config_file;
    if (config_path) config_file = fs::absolute(*config_path);
    settings.components.config_for = [config_file](const std::string& instance) {
        return read_component_config(config_file, instance);
    };

    {
        HostService host(*bus, settings);
        bus->start();
        spdlog::info("host {} on {} (pid {})", settings.name, bus->url(), getpid());

        std::vector<std::string> all_loads = host_config.load;
        all_loads.insert(all_loads.end(), loads.begin(), loads.end());
        for (const auto& text : all_loads) {
            const LoadSpec spec = parse_load_spec(text);
            const Reply reply = host.install(spec.name, spec.path);
            if (reply.ok) {
                spdlog::info("{}", reply.message);
            } else {
                spdlog::error("{}", reply.message);  // the host keeps running with the others
            }
        }

        const int signal = wait_for_termination(termination_signals);
        spdlog::info("{}: stopping components, last started first", strsignal(signal));
        host.shut_down();
    }
    bus->stop();
    std::error_code ignored;
    fs::remove_all(settings.components.private_directory, ignored);
    spdlog::info("host {} exits", settings.name);
    return 0;
}
