#pragma once
// The end of calibrate rotation and speed once they have measured: the new points
// written into the pathfinder's table of the calibration file (motion_file.hpp), and the
// pathfinder reloaded so that its estimator reads them; or nothing written, with --dry-run or
// after a signal.

#include "motion_file.hpp"

#include "host_client.hpp"

#include <nlohmann/json.hpp>

#include <ostream>
#include <vector>

namespace diddy::ctl {

// Says what the file had for the part; stops there with --dry-run or a signal pending
// (stop_before_writing); else writes `points`, says what the file holds now (json["curve"],
// json["written"]) and reloads the pathfinder (none running: says that nothing was reloaded).
// Returns the exit code: 0, 1 (not written, or the reload failed) or 3 (no answer to the reload).
int update_pathfinder(host_client::HostClient& client, const MotionRequest& request, const MotionTargets& targets,
                      const MotionFile& file, const MotionPart& part, const std::vector<MotionPoint>& points,
                      std::ostream& out, nlohmann::json& json);

}  // namespace diddy::ctl
