#include "bearing_check.hpp"

#include <diddy/bearing.hpp>
#include <diddy/channels.hpp>
#include <diddy/load_names.hpp>
#include <diddy/measurement_t.hpp>

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>

namespace diddy::ctl {

namespace {

constexpr double kDegrees = 180.0 / std::numbers::pi;
constexpr std::size_t kMaxBearings = 360'000;  // per sensor: an hour at 100 Hz

std::optional<BearingAgreement> agreement(const std::string& sensor, const std::map<int64_t, double>& bearings,
                                          const std::vector<FieldSample>& samples,
                                          const calibration::MagnetometerCalibration& calibration) {
    std::vector<double> differences;
    for (const auto& sample : samples) {
        const auto bearing = bearings.find(sample.utime);
        if (bearing == bearings.end()) continue;
        const auto [x, y] = calibration::calibrated_horizontal(calibration, sample.field_ut[0], sample.field_ut[1]);
        if (x == 0.0 && y == 0.0) continue;
        differences.push_back(turn_between_deg(std::atan2(y, x) * kDegrees, bearing->second));
    }
    if (differences.empty()) return std::nullopt;
    std::complex<double> sum;
    for (double difference : differences) sum += std::polar(1.0, difference / kDegrees);
    BearingAgreement found;
    found.sensor = sensor;
    found.pairs = differences.size();
    found.difference_deg = std::arg(sum) * kDegrees;
    for (double difference : differences) {
        found.spread_deg = std::max(found.spread_deg, std::abs(turn_between_deg(found.difference_deg, difference)));
    }
    return found;
}

}  // namespace

BearingCheck::BearingCheck(runtime::Bus& bus) : bus_(bus) {
    subscription_ = bus_.subscribe<measurement_t>(channel::measurement, [this](const measurement_t& measurement) {
        for (const auto& load : measurement.loads) {
            if (load.description != load::bearing) continue;
            std::lock_guard lock(mutex_);
            auto& bearings = bearings_[measurement.sensor];
            if (bearings.size() >= kMaxBearings) bearings.erase(bearings.begin());
            bearings[measurement.utime] = load.value;
        }
    });
}

BearingCheck::~BearingCheck() { bus_.unsubscribe(subscription_); }

void BearingCheck::clear() {
    std::lock_guard lock(mutex_);
    bearings_.clear();
}

std::optional<BearingAgreement> BearingCheck::compare(const std::vector<FieldSample>& samples,
                                                      const calibration::MagnetometerCalibration& calibration,
                                                      const std::string& preferred) const {
    std::lock_guard lock(mutex_);
    if (const auto named = bearings_.find(preferred); named != bearings_.end()) {
        if (auto found = agreement(preferred, named->second, samples, calibration)) return found;
    }
    std::optional<BearingAgreement> only;
    for (const auto& [sensor, bearings] : bearings_) {
        if (sensor == preferred) continue;
        auto found = agreement(sensor, bearings, samples, calibration);
        if (!found) continue;
        if (only) return std::nullopt;  // two magnetometers on the one sensor: cannot tell which
        only = found;
    }
    return only;
}

}  // namespace diddy::ctl
