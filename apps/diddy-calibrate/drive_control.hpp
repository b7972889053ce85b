#pragma once
// What the calibrations that drive the robot share (calibrate magnetometer, rotation
// and speed): the engine power diddy-ctl publishes itself, often enough for the motor drivers'
// deadman (250 ms); the brake; the signals that end a drive (SIGINT, SIGTERM, SIGHUP: blocked in
// every thread before the bus started, waited for between two engine powers); and the robot
// component, stopped while diddy-ctl drives (it publishes DIDDY_ENGINE_POWER for every physical
// state the pathfinder decides, and would fight the drive) and started again however the drive
// ends.

#include "host_client.hpp"
#include "instance_lookup.hpp"
#include "paused_component.hpp"

#include "bus.hpp"

#include <diddy/motor_deadman.hpp>

#include <chrono>
#include <csignal>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>

namespace diddy::ctl {

// Between two engine powers while diddy-ctl drives: 25 Hz, six within the motor board's deadman.
// In a simulation faster than real time the deadman counts sim time, the period wall time: at
// rate 5 one period is 200 ms of the robot's (docs/simulator-sensors.md, the motors' deadman).
inline constexpr std::chrono::milliseconds kPowerPeriod{40};
static_assert(kPowerPeriod.count() * 6 <= motor_deadman_ms, "several engine powers within the deadman");
// After a drive: power 0 for at least this long before the robot component takes over again.
inline constexpr std::chrono::milliseconds kBrakeFor{500};

// What an engine power is stamped with: the utime of the newest sample it follows (a causal
// stamp, as the robot stamps its own); 0 before the first.
using UtimeSource = std::function<int64_t()>;

void publish_power(runtime::Bus& bus, int64_t utime, int left_percent, int right_percent);

// Waits `period`, or less when one of `signals` comes: the signal, else 0.
int wait_for_signal(const sigset_t& signals, std::chrono::milliseconds period);
// Whether one of `signals` is pending (and so the command should end without writing).
bool signal_pending(const sigset_t& signals);
// "SIGINT"
std::string signal_name(int signal);
// Says on stderr that `signal` ended the drive before anything was written: "diddy-ctl:
// interrupted by SIGINT: stopped turning, the robot component runs again; nothing written"
// (`done` = "stopped turning"; without what the robot does when it would not start again).
void say_interrupted(int signal, const std::string& done, bool robot_runs);

// Publishes power 0 on both sides for `duration`, every `period`, so that the motors stop
// whether or not an earlier message was lost. Signals wait: the robot must stop first.
void brake(runtime::Bus& bus, const UtimeSource& stamp, std::chrono::milliseconds period,
           std::chrono::milliseconds duration);

// A drive at one engine power for a while: published every period, stamped by `stamp`.
struct DriveSettings {
    int left_percent = 0;
    int right_percent = 0;
    std::chrono::milliseconds duration{0};          // diddy-ctl's clock
    std::chrono::milliseconds period = kPowerPeriod;
    sigset_t signals{};                             // end it early
    UtimeSource stamp;
    std::function<bool()> silent;                   // true when a sensor it needs has gone silent (empty: none)
    std::function<void(int second)> each_second;    // progress, after each whole second (empty: none)
};

struct DriveResult {
    enum class Outcome { done, interrupted, sensor_silent };
    Outcome outcome = Outcome::done;
    int signal = 0;                                 // interrupted: which
    double seconds = 0.0;                           // diddy-ctl's clock
};

// Drives as set until the duration is over, a signal comes or the sensor goes silent. It does
// not stop the motors: brake() does, and the caller calls it however the drive ended.
DriveResult drive(runtime::Bus& bus, const DriveSettings& settings);

// The robot component, stopped for a drive and started again: by resume(), or at the latest
// when this goes out of scope. What it does is said on `out`.
class RobotPause {
public:
    RobotPause(host_client::HostClient& client, const FoundInstance& robot, std::chrono::milliseconds timeout);

    // Stops it when it is ACTIVE ("stopped robot on host sim: diddy-ctl drives the motors until
    // it starts it again"); one in another state stays so. True when diddy-ctl may drive, else
    // false after saying on stderr why not, with what to do (nothing was moved).
    bool stop(std::ostream& out);
    // Starts it again if stop() stopped it ("stopped turning; started robot on host sim again",
    // with `done` = "stopped turning"). False when it would not start (said on stderr, with the
    // command that starts it).
    bool resume(std::ostream& out, const std::string& done);

private:
    const FoundInstance robot_;
    PausedComponent paused_;
    bool stopped_ = false;
};

}  // namespace diddy::ctl
