#pragma once
// What calibrate rotation and speed share around the pathfinder's motion tables
// (motion_calibration.hpp): the robot and pathfinder instances they act on, the calibration
// file read before the drive, and the write of the new points merged with those already there
// (the other part and every other table kept). What ends both, the write and the reload, is
// in pathfinder_update.hpp.

#include "host_client.hpp"
#include "instance_lookup.hpp"

#include "motion_calibration.hpp"

#include <toml++/toml.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace diddy::ctl {

// What both commands are asked (their own options are in calibrate_rotation.hpp and
// calibrate_speed.hpp).
struct MotionRequest {
    std::string robot;                   // --robot: the instance to stop ("" = the one from robot.so)
    std::string pathfinder;              // --pathfinder: the instance, and its table ("" = the one from pathfinder.so)
    std::string host;                    // --host: look only there
    std::string file = "calibration.toml";
    bool dry_run = false;                // measure and show, write nothing, reload nothing
    bool json = false;
    std::chrono::milliseconds timeout{3000};  // --timeout: for hosts' answers and the first measurements
    sigset_t signals{};                  // blocked before the bus started; end the drive
    std::string command_line;            // for the file: how it was made
};

struct MotionTargets {
    FoundInstance robot;                     // stopped while diddy-ctl drives
    std::optional<FoundInstance> pathfinder; // reloaded after the write; none running: nothing reloaded
    std::string table;                       // the pathfinder's table in the file: its instance name
};

// The robot (--robot, else robot.so's) and the pathfinder (--pathfinder, else pathfinder.so's;
// none running: the table is `pathfinder`, or the name given). nullopt after saying why not.
std::optional<MotionTargets> find_motion_targets(const host_client::BusDirectory& directory, const std::string& robot,
                                                 const std::string& pathfinder);

struct MotionFile {
    std::filesystem::path path;              // absolute
    std::string table;
    calibration::MotionCalibration held;     // what the file holds for the table now
};

// Reads `file` for `table` before the robot moves; nullopt after saying that it cannot be read
// (it is kept: it may hold other calibrations), or (unless `dry_run`) written.
std::optional<MotionFile> open_motion_file(const std::string& file, const std::string& table, bool dry_run);

// One part of the pathfinder's table: calibrate rotation writes the one, calibrate speed the other.
struct MotionPart {
    const char* name;          // "rotation": [<table>.rotation]
    const char* value_key;     // "dps": the key of its values in the file and in the JSON
    const char* value_format;  // "{:.3f} deg/s": how diddy-ctl shows one value
    std::optional<calibration::PowerCurve> calibration::MotionCalibration::*held;  // where it is read into
};
inline constexpr MotionPart kRotationPart{"rotation", "dps", "{:.3f} deg/s",
                                          &calibration::MotionCalibration::rotation_dps};
inline constexpr MotionPart kSpeedPart{"speed", "mps", "{:.4f} m/s", &calibration::MotionCalibration::speed_mps};

struct MotionPoint {
    double power_percent = 0.0;
    double value = 0.0;
    toml::table fit;  // how it was found: [<table>.<part>.fit.power_<P>]
};

// Writes the part of the table with `points` merged into the points the file holds now (read
// again: with_point), keeping the other part, the fit tables of the other powers, and every
// other table; the fit's `made` and `by` say the last write. Returns the curve as read back, or
// nullopt after saying why it could not be written.
std::optional<calibration::PowerCurve> write_motion_points(const MotionFile& file, const MotionPart& part,
                                                           const std::vector<MotionPoint>& points,
                                                           const std::string& command_line);

}  // namespace diddy::ctl
