#include "magnetometer_reload.hpp"

#include "exit_codes.hpp"
#include "instance_reload.hpp"
#include "program_name.hpp"

#include <diddy/bearing.hpp>

#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <thread>

namespace diddy::ctl {

namespace fs = std::filesystem;

namespace {

// Bearings that agree within this agree: the magnetometer and diddy-ctl compute them from the
// same samples with the same numbers, so only rounding separates them.
constexpr double kAgreeDeg = 0.5;
// How long after the reload the magnetometer's bearings are gathered, and how many suffice.
constexpr auto kCheckFor = std::chrono::milliseconds(3000);
constexpr std::size_t kCheckPairs = 20;
// After the reload's reply, before the bearings count (see below).
constexpr auto kSettleAfterReload = std::chrono::milliseconds(200);


// Says whether the reloaded magnetometer applies what was written (bearing_check.hpp); false
// when it clearly does not.
bool check_bearings(std::ostream& out, const std::optional<BearingAgreement>& before,
                    const std::optional<BearingAgreement>& after, const fs::path& path, nlohmann::json& json) {
    if (!after) {
        out << "could not check the magnetometer's bearings: none of its measurements matched the sensor's samples "
               "after the reload (is it ACTIVE, and does it read this sensor?)\n";
        json["check"] = "no measurements";
        return true;
    }
    json["check"] = {{"pairs", after->pairs}, {"difference_deg", after->difference_deg}, {"spread_deg", after->spread_deg}};
    const bool known_declination = before && before->spread_deg <= kAgreeDeg;
    const double declination = known_declination ? before->difference_deg : 0.0;
    const double off = std::abs(turn_between_deg(declination, after->difference_deg));
    if (off <= kAgreeDeg && after->spread_deg <= kAgreeDeg) {
        out << fmt::format("the magnetometer applies the new calibration: {} of its bearings agree with it within "
                           "{:.2f} deg{}\n",
                           after->pairs, off + after->spread_deg,
                           std::abs(declination) > kAgreeDeg ? fmt::format(" (after its declination, {:+.1f} deg)", declination)
                                                             : "");
        json["check"]["applies_new_calibration"] = true;
        return true;
    }
    json["check"]["applies_new_calibration"] = false;
    if (!known_declination) {
        out << fmt::format("note: the magnetometer's bearings differ from the new calibration's by {:+.1f} deg: its "
                           "declination_deg, if it has one; otherwise it does not read {}\n",
                           after->difference_deg, path.string());
        return true;
    }
    std::cerr << fmt::format("{}: the magnetometer's bearings do not follow the new calibration (off by {:.1f} "
                             "deg): it does not read {}. Its calibration_file is relative to diddy-host's working "
                             "directory (its log names the file at start): give --file that path, or set "
                             "calibration_file = \"{}\" in its config\n",
                             program_name(), off, path.string(), path.string());
    return false;
}

}  // namespace

int MagnetometerReload::reload_and_check(const FoundInstance& magnetometer, const std::string& sensor,
                                         const fs::path& path, const std::optional<BearingAgreement>& before,
                                         const calibration::MagnetometerCalibration& written, std::ostream& out,
                                         nlohmann::json& json) const {
    if (const int failed = reload_instance(client, magnetometer, timeout, "", out, json); failed != 0) return failed;
    // The old instance's last bearings may still be on their way: only what comes after counts.
    std::this_thread::sleep_for(kSettleAfterReload);
    recorder.record(sensor, FieldRecorder::kFieldLoad);
    bearings.clear();
    std::optional<BearingAgreement> after;
    const auto check_until = std::chrono::steady_clock::now() + kCheckFor;
    while (std::chrono::steady_clock::now() < check_until) {
        std::this_thread::sleep_for(std::chrono::milliseconds(100));
        after = bearings.compare(recorder.values(), written, magnetometer.status.name);
        if (after && after->pairs >= kCheckPairs) break;
    }
    return check_bearings(out, before, after, path, json) ? 0 : kRefused;
}

}  // namespace diddy::ctl
