#pragma once
// Which calibration a running magnetometer applies, told from outside: its bearings on
// DIDDY_MEASUREMENT are paired by utime with the raw samples they came from, and compared
// with the bearing a calibration gives for the same sample. Its declination_deg (unknown
// here) adds the same to every difference, so what tells is whether the difference stays the
// same: during the turn, against the calibration diddy-ctl read from the file, and after the
// reload, against the one it wrote. A magnetometer that reads another file (its
// calibration_file is relative to diddy-host's working directory) shows a different
// difference after the reload, or one that changes along the turn.

#include "bus.hpp"
#include "channel_recorders.hpp"

#include "magnetometer_calibration.hpp"

#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace diddy::ctl {

struct BearingAgreement {
    std::string sensor;             // the measurements' sensor name
    std::size_t pairs = 0;          // samples with the magnetometer's bearing for them
    double difference_deg = 0.0;    // its bearing minus the calibration's: the circular mean, -180..180
    double spread_deg = 0.0;        // the largest departure of one pair from that mean
};

class BearingCheck {
public:
    explicit BearingCheck(runtime::Bus& bus);
    ~BearingCheck();
    BearingCheck(const BearingCheck&) = delete;
    BearingCheck& operator=(const BearingCheck&) = delete;

    // Forgets the bearings heard so far.
    void clear();
    // How the bearings heard agree with `calibration` applied to `samples`, among measurements
    // named `preferred` (the magnetometer instance's default `sensor`), else of the one other
    // name whose utimes match; nullopt when no measurement matches a sample.
    std::optional<BearingAgreement> compare(const std::vector<FieldSample>& samples,
                                            const calibration::MagnetometerCalibration& calibration,
                                            const std::string& preferred) const;

private:
    runtime::Bus& bus_;
    runtime::Bus::SubscriptionId subscription_;
    mutable std::mutex mutex_;
    std::map<std::string, std::map<int64_t, double>> bearings_;  // by measurement sensor, then utime
};

}  // namespace diddy::ctl
