#include "calibrate_rotation.hpp"

#include "calibration_setup.hpp"
#include "channel_recorders.hpp"
#include "drive_control.hpp"
#include "exit_codes.hpp"
#include "output.hpp"
#include "pathfinder_update.hpp"
#include "program_name.hpp"

#include "motion_calibration.hpp"

#include <diddy/bearing.hpp>
#include <diddy/channels.hpp>
#include <diddy/component_states.hpp>
#include <diddy/load_names.hpp>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <iostream>

namespace diddy::ctl {

namespace {

using calibration::RotationFit;
using calibration::TimedBearing;

// The magnetometer silent this long during a turn: its sensor or it has gone.
constexpr auto kSilentAfter = std::chrono::milliseconds(2000);
// Between the turns: power 0 for this long, so that the motors do not reverse at once.
constexpr auto kBetweenTurns = std::chrono::milliseconds(500);
// A turn needs at least this many bearings after its settle time for a slope.
constexpr std::size_t kMinBearings = 10;
// Slower than this (deg/s), the robot did not turn: a power its motors cannot turn it at.
constexpr double kMinRateDps = 0.5;
// Warnings, not refusals: the directions differ by more than this share of the mean; the
// bearings scatter more than this about a steady turn (deg).
constexpr double kUnevenShare = 0.10;
constexpr double kWanderingDeg = 5.0;

struct Turn {
    int power = 0;
    bool left = true;                   // (-P, +P): counter-clockwise, the bearing falls
    std::vector<TimedBearing> bearings; // all heard during the turn
    std::optional<RotationFit> fit;     // of those after the settle time
    std::size_t fitted = 0;             // how many the fit took
};

const char* direction(bool left) { return left ? "left" : "right"; }

std::string powers_text(int power, bool left) {
    return left ? fmt::format("-{0} %, +{0} %", power) : fmt::format("+{0} %, -{0} %", power);
}

std::vector<TimedBearing> bearings_of(const std::vector<TimedValue>& values) {
    std::vector<TimedBearing> bearings;
    bearings.reserve(values.size());
    for (const auto& value : values) bearings.push_back({value.utime, value.value});
    return bearings;
}

// The bearings from `settle` after the first on.
std::vector<TimedBearing> settled(const std::vector<TimedBearing>& bearings, double settle_seconds) {
    if (bearings.empty()) return {};
    const int64_t from = bearings.front().utime + static_cast<int64_t>(settle_seconds * 1e6);
    std::vector<TimedBearing> kept;
    for (const auto& bearing : bearings) {
        if (bearing.utime >= from) kept.push_back(bearing);
    }
    return kept;
}

// How far the bearings have turned so far, unwrapped.
double turned_so_far(const std::vector<TimedValue>& values) {
    TurnedAngle turned;
    for (const auto& bearing : values) turned.add(bearing.value);
    return turned.turned_deg();
}

// The rate at one power, from its two turns.
struct PowerRate {
    int power = 0;
    RotationFit left;
    RotationFit right;
    double dps() const { return (std::abs(left.dps) + std::abs(right.dps)) / 2.0; }
    double difference() const { return std::abs(right.dps) - std::abs(left.dps); }
};

// What is wrong with a turn's fit ("" when nothing), with the fix.
std::string turn_problem(const Turn& turn, const RotationRequest& request) {
    const std::string which = fmt::format("the {} turn at {} % ({})", direction(turn.left), turn.power,
                                          powers_text(turn.power, turn.left));
    if (!turn.fit || turn.fitted < kMinBearings) {
        return fmt::format("{} left only {} bearings after its first {:g} s (the settle time; {} in all): turn longer "
                           "(--seconds-per-power, now {:g}) or settle shorter (--settle-seconds)",
                           which, turn.fitted, request.settle_seconds, turn.bearings.size(), request.seconds_per_power);
    }
    const double rate = turn.fit->dps;
    if (std::abs(rate) < kMinRateDps) {
        return fmt::format("{} did not turn the robot: its bearing changed by {:+.1f} deg in {:.1f} s ({:+.2f} deg/s). "
                           "Is it on the floor, its battery charged, the motor driver running (`diddy-ctl list`)? A "
                           "power too low to turn it: leave it out of --powers",
                           which, turn.fit->turned_deg, turn.fit->seconds, rate);
    }
    if ((turn.left && rate > 0.0) || (!turn.left && rate < 0.0)) {
        return fmt::format("{} turned the robot {} ({:+.2f} deg/s; a {} turn makes the compass bearing {}): the "
                           "motors are wired the other way round, or the magnetometer's axes are not x forward, y "
                           "left (docs/hardware.md)",
                           which, rate > 0.0 ? "clockwise" : "counter-clockwise", rate, direction(turn.left),
                           turn.left ? "fall" : "grow");
    }
    return "";
}

void print_rate(std::ostream& out, const PowerRate& rate, double settle_seconds) {
    const double mean = rate.dps();
    out << fmt::format("rotation at {} %: {:.3f} deg/s, the mean of left {:+.3f} and right {:+.3f} deg/s (they "
                       "differ by {:.3f} deg/s, {:.1f} %)\n",
                       rate.power, mean, rate.left.dps, rate.right.dps, std::abs(rate.difference()),
                       100.0 * std::abs(rate.difference()) / mean)
        << fmt::format("  fit: left {} bearings over {:.1f} s, residual {:.2f} deg; right {} bearings over {:.1f} s, "
                       "residual {:.2f} deg (after {:g} s of settling each, by the measurements' utime)\n",
                       rate.left.bearings, rate.left.seconds, rate.left.residual_deg, rate.right.bearings,
                       rate.right.seconds, rate.right.residual_deg, settle_seconds);
    if (std::abs(rate.difference()) > kUnevenShare * mean) {
        out << fmt::format("warning: at {} % the two directions differ by {:.0f} %: uneven motors or floor; the "
                           "estimator gets the mean\n",
                           rate.power, 100.0 * std::abs(rate.difference()) / mean);
    }
    if (std::max(rate.left.residual_deg, rate.right.residual_deg) > kWanderingDeg) {
        out << fmt::format("warning: at {} % the bearings wander up to {:.1f} deg about a steady turn: an uncalibrated "
                           "magnetometer bends them (`diddy-ctl calibrate magnetometer` first), or steel, cables or "
                           "magnets near the robot\n",
                           rate.power, std::max(rate.left.residual_deg, rate.right.residual_deg));
    }
}

nlohmann::json rate_json(const PowerRate& rate) {
    auto turn = [](const RotationFit& fit) {
        return nlohmann::json{{"dps", fit.dps},
                              {"residual_deg", fit.residual_deg},
                              {"bearings", fit.bearings},
                              {"seconds", fit.seconds},
                              {"turned_deg", fit.turned_deg}};
    };
    return {{"power_percent", rate.power},
            {"dps", rate.dps()},
            {"difference_dps", rate.difference()},
            {"left", turn(rate.left)},
            {"right", turn(rate.right)}};
}

toml::table rate_fit(const PowerRate& rate, const std::string& magnetometer, const RotationRequest& request) {
    return toml::table{{"made", utc_now()},
                       {"by", request.command_line},
                       {"magnetometer", magnetometer},
                       {"left_dps", rounded(rate.left.dps, 0.001)},
                       {"right_dps", rounded(rate.right.dps, 0.001)},
                       {"difference_dps", rounded(rate.difference(), 0.001)},
                       {"left_residual_deg", rounded(rate.left.residual_deg, 0.01)},
                       {"right_residual_deg", rounded(rate.right.residual_deg, 0.01)},
                       {"bearings", static_cast<int64_t>(rate.left.bearings + rate.right.bearings)},
                       {"seconds_each", rounded(std::min(rate.left.seconds, rate.right.seconds), 0.01)},
                       {"settle_s", request.settle_seconds}};
}

}  // namespace

int run_calibrate_rotation(runtime::Bus& bus, host_client::HostClient& client, const RotationRequest& request) {
    std::ostream& out = request.json ? std::cerr : std::cout;  // --json: stdout has only the JSON
    MeasurementRecorder measurements(bus);
    int exit_code = 0;
    const auto directory = discover_hosts(client, bus, request.host, request.timeout, exit_code);
    if (!directory) return exit_code;
    const auto targets = find_motion_targets(*directory, request.robot, request.pathfinder);
    if (!targets) return kRefused;
    std::optional<FoundInstance> magnetometer;
    if (!find_at_most_one(*directory, "magnetometer.so", request.magnetometer, "--magnetometer", "one measures the turn",
                          magnetometer)) {
        return kRefused;
    }
    if (!magnetometer) {
        std::cerr << program_name() << ": "
                  << (request.magnetometer.empty() ? "no magnetometer component (magnetometer.so) runs on any host"
                                                   : "no component named '" + request.magnetometer + "' on any host")
                  << " (hosts: " << host_list(*directory)
                  << "); calibrate rotation measures the turn from its bearings: load magnetometer.so, or name the "
                     "instance with --magnetometer NAME (`diddy-ctl list` shows what runs where)\n";
        return kRefused;
    }
    const std::string& magnetometer_name = magnetometer->status.name;
    if (magnetometer->status.problem.find("uncalibrated") != std::string::npos) {
        out << "warning: " << magnetometer_name << " says: " << magnetometer->status.problem
            << "\nwarning: the rotation rate comes from its bearings, which an uncalibrated compass bends: run "
               "`diddy-ctl calibrate magnetometer` first\n";
    }
    const auto file = open_motion_file(request.file, targets->table, request.dry_run);
    if (!file) return kRefused;

    std::map<std::string, uint64_t> heard;
    const auto sensor = measurements.choose_sensor(load::bearing, magnetometer_name, request.timeout, heard);
    if (!sensor) {
        std::string listed;
        for (const auto& [name, count] : heard) listed += fmt::format("{}{} ({})", listed.empty() ? "" : ", ", name, count);
        if (heard.empty()) {
            std::cerr << program_name() << ": no bearings from " << magnetometer_name << " on " << channel::measurement
                      << " within " << seconds_text(request.timeout) << " (it is "
                      << component_state_name(magnetometer->status.state)
                      << "): does its sensor publish (the simulator, or the XLoBorg driver: `diddy-ctl list`)? "
                         "--timeout waits longer\n";
            return kNoAnswer;
        }
        std::cerr << program_name() << ": several sensors publish bearings on " << channel::measurement << " (" << listed
                  << "), none named " << magnetometer_name << ": say which magnetometer with --magnetometer NAME\n";
        return kRefused;
    }
    std::vector<int> powers = request.powers;
    std::sort(powers.begin(), powers.end());
    powers.erase(std::unique(powers.begin(), powers.end()), powers.end());
    out << "calibrating the rotation of " << targets->table << " (table [" << targets->table << ".rotation] of "
        << file->path.string() << ") from the bearings of " << magnetometer_name << "\n";

    const UtimeSource stamp = [&measurements] { return measurements.newest_utime(); };
    std::vector<Turn> turns;
    DriveResult ended;
    bool restarted = true;
    {
        RobotPause paused(client, targets->robot, request.timeout);
        if (!paused.stop(out)) return kRefused;
        for (int power : powers) {
            for (bool left : {true, false}) {
                Turn turn{power, left, {}, std::nullopt, 0};
                measurements.record(*sensor, load::bearing);
                DriveSettings settings;
                settings.left_percent = left ? -power : power;
                settings.right_percent = left ? power : -power;
                settings.duration = std::chrono::milliseconds(static_cast<int64_t>(request.seconds_per_power * 1000));
                settings.signals = request.signals;
                settings.stamp = stamp;
                settings.silent = [&measurements] {
                    return std::chrono::steady_clock::now() - measurements.last_arrival() > kSilentAfter;
                };
                settings.each_second = [&](int) {
                    out << fmt::format(" {:.0f}", std::abs(turned_so_far(measurements.values()))) << std::flush;
                };
                out << fmt::format("turning {} at {} % ({}) for {:g} s, deg so far:", direction(left), power,
                                   powers_text(power, left), request.seconds_per_power)
                    << std::flush;
                ended = drive(bus, settings);
                turn.bearings = bearings_of(measurements.values());
                measurements.stop();  // what comes while it brakes is no part of the turn
                brake(bus, stamp, kPowerPeriod, kBetweenTurns);
                out << fmt::format(", {:.1f} s\n", ended.seconds);
                turns.push_back(std::move(turn));
                if (ended.outcome != DriveResult::Outcome::done) break;
            }
            if (ended.outcome != DriveResult::Outcome::done) break;
        }
        brake(bus, stamp, kPowerPeriod, kBrakeFor);
        restarted = paused.resume(out, "stopped turning");
    }
    const int restart_failed = restarted ? 0 : kRefused;

    switch (ended.outcome) {
        case DriveResult::Outcome::done: break;
        case DriveResult::Outcome::interrupted:
            say_interrupted(ended.signal, "stopped turning", !restart_failed);
            return kRefused;
        case DriveResult::Outcome::sensor_silent:
            std::cerr << program_name() << ": " << magnetometer_name << " published no bearing for " << seconds_text(kSilentAfter)
                      << " during the turn: is it and its sensor still running (`diddy-ctl list`)? nothing written\n";
            return kNoAnswer;
    }

    std::vector<PowerRate> rates;
    for (auto& turn : turns) {
        const auto kept = settled(turn.bearings, request.settle_seconds);
        turn.fitted = kept.size();
        turn.fit = calibration::fit_rotation_rate(kept);
        if (const std::string problem = turn_problem(turn, request); !problem.empty()) {
            std::cerr << program_name() << ": " << problem << "; nothing written\n";
            return std::max(kRefused, restart_failed);
        }
        if (turn.left) {
            rates.push_back({turn.power, *turn.fit, {}});
        } else {
            rates.back().right = *turn.fit;
        }
    }
    nlohmann::json json = {{"table", targets->table}, {"file", file->path.string()}, {"magnetometer", magnetometer_name},
                           {"sensor", *sensor},       {"powers", nlohmann::json::array()}, {"written", false}};
    for (const auto& rate : rates) {
        print_rate(out, rate, request.settle_seconds);
        json["powers"].push_back(rate_json(rate));
    }
    auto finish = [&](int code) {
        if (request.json) std::cout << json_text(json) << "\n";
        return std::max(code, restart_failed);
    };
    std::vector<MotionPoint> points;
    for (const auto& rate : rates) points.push_back({static_cast<double>(rate.power), rate.dps(), rate_fit(rate, magnetometer_name, request)});
    return finish(update_pathfinder(client, request, *targets, *file, kRotationPart, points, out, json));
}

}  // namespace diddy::ctl
