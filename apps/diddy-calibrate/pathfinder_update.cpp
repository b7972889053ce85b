#include "pathfinder_update.hpp"

#include "calibration_setup.hpp"
#include "exit_codes.hpp"
#include "instance_reload.hpp"

#include <fmt/format.h>

namespace diddy::ctl {

namespace {

// "50 % 0.041 m/s, 100 % 0.0793 m/s"
std::string curve_text(const calibration::PowerCurve& curve, const MotionPart& part) {
    std::string text;
    for (std::size_t i = 0; i < curve.power_percent.size() && i < curve.value.size(); ++i) {
        text += fmt::format("{}{:g} % {}", text.empty() ? "" : ", ", curve.power_percent[i],
                            fmt::format(fmt::runtime(part.value_format), curve.value[i]));
    }
    return text;
}

// The pathfinder reads the file again as it is constructed; none running: one that starts reads it.
int reload_pathfinder(host_client::HostClient& client, const MotionRequest& request, const MotionTargets& targets,
                      const MotionFile& file, const MotionPart& part, std::ostream& out, nlohmann::json& json) {
    if (!targets.pathfinder) {
        out << "no pathfinder component runs: nothing to reload; one with calibration_file = \"" << file.path.string()
            << "\" reads [" << file.table << "." << part.name << "] when it starts\n";
        return 0;
    }
    const auto& pathfinder = *targets.pathfinder;
    if (const int failed = reload_instance(client, pathfinder, request.timeout,
                                           " (`diddy-ctl list` says why; the file is written)", out, json);
        failed != 0) {
        return failed;
    }
    out << pathfinder.status.name << " reads [" << file.table << "." << part.name << "] from " << file.path.string()
        << " as it starts, when its calibration_file names that file (relative to diddy-host's working directory)\n";
    return 0;
}

}  // namespace

int update_pathfinder(host_client::HostClient& client, const MotionRequest& request, const MotionTargets& targets,
                      const MotionFile& file, const MotionPart& part, const std::vector<MotionPoint>& points,
                      std::ostream& out, nlohmann::json& json) {
    if (const auto& held = file.held.*part.held) out << "the file had: " << curve_text(*held, part) << "\n";
    if (const auto stopped = stop_before_writing(request.dry_run, request.signals, out)) return *stopped;
    const auto written = write_motion_points(file, part, points, request.command_line);
    if (!written) return kRefused;
    json["written"] = true;
    json["curve"] = {{"power_percent", written->power_percent}, {part.value_key, written->value}};
    out << "wrote [" << targets.table << "." << part.name << "] to " << file.path.string() << ": "
        << curve_text(*written, part) << "\n";
    return reload_pathfinder(client, request, targets, file, part, out, json);
}

}  // namespace diddy::ctl
