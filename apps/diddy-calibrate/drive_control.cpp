#include "drive_control.hpp"

#include "program_name.hpp"

#include <diddy/channels.hpp>
#include <diddy/component_states.hpp>
#include <diddy/engine_power_t.hpp>

#include <ctime>
#include <iostream>
#include <thread>

namespace diddy::ctl {

void publish_power(runtime::Bus& bus, int64_t utime, int left_percent, int right_percent) {
    engine_power_t power;
    power.utime = utime;
    power.left = static_cast<int16_t>(left_percent);
    power.right = static_cast<int16_t>(right_percent);
    bus.publish(channel::engine_power, power);
}

int wait_for_signal(const sigset_t& signals, std::chrono::milliseconds period) {
    timespec wait{};
    wait.tv_sec = period.count() / 1000;
    wait.tv_nsec = (period.count() % 1000) * 1'000'000;
    const int signal = sigtimedwait(&signals, nullptr, &wait);
    return signal > 0 ? signal : 0;
}

bool signal_pending(const sigset_t& signals) {
    sigset_t pending;
    sigpending(&pending);
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
        if (sigismember(&signals, signal) && sigismember(&pending, signal)) return true;
    }
    return false;
}

std::string signal_name(int signal) {
    switch (signal) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        case SIGHUP: return "SIGHUP";
    }
    return "signal " + std::to_string(signal);
}

void say_interrupted(int signal, const std::string& done, bool robot_runs) {
    std::cerr << program_name() << ": interrupted by " << signal_name(signal) << ": " << done
              << (robot_runs ? ", the robot component runs again" : "") << "; nothing written\n";
}

void brake(runtime::Bus& bus, const UtimeSource& stamp, std::chrono::milliseconds period,
           std::chrono::milliseconds duration) {
    const auto until = std::chrono::steady_clock::now() + duration;
    do {
        publish_power(bus, stamp(), 0, 0);
        std::this_thread::sleep_for(period);
    } while (std::chrono::steady_clock::now() < until);
}

DriveResult drive(runtime::Bus& bus, const DriveSettings& settings) {
    DriveResult result;
    const auto began = std::chrono::steady_clock::now();
    int seconds_told = 0;
    for (;;) {
        publish_power(bus, settings.stamp(), settings.left_percent, settings.right_percent);
        if (const int signal = wait_for_signal(settings.signals, settings.period)) {
            result.outcome = DriveResult::Outcome::interrupted;
            result.signal = signal;
            break;
        }
        const auto elapsed = std::chrono::steady_clock::now() - began;
        if (settings.silent && settings.silent()) {
            result.outcome = DriveResult::Outcome::sensor_silent;
            break;
        }
        while (settings.each_second && elapsed >= std::chrono::seconds(seconds_told + 1)) {
            settings.each_second(++seconds_told);
        }
        if (elapsed >= settings.duration) break;
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return result;
}

RobotPause::RobotPause(host_client::HostClient& client, const FoundInstance& robot, std::chrono::milliseconds timeout)
    : robot_(robot), paused_(client, robot.host, robot.status.name, timeout) {}

bool RobotPause::stop(std::ostream& out) {
    if (robot_.status.state != component_status_t::ACTIVE) {
        out << robot_.status.name << " on host " << robot_.host << " is "
            << component_state_name(robot_.status.state) << ": nothing to stop, and it stays so\n";
        return true;
    }
    if (const std::string failed = paused_.stop(); !failed.empty()) {
        std::cerr << program_name() << ": " << failed << " (nothing was moved)\n";
        return false;
    }
    stopped_ = true;
    out << "stopped " << robot_.status.name << " on host " << robot_.host
        << ": " << program_name() << " drives the motors until it starts it again\n";
    return true;
}

bool RobotPause::resume(std::ostream& out, const std::string& done) {
    if (!stopped_) return true;
    stopped_ = false;
    if (const std::string failed = paused_.resume(); !failed.empty()) {
        std::cerr << program_name() << ": " << failed << "\n";
        return false;
    }
    out << done << "; started " << robot_.status.name << " on host " << robot_.host << " again\n";
    return true;
}

}  // namespace diddy::ctl
