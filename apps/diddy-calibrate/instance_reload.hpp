#pragma once
// The reload that ends a calibration (calibrate magnetometer, rotation and speed):
// the host constructs the calibrated component instance anew from its config, and so it reads
// the calibration file just written.

#include "host_client.hpp"
#include "instance_lookup.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <ostream>
#include <string>

namespace diddy::ctl {

// Asks the host of `instance` to reload it. Says on stderr when the host does not answer (the
// file is written: `diddy-ctl reload NAME` applies it) or refuses (its reason, then
// `refused_note`: " (...)" or ""); else says the host's reply on `out` and sets
// json["reloaded"]. Returns 0, 1 (refused) or 3 (no answer).
int reload_instance(host_client::HostClient& client, const FoundInstance& instance, std::chrono::milliseconds timeout,
                    const std::string& refused_note, std::ostream& out, nlohmann::json& json);

}  // namespace diddy::ctl
