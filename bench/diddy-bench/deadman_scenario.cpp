#include "deadman_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"
#include "wall_clock.hpp"

#include <diddy/channels.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/fake_motors_t.hpp>

#include <condition_variable>
#include <mutex>
#include <thread>

namespace diddy::bench {
namespace {

constexpr auto kPublishPeriod = std::chrono::milliseconds(10);  // 100 Hz, as the robot component
constexpr auto kDrive = std::chrono::milliseconds(300);         // at least this long per trial
constexpr auto kDriveTimeout = std::chrono::seconds(3);         // the motors must run by then
constexpr auto kStopTimeout = std::chrono::seconds(3);          // and stop by then
constexpr auto kPause = std::chrono::milliseconds(50);          // between trials

// The fake world's board as it arrives: running, and the first stop after a given time.
class MotorWatch {
public:
    explicit MotorWatch(runtime::Bus& bus) : bus_(bus) {
        id_ = bus_.subscribe<fake_motors_t>(channel::fake_motors, [this](const fake_motors_t& motors) {
            const int64_t arrival = runtime::wall_utime();
            std::lock_guard lock(mutex_);
            running_ = motors.motor1 != 0.0 && motors.motor2 != 0.0;
            stopped_ = motors.motor1 == 0.0 && motors.motor2 == 0.0;
            failsafe_trips_ = motors.failsafe_trips;
            if (stopped_ && first_stop_us_ == 0 && watch_from_us_ > 0 && arrival >= watch_from_us_) {
                first_stop_us_ = arrival;
            }
            changed_.notify_all();
        });
    }
    ~MotorWatch() { bus_.unsubscribe(id_); }

    bool running() {
        std::lock_guard lock(mutex_);
        return running_;
    }
    // From now on, the first stopped report is kept.
    void watch_for_stop_after(int64_t wall_us) {
        std::lock_guard lock(mutex_);
        watch_from_us_ = wall_us;
        first_stop_us_ = 0;
    }
    // The arrival of the first stopped report after watch_for_stop_after(); 0 on timeout.
    int64_t wait_for_stop() {
        std::unique_lock lock(mutex_);
        changed_.wait_for(lock, kStopTimeout, [&] { return first_stop_us_ != 0; });
        watch_from_us_ = 0;
        return first_stop_us_;
    }
    bool wait_until_stopped(std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        return changed_.wait_for(lock, timeout, [&] { return stopped_; });
    }
    int failsafe_trips() {
        std::lock_guard lock(mutex_);
        return failsafe_trips_;
    }

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId id_ = 0;
    std::mutex mutex_;
    std::condition_variable changed_;
    bool running_ = false, stopped_ = false;
    int failsafe_trips_ = 0;
    int64_t watch_from_us_ = 0, first_stop_us_ = 0;
};

int64_t publish_power(runtime::Bus& bus, int16_t left, int16_t right) {
    engine_power_t power;
    power.utime = runtime::wall_utime();
    power.left = left;
    power.right = right;
    bus.publish(channel::engine_power, power);
    return power.utime;
}

}  // namespace

DeadmanMeasurement measure_deadman(const BenchPaths& paths, const BenchOptions& options, int port) {
    const Workspace workspace(paths, "deadman");
    const std::string url = lcm_url_for_port(port);
    DeadmanMeasurement measurement;
    const auto config = workspace.write_config(toml::table{
        {"fake_world", toml::table{{"bus", "fake:robot"}}},
        {"thunderborg", toml::table{{"bus", "fake:robot"},
                                    {"deadman_ms", measurement.deadman_ms},
                                    {"control_period_ms", measurement.control_period_ms}}},
    });
    const std::string name = "bench_deadman";
    HostProcess host(HostLaunch{paths.diddy_host(), name, url, config,
                                {"fake_world=" + paths.fake_component("fake_world").string(),
                                 "thunderborg=" + paths.hw_component("thunderborg").string()},
                                workspace.file(name + ".log")});
    HostControl control(url);
    control.wait_until_active(host.name(), {"fake_world", "thunderborg"});
    MotorWatch watch(control.bus());
    if (!watch.wait_until_stopped(std::chrono::milliseconds(3000))) {
        throw BenchError("no DIDDY_FAKE_MOTORS with the motors off within 3 s of the start (see " +
                         workspace.file(name + ".log").string() + ")");
    }

    const int trips_before = watch.failsafe_trips();
    for (int trial = 0; trial < options.deadman_trials; ++trial) {
        const auto started = std::chrono::steady_clock::now();
        auto next = started;
        int64_t last_publish = 0;
        while (true) {
            last_publish = publish_power(control.bus(), 100, 100);
            next += kPublishPeriod;
            const auto now = std::chrono::steady_clock::now();
            if (now - started >= kDrive && watch.running()) break;
            if (now - started > kDriveTimeout) {
                throw BenchError("trial " + std::to_string(trial + 1) +
                                 ": the fake board's motors did not run within 3 s of engine power (100, 100) (see " +
                                 workspace.file(name + ".log").string() + ")");
            }
            std::this_thread::sleep_until(next);
        }
        watch.watch_for_stop_after(last_publish);
        const int64_t stopped = watch.wait_for_stop();
        if (stopped == 0) {
            throw BenchError("trial " + std::to_string(trial + 1) +
                             ": the motors did not stop within 3 s of the last engine power: no deadman (see " +
                             workspace.file(name + ".log").string() + ")");
        }
        measurement.reaction_ms.push_back(static_cast<double>(stopped - last_publish) / 1000.0);
        std::this_thread::sleep_for(kPause);
    }
    measurement.failsafe_trips = watch.failsafe_trips() - trips_before;
    return measurement;
}

}  // namespace diddy::bench
