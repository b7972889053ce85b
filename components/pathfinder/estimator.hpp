#pragma once
// The pathfinder's estimator: the thesis's dead reckoning or the fused Kalman filter
// (`estimator = "dead_reckoning"` or `"fused"`, the default), behind one face so that the
// pathfinder, its late-sample replay and its saved state do not care which.

#include "dead_reckoning.hpp"
#include "estimate.hpp"
#include "fused_estimator.hpp"
#include "map_localisation.hpp"
#include "motor_model.hpp"
#include "relocalise.hpp"
#include "sample.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

namespace diddy::pathfinder {

enum class EstimatorKind { dead_reckoning, fused };
const char* estimator_name(EstimatorKind kind);

struct EstimatorSettings {
    EstimatorKind kind = EstimatorKind::dead_reckoning;  // the thesis's; the component's config defaults to fused
    StartPose start;
    FusedSettings fused;
};

class Estimator {
public:
    explicit Estimator(const EstimatorSettings& settings);

    // One group; `power`: what the robot drove with since the group before (the fused
    // estimator's process model; dead reckoning ignores it).
    void apply(const Sample& group, const CommandedPower& power);
    // The robot is known to stand (Standstill, dead reckoning only: the fused estimator
    // decides that itself, from the commanded power and the acceleration).
    void stand_still();
    // A range reading of `sensor` against the map (the fused estimator only: dead reckoning, as the
    // thesis's, takes none, and gets nullopt). Readings refused as relocalise.hpp says widen the
    // position's uncertainty until the map explains one again.
    std::optional<RangeFix> localise(const map::OccupancyGrid& map, const std::string& sensor,
                                     const RangeMeasurement& reading, const MapLocalisationSettings& settings);
    // The estimate is taken to be off the map (relocalise.hpp).
    bool lost() const { return relocalise_.lost(); }

    EstimatorKind kind() const { return settings_.kind; }
    const Estimate& estimate() const { return estimate_; }
    std::optional<int64_t> last_utime() const;
    const FusedEstimator* fused() const { return std::get_if<FusedEstimator>(&filter_); }

    // The clock went back (a new run): keeps the estimate (and what the filter has learned) and
    // starts the timing again with the next group.
    void forget_timing();
    // Continues from an estimate alone (a saved state from before the fused estimator).
    void restore(const Estimate& estimate, std::optional<int64_t> last_utime);
    // Continues from a saved filter (fused only; a dead reckoning ignores it).
    void restore(const FusedEstimator::Saved& saved, std::optional<int64_t> last_utime);

private:
    EstimatorSettings settings_;
    std::variant<DeadReckoning, FusedEstimator> filter_;
    Estimate estimate_;  // the filter's, kept so that estimate() is a reference
    RelocaliseWatch relocalise_;
};

}  // namespace diddy::pathfinder
