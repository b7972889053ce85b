#pragma once
// The costmap the planner plans on: for every cell of a map, what it costs the robot's centre
// to stand there, from the static map and from what the range sensors see, inflated by the
// robot's size (Nav2's costmap_2d with a static, an obstacle and an inflation layer).
//
//   Costmap costmap(grid, map::Footprint{0.24, 0.20});          // once, from the loaded map
//   if (costmap.apply_range(reading)) replan();                  // each range measurement
//   plan_route(costmap, start, goal);                            // grid_planner.hpp
//
// Costs are Nav2's scale: 0 free, 1..252 near an obstacle (the nearer the dearer), 253
// kInscribedCost (the robot's centre here puts its footprint on the obstacle, as far as a
// disc of the inscribed radius tells), 254 kObstacleCost (an obstacle cell). Both top values
// are lethal. Beyond the map's edge is an obstacle (the simulator's world ends in a wall
// there), so cells near the edge are inflated too.
//
// The obstacle layer holds what the sensors marked; it never holds a static map cell, so the
// sensors can clear only what they marked themselves. Not thread-safe: one owner (the
// pathfinder) updates and plans.

#include "costmap_settings.hpp"
#include "footprint.hpp"       // diddy::map's
#include "occupancy_grid.hpp"  // diddy::map's
#include "range_cone.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace diddy::planning {

constexpr std::uint8_t kFreeCost = 0;
constexpr std::uint8_t kInscribedCost = 253;
constexpr std::uint8_t kObstacleCost = 254;

constexpr bool is_lethal(std::uint8_t cost) { return cost >= kInscribedCost; }

// What an obstacle cell is, for a message.
enum class ObstacleKind {
    wall,     // occupied in the map's file
    unknown,  // unknown in the map's file, and allow_unknown is off
    sensed,   // marked by the range sensors
    edge,     // beyond the map's edge
};

// The obstacle cell that makes a place costly: the nearest within the inflation radius.
struct ObstacleNear {
    map::Cell cell;          // a pixel of the map's image (outside it for the edge)
    map::WorldPoint center;  // the cell's centre
    ObstacleKind kind;
    double distance_m;       // from the place's cell centre to the obstacle cell's centre
};

// The default lethal radius: half the footprint's diagonal (the reach of its corners when it
// turns in place) plus half a cell. Distances are measured centre to cell centre, and an
// obstacle cell's face is half a cell nearer than its centre: with the diagonal alone a
// robot at a cell 3 across and 1 along from a wall cell (0.158 m > 0.156 m) is free, and its
// corner, turning, reaches the wall's face 0.127 m away.
double turning_radius_m(map::Footprint footprint, double resolution);

class Costmap {
public:
    Costmap(map::OccupancyGrid grid, map::Footprint footprint, CostmapSettings settings = {});

    const map::OccupancyGrid& grid() const { return grid_; }
    const CostmapSettings& settings() const { return settings_; }
    const map::Footprint& footprint() const { return footprint_; }
    // The lethal distance of the robot's centre from an obstacle: turning_radius_m() unless the
    // settings give another.
    double lethal_radius_m() const { return lethal_radius_m_; }

    // kObstacleCost beyond the edge.
    std::uint8_t cost(map::Cell cell) const;
    std::uint8_t cost_at(map::WorldPoint point) const;
    bool lethal(map::Cell cell) const { return is_lethal(cost(cell)); }
    bool lethal_at(map::WorldPoint point) const { return is_lethal(cost_at(point)); }
    // The costs row after row from the top, as the grid's values (for a picture of it).
    const std::vector<std::uint8_t>& costs() const { return costs_; }

    // Why a place costs what it does: the nearest obstacle cell within the inflation radius
    // (the cell itself when it is one), or nullopt where nothing is that near. Beyond the
    // edge, the place's own cell, of kind edge.
    std::optional<ObstacleNear> obstacle_near(map::Cell cell) const;
    std::optional<ObstacleNear> obstacle_near_at(map::WorldPoint point) const;

    // An obstacle cell of the static map or of the obstacle layer (or beyond the edge).
    bool is_obstacle(map::Cell cell) const;
    // Marked by the range sensors (and not cleared since).
    bool is_sensed(map::Cell cell) const;

    // Marks and clears the obstacle layer from one reading (range_cone.hpp), then updates the
    // inflation of the cells within the inflation radius of those that changed (and of those
    // only the ones it changes: tens of microseconds, bench/README.md). Returns whether any
    // cell's obstacle changed, so the caller replans only then.
    bool apply_range(const RangeReading& reading);
    // Forgets everything the sensors marked; returns whether there was anything.
    bool clear_sensed();

    // Counts the changes apply_range() and clear_sensed() made: a caller that publishes the
    // costmap compares it with the revision it last published.
    std::uint64_t revision() const { return revision_; }

private:
    struct KernelCell {
        int d_column;
        int d_row;
        std::ptrdiff_t offset;  // in the cell vectors: d_row * width + d_column
        double distance_m;
        std::uint8_t cost;
    };
    // What stands in a cell: the static map's obstacle, one the sensors marked, or nothing.
    enum Layer : std::uint8_t { kNone = 0, kStatic = 1, kSensed = 2 };

    std::size_t index(map::Cell cell) const;
    // A static map obstacle (or the edge) within map_echo_tolerance_m of the cell.
    bool beside_map_wall(map::Cell cell) const;
    // The kernel entry of the cell's nearest obstacle, -1 for none within the radius; the
    // entries before `first` are not looked at.
    std::int32_t nearest_obstacle(map::Cell cell, std::size_t first = 0) const;
    void set_nearest(std::size_t cell, std::int32_t nearest);
    // Recomputes costs_ and nearest_ for the cells of the rectangle (clamped to the grid).
    void inflate(int first_column, int first_row, int last_column, int last_row);

    map::OccupancyGrid grid_;
    map::Footprint footprint_;
    CostmapSettings settings_;
    double lethal_radius_m_;
    int kernel_reach_;                  // cells: the kernel's half side
    std::vector<KernelCell> kernel_;    // every offset within the inflation radius, nearest first
    std::vector<std::uint8_t> obstacles_;  // a Layer per cell
    std::vector<std::uint8_t> costs_;
    std::vector<std::int32_t> nearest_;  // index into kernel_ of the nearest obstacle, -1: none
    std::vector<map::Cell> cleared_, marked_;  // apply_range()'s changes, kept for their capacity
    std::uint64_t revision_ = 0;
};

// "the wall at pixel (12, 40) of maps/room.pgm", "an obstacle the range sensors saw at
// (2.03, 1.48)", "the unknown pixel (3, 4) of ... (allow_unknown is off)", "the map's edge".
std::string describe(const ObstacleNear& obstacle, const map::OccupancyGrid& grid);

// The grid's file ("maps/room.pgm"), or "the map" for a grid made in code.
std::string map_file_text(const map::OccupancyGrid& grid);

}  // namespace diddy::planning
