#pragma once
// What the calibrations check before anything moves, and what each says the same way
// (calibrate magnetometer, rotation and speed): the hosts, the robot component that
// diddy-ctl stops while it drives, the component instances it reads or reloads, the
// calibration file (readable, so that its other tables are kept; writable); whether it may
// write once it has measured; and when a calibration was made, for its `fit` table.

#include "host_client.hpp"
#include "instance_lookup.hpp"

#include "bus.hpp"
#include "calibration_file.hpp"

#include <toml++/toml.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace diddy::ctl {

// Every host (or the one named `host`); nullopt after saying that none answered (exit_code 3).
std::optional<host_client::BusDirectory> discover_hosts(host_client::HostClient& client, const runtime::Bus& bus,
                                                        const std::string& host, std::chrono::milliseconds timeout,
                                                        int& exit_code);

// The robot component that drives the motors: the one named `name`, else the one loaded from
// robot.so. nullopt after saying why not (none, or several: exit code 1).
std::optional<FoundInstance> find_robot(const host_client::BusDirectory& directory, const std::string& name);

// At most one instance of `library` ("magnetometer.so"), or the one named `name`: `found` is
// set when there is one. False after saying so when there are several ("say which <purpose>
// with <option> NAME").
bool find_at_most_one(const host_client::BusDirectory& directory, const std::string& library, const std::string& name,
                      const std::string& option, const std::string& purpose, std::optional<FoundInstance>& found);

// The instance a calibration is for: it writes its table and reloads it.
struct CalibratedInstance {
    std::optional<FoundInstance> instance;  // none running: the file is written, nothing reloaded
    std::string table;  // its instance name; none running: `name`, else the library's stem ("pathfinder")
};
// At most one instance of `library`, or the one named `name` (as find_at_most_one), with its
// table. nullopt after saying that there are several.
std::optional<CalibratedInstance> find_calibrated(const host_client::BusDirectory& directory,
                                                  const std::string& library, const std::string& name,
                                                  const std::string& option, const std::string& purpose);

// Says that the calibration file cannot be read (it is kept: it may hold other calibrations).
void say_unreadable(const calibration::CalibrationFileError& error);

// Why `path` cannot take the calibration ("" when it can): checked before the robot moves.
std::string unwritable(const std::filesystem::path& path);
// Says so when `path` cannot take the calibration ("... give --file a path in a writable
// directory (nothing was moved)"); true when it can.
bool writable_or_say(const std::filesystem::path& path);

// Whether a calibration that has measured ends before it writes: with `dry_run` (exit code 0,
// "dry run: nothing written, nothing reloaded" on `out`), or with one of `signals` pending
// (exit code 1, said on stderr). nullopt: it writes.
std::optional<int> stop_before_writing(bool dry_run, const sigset_t& signals, std::ostream& out);

// Now, in UTC to the second: a fit's `made`.
toml::date_time utc_now();

// A number for a fit table, rounded to `step` (0.001: 1.234), never "-0.0".
double rounded(double value, double step);

}  // namespace diddy::ctl
