#include "obstacle_world.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace diddy::simulator {

namespace {

bool printable_name(const std::string& name) {
    return !name.empty() && name.size() <= 64 &&
           std::all_of(name.begin(), name.end(), [](char c) { return c > ' ' && c < 127; });
}

}  // namespace

ObstacleWorld::ObstacleWorld(std::shared_ptr<const map::OccupancyGrid> map, std::vector<map::Box> boxes)
    : map_(std::move(map)), boxes_(std::move(boxes)),
      world_(std::make_shared<const map::OccupancyGrid>(map::with_obstacles(*map_, boxes_))) {}

bool ObstacleWorld::taken(const std::string& name) const {
    return std::any_of(boxes_.begin(), boxes_.end(), [&](const map::Box& box) { return box.name == name; });
}

ObstacleOutcome ObstacleWorld::add(map::Box box, const map::Footprint& footprint, const map::Pose& robot) {
    return add(std::move(box), footprint, std::vector<PlacedRobot>{{"", robot}});
}

ObstacleOutcome ObstacleWorld::add(map::Box box, const map::Footprint& footprint,
                                   const std::vector<PlacedRobot>& robots) {
    if (box.name.empty()) {
        for (int number = 1; box.name.empty(); ++number) {
            const std::string name = "obstacle-" + std::to_string(number);
            if (!taken(name)) box.name = name;
        }
    } else if (!printable_name(box.name)) {
        return {false, "obstacle name '" + box.name + "' is not 1 to 64 printable characters without spaces: "
                       "give another, or none and the simulator names it"};
    } else if (taken(box.name)) {
        return {false, "an obstacle named " + box.name + " is there already: give another name, or remove it first"};
    }
    if (auto problem = map::box_problem(*map_, box)) return {false, "obstacle " + box.name + ": " + *problem};
    auto world = std::make_shared<const map::OccupancyGrid>(map::with_obstacles(*world_, {box}));
    for (const auto& [name, robot] : robots) {
        if (map::where_blocked(*world, footprint, robot) && !map::where_blocked(*world_, footprint, robot)) {
            const std::string who = name.empty() ? "the robot" : "robot " + name;
            return {false, fmt::format("obstacle {}: {} would cover {}, at ({:.2f}, {:.2f}): place it beside {}",
                                       box.name, map::describe(box), who, robot.x, robot.y, who)};
        }
    }
    world_ = std::move(world);
    boxes_.push_back(box);
    return {true, fmt::format("obstacle {} placed: {}", box.name, map::describe(box))};
}

ObstacleOutcome ObstacleWorld::remove(const std::string& name) {
    const auto found = std::find_if(boxes_.begin(), boxes_.end(), [&](const map::Box& box) { return box.name == name; });
    if (found == boxes_.end()) {
        std::string names;
        for (const auto& box : boxes_) names += (names.empty() ? "" : ", ") + box.name;
        return {false, "no obstacle named '" + name + "'; " +
                           (names.empty() ? std::string("the world has none") : "the world has " + names)};
    }
    boxes_.erase(found);
    world_ = std::make_shared<const map::OccupancyGrid>(map::with_obstacles(*map_, boxes_));
    return {true, "obstacle " + name + " taken away"};
}

ObstacleOutcome ObstacleWorld::clear() {
    const std::size_t count = boxes_.size();
    boxes_.clear();
    world_ = map_;
    return {true, fmt::format("{} obstacle{} taken away", count, count == 1 ? "" : "s")};
}

}  // namespace diddy::simulator
