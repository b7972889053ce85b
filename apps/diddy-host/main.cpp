// diddy-host: loads components and runs their life-cycle while it runs.
//
//   diddy-host --load build/components/*.so
//   diddy-host --config robot.toml --name bars --load mag_b=build/components/magnetometer.so
//   diddy-host --load build/components/*.so --isolate control_panel   # the panel in a child host

#include "bus.hpp"
#include "bus_name.hpp"
#include "command_line.hpp"
#include "component_directories.hpp"
#include "host_client.hpp"
#include "host_config.hpp"
#include "host_service.hpp"
#include "load_spec.hpp"
#include "termination_signals.hpp"

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace diddy;
using namespace diddy::host;

namespace {

// A name given by hand may already be taken on the bus; then requests would reach both hosts.
std::optional<std::string> name_in_use(runtime::Bus& bus, const std::string& name) {
    host_client::HostClient client(bus);
    const auto found = client.discover(name, std::chrono::milliseconds(300), std::chrono::milliseconds(0));
    auto other = found.hosts.find(name);
    if (other == found.hosts.end()) return std::nullopt;
    return "another host named " + name + " (pid " + std::to_string(other->second.pid) + ") is on " + bus.url() +
           " already: stop it, or give this one its own name with --name NAME (or [host] name)";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-host: loads diddy components (.so) and runs their life-cycle; "
                 "diddy-ctl changes them while the host runs"};
    std::vector<std::string> loads;
    std::vector<std::string> component_dirs;
    std::optional<std::string> config_path, name, lcm_url, log_level;
    app.add_option("--load", loads,
                   "component libraries to install and start, as PATH or NAME=PATH (NAME: the instance name, "
                   "also its config section; default: the component's own name). A relative PATH is looked for in "
                   "the working directory, then in the component directories ([host] load's: beside the config "
                   "file, then there)")
        ->expected(1, -1);
    app.add_option("--config", config_path, "TOML config: a [host] table, and one table per instance");
    app.add_option("--name", name, "this host's name, unique on the bus (default: hostname-pid)");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error (default: info)")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error"}));
    app.add_option("--component-dir", component_dirs,
                   "a directory components may be loaded from (repeatable; default: [host] component_dirs, else "
                   "the components/ beside this program's bin/ and the installed lib/diddy/components/)");
    bool sim_time = false;
    app.add_flag("--sim-time", sim_time, "components take their time from the simulator (DIDDY_CLOCK)");
    bool no_in_host_delivery = false;
    app.add_flag("--no-in-host-delivery", no_in_host_delivery,
                 "every message between this host's components goes through LCM, as between processes "
                 "(for comparison; also [host] in_host_delivery = false)");
    std::vector<std::string> isolate;
    app.add_option("--isolate", isolate,
                   "run this instance in a child host the host supervises, so that its crash kills only the child "
                   "(repeatable; also `isolated = true` in its config table)");
    if (auto exit_code = runtime::parse_command_line(app, argc, argv)) return *exit_code;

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

    const sigset_t termination_signals = runtime::block_termination_signals();

    std::unique_ptr<runtime::Bus> bus;
    try {
        bus = std::make_unique<runtime::Bus>(lcm_url.value_or(host_config.lcm_url.value_or("")));
    } catch (const runtime::BusError& error) {
        std::cerr << "diddy-host: " << error.what() << "\n";
        return 1;
    }
    bus->set_in_host_delivery(host_config.in_host_delivery && !no_in_host_delivery);
    bus->start();

    HostServiceSettings settings;
    settings.name = name.value_or(host_config.name.value_or(runtime::default_bus_name()));
    if (name || host_config.name) {
        if (auto taken = name_in_use(*bus, settings.name)) {
            std::cerr << "diddy-host: " << *taken << "\n";
            return 1;
        }
    }
    // Every component's logger shares these sinks: lines read "[host-name/component] ...".
    spdlog::set_pattern("%H:%M:%S.%e %^%-5l%$ [" + settings.name + "/%n] %v");
    // The private copies of libraries: a directory only this host can write (mkdtemp makes it
    // 0700, under a name nobody could have made beforehand), so no one swaps a copy before dlopen.
    std::string private_directory =
        (fs::temp_directory_path() / ("diddy-host." + std::to_string(getpid()) + ".XXXXXX")).string();
    if (mkdtemp(private_directory.data()) == nullptr) {
        std::cerr << "diddy-host: cannot make a private directory in " << fs::temp_directory_path().string() << ": "
                  << std::strerror(errno) << "; set TMPDIR to a writable directory\n";
        return 1;
    }
    settings.components.private_directory = private_directory;
    std::vector<fs::path> directories(component_dirs.begin(), component_dirs.end());
    if (directories.empty()) directories = host_config.component_dirs;
    if (directories.empty()) directories = ComponentDirectories::defaults_for(fs::read_symlink("/proc/self/exe"));
    settings.components.directories = ComponentDirectories(directories);
    settings.components.instance.hook_timeout = host_config.hook_timeout;
    // Isolated instances run in diddy-child-host, which is installed and built beside this program.
    settings.components.child_launch.program = fs::read_symlink("/proc/self/exe").parent_path() / "diddy-child-host";
    settings.components.child_launch.log_level = spdlog::level::to_string_view(spdlog::get_level()).data();
    settings.components.isolate.insert(isolate.begin(), isolate.end());
    settings.sim_time = sim_time || host_config.sim_time;
    std::optional<fs::path> config_file;
    if (config_path) config_file = fs::absolute(*config_path);
    settings.config_file = config_file;
    settings.components.config_for = [config_file](const std::string& instance) {
        return read_component_config(config_file, instance);
    };

    int exit_code = 0;
    {
        HostService host(*bus, settings);
        spdlog::info("host {} on {} (pid {}); components from {}; in-host delivery {}", settings.name, bus->url(),
                     getpid(), settings.components.directories.describe(), bus->in_host_delivery() ? "on" : "off");

        std::vector<LoadSpec> all_loads = host_config.load;  // relative to the config file's folder
        for (const auto& text : loads) all_loads.push_back(parse_load_spec(text));  // to the working directory
        try {
            host.load(all_loads, host_config.not_started);
        } catch (const ConfigError& error) {
            std::cerr << "diddy-host: " << error.what() << "\n";  // nothing was started
            exit_code = 2;
        }
        if (exit_code == 0) {
            host.check_config_tables();
            const int signal = runtime::wait_for_termination(termination_signals);
            spdlog::info("{}: stopping components, last started first", strsignal(signal));
        }
        host.shut_down();
    }
    bus->stop();
    std::error_code ignored;
    fs::remove_all(settings.components.private_directory, ignored);
    spdlog::info("host {} exits", settings.name);
    return exit_code;
}
