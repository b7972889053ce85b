// diddy-plan-bench: what the costmap and the grid planner cost on the shipped maps (200 x 200
// cells at 0.05 m), in-process, no bus. For each map: --pairs seeded random start and goal
// pairs in free space planned with plan_route() (the median, p99 and longest ms per plan),
// the route's length over the shortest 8-connected grid route and over its string-pulled
// version (shortest_route.hpp), and the cost of one Costmap::apply_range() in µs, over
// --readings simulated HC-SR04 readings in the map with --boxes obstacles it lacks. Prints a
// Markdown table for bench/README.md. A benchmark, not a test: it never fails on a figure.
//
//   bench/run.sh --planning [--pairs 1000] [--readings 20000] [--seed 1] [--maps maps/room.yaml ...]

#include "costmap.hpp"
#include "fixed_text.hpp"
#include "grid_planner.hpp"
#include "map_file.hpp"
#include "percentile.hpp"
#include "plan_measurement.hpp"
#include "range_measurement.hpp"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using diddy::bench::fixed;
using diddy::bench::percentile;
using namespace diddy::planning;

namespace {

std::vector<std::string> shipped_maps() {
    std::vector<std::string> maps;
    for (const auto& entry : fs::directory_iterator(DIDDY_MAPS_DIR))
        if (entry.path().extension() == ".yaml") maps.push_back(entry.path().string());
    std::sort(maps.begin(), maps.end());
    return maps;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-plan-bench: the costmap's and the grid planner's cost on the shipped maps"};
    int pairs = 1000, readings = 20000, boxes = 20;
    std::uint64_t seed = 1;
    double min_distance_m = 1.0, length_m = 0.24, width_m = 0.20;
    std::vector<std::string> maps = shipped_maps();
    PlannerSettings planner;
    CostmapSettings costmap_settings;
    app.option_defaults()->always_capture_default();
    app.add_option("--pairs", pairs, "start and goal pairs planned per map")->check(CLI::Range(1, 1000000));
    app.add_option("--readings", readings, "range readings applied per map")->check(CLI::Range(1, 10000000));
    app.add_option("--boxes", boxes, "0.3 m obstacles in the sensors' world that the map lacks")->check(CLI::Range(0, 1000));
    app.add_option("--seed", seed, "the random pairs', places' and bearings' seed");
    app.add_option("--min-distance", min_distance_m, "metres between a pair's start and goal at least");
    app.add_option("--footprint-length", length_m, "the robot's length, metres");
    app.add_option("--footprint-width", width_m, "the robot's width, metres");
    app.add_option("--cost-weight", planner.cost_weight, "PlannerSettings::cost_weight");
    app.add_option("--inflation-radius", costmap_settings.inflation_radius_m, "CostmapSettings::inflation_radius_m");
    app.add_option("--maps", maps, "map YAML files");
    CLI11_PARSE(app, argc, argv);

    std::cout << "| map | plans | no route | plan ms p50 | p99 | max | waypoints p50 | length / grid shortest p50 | max "
                 "| length / any-angle shortest p50 | max | apply_range µs p50 | p99 | changed | changed µs p50 | p99 |\n"
                 "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const std::string& path : maps) {
        const Costmap costmap(diddy::map::load_map(path), diddy::map::Footprint{length_m, width_m}, costmap_settings);
        const auto plans = bench::measure_plans(costmap, planner, pairs, seed, min_distance_m);
        const auto ranges = bench::measure_range_updates(costmap, readings, boxes, seed);
        const double changed_share = 100.0 * static_cast<double>(ranges.changed_us.size()) / ranges.all_us.size();
        std::cout << "| " << fs::path(path).stem().string() << " | " << plans.planned << " | " << plans.no_route << " | "
                  << fixed(percentile(plans.plan_ms, 50), 2) << " | " << fixed(percentile(plans.plan_ms, 99), 2) << " | "
                  << fixed(percentile(plans.plan_ms, 100), 2) << " | " << fixed(percentile(plans.waypoints, 50), 0)
                  << " | " << fixed(percentile(plans.to_grid_shortest, 50), 3) << " | "
                  << fixed(percentile(plans.to_grid_shortest, 100), 3) << " | "
                  << fixed(percentile(plans.to_any_angle, 50), 3) << " | " << fixed(percentile(plans.to_any_angle, 100), 3)
                  << " | " << fixed(percentile(ranges.all_us, 50), 1) << " | " << fixed(percentile(ranges.all_us, 99), 1)
                  << " | " << fixed(changed_share, 0) << " % | " << fixed(percentile(ranges.changed_us, 50), 1) << " | "
                  << fixed(percentile(ranges.changed_us, 99), 1) << " |\n";
    }
    return 0;
}
