#include "isolation_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"
#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/command_t.hpp>
#include <diddy/component_status_t.hpp>
#include <diddy/host_status_t.hpp>

#include <condition_variable>
#include <fstream>
#include <mutex>
#include <optional>
#include <thread>

namespace diddy::bench {
namespace {

using namespace std::chrono_literals;

constexpr auto kPause = 300ms;               // between an ACTIVE and the next crash
constexpr auto kRestartTimeout = 10s;        // ACTIVE again by then, or the scenario gives up
constexpr auto kSettle = 1s;                 // before a memory reading
const std::string kComponent = "crasher";

struct Transition {
    int8_t state = 0;
    int64_t since_utime = 0;
    int child_pid = 0;
};

// The crasher's states as its host's DIDDY_HOST_STATUS shows them, each change once (by its
// state and since_utime), in the order they arrived.
class CrasherWatch {
public:
    CrasherWatch(runtime::Bus& bus, std::string host) : bus_(bus), host_(std::move(host)) {
        id_ = bus_.subscribe<host_status_t>(channel::host_status, [this](const host_status_t& status) {
            if (status.host != host_) return;
            for (const auto& component : status.components) {
                if (component.name != kComponent) continue;
                std::lock_guard lock(mutex_);
                restarts_ = component.restarts;
                if (component.state == component_status_t::FAILED) last_failure_ = component.error;
                const bool same = !transitions_.empty() && transitions_.back().state == component.state &&
                                  transitions_.back().since_utime == component.since_utime;
                if (!same) {
                    transitions_.push_back({component.state, component.since_utime, component.child_pid});
                    changed_.notify_all();
                } else if (component.child_pid != transitions_.back().child_pid) {
                    transitions_.back().child_pid = component.child_pid;
                    changed_.notify_all();
                }
            }
        });
    }
    ~CrasherWatch() { bus_.unsubscribe(id_); }

    std::size_t seen() {
        std::lock_guard lock(mutex_);
        return transitions_.size();
    }
    // The first ACTIVE from index `from` on in a child other than `old_pid`; none on timeout.
    std::optional<std::size_t> wait_for_active(std::size_t from, int old_pid, std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        std::optional<std::size_t> found;
        changed_.wait_for(lock, timeout, [&] {
            for (std::size_t i = from; i < transitions_.size(); ++i) {
                const Transition& t = transitions_[i];
                if (t.state == component_status_t::ACTIVE && t.child_pid != 0 && t.child_pid != old_pid) {
                    found = i;
                    return true;
                }
            }
            return false;
        });
        return found;
    }
    std::vector<Transition> transitions() {
        std::lock_guard lock(mutex_);
        return transitions_;
    }
    int restarts() {
        std::lock_guard lock(mutex_);
        return restarts_;
    }
    std::string last_failure() {
        std::lock_guard lock(mutex_);
        return last_failure_;
    }

private:
    runtime::Bus& bus_;
    const std::string host_;
    runtime::Bus::SubscriptionId id_ = 0;
    std::mutex mutex_;
    std::condition_variable changed_;
    std::vector<Transition> transitions_;
    int restarts_ = 0;
    std::string last_failure_;
};

const char* state_text(int8_t state) {
    switch (state) {
        case component_status_t::INSTALLED: return "INSTALLED";
        case component_status_t::RESOLVED: return "RESOLVED";
        case component_status_t::STARTING: return "STARTING";
        case component_status_t::ACTIVE: return "ACTIVE";
        case component_status_t::STOPPING: return "STOPPING";
        case component_status_t::UNINSTALLED: return "UNINSTALLED";
        case component_status_t::FAILED: return "FAILED";
        default: return "UNKNOWN";
    }
}

double ms_between(int64_t from_us, int64_t to_us) { return static_cast<double>(to_us - from_us) / 1000.0; }

// The host's timeline from the crash to the new ACTIVE (transitions[from..active]).
CrashRestart timeline(const std::vector<Transition>& transitions, std::size_t from, std::size_t active, int64_t sent_us,
                      int old_pid) {
    CrashRestart crash;
    const Transition& up = transitions[active];
    crash.to_active_ms = ms_between(sent_us, up.since_utime);
    crash.old_pid = old_pid;
    crash.new_pid = up.child_pid;
    // The last FAILED before that ACTIVE (a restart that failed again would show two), and the
    // INSTALLED and RESOLVED of the load that became ACTIVE.
    std::optional<std::size_t> failed, installed, resolved;
    for (std::size_t i = from; i < active; ++i) {
        switch (transitions[i].state) {
            case component_status_t::FAILED: failed = i; installed.reset(); resolved.reset(); break;
            case component_status_t::INSTALLED: installed = i; resolved.reset(); break;
            case component_status_t::RESOLVED: resolved = i; break;
            default: break;
        }
    }
    if (failed && installed && resolved && *failed < *installed && *installed < *resolved) {
        crash.to_failed_ms = ms_between(sent_us, transitions[*failed].since_utime);
        crash.delay_ms = ms_between(transitions[*failed].since_utime, transitions[*installed].since_utime);
        crash.load_ms = ms_between(transitions[*installed].since_utime, transitions[*resolved].since_utime);
        crash.start_ms = ms_between(transitions[*resolved].since_utime, up.since_utime);
    }
    return crash;
}

ProcessMemory memory_of(pid_t pid) { return {memory_usage(pid), shared_memory_usage(pid)}; }

ProcessMemory settled_memory(pid_t pid) {
    std::this_thread::sleep_for(kSettle);
    return memory_of(pid);
}

}  // namespace

IsolationMeasurement measure_isolation(const BenchPaths& paths, const BenchOptions& options, int port) {
    const Workspace workspace(paths, "isolation");
    const std::string url = lcm_url_for_port(port);
    IsolationMeasurement measurement;
    const auto config = workspace.write_config(toml::table{
        {kComponent, toml::table{{"isolated", true},
                                 {"isolation", toml::table{{"restart_limit", measurement.restart_limit},
                                                           {"restart_delay_ms", measurement.restart_delay_ms},
                                                           {"stable_after_ms", measurement.stable_after_ms}}}}},
    });
    const std::string crasher = paths.bench_component("crasher").string();
    const std::string name = "bench_isolation";
    auto host = std::make_unique<HostProcess>(HostLaunch{paths.diddy_host(), name, url, config,
                                                         {kComponent + "=" + crasher}, workspace.file(name + ".log")});
    const std::string log = workspace.file(name + ".log").string();
    HostControl control(url);
    control.wait_until_active(name, {kComponent});
    CrasherWatch watch(control.bus(), name);
    // Its pid, from the next status (1 Hz heartbeat at the latest).
    const auto first = watch.wait_for_active(0, 0, 3s);
    if (!first) throw BenchError("no DIDDY_HOST_STATUS of " + name + " with crasher ACTIVE in a child host within 3 s");
    int pid = watch.transitions()[*first].child_pid;

    std::ofstream raw(workspace.file("crashes.tsv"));
    raw << "# crash\told_pid\tnew_pid\tto_active_ms\tto_failed_ms\tdelay_ms\tload_ms\tstart_ms\n";
    for (int crash = 1; crash <= options.crashes; ++crash) {
        std::this_thread::sleep_for(kPause);
        const std::size_t from = watch.seen();
        command_t command{};
        command.x = 1;  // segfault
        command.utime = runtime::wall_utime();
        const int64_t sent_us = runtime::wall_utime();
        if (control.bus().publish("TEST_CRASH", command) != 0) throw BenchError("cannot publish on TEST_CRASH");
        const auto active = watch.wait_for_active(from, pid, kRestartTimeout);
        if (!active) {
            const auto seen = watch.transitions();
            const std::string last = seen.empty() ? "nothing" : state_text(seen.back().state);
            throw BenchError("crash " + std::to_string(crash) + ": crasher not ACTIVE in a new child host within " +
                             std::to_string(kRestartTimeout.count()) + " s (last seen " + last + ": " +
                             watch.last_failure() + "; see " + log + ")");
        }
        const CrashRestart restart = timeline(watch.transitions(), from, *active, sent_us, pid);
        measurement.crashes.push_back(restart);
        pid = restart.new_pid;
        raw << crash << '\t' << restart.old_pid << '\t' << restart.new_pid << '\t' << restart.to_active_ms << '\t'
            << restart.to_failed_ms << '\t' << restart.delay_ms << '\t' << restart.load_ms << '\t' << restart.start_ms
            << '\n';
    }
    std::this_thread::sleep_for(kPause);
    measurement.restarts_reported = watch.restarts();
    measurement.last_failure = watch.last_failure();

    // Memory: the newest child (after a second of its life), and its supervisor.
    measurement.memory.child_pid = pid;
    measurement.memory.child = settled_memory(pid);
    measurement.memory.supervisor = memory_of(host->pid());
    host->terminate();
    host.reset();

    // The same component in-process: a second host before and after installing it (no config:
    // not isolated). Nothing crashes it: no command goes to TEST_CRASH from here on.
    const std::string second = "bench_in_process";
    HostProcess in_process(HostLaunch{paths.diddy_host(), second, url, "", {}, workspace.file(second + ".log")});
    control.wait_until_active(second, {});
    std::this_thread::sleep_for(kSettle);  // start-up work done
    measurement.memory.empty_host = settled_memory(in_process.pid());
    control.request(second, "install", kComponent, crasher);
    control.wait_until_active(second, {kComponent});
    measurement.memory.in_process = settled_memory(in_process.pid());
    return measurement;
}

}  // namespace diddy::bench
