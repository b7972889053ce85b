#include "motion_file.hpp"

#include "calibration_setup.hpp"
#include "program_name.hpp"

#include "calibration_file.hpp"

#include <fmt/format.h>

#include <iostream>

namespace diddy::ctl {

namespace fs = std::filesystem;

std::optional<MotionTargets> find_motion_targets(const host_client::BusDirectory& directory, const std::string& robot,
                                                 const std::string& pathfinder) {
    const auto found_robot = find_robot(directory, robot);
    if (!found_robot) return std::nullopt;
    const auto found_pathfinder =
        find_calibrated(directory, "pathfinder.so", pathfinder, "--pathfinder", "one is calibrated");
    if (!found_pathfinder) return std::nullopt;
    return MotionTargets{*found_robot, found_pathfinder->instance, found_pathfinder->table};
}

namespace {

// The table's motion calibration in the file now (none: empty parts). Throws CalibrationFileError.
calibration::MotionCalibration held_in(const fs::path& path, const std::string& table) {
    const auto root = calibration::read_calibration_file(path);
    if (!root) return {};
    return calibration::motion_calibration(*root, table, path).value_or(calibration::MotionCalibration{});
}

// The fit table the file has for the part now, to keep its other powers' tables.
toml::table fit_held(const fs::path& path, const std::string& table, const std::string& part) {
    const auto root = calibration::read_calibration_file(path);
    if (!root) return {};
    const toml::table* fit = root->at_path(table + "." + part + ".fit").as_table();
    return fit != nullptr ? *fit : toml::table{};
}

}  // namespace

std::optional<MotionFile> open_motion_file(const std::string& file, const std::string& table, bool dry_run) {
    MotionFile opened{fs::absolute(file).lexically_normal(), table, {}};
    try {
        opened.held = held_in(opened.path, table);
    } catch (const calibration::CalibrationFileError& error) {
        say_unreadable(error);
        return std::nullopt;
    }
    if (!dry_run && !writable_or_say(opened.path)) return std::nullopt;
    return opened;
}

std::optional<calibration::PowerCurve> write_motion_points(const MotionFile& file, const MotionPart& part,
                                                           const std::vector<MotionPoint>& points,
                                                           const std::string& command_line) {
    try {
        // Read again: what the file holds now is what the write keeps.
        const auto held = held_in(file.path, file.table);
        calibration::PowerCurve curve = (held.*part.held).value_or(calibration::PowerCurve{});
        toml::table fit = fit_held(file.path, file.table, part.name);
        fit.insert_or_assign("made", utc_now());
        fit.insert_or_assign("by", command_line);
        for (const auto& point : points) {
            curve = calibration::with_point(std::move(curve), point.power_percent, point.value);
            fit.insert_or_assign(fmt::format("power_{:g}", point.power_percent), point.fit);
        }
        toml::table instance;
        if (held.speed_mps || held.rotation_dps) {
            // The other part as the file has it, fit and all.
            const auto root = calibration::read_calibration_file(file.path);
            if (const toml::table* old = root->get_as<toml::table>(file.table)) instance = *old;
        }
        instance.insert_or_assign(part.name, calibration::motion_part_table(curve, part.value_key, std::move(fit)));
        calibration::write_calibration_table(file.path, file.table, std::move(instance));
        // Read back: the values as the pathfinder will read them (rounded), and proof they are there.
        return (held_in(file.path, file.table).*part.held).value();
    } catch (const std::exception& error) {
        std::cerr << program_name() << ": cannot write the calibration to " << file.path.string() << ": " << error.what()
                  << "; give --file a path in a writable directory\n";
        return std::nullopt;
    }
}

}  // namespace diddy::ctl
