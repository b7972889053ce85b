#pragma once
// The simulated world's obstacles: boxes that the robot's map does not have, from config and
// placed or taken away while the simulator runs (diddy-ctl obstacle, the control panel). It
// keeps the map as loaded and paints the boxes into a copy of it: the grid the robot meets.
//
// A box is refused where the robot stands (it would start in contact, for ever), beyond the
// map, or with a name already taken; each refusal says why and what to do.

#include "obstacles.hpp"
#include "footprint.hpp"

#include <memory>
#include <string>
#include <vector>

namespace diddy::simulator {

struct ObstacleOutcome {
    bool accepted = false;
    std::string message;  // what was done, or exactly why not
};

class ObstacleWorld {
public:
    // `boxes` as checked by the config reader (named, on the map, off the start pose).
    ObstacleWorld(std::shared_ptr<const map::OccupancyGrid> map, std::vector<map::Box> boxes);

    // A robot where it stands now, by name ("" for the robot with no name).
    struct PlacedRobot {
        std::string name;
        map::Pose pose;
    };

    // Names an unnamed box obstacle-N (the first N not taken). Refused when it would cover a robot.
    ObstacleOutcome add(map::Box box, const map::Footprint& footprint, const map::Pose& robot);
    ObstacleOutcome add(map::Box box, const map::Footprint& footprint, const std::vector<PlacedRobot>& robots);
    ObstacleOutcome remove(const std::string& name);
    ObstacleOutcome clear();

    const std::vector<map::Box>& boxes() const { return boxes_; }
    // The map with the boxes: what the robot's footprint and sensors meet.
    const std::shared_ptr<const map::OccupancyGrid>& world() const { return world_; }

private:
    bool taken(const std::string& name) const;

    std::shared_ptr<const map::OccupancyGrid> map_;
    std::vector<map::Box> boxes_;
    std::shared_ptr<const map::OccupancyGrid> world_;
};

}  // namespace diddy::simulator
