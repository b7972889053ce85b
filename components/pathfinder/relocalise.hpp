#pragma once
// An estimate off the map, and how it comes back. The gate (map_localisation.hpp) refuses a
// reading the map does not explain, which keeps another robot or a box out of the estimate. But
// it also locks an estimate out that is already off, by a shove from another robot say: the
// filter does not know it was moved, so it is as sure of the old position as before, and every
// wall it reads across the shove is beyond the gate (the walls along it still read right, and
// are used). Refusals alone do not say which of the two it is; a reading further than the map's
// wall does, since nothing standing in the way makes a wall look further. So when two sensors or
// more have each had their readings refused in a row (none of theirs used between), and most of
// one's read further than the map, the estimate is taken to be off: each further refusal of
// theirs widens the position's uncertainty a step, until the gate lets the nearest explanation in
// and the walls place the robot again. A reading of theirs used ends it. (Most, not one: a noisy
// echo now and then reads long, also among the readings of a box the map lacks.)
//
// The watch is part of the estimator, so that a late sample's replay, which filters again from
// an older copy, replays it too.

#include "map_localisation.hpp"

#include <string>
#include <vector>

namespace diddy::pathfinder {

class RelocaliseWatch {
public:
    // One reading's outcome from `sensor`, with the position's variance now (the larger of x's and
    // y's): returns the variance to add to the position's (0: none).
    double observe(RangeFix fix, const std::string& sensor, double position_variance_m2,
                   const RelocaliseSettings& settings);
    // Readings refused as above: the estimate is taken to be off the map.
    bool lost() const { return lost_; }

private:
    struct Streak {
        std::string sensor;
        int refusals = 0;  // in a row, none of this sensor's used between
        int further = 0;   // of them, those further than the map's wall
    };
    Streak& streak_of(const std::string& sensor);

    std::vector<Streak> streaks_;  // one per sensor heard (a robot's few)
    bool lost_ = false;
};

}  // namespace diddy::pathfinder
