#include "calibrate_speed.hpp"

#include "calibration_setup.hpp"
#include "channel_recorders.hpp"
#include "drive_control.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "pathfinder_update.hpp"
#include "program_name.hpp"

#include "motion_calibration.hpp"

#include <diddy/channels.hpp>
#include <diddy/ground_truth_t.hpp>
#include <diddy/load_names.hpp>

#include <fmt/format.h>

#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <iostream>
#include <mutex>

namespace diddy::ctl {

namespace {

// The robot stands once its accelerometer's x has stayed within this for kStillFor of its
// clock after the brake (the pathfinder's still_acceleration_mps2 and still_after_ms).
constexpr double kStillMps2 = 0.01;
constexpr int64_t kStillForUs = 500'000;
// Waiting for that at most this long (diddy-ctl's clock); without an accelerometer, this fixed wait.
constexpr auto kStandWithin = std::chrono::milliseconds(10'000);
constexpr auto kStandWait = std::chrono::milliseconds(3'000);
// The robot accelerating for more than this share of the drive: the speed rests on the model's A.
constexpr double kMostlyAccelerating = 0.5;

// The simulator's true pose (DIDDY_GROUND_TRUTH), when it runs: what it says the robot drove.
class TruthWatch {
public:
    explicit TruthWatch(runtime::Bus& bus) : bus_(bus) {
        subscription_ = bus_.subscribe<ground_truth_t>(channel::ground_truth, [this](const ground_truth_t& truth) {
            std::lock_guard lock(mutex_);
            newest_ = truth;
        });
    }
    ~TruthWatch() { bus_.unsubscribe(subscription_); }
    TruthWatch(const TruthWatch&) = delete;
    TruthWatch& operator=(const TruthWatch&) = delete;

    std::optional<ground_truth_t> newest() const {
        std::lock_guard lock(mutex_);
        return newest_;
    }

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_;
    mutable std::mutex mutex_;
    std::optional<ground_truth_t> newest_;
};

// How the wait for the robot to stand ended.
struct Standing {
    bool interrupted = false;
    int signal = 0;
    std::string how;  // "its accelerometer still for 0.5 s after 2.1 s", ...
};

// Whether `values` (the accelerometer's x) end in a still stretch of kStillForUs that began
// after `braked_utime`.
bool stands(const std::vector<TimedValue>& values, int64_t braked_utime) {
    if (values.empty()) return false;
    int64_t still_since = values.back().utime;
    for (auto value = values.rbegin(); value != values.rend() && std::abs(value->value) <= kStillMps2; ++value) {
        still_since = value->utime;
    }
    if (std::abs(values.back().value) > kStillMps2 || still_since <= braked_utime) return false;
    return values.back().utime - still_since >= kStillForUs;
}

// Brakes until the robot stands: its accelerometer still (or, without one, a fixed wait).
Standing brake_until_standing(runtime::Bus& bus, MeasurementRecorder& measurements, const UtimeSource& stamp,
                              const std::optional<std::string>& accelerometer, int64_t braked_utime,
                              const sigset_t& signals) {
    Standing standing;
    const auto began = std::chrono::steady_clock::now();
    const auto limit = accelerometer ? kStandWithin : kStandWait;
    if (accelerometer) measurements.record(*accelerometer, load::x);
    for (;;) {
        publish_power(bus, stamp(), 0, 0);
        if (const int signal = wait_for_signal(signals, kPowerPeriod)) {
            standing.interrupted = true;
            standing.signal = signal;
            return standing;
        }
        const auto waited = std::chrono::steady_clock::now() - began;
        const double seconds = std::chrono::duration<double>(waited).count();
        if (waited < kBrakeFor) continue;
        if (accelerometer && stands(measurements.values(), braked_utime)) {
            standing.how = fmt::format("stood after {:.1f} s (its accelerometer still within {:g} m/s^2 for {:g} s)",
                                       seconds, kStillMps2, kStillForUs / 1e6);
            return standing;
        }
        if (waited >= limit) {
            standing.how = accelerometer ? fmt::format("braked {:.1f} s: its accelerometer did not settle within "
                                                       "{:g} m/s^2; measure once it stands",
                                                       seconds, kStillMps2)
                                         : fmt::format("braked {:.1f} s (no accelerometer to tell when it stands)",
                                                       seconds);
            return standing;
        }
    }
}

enum class Answer { line, closed, interrupted };

// One line from standard input, or the signal that came first, or its end.
Answer read_line(const sigset_t& signals, std::string& line, int& signal) {
    line.clear();
    for (;;) {
        if ((signal = wait_for_signal(signals, std::chrono::milliseconds(0)))) return Answer::interrupted;
        pollfd input{STDIN_FILENO, POLLIN, 0};
        const int ready = ::poll(&input, 1, 100);
        if (ready < 0 && errno == EINTR) continue;
        if (ready <= 0) {
            if (ready < 0) return Answer::closed;
            continue;
        }
        char byte = 0;
        const ssize_t n = ::read(STDIN_FILENO, &byte, 1);  // a byte at a time: nothing after the line is taken
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return line.empty() ? Answer::closed : Answer::line;
        if (byte == '\n') return Answer::line;
        line += byte;
    }
}

std::string trimmed(const std::string& text) {
    const auto first = text.find_first_not_of(" \t\r");
    if (first == std::string::npos) return "";
    return text.substr(first, text.find_last_not_of(" \t\r") - first + 1);
}

// `then`: what happens now ("nothing was moved", "nothing written", "" to ask again).
void say_not_a_distance(const std::string& text, bool asked, const std::string& then) {
    std::cerr << program_name() << ": '" << text << "' is not a distance: give the metres the robot drove as a positive "
              << "number, e.g. 1.25" << (asked ? " (or give it with --distance M)" : "")
              << (then.empty() ? "" : "; " + then) << "\n";
}

std::string model_text(const calibration::DriveModel& model) {
    return fmt::format("it accelerates at {:g} m/s^2 (--acceleration-mps2) to the speed, holds it, and brakes at {:g} "
                       "m/s^2 (--braking-mps2)",
                       model.acceleration_mps2, model.braking_mps2);
}

}  // namespace

std::optional<double> parse_distance(const std::string& text) {
    std::string number = trimmed(text);
    if (!number.empty() && number.back() == 'm') number = trimmed(number.substr(0, number.size() - 1));
    if (number.empty()) return std::nullopt;
    char* end = nullptr;
    errno = 0;
    const double value = std::strtod(number.c_str(), &end);
    if (errno != 0 || end != number.c_str() + number.size() || !std::isfinite(value) || !(value > 0.0)) {
        return std::nullopt;
    }
    return value;
}

int run_calibrate_speed(runtime::Bus& bus, host_client::HostClient& client, const SpeedRequest& request) {
    std::ostream& out = request.json ? std::cerr : std::cout;  // --json: stdout has only the JSON
    std::optional<double> given;
    if (request.distance) {
        given = parse_distance(*request.distance);
        if (!given) {
            say_not_a_distance(*request.distance, false, "nothing was moved");
            return 2;
        }
    }
    const calibration::DriveModel model{request.acceleration_mps2, request.braking_mps2};
    MeasurementRecorder measurements(bus);
    TruthWatch truth(bus);
    int exit_code = 0;
    const auto directory = discover_hosts(client, bus, request.host, request.timeout, exit_code);
    if (!directory) return exit_code;
    const auto targets = find_motion_targets(*directory, request.robot, request.pathfinder);
    if (!targets) return kRefused;
    std::optional<FoundInstance> accelerometer;
    if (!find_at_most_one(*directory, "accelerometer.so", request.accelerometer, "--accelerometer",
                          "one tells when the robot stands", accelerometer)) {
        return kRefused;
    }
    if (!accelerometer && !request.accelerometer.empty()) {
        std::cerr << program_name() << ": no component named '" << request.accelerometer << "' on any host (hosts: "
                  << host_list(*directory) << "); `diddy-ctl list` shows what runs where\n";
        return kRefused;
    }
    const auto file = open_motion_file(request.file, targets->table, request.dry_run);
    if (!file) return kRefused;

    // The robot's clock: the measurements' utime (the simulator's in simulation). The
    // accelerometer's x, when it publishes, says when the robot stands.
    std::optional<std::string> still_sensor;
    if (accelerometer) {
        std::map<std::string, uint64_t> heard;
        still_sensor = measurements.choose_sensor(load::x, accelerometer->status.name, request.timeout, heard);
        if (!still_sensor) {
            out << "note: no accelerations from " << accelerometer->status.name << " on " << channel::measurement
                << " within " << seconds_text(request.timeout) << ": a fixed wait of " << seconds_text(kStandWait)
                << " after the brake\n";
        }
    }
    const bool robot_clock = measurements.wait_for_any(still_sensor ? std::chrono::milliseconds(0) : request.timeout);
    if (!robot_clock) {
        out << "note: no measurements on " << channel::measurement << " within " << seconds_text(request.timeout)
            << ": the time the power was on comes from " << program_name() << "'s clock (in simulation at another rate than real "
               "time, that is not the robot's)\n";
    }
    out << "calibrating the speed of " << targets->table << " at " << request.power_percent << " % (table ["
        << targets->table << ".speed] of " << file->path.string() << ")\n"
        << "mark where the robot stands: the distance it drives is measured from there\n";

    const UtimeSource stamp = [&measurements] { return measurements.newest_utime(); };
    const auto truth_before = truth.newest();
    DriveResult driven;
    Standing standing;
    int64_t on_utime = 0, off_utime = 0;
    bool restarted = true;
    {
        RobotPause paused(client, targets->robot, request.timeout);
        if (!paused.stop(out)) return kRefused;
        DriveSettings settings;
        settings.left_percent = request.power_percent;
        settings.right_percent = request.power_percent;
        settings.duration = std::chrono::milliseconds(static_cast<int64_t>(request.seconds * 1000));
        settings.signals = request.signals;
        settings.stamp = stamp;
        settings.each_second = [&](int second) { out << " " << second << std::flush; };
        out << fmt::format("driving straight at {0} % ({0} %, {0} %) for {1:g} s, seconds so far:", request.power_percent,
                           request.seconds)
            << std::flush;
        on_utime = measurements.newest_utime();
        driven = drive(bus, settings);
        off_utime = measurements.newest_utime();
        out << fmt::format(", {:.1f} s\n", driven.seconds);
        if (driven.outcome == DriveResult::Outcome::done) {
            out << "braking: " << std::flush;
            standing = brake_until_standing(bus, measurements, stamp, still_sensor, off_utime, request.signals);
            if (!standing.interrupted) out << standing.how << "\n";
            if (standing.interrupted) out << "interrupted\n";
        }
        brake(bus, stamp, kPowerPeriod, kBrakeFor);
        restarted = paused.resume(out, "stopped driving");
    }
    const int restart_failed = restarted ? 0 : kRefused;
    const int interrupted_by = driven.outcome == DriveResult::Outcome::interrupted ? driven.signal
                               : standing.interrupted                             ? standing.signal
                                                                                  : 0;
    if (interrupted_by != 0) {
        say_interrupted(interrupted_by, "stopped driving", !restart_failed);
        return kRefused;
    }

    const bool on_robot_clock = robot_clock && off_utime > on_utime && on_utime > 0;
    const double seconds_on = on_robot_clock ? static_cast<double>(off_utime - on_utime) / 1e6 : driven.seconds;
    nlohmann::json json = {{"table", targets->table},
                           {"file", file->path.string()},
                           {"power_percent", request.power_percent},
                           {"seconds", seconds_on},
                           {"clock", on_robot_clock ? "robot" : "diddy-ctl"},
                           {"wall_seconds", driven.seconds},
                           {"acceleration_mps2", model.acceleration_mps2},
                           {"braking_mps2", model.braking_mps2},
                           {"written", false}};
    std::optional<double> simulated;
    if (const auto truth_after = truth.newest(); truth_before && truth_after) {
        simulated = std::hypot(truth_after->x - truth_before->x, truth_after->y - truth_before->y);
        out << fmt::format("the simulator says: {:.4f} m\n", *simulated);
        json["simulator_m"] = *simulated;
    }
    auto finish = [&](int code) {
        if (request.json) std::cout << json_text(json) << "\n";
        return std::max(code, restart_failed);
    };

    double distance = given.value_or(0.0);
    if (given) {
        out << fmt::format("distance: {:g} m (--distance)\n", distance);
    } else {
        const bool terminal = ::isatty(STDIN_FILENO) != 0;
        for (;;) {
            out << "How far did it drive, in metres? " << std::flush;
            std::string line;
            int signal = 0;
            const Answer answer = read_line(request.signals, line, signal);
            if (answer == Answer::interrupted) {
                std::cerr << "\n" << program_name() << ": interrupted by " << signal_name(signal) << ": nothing written\n";
                return finish(kRefused);
            }
            if (answer == Answer::closed) {
                std::cerr << "\n" << program_name() << ": no distance: standard input ended before a line; give it with --distance M, "
                             "or type it when asked; nothing written\n";
                return finish(kRefused);
            }
            if (const auto parsed = parse_distance(line)) {
                distance = *parsed;
                break;
            }
            say_not_a_distance(trimmed(line), true, terminal ? "" : "nothing written");
            if (!terminal) return finish(kRefused);
        }
    }
    json["distance_m"] = distance;

    const auto speed = calibration::speed_for_distance(distance, seconds_on, model);
    if (!speed) {
        const double longest = calibration::longest_explained_distance(seconds_on, model);
        std::cerr << fmt::format(
            "{}: no speed explains {:g} m in {:.2f} s: if {}, it drives at most {:.4f} m in that time (still "
            "accelerating when the power goes off, at {:.4f} m/s). If it did drive {:g} m, it accelerates faster: "
            "give its acceleration with --acceleration-mps2 (and its braking with --braking-mps2), the same as the "
            "estimator's; otherwise measure again; nothing written\n",
            program_name(), distance, seconds_on, model_text(model), longest, model.acceleration_mps2 * seconds_on,
            distance);
        return finish(kRefused);
    }
    const double accelerating_s = *speed / model.acceleration_mps2;
    const double braking_s = *speed / model.braking_mps2;
    out << fmt::format("speed at {} %: {:.4f} m/s\n", request.power_percent, *speed)
        << fmt::format("  from {:g} m with the power on for {:.2f} s of {} ({:.1f} s of {}'s)\n", distance, seconds_on,
                       on_robot_clock ? "the robot's clock" : program_name() + "'s clock", driven.seconds, program_name())
        << fmt::format("  assuming the estimator's model: {}: d = v*T - v^2/(2A) + v^2/(2B); so {:.1f} s and {:.3f} m "
                       "speeding up, {:.1f} s and {:.3f} m braking\n",
                       model_text(model), accelerating_s, *speed * *speed / (2.0 * model.acceleration_mps2), braking_s,
                       *speed * *speed / (2.0 * model.braking_mps2));
    if (accelerating_s > kMostlyAccelerating * seconds_on) {
        out << fmt::format("warning: by the model the robot was still speeding up for {:.0f} % of the drive, so the "
                           "speed rests on --acceleration-mps2: drive longer (--seconds) for a measure that does not\n",
                           100.0 * accelerating_s / seconds_on);
    }
    json["mps"] = *speed;
    toml::table fit{{"made", utc_now()},
                    {"by", request.command_line},
                    {"distance_m", distance},
                    {"seconds", rounded(seconds_on, 0.001)},
                    {"clock", on_robot_clock ? "robot" : "diddy-ctl"},
                    {"acceleration_mps2", model.acceleration_mps2},
                    {"braking_mps2", model.braking_mps2}};
    if (simulated) fit.insert("simulator_m", rounded(*simulated, 0.0001));
    const std::vector<MotionPoint> points{{static_cast<double>(request.power_percent), *speed, std::move(fit)}};
    return finish(update_pathfinder(client, request, *targets, *file, kSpeedPart, points, out, json));
}

}  // namespace diddy::ctl
