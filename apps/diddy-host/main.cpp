// diddy-host: loads components and runs their life-cycle while it runs.
//
//   diddy-host --load build/components/*.so
//   diddy-host --config robot.toml --name bars --load mag_b=build/components/magnetometer.so
//   diddy-host --load build/components/*.so --isolate control_panel   # the panel in a child host
//   diddy-host --config run.toml --batch run.lcmlog    # a batch run: [batch] goto or route, nothing on LCM

#include "batch_route.hpp"
#include "batch_run.hpp"
#include "bus.hpp"
#include "bus_name.hpp"
#include "command_line.hpp"
#include "component_directories.hpp"
#include "event_log_writer.hpp"
#include "host_client.hpp"
#include "host_config.hpp"
#include "host_service.hpp"
#include "load_spec.hpp"
#include "program_name.hpp"
#include "termination_signals.hpp"
#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/random_id.hpp>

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
#include <set>
#include <thread>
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

// A batch run's route ends it, so a SIGINT or SIGTERM cancels the route (as diddy-ctl cancel
// does): the pathfinder stops the robot, the route is over, and the run reports that it did
// not arrive. While it lives: its destructor wakes its thread at once (a signal to that thread
// alone), so the run ends when its route does, not at a poll's next turn.
class RouteCanceller {
public:
    RouteCanceller(runtime::Bus& bus, const sigset_t& termination) {
        sigset_t wake;
        sigemptyset(&wake);
        sigaddset(&wake, kWake);
        // Blocked before the thread starts, which inherits the mask: the wake can never find
        // it unblocked (SIGUSR2's default would end the process).
        sigset_t before;
        pthread_sigmask(SIG_BLOCK, &wake, &before);
        sigset_t waited = termination;
        sigaddset(&waited, kWake);
        thread_ = std::thread([&bus, waited] {
            for (;;) {
                int signal = 0;
                sigwait(&waited, &signal);
                if (signal == kWake) return;
                spdlog::info("{}: cancelling the batch run's route", strsignal(signal));
                command_t cancel{};
                cancel.utime = runtime::wall_utime();
                cancel.action = command_t::CANCEL;
                cancel.request_id = random_id();
                bus.publish(channel::command, cancel);
            }
        });
        pthread_sigmask(SIG_SETMASK, &before, nullptr);
    }
    ~RouteCanceller() {
        pthread_kill(thread_.native_handle(), kWake);
        thread_.join();
    }
    RouteCanceller(const RouteCanceller&) = delete;
    RouteCanceller& operator=(const RouteCanceller&) = delete;

private:
    static constexpr int kWake = SIGUSR2;
    std::thread thread_;
};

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
    std::vector<std::string> only;
    app.add_option("--only", only,
                   "load only the instances whose names match one of these patterns (* ? [...]; an entry without "
                   "NAME= by its file name without .so): one config of a whole fleet, a host per machine "
                   "(docs/traffic.md)")
        ->expected(1, -1);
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
    bool own_threads = false;
    app.add_flag("--own-threads", own_threads,
                 "every component runs on a thread of its own, also with sim time on, where they share one by "
                 "default (for comparison; also [host] shared_thread = false)");
    std::vector<std::string> isolate;
    app.add_option("--isolate", isolate,
                   "run this instance in a child host the host supervises, so that its crash kills only the child "
                   "(repeatable; also `isolated = true` in its config table)");
    std::optional<std::string> batch_log;
    app.add_option("--batch", batch_log,
                   "a batch run: keep every message in this host (nothing goes on LCM), write them to this LCM "
                   "event log file, send the config's [batch] goto at the start and exit when the route is over, "
                   "with diddy-ctl goto --wait's report and exit code");
    bool json = false;
    app.add_flag("--json", json, "with --batch: the report as diddy-ctl --json goto --wait prints it");
    if (auto exit_code = runtime::parse_command_line(app, argc, argv)) return *exit_code;

    HostConfig host_config;
    std::optional<BatchConfig> batch;
    std::vector<LoadSpec> all_loads;
    std::set<std::string> left_out;  // by --only
    try {
        if (config_path) {
            host_config = read_host_config(*config_path);
        }
        all_loads = host_config.load;  // relative to the config file's folder
        for (const auto& text : loads) all_loads.push_back(parse_load_spec(text));  // to the working directory
        if (!only.empty()) {  // one fleet's file, a host per machine: the rest is the other hosts'
            const std::vector<LoadSpec> kept = only_matching(all_loads, only);
            for (const LoadSpec& spec : all_loads) left_out.insert(load_name(spec));
            for (const LoadSpec& spec : kept) left_out.erase(load_name(spec));
            all_loads = kept;
        }
        if (json && !batch_log) {
            throw ConfigError("--json prints a batch run's report as JSON: give --batch LOG too (a host that "
                              "stays up has no report; diddy-ctl --json asks it)");
        }
        if (batch_log) {
            if (!config_path) {
                throw ConfigError("--batch needs a --config with its [batch] table, e.g. [batch] goto = [2.5, 3.5]");
            }
            if (lcm_url) {
                // It would be ignored: say so rather than let the user look for the run on that bus.
                throw ConfigError("--batch keeps every message in this host and joins no bus, so --lcm-url " +
                                  *lcm_url + " would do nothing: leave it out, or drop --batch to run on that bus");
            }
            batch = read_batch_config(*config_path);
            const std::string refused =
                batch_refusal(fs::absolute(*config_path), all_loads, {isolate.begin(), isolate.end()},
                              host_config.in_host_delivery && !no_in_host_delivery);
            if (!refused.empty()) throw ConfigError(refused);
        }
    } catch (const std::exception& error) {
        std::cerr << "diddy-host: " << error.what() << "\n";
        return 2;
    }
    spdlog::set_default_logger(spdlog::stderr_color_mt("host"));
    spdlog::set_level(spdlog::level::from_str(log_level.value_or(host_config.log_level.value_or("info"))));
    // Before the first thread (the event log's writer): a thread started earlier would take a
    // SIGTERM with its default action and end the process uncleanly.
    const sigset_t termination_signals = runtime::block_termination_signals();
    std::unique_ptr<runtime::EventLogWriter> event_log;
    if (batch_log) {
        try {
            event_log = std::make_unique<runtime::EventLogWriter>(*batch_log);
        } catch (const runtime::EventLogError& error) {
            std::cerr << "diddy-host: " << error.what() << "\n";
            return 1;
        }
    }

    std::unique_ptr<runtime::Bus> bus;
    try {
        // A batch run's LCM is in this process only (memq://): nothing could go out even by mistake.
        bus = std::make_unique<runtime::Bus>(batch ? std::string("memq://")
                                                   : lcm_url.value_or(host_config.lcm_url.value_or("")));
    } catch (const runtime::BusError& error) {
        std::cerr << "diddy-host: " << error.what() << "\n";
        return 1;
    }
    if (event_log) {
        bus->keep_in_host([log = event_log.get()](const std::string& channel, const void* data, std::size_t size) {
            log->write(channel, data, size);
        });
    } else {
        bus->set_in_host_delivery(host_config.in_host_delivery && !no_in_host_delivery);
    }
    bus->start();

    HostServiceSettings settings;
    settings.name = name.value_or(host_config.name.value_or(runtime::default_bus_name()));
    if ((name || host_config.name) && !batch) {
        if (auto taken = name_in_use(*bus, settings.name)) {
            std::cerr << "diddy-host: " << *taken << "\n";
            return 1;
        }
    }
    // Every component's logger shares these sinks: lines read "[host-name/component] ...".
    spdlog::set_pattern("%H:%M:%S.%e %^%-5l%$ [" + settings.name + "/%n] %v");
    if (event_log) {  // the first line of its log
        spdlog::info("batch run: messages stay in this host, written to {} (stamped with the wall time); nothing "
                     "goes on LCM", event_log->file().string());
    }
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
    settings.components.robot = host_config.robot;
    settings.sim_time = sim_time || host_config.sim_time;
    // With sim time on nothing waits for the wall clock, and one thread runs a step's chain of
    // components without a wake-up between them (core/host/shared_thread.hpp).
    settings.components.shared_thread = !own_threads && host_config.shared_thread.value_or(settings.sim_time);
    settings.components.handoff_after = host_config.handoff_after;
    std::optional<fs::path> config_file;
    if (config_path) config_file = fs::absolute(*config_path);
    settings.config_file = config_file;
    settings.left_out = left_out;
    settings.components.config_for = [config_file](const std::string& instance) {
        return read_component_config(config_file, instance);
    };

    int exit_code = 0;
    {
        HostService host(*bus, settings);
        spdlog::info("host {} on {} (pid {}); components from {}; in-host delivery {}; {}", settings.name,
                     bus->url(), getpid(), settings.components.directories.describe(),
                     bus->kept_in_host() ? "only (a batch run)" : bus->in_host_delivery() ? "on" : "off",
                     settings.components.shared_thread ? "components share one thread" : "a thread per component");

        std::vector<std::string> loaded;
        try {
            loaded = host.load(all_loads, host_config.not_started, batch.has_value());
        } catch (const ConfigError& error) {
            std::cerr << "diddy-host: " << error.what() << "\n";  // nothing was started
            exit_code = 2;
        }
        if (exit_code == 0 && batch) {
            host.check_config_tables();
            // What diddy-ctl goto, goto --append and goto --wait send, and the report: the same
            // code, on this host's own bus. A termination signal still ends the run (the route
            // then fails).
            host_client::HostClient client(*bus);
            ctl::set_program_name("diddy-host");  // the route's messages are this program's
            RouteCanceller canceller(*bus, termination_signals);
            exit_code = run_batch_route(*bus, client, {*batch, settings.name, loaded, json});
            spdlog::info("batch run over (exit code {}): {} messages written to {}{}", exit_code, event_log->written(),
                         event_log->file().string(),
                         event_log->failures() == 0 ? ""
                                                    : "; " + std::to_string(event_log->failures()) + " failed to write");
        } else if (exit_code == 0) {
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
