#include "calibrate_command.hpp"

#include "bearing_check.hpp"
#include "calibration_report.hpp"
#include "exit_codes.hpp"
#include "field_recorder.hpp"
#include "instance_lookup.hpp"
#include "magnetometer_reload.hpp"
#include "output.hpp"
#include "paused_component.hpp"
#include "turn_in_place.hpp"

#include "calibration_file.hpp"
#include "fit_verdict.hpp"
#include "magnetometer_calibration.hpp"
#include "magnetometer_fit.hpp"

#include <diddy/channels.hpp>
#include <diddy/component_states.hpp>

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

namespace diddy::ctl {

namespace fs = std::filesystem;

namespace {

// After the turn: power 0 for this long before the robot component takes over again.
constexpr auto kBrakeFor = std::chrono::milliseconds(500);


// What the command acts on: the robot instance it stops, the magnetometer instance it reloads
// (none running: the file is written, nothing reloaded), and the table it writes.
struct Targets {
    FoundInstance robot;
    std::optional<FoundInstance> magnetometer;
    std::string table;
};

std::optional<Targets> find_targets(host_client::HostClient& client, runtime::Bus& bus, const CalibrateRequest& request,
                                    int& exit_code) {
    const auto directory = client.discover(request.host, request.timeout, std::chrono::milliseconds(300));
    exit_code = kRefused;
    if (directory.hosts.empty()) {
        say_no_host(std::cerr, request.host, bus.url(), request.timeout);
        exit_code = kNoAnswer;
        return std::nullopt;
    }
    const auto robots = find_instances(directory, "robot.so", request.robot);
    if (robots.empty()) {
        std::cerr << "diddy-ctl: "
                  << (request.robot.empty() ? "no robot component (robot.so) runs on any host"
                                            : "no component named '" + request.robot + "' on any host")
                  << " (hosts: " << host_list(directory)
                  << "); calibrate stops the robot component while it drives the motors itself, so that the two do "
                     "not fight over DIDDY_ENGINE_POWER: load robot.so, or name the instance that drives them with "
                     "--robot NAME (`diddy-ctl list` shows what runs where)\n";
        return std::nullopt;
    }
    if (robots.size() > 1) {
        std::cerr << "diddy-ctl: several robot components run (" << instance_list(robots)
                  << "); say which drives the motors with --robot NAME\n";
        return std::nullopt;
    }
    Targets targets{robots.front(), std::nullopt, request.magnetometer};
    const auto magnetometers = find_instances(directory, "magnetometer.so", request.magnetometer);
    if (magnetometers.size() > 1) {
        std::cerr << "diddy-ctl: several magnetometer components run (" << instance_list(magnetometers)
                  << "); say which one to calibrate with --magnetometer NAME\n";
        return std::nullopt;
    }
    if (!magnetometers.empty()) {
        targets.magnetometer = magnetometers.front();
        targets.table = magnetometers.front().status.name;
    } else if (targets.table.empty()) {
        targets.table = "magnetometer";
    }
    return targets;
}

// The sensor to calibrate: --sensor, or the only one heard on DIDDY_RAW_MAG.
std::optional<std::string> choose_sensor(FieldRecorder& recorder, const CalibrateRequest& request, int& exit_code) {
    const auto heard = recorder.wait_for_sensor(request.sensor, request.timeout);
    std::string listed;
    for (const auto& [name, count] : heard) listed += fmt::format("{}{} ({} samples)", listed.empty() ? "" : ", ", name, count);
    if (heard.empty()) {
        std::cerr << "diddy-ctl: no samples on " << channel::raw_magnetometer << " within "
                  << seconds_text(request.timeout)
                  << ": is the simulator or the XLoBorg driver running (`diddy-ctl list`)? --timeout waits longer\n";
        exit_code = kNoAnswer;
        return std::nullopt;
    }
    exit_code = kRefused;
    if (!request.sensor.empty()) {
        if (heard.count(request.sensor) > 0) return request.sensor;
        std::cerr << "diddy-ctl: no samples from sensor '" << request.sensor << "' on " << channel::raw_magnetometer
                  << " within " << seconds_text(request.timeout) << "; heard: " << listed
                  << "; give --sensor one of them\n";
        return std::nullopt;
    }
    if (heard.size() == 1) return heard.begin()->first;
    std::cerr << "diddy-ctl: several sensors publish on " << channel::raw_magnetometer << ": " << listed
              << "; say which to calibrate with --sensor NAME\n";
    return std::nullopt;
}

// Why `path` cannot take the calibration ("" when it can): checked before the robot moves.
std::string unwritable(const fs::path& path) {
    std::error_code error;
    if (fs::is_directory(path, error)) return path.string() + " is a directory";
    const fs::path directory = path.parent_path();
    if (!fs::is_directory(directory, error)) return "its directory " + directory.string() + " does not exist";
    if (::access(directory.c_str(), W_OK) != 0) {
        return "its directory " + directory.string() + " is not writable (" + std::strerror(errno) + ")";
    }
    if (fs::exists(path, error) && ::access(path.c_str(), W_OK) != 0) {
        return path.string() + " is not writable (" + std::strerror(errno) + ")";
    }
    return "";
}

std::string signal_name(int signal) {
    switch (signal) {
        case SIGINT: return "SIGINT";
        case SIGTERM: return "SIGTERM";
        case SIGHUP: return "SIGHUP";
    }
    return "signal " + std::to_string(signal);
}

bool signal_pending(const sigset_t& signals) {
    sigset_t pending;
    sigpending(&pending);
    for (int signal : {SIGINT, SIGTERM, SIGHUP}) {
        if (sigismember(&signals, signal) && sigismember(&pending, signal)) return true;
    }
    return false;
}

}  // namespace

int run_calibrate_magnetometer(runtime::Bus& bus, host_client::HostClient& client, const CalibrateRequest& request) {
    std::ostream& out = request.json ? std::cerr : std::cout;  // --json: stdout has only the JSON
    FieldRecorder recorder(bus);
    BearingCheck bearings(bus);
    int exit_code = 0;
    const auto targets = find_targets(client, bus, request, exit_code);
    if (!targets) return exit_code;
    const auto sensor = choose_sensor(recorder, request, exit_code);
    if (!sensor) return exit_code;
    int restart_failed = 0;  // kRefused when the robot could not be started again: the final code

    const fs::path path = fs::absolute(request.file).lexically_normal();
    calibration::MagnetometerCalibration before;  // what the file holds now (z is kept)
    try {
        if (const auto root = calibration::read_calibration_file(path)) {
            before = calibration::magnetometer_calibration(*root, targets->table, path).value_or(before);
        }
    } catch (const calibration::CalibrationFileError& error) {
        std::cerr << "diddy-ctl: " << error.what() << " (calibrate keeps the file's other tables, so it must be able to "
                  << "read it; or give --file another path)\n";
        return kRefused;
    }
    if (!request.dry_run) {
        if (const std::string why = unwritable(path); !why.empty()) {
            std::cerr << "diddy-ctl: cannot write the calibration to " << path.string() << ": " << why
                      << "; give --file a path in a writable directory (nothing was moved)\n";
            return kRefused;
        }
    }
    out << "calibrating " << targets->table << " (table [" << targets->table << "] of " << path.string()
        << ") from sensor " << *sensor << "\n";

    TurnSettings turn;
    turn.power_percent = request.power_percent;
    turn.within = std::chrono::milliseconds(static_cast<int64_t>(request.seconds * 1000));
    turn.signals = request.signals;
    turn.progress = &out;
    TurnResult turned;
    std::vector<FieldSample> turn_samples;
    {
        const auto& robot = targets->robot;
        PausedComponent paused(client, robot.host, robot.status.name, request.timeout);
        if (robot.status.state == component_status_t::ACTIVE) {
            if (const std::string failed = paused.stop(); !failed.empty()) {
                std::cerr << "diddy-ctl: " << failed << " (nothing was moved)\n";
                return kRefused;
            }
            out << "stopped " << robot.status.name << " on host " << robot.host
                << ": diddy-ctl drives the motors until it starts it again\n";
        } else {
            out << robot.status.name << " on host " << robot.host << " is "
                << component_state_name(robot.status.state) << ": nothing to stop, and it stays so\n";
        }
        recorder.record(*sensor);
        bearings.clear();
        out << "turning in place (left " << -request.power_percent << " %, right +" << request.power_percent
            << " %):" << std::flush;
        turned = turn_in_place(bus, recorder, turn);
        brake(bus, recorder, turn, kBrakeFor);
        turn_samples = recorder.samples();
        out << fmt::format(", {:.1f} s\n", turned.seconds);
        if (robot.status.state == component_status_t::ACTIVE) {
            if (const std::string failed = paused.resume(); !failed.empty()) {
                std::cerr << "diddy-ctl: " << failed << "\n";
                restart_failed = kRefused;
            } else {
                out << "stopped turning; started " << robot.status.name << " on host " << robot.host << " again\n";
            }
        }
    }

    switch (turned.outcome) {
        case TurnResult::Outcome::full_turn: break;
        case TurnResult::Outcome::interrupted:
            std::cerr << "diddy-ctl: interrupted by " << signal_name(turned.signal) << ": stopped turning"
                      << (restart_failed ? "" : ", the robot component runs again") << "; nothing written\n";
            return kRefused;
        case TurnResult::Outcome::sensor_silent:
            std::cerr << "diddy-ctl: sensor " << *sensor << " went silent for " << seconds_text(turn.silent_after)
                      << " during the turn (" << turned.points.size()
                      << " samples); is its driver still running (`diddy-ctl list`)? nothing written\n";
            return kNoAnswer;
        case TurnResult::Outcome::timed_out:
            std::cerr << fmt::format("diddy-ctl: no full turn within {:g} s: the samples swept {:.0f} deg around the "
                                     "field's centre ({} samples, scattering {:.0f} % of the radius about it). If the "
                                     "robot turned slowly or not at all, raise --power (now {} %); if it was turning, "
                                     "raise --seconds; a scatter above 10 % is too noisy to follow: turn away from "
                                     "steel, cables and magnets; nothing written\n",
                                     request.seconds, turned.coverage.swept_deg, turned.points.size(),
                                     turned.scatter_percent, request.power_percent);
            return kNoAnswer;
    }

    const auto fit = calibration::fit_magnetometer(turned.points, !request.hard_iron_only);
    if (!fit) {
        std::cerr << "diddy-ctl: no circle fits the " << turned.points.size()
                  << " samples (all in one place, or on a line): did the robot turn? nothing written\n";
        return kRefused;
    }
    FitReport report{*sensor, *fit, calibration::judge_fit(*fit), before, !request.hard_iron_only};
    report.result.offset_ut = {fit->offset_x, fit->offset_y, before.offset_ut[2]};
    report.result.scale = {fit->scale_x, fit->scale_y, before.scale[2]};
    report.result.sensor = *sensor;
    print_fit(out, report);
    nlohmann::json json = fit_json(report);
    json["file"] = path.string();
    json["table"] = targets->table;
    json["written"] = false;
    auto finish = [&](int code) {
        if (request.json) std::cout << json_text(json) << "\n";
        return std::max(code, restart_failed);
    };

    if (!report.verdict.good && !request.force) {
        std::cerr << "diddy-ctl: a poor fit: not written (the file keeps what it had); fix what the verdict says and "
                     "calibrate again, or write it anyway with --force\n";
        return finish(kRefused);
    }
    if (request.dry_run) {
        out << "dry run: nothing written, nothing reloaded\n";
        return finish(0);
    }
    if (signal_pending(request.signals)) {
        std::cerr << "diddy-ctl: interrupted: nothing written\n";
        return finish(kRefused);
    }
    calibration::MagnetometerCalibration written;
    try {
        calibration::write_calibration_table(
            path, targets->table,
            calibration::magnetometer_table(report.result,
                                            fit_provenance(report, request.command_line, !report.verdict.good)));
        // Read back: the values as the magnetometer will read them (rounded), and proof they are there.
        written = calibration::magnetometer_calibration(*calibration::read_calibration_file(path), targets->table, path)
                      .value();
    } catch (const std::exception& error) {
        std::cerr << "diddy-ctl: cannot write the calibration to " << path.string() << ": " << error.what()
                  << "; give --file a path in a writable directory\n";
        return finish(kRefused);
    }
    json["written"] = true;
    out << "wrote [" << targets->table << "] to " << path.string() << "\n";

    if (!targets->magnetometer) {
        out << "no magnetometer component runs: nothing to reload; one with calibration_file = \"" << path.string()
            << "\" reads it when it starts\n";
        return finish(0);
    }
    const auto before_agreement = bearings.compare(turn_samples, before, targets->magnetometer->status.name);
    const MagnetometerReload reload{client, recorder, bearings, request.timeout};
    return finish(reload.reload_and_check(*targets->magnetometer, *sensor, path, before_agreement, written, out, json));
}

}  // namespace diddy::ctl
