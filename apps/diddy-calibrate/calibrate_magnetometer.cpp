#include "calibrate_magnetometer.hpp"

#include "bearing_check.hpp"
#include "calibration_report.hpp"
#include "calibration_setup.hpp"
#include "channel_recorders.hpp"
#include "drive_control.hpp"
#include "exit_codes.hpp"
#include "instance_lookup.hpp"
#include "magnetometer_reload.hpp"
#include "output.hpp"
#include "program_name.hpp"
#include "turn_in_place.hpp"

#include "calibration_file.hpp"
#include "fit_verdict.hpp"
#include "magnetometer_calibration.hpp"
#include "magnetometer_fit.hpp"

#include <diddy/channels.hpp>

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <optional>

namespace diddy::ctl {

namespace fs = std::filesystem;

namespace {

// What the command acts on: the robot instance it stops, the magnetometer instance it reloads
// (none running: the file is written, nothing reloaded), and the table it writes.
struct Targets {
    FoundInstance robot;
    std::optional<FoundInstance> magnetometer;
    std::string table;
};

std::optional<Targets> find_targets(host_client::HostClient& client, runtime::Bus& bus, const CalibrateRequest& request,
                                    int& exit_code) {
    const auto directory = discover_hosts(client, bus, request.host, request.timeout, exit_code);
    if (!directory) return std::nullopt;
    exit_code = kRefused;
    const auto robot = find_robot(*directory, request.robot);
    if (!robot) return std::nullopt;
    const auto magnetometer =
        find_calibrated(*directory, "magnetometer.so", request.magnetometer, "--magnetometer", "one to calibrate");
    if (!magnetometer) return std::nullopt;
    return Targets{*robot, magnetometer->instance, magnetometer->table};
}

// The sensor to calibrate: --sensor, or the only one heard on DIDDY_RAW_MAG.
std::optional<std::string> choose_sensor(FieldRecorder& recorder, const CalibrateRequest& request, int& exit_code) {
    const auto heard = recorder.wait_for_sensor(FieldRecorder::kFieldLoad, request.sensor, request.timeout);
    std::string listed;
    for (const auto& [name, count] : heard) listed += fmt::format("{}{} ({} samples)", listed.empty() ? "" : ", ", name, count);
    if (heard.empty()) {
        std::cerr << program_name() << ": no samples on " << channel::raw_magnetometer << " within "
                  << seconds_text(request.timeout)
                  << ": is the simulator or the XLoBorg driver running (`diddy-ctl list`)? --timeout waits longer\n";
        exit_code = kNoAnswer;
        return std::nullopt;
    }
    exit_code = kRefused;
    if (!request.sensor.empty()) {
        if (heard.count(request.sensor) > 0) return request.sensor;
        std::cerr << program_name() << ": no samples from sensor '" << request.sensor << "' on " << channel::raw_magnetometer
                  << " within " << seconds_text(request.timeout) << "; heard: " << listed
                  << "; give --sensor one of them\n";
        return std::nullopt;
    }
    if (heard.size() == 1) return heard.begin()->first;
    std::cerr << program_name() << ": several sensors publish on " << channel::raw_magnetometer << ": " << listed
              << "; say which to calibrate with --sensor NAME\n";
    return std::nullopt;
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
        say_unreadable(error);
        return kRefused;
    }
    if (!request.dry_run && !writable_or_say(path)) return kRefused;
    out << "calibrating " << targets->table << " (table [" << targets->table << "] of " << path.string()
        << ") from sensor " << *sensor << "\n";

    TurnSettings turn;
    turn.power_percent = request.power_percent;
    turn.within = std::chrono::milliseconds(static_cast<int64_t>(request.seconds * 1000));
    turn.signals = request.signals;
    turn.progress = &out;
    std::vector<TurnDirection> directions{TurnDirection::counter_clockwise};
    if (!request.one_way) directions.push_back(TurnDirection::clockwise);
    std::vector<TurnResult> turns;         // as far as they went: the last one may have failed
    std::vector<FieldSample> turn_samples;  // every sample while turning and braking, for the bearing check
    {
        RobotPause paused(client, targets->robot, request.timeout);
        if (!paused.stop(out)) return kRefused;
        bearings.clear();
        for (const TurnDirection direction : directions) {
            if (!turns.empty()) {
                // A signal during the brake before it: no turn starts.
                if (const int signal = wait_for_signal(request.signals, std::chrono::milliseconds(0))) {
                    TurnResult interrupted;
                    interrupted.outcome = TurnResult::Outcome::interrupted;
                    interrupted.signal = signal;
                    turns.push_back(interrupted);
                    break;
                }
            }
            recorder.record(*sensor, FieldRecorder::kFieldLoad);  // the running fit follows this turn's samples only
            turn.direction = direction;
            out << "turning in place " << direction_name(direction) << " (left "
                << fmt::format("{:+d}", left_percent(direction, request.power_percent)) << " %, right "
                << fmt::format("{:+d}", right_percent(direction, request.power_percent)) << " %):" << std::flush;
            turns.push_back(turn_in_place(bus, recorder, turn));
            brake(bus, recorder, turn, kBrakeFor);
            const auto samples = recorder.values();
            turn_samples.insert(turn_samples.end(), samples.begin(), samples.end());
            out << fmt::format(", {:.1f} s\n", turns.back().seconds);
            if (turns.back().outcome != TurnResult::Outcome::full_turn) break;
        }
        if (!paused.resume(out, "stopped turning")) restart_failed = kRefused;
    }

    const TurnResult& last = turns.back();
    const char* last_direction = direction_name(directions[turns.size() - 1]);
    switch (last.outcome) {
        case TurnResult::Outcome::full_turn: break;
        case TurnResult::Outcome::interrupted:
            say_interrupted(last.signal, "stopped turning", !restart_failed);
            return kRefused;
        case TurnResult::Outcome::sensor_silent:
            std::cerr << program_name() << ": sensor " << *sensor << " went silent for " << seconds_text(turn.silent_after)
                      << " during the " << last_direction << " turn (" << last.points.size()
                      << " samples); is its driver still running (`diddy-ctl list`)? nothing written\n";
            return kNoAnswer;
        case TurnResult::Outcome::timed_out:
            std::cerr << fmt::format("{}: no full {} turn within {:g} s: the samples swept {:.0f} deg around "
                                     "the field's centre ({} samples, scattering {:.0f} % of the radius about it). If "
                                     "the robot turned slowly or not at all, raise --power (now {} %); if it was "
                                     "turning, raise --seconds (the limit of each turn); a scatter above 10 % is too "
                                     "noisy to follow: turn away from steel, cables and magnets; nothing written\n",
                                     program_name(), last_direction, request.seconds, last.coverage.swept_deg, last.points.size(),
                                     last.scatter_percent, request.power_percent);
            return kNoAnswer;
    }

    // --one-way: one turn's fit as it always was; else both turns' together (each turn's first
    // full revolution, as many samples of each), where their motors' fields cancel.
    std::vector<std::vector<calibration::PlanePoint>> points;
    std::size_t sample_count = 0;
    for (const auto& turned : turns) {
        points.push_back(turned.points);
        sample_count += turned.points.size();
    }
    const auto fit = turns.size() == 1 ? calibration::fit_magnetometer(points.front(), !request.hard_iron_only)
                                       : calibration::fit_magnetometer_turns(points, !request.hard_iron_only);
    if (!fit) {
        std::cerr << program_name() << ": no circle fits the " << sample_count
                  << " samples (all in one place, or on a line): did the robot turn? nothing written\n";
        return kRefused;
    }
    FitReport report;
    report.sensor = *sensor;
    report.fit = *fit;
    report.verdict = calibration::judge_fit(*fit);
    report.result = before;
    report.soft_iron_asked = !request.hard_iron_only;
    report.power_percent = request.power_percent;
    bool each_fitted = true;  // every turn's own fit: else no motors' field
    for (std::size_t i = 0; i < turns.size(); ++i) {
        TurnFit own{direction_name(directions[i]), left_percent(directions[i], request.power_percent),
                    right_percent(directions[i], request.power_percent), turns[i].points.size(), turns[i].seconds};
        // Each turn's own centre, with the same model as the fit of both.
        const auto alone =
            turns.size() == 1 ? fit : calibration::fit_magnetometer(turns[i].points, !request.hard_iron_only);
        if (alone) {
            own.swept_deg = alone->coverage.swept_deg;
            own.offset_x = alone->offset_x;
            own.offset_y = alone->offset_y;
            own.rms_ut = alone->rms;
        } else {
            own.offset_x = own.offset_y = own.rms_ut = std::nan("");  // null in the JSON
            each_fitted = false;
        }
        report.turns.push_back(own);
    }
    if (each_fitted) add_motor_field(report);
    if (report.turns_rms_ut) {
        // The scatter judged is the turns' own: the motors' field's is measured, and not in the offset.
        calibration::MagnetometerFit judged = *fit;
        judged.rms = *report.turns_rms_ut;
        report.verdict = calibration::judge_fit(judged);
    }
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
        std::cerr << program_name() << ": a poor fit: not written (the file keeps what it had); fix what the verdict says and "
                     "calibrate again, or write it anyway with --force\n";
        return finish(kRefused);
    }
    if (const auto stopped = stop_before_writing(request.dry_run, request.signals, out)) return finish(*stopped);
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
        std::cerr << program_name() << ": cannot write the calibration to " << path.string() << ": " << error.what()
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
