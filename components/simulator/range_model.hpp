#pragma once
// One HC-SR04 on the world's map: what its cone sees, and the echo time it reports for it.
//
// The cone is a fan of rays (core/map/cone_rays.hpp) from the module's place on the robot, each
// cast to the first reflecting cell (core/map/grid_ray.hpp), or the nearer face of another robot
// (robot_ray.hpp). A ray that meets its surface further from the normal than the grazing limit
// brings nothing back (the pulse glances off, away from the module); the others are the cone's
// echoes, and the nearest of them is what the module times.
// What it reports (measured_echo_us): that distance with Gaussian noise, on the module's 3 mm
// step, as a round trip in microseconds (the UltraBorg's unit); NO_ECHO beyond the maximum
// range, the minimum range for anything nearer.

#include "pose.hpp"
#include "robot_ray.hpp"
#include "ultrasonic_settings.hpp"

#include "grid_ray.hpp"        // diddy::map's
#include "occupancy_grid.hpp"

#include <diddy/raw_range_t.hpp>

#include <diddy/echo_time.hpp>

#include <cstdint>
#include <optional>
#include <vector>

namespace diddy::simulator {

// Echo times as PiBorg's UltraBorg library reads them (diddy/echo_time.hpp); the bus
// contract's NO_ECHO when nothing came back.
using ultrasonic::kMillimetresPerEchoMicrosecond;
inline constexpr int32_t kNoEcho = raw_range_t::NO_ECHO;

// One ray of the cone that came back: the cell it met and how far it is from the module.
struct ConeEcho {
    map::Cell cell;
    double distance_m = 0.0;
};

struct ConeView {
    std::vector<ConeEcho> echoes;  // one per ray that came back, from one edge of the cone to the other
    std::optional<double> nearest_m() const;
};

// Where the module is in the world, and where it points (counter-clockwise from east, radians).
struct ModuleInWorld {
    map::WorldPoint position;
    double direction_rad = 0.0;
};
ModuleInWorld module_in_world(const Pose& robot, const UltrasonicModule& module);

// `others`: the other robots of the world, whose rectangles reflect as walls do (none: null).
ConeView look(const map::OccupancyGrid& world, const Pose& robot, const UltrasonicModule& module,
              const RangeModelParameters& model, const RobotBodies* others = nullptr);

// The echo time the board gives for the first echo to arrive from `distance_m` (nullopt:
// none), with `noise_m` added: NO_ECHO when the noisy distance is beyond max_range_m, else the
// distance (at least min_range_m, on resolution_m's step) as round-trip microseconds.
int32_t measured_echo_us(std::optional<double> distance_m, double noise_m, const RangeModelParameters& model);

}  // namespace diddy::simulator
