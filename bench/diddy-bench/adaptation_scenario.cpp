#include "adaptation_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"
#include "wall_clock.hpp"

#include <diddy/battery_t.hpp>
#include <diddy/channels.hpp>
#include <diddy/host_reply_t.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/raw_magnetometer_t.hpp>

#include <condition_variable>
#include <mutex>
#include <random>
#include <thread>

namespace diddy::bench {
namespace {

constexpr int64_t kHoldMs = 20;
constexpr auto kReplyTimeout = std::chrono::seconds(3);

double milliseconds_between(int64_t from_us, int64_t to_us) { return static_cast<double>(to_us - from_us) / 1000.0; }

// The arrival times (wall clock) of the host's replies that name command_log.
class ReplyClock {
public:
    explicit ReplyClock(runtime::Bus& bus) : bus_(bus) {
        id_ = bus_.subscribe<host_reply_t>(channel::host_reply, [this](const host_reply_t& reply) {
            if (reply.message.find("command_log") == std::string::npos) return;
            std::lock_guard lock(mutex_);
            arrivals_.push_back(runtime::wall_utime());
            arrived_.notify_all();
        });
    }
    ~ReplyClock() { bus_.unsubscribe(id_); }

    // The arrival of reply number `count` (1 for the first), waiting for it.
    int64_t wait_for(std::size_t count) {
        std::unique_lock lock(mutex_);
        if (!arrived_.wait_for(lock, kReplyTimeout, [&] { return arrivals_.size() >= count; })) {
            throw BenchError("the adaptation's request got no reply within 3 s (see adaptation/*.log)");
        }
        return arrivals_[count - 1];
    }
    std::size_t count() {
        std::lock_guard lock(mutex_);
        return arrivals_.size();
    }

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId id_ = 0;
    std::mutex mutex_;
    std::condition_variable arrived_;
    std::vector<int64_t> arrivals_;
};

void publish_battery(runtime::Bus& bus, int64_t utime, double volts) {
    battery_t battery;
    battery.utime = utime;
    battery.source = "bench";
    battery.volts = volts;
    bus.publish(channel::battery, battery);
}

ReactionMeasurement measure_reaction(const BenchPaths& paths, const BenchOptions& options, const std::string& url,
                                     const Workspace& workspace, int check_period_ms,
                                     std::vector<double>* baseline_ms) {
    toml::table rule{{"name", "bench-battery"},
                     {"when", "DIDDY_BATTERY[bench].volts < 10"},
                     {"for_ms", kHoldMs},
                     {"do", "stop command_log"},
                     {"on_clear", "start command_log"}};
    toml::array rules;
    rules.push_back(rule);
    const auto config = workspace.write_config(toml::table{
        {"adaptation", toml::table{{"check_period_ms", check_period_ms}, {"rule", rules}}}});
    const std::string name = "bench_adapt_" + std::to_string(check_period_ms);
    HostProcess host(HostLaunch{paths.diddy_host(), name, url, config,
                                {"command_log=" + paths.component("command_log").string(),
                                 "adaptation=" + paths.component("adaptation").string()},
                                workspace.file(name + ".log")});
    HostControl control(url);
    control.wait_until_active(host.name(), {"adaptation", "command_log"});

    if (baseline_ms != nullptr) {
        for (int i = 0; i < options.adaptation_triggers / 2; ++i) {
            for (const char* verb : {"stop", "start"}) {
                const auto sent = std::chrono::steady_clock::now();
                control.request(host.name(), verb, "command_log");
                baseline_ms->push_back(
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - sent).count());
            }
        }
    }

    ReactionMeasurement measurement;
    measurement.check_period_ms = check_period_ms;
    ReplyClock replies(control.bus());
    // A random pause before each trigger, so the holds end at every phase of the check
    // period; without it each cycle starts just after a check and always waits nearly a whole one.
    std::mt19937 random(1);
    std::uniform_int_distribution<int> pause_us(0, 10'000);
    for (int trigger = 0; trigger < options.adaptation_triggers; ++trigger) {
        std::this_thread::sleep_for(std::chrono::microseconds(pause_us(random)));
        // Counted before publishing: the reply may come before this thread looks again.
        const std::size_t before_fire = replies.count();
        const int64_t low = runtime::wall_utime();
        publish_battery(control.bus(), low, 9.0);
        const int64_t stopped = replies.wait_for(before_fire + 1);
        measurement.fire_ms.push_back(milliseconds_between(low + kHoldMs * 1000, stopped));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        const std::size_t before_clear = replies.count();
        const int64_t high = runtime::wall_utime();
        publish_battery(control.bus(), high, 12.0);
        const int64_t started = replies.wait_for(before_clear + 1);
        measurement.clear_ms.push_back(milliseconds_between(high, started));
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
    }
    return measurement;
}

toml::table fallback_config() {
    toml::array fault;
    fault.push_back(toml::table{{"at_s", 2.0}, {"sensor", "sim_mag"}, {"kind", "silent"}});
    toml::array rules;
    rules.push_back(toml::table{{"name", "compass-fallback"},
                                {"when", "DIDDY_RAW_MAG[sim_mag] silent 300 ms"},
                                {"do", "mode degraded"}});
    return toml::table{
        {"host", toml::table{{"sim_time", true}, {"not_started", toml::array{"mag_b"}}}},
        {"magnetometer", toml::table{{"input_sensor", "sim_mag"}}},
        {"mag_b", toml::table{{"input_sensor", "sim_mag_b"}}},
        {"pathfinder", toml::table{{"source", "direct"}}},
        {"adaptation", toml::table{{"initial_mode", "normal"},
                                   {"modes", toml::table{{"normal", toml::array{"magnetometer", "pathfinder", "robot"}},
                                                         {"degraded", toml::array{"mag_b", "pathfinder", "robot"}}}},
                                   {"rule", rules}}},
        {"simulator", toml::table{{"rate", 1.0}, {"magnetometers", toml::array{"sim_mag", "sim_mag_b"}}, {"fault", fault}}},
    };
}

// One run: sensor A's last raw sample and mag_b's first measurement, arrival and utime.
std::pair<double, double> measure_fallback(const BenchPaths& paths, const std::string& url, const Workspace& workspace,
                                           int run) {
    const auto config = workspace.write_config(fallback_config());
    const std::string name = "bench_fallback_" + std::to_string(run);
    std::vector<std::string> loads;
    for (const char* component : {"magnetometer", "accelerometer", "pathfinder", "robot", "adaptation", "simulator"}) {
        loads.push_back(std::string(component) + "=" + paths.component(component).string());
    }
    loads.insert(loads.begin() + 1, "mag_b=" + paths.component("magnetometer").string());
    HostProcess host(HostLaunch{paths.diddy_host(), name, url, config, loads, workspace.file(name + ".log")});
    HostControl control(url);
    std::mutex mutex;
    std::condition_variable arrived;
    int64_t last_a_wall = 0, last_a_utime = 0, first_b_wall = 0, first_b_utime = 0;
    const auto raw = control.bus().subscribe<raw_magnetometer_t>(channel::raw_magnetometer,
                                                                   [&](const raw_magnetometer_t& sample) {
        if (sample.sensor != "sim_mag") return;
        std::lock_guard lock(mutex);
        last_a_wall = runtime::wall_utime();
        last_a_utime = sample.utime;
    });
    const auto measured = control.bus().subscribe<measurement_t>(channel::measurement, [&](const measurement_t& m) {
        if (m.sensor != "mag_b") return;
        std::lock_guard lock(mutex);
        if (first_b_wall == 0) {
            first_b_wall = runtime::wall_utime();
            first_b_utime = m.utime;
            arrived.notify_all();
        }
    });
    {
        std::unique_lock lock(mutex);
        if (!arrived.wait_for(lock, std::chrono::seconds(15), [&] { return first_b_wall != 0; })) {
            throw BenchError("no measurement from mag_b within 15 s: the fallback did not happen (see " +
                             workspace.file(name + ".log").string() + ")");
        }
    }
    control.bus().unsubscribe(raw);
    control.bus().unsubscribe(measured);
    return {milliseconds_between(last_a_wall, first_b_wall), milliseconds_between(last_a_utime, first_b_utime)};
}

}  // namespace

AdaptationMeasurement measure_adaptation(const BenchPaths& paths, const BenchOptions& options, int port) {
    const Workspace workspace(paths, "adaptation");
    const std::string url = lcm_url_for_port(port);
    AdaptationMeasurement measurement;
    for (const int period : {10, 1}) {
        measurement.reaction.push_back(measure_reaction(paths, options, url, workspace, period,
                                                        period == 10 ? &measurement.baseline_ms : nullptr));
    }
    for (int run = 1; run <= options.fallback_runs; ++run) {
        const auto [wall_ms, sim_ms] = measure_fallback(paths, url, workspace, run);
        measurement.fallback_ms.push_back(wall_ms);
        measurement.fallback_sim_ms.push_back(sim_ms);
    }
    return measurement;
}

}  // namespace diddy::bench
