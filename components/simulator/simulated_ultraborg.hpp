#pragma once
// The simulated UltraBorg: at each step, the echo time of every module that fires then
// (ultraborg_schedule.hpp), from what its cone sees on the world's map (range_model.hpp).
//
// Crosstalk, with firing = "together": a module times the first echo that reaches it, its own
// or a neighbour's. A neighbour's pulse reaches it by way of a surface both cones see (a cell
// that a ray of each brings an echo back from), over the neighbour's distance to that cell
// plus its own; the module reads half that path, as it reads half its own round trip. So a
// module further from a wall than its neighbour reads the wall nearer than it is. Pulses
// between modules that no common surface links, and echoes by way of two surfaces, are left
// out. Sequential firing has none: the board waits for each module before the next.
//
// The noise of each reading is a function of the seed, the step and the socket alone
// (random_streams.hpp), so fire() is too: the same step gives the same readings.

#include "pose.hpp"
#include "range_model.hpp"
#include "ultraborg_schedule.hpp"
#include "ultrasonic_settings.hpp"

#include "occupancy_grid.hpp"  // diddy::map's

#include <cstdint>
#include <vector>

namespace diddy::simulator {

inline constexpr const char* ultraborg_board_name = "sim_ultraborg";  // raw_range_t.board

struct RangeEcho {
    int socket = 1;
    int32_t echo_us = kNoEcho;
};

class SimulatedUltraBorg {
public:
    SimulatedUltraBorg(const UltrasonicSettings& settings, int64_t step_us, uint64_t seed);

    // The modules firing at step `step_index`, in socket order, and what each reads with the
    // robot at `robot` on `world`, among `others` (the world's other robots; none: null). None
    // when no module is configured or none fires.
    std::vector<RangeEcho> fire(int64_t step_index, const Pose& robot, const map::OccupancyGrid& world,
                                const RobotBodies* others = nullptr) const;

    const UltraBorgSchedule& schedule() const { return schedule_; }

private:
    UltrasonicSettings settings_;
    UltraBorgSchedule schedule_;
    uint64_t noise_seed_;
};

// The path from module `own` to the first echo it hears when it and `neighbours` fire at once
// (the crosstalk model above), halved as the module reads it; nullopt when nothing echoes.
std::optional<double> first_echo_m(const ConeView& own, const std::vector<const ConeView*>& neighbours);

}  // namespace diddy::simulator
