#include "estimator.hpp"

#include <algorithm>

namespace diddy::pathfinder {
namespace {

std::variant<DeadReckoning, FusedEstimator> make_filter(const EstimatorSettings& settings) {
    if (settings.kind == EstimatorKind::dead_reckoning) return DeadReckoning(settings.start);
    return FusedEstimator(settings.start, settings.fused);
}

}  // namespace

const char* estimator_name(EstimatorKind kind) {
    return kind == EstimatorKind::dead_reckoning ? "dead_reckoning" : "fused";
}

Estimator::Estimator(const EstimatorSettings& settings) : settings_(settings), filter_(make_filter(settings)) {
    std::visit([this](const auto& filter) { estimate_ = filter.estimate(); }, filter_);
}

void Estimator::apply(const Sample& group, const CommandedPower& power) {
    if (auto* fused = std::get_if<FusedEstimator>(&filter_)) {
        fused->apply(group, power);
        estimate_ = fused->estimate();
    } else {
        auto& reckoning = std::get<DeadReckoning>(filter_);
        reckoning.apply(group, power.common_percent() < 0.0);
        estimate_ = reckoning.estimate();
    }
}

void Estimator::stand_still() {
    if (auto* reckoning = std::get_if<DeadReckoning>(&filter_)) {
        reckoning->stand_still();
        estimate_ = reckoning->estimate();
    }
}

std::optional<RangeFix> Estimator::localise(const map::OccupancyGrid& map, const std::string& sensor,
                                            const RangeMeasurement& reading, const MapLocalisationSettings& settings) {
    auto* fused = std::get_if<FusedEstimator>(&filter_);
    if (fused == nullptr) return std::nullopt;
    const RangeFix fix = pathfinder::localise(*fused, map, reading, settings);
    const auto& p = fused->covariance();
    const double widen = relocalise_.observe(
        fix, sensor, std::max(p(FusedEstimator::px, FusedEstimator::px), p(FusedEstimator::py, FusedEstimator::py)),
        settings.relocalise);
    if (widen > 0.0) fused->widen_position(widen);
    if (fix == RangeFix::used || widen > 0.0) estimate_ = fused->estimate();
    return fix;
}

std::optional<int64_t> Estimator::last_utime() const {
    return std::visit([](const auto& filter) { return filter.last_utime(); }, filter_);
}

void Estimator::restore(const Estimate& estimate, std::optional<int64_t> last_utime) {
    if (auto* fused = std::get_if<FusedEstimator>(&filter_)) {
        fused->restore(estimate, last_utime);
        estimate_ = fused->estimate();
    } else {
        auto& reckoning = std::get<DeadReckoning>(filter_);
        reckoning.restore(estimate, last_utime);
        estimate_ = reckoning.estimate();
    }
}

void Estimator::forget_timing() {
    if (auto* fused = std::get_if<FusedEstimator>(&filter_)) {
        fused->forget_timing();
    } else {
        auto& reckoning = std::get<DeadReckoning>(filter_);
        reckoning.restore(reckoning.estimate(), std::nullopt);
    }
}

void Estimator::restore(const FusedEstimator::Saved& saved, std::optional<int64_t> last_utime) {
    if (auto* fused = std::get_if<FusedEstimator>(&filter_)) {
        fused->restore(saved, last_utime);
        estimate_ = fused->estimate();
    }
}

}  // namespace diddy::pathfinder
