#pragma once
// The end of a magnetometer calibration: the host reloads the magnetometer component, which
// constructs it anew from its config and so reads the calibration file again, and diddy-ctl
// checks that its bearings then follow the calibration written (bearing_check.hpp).

#include "bearing_check.hpp"
#include "channel_recorders.hpp"
#include "host_client.hpp"
#include "instance_lookup.hpp"

#include "magnetometer_calibration.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

namespace diddy::ctl {

struct MagnetometerReload {
    host_client::HostClient& client;
    FieldRecorder& recorder;
    BearingCheck& bearings;
    std::chrono::milliseconds timeout;  // for the host's answer

    // Reloads `magnetometer` and compares its bearings of `sensor`'s samples with `written`
    // (as read back from `path`); `before` is how they agreed during the turn with the
    // calibration the file held then. Says what it found on `out` and in `json["check"]`.
    // Returns 0, 1 (the reload failed, or the bearings do not follow) or 3 (no answer).
    int reload_and_check(const FoundInstance& magnetometer, const std::string& sensor, const std::filesystem::path& path,
                         const std::optional<BearingAgreement>& before,
                         const calibration::MagnetometerCalibration& written, std::ostream& out,
                         nlohmann::json& json) const;
};

}  // namespace diddy::ctl
