#include "obstacle_benchmark.hpp"

#include "fixed_text.hpp"
#include "map_file.hpp"
#include "obstacle_trial.hpp"
#include "percentile.hpp"
#include "route_picture.hpp"

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>
#include <iostream>
#include <map>

namespace diddy::navigation {
namespace {

namespace fs = std::filesystem;
using bench::fixed;
using bench::percentile;

const map::Footprint kDiddyBorg{0.24, 0.20};

struct Run {
    std::string map;   // its stem
    bool with_box = false;
    std::uint64_t seed = 0;
    Scenario scenario;
    ObstacleTrialResult result;
    std::string error;  // the run gave no report
};

nlohmann::json run_json(const Run& run) {
    const Scenario& s = run.scenario;
    nlohmann::json out = {{"map", run.map},
                          {"unknown_box", run.with_box},
                          {"seed", run.seed},
                          {"start", {s.start.x, s.start.y, s.start_bearing_deg}},
                          {"goal", {s.goal.x, s.goal.y}},
                          {"planned_m", s.planned_m},
                          {"shortest_grid_m", s.shortest_grid_m},
                          {"taken_m", run.result.truth.length_m},
                          {"shortest_any_angle_m", s.shortest_any_angle_m},
                          {"to_shortest", run.result.truth.length_m / s.shortest_grid_m},
                          {"to_any_angle", run.result.truth.length_m / s.shortest_any_angle_m},
                          {"contacts", run.result.truth.contact_count},
                          {"back_offs", run.result.back_offs},
                          {"finished", run.result.finished},
                          {"within_margin", run.result.within_margin},
                          {"error_m", run.result.error_m},
                          {"exit_code", run.result.exit_code}};
    if (s.box) out["box"] = {s.box->x_min, s.box->y_min, s.box->x_max, s.box->y_max};
    if (!run.result.reason.empty()) out["reason"] = run.result.reason;
    if (!run.error.empty()) out["error"] = run.error;
    nlohmann::json contacts = nlohmann::json::array();
    for (const TruthPoint& p : run.result.truth.contacts) contacts.push_back({p.x, p.y});
    out["contact_points"] = contacts;
    return out;
}

struct Group {
    int runs = 0, collided = 0, within = 0, no_report = 0, backed_off = 0;
    std::int64_t contacts = 0, back_offs = 0;
    std::vector<double> ratios;      // of the runs within the margin: to the shortest grid route
    std::vector<double> any_angle;   // and to its string-pulled version
};

}  // namespace

int run_obstacle_benchmark(const ObstacleBenchmarkOptions& options) {
    fs::create_directories(options.output / "missed");
    struct MapData {
        std::string name;
        fs::path yaml;
        map::OccupancyGrid grid;
        planning::Costmap costmap;
    };
    std::vector<MapData> maps;
    for (const fs::path& yaml : options.maps) {
        map::OccupancyGrid grid = map::load_map(yaml);
        planning::Costmap costmap(grid, kDiddyBorg);
        maps.push_back({yaml.stem().string(), yaml, std::move(grid), std::move(costmap)});
    }
    // The runs: `runs` per map without a box, then `runs` with one, the maps in turn.
    std::vector<std::pair<std::size_t, bool>> plan;
    for (std::size_t m = 0; m < maps.size(); ++m)
        for (int i = 0; i < options.runs; ++i) plan.emplace_back(m, false);
    for (int i = 0; i < options.runs; ++i) plan.emplace_back(static_cast<std::size_t>(i) % maps.size(), true);

    const auto started = std::chrono::steady_clock::now();
    std::vector<Run> runs;
    int failed_reports = 0;
    for (std::size_t index = 0; index < plan.size(); ++index) {
        const auto [m, with_box] = plan[index];
        Run run;
        run.map = maps[m].name;
        run.with_box = with_box;
        run.seed = options.first_seed + index;
        // The scenario's own generator, from the seed and what is drawn, so that --runs N
        // draws the first N runs of the full benchmark's.
        std::mt19937_64 random(run.seed * 1000003ULL + (with_box ? 1 : 0));
        const auto scenario = sample_scenario(maps[m].costmap, random, with_box);
        if (!scenario) {
            std::cerr << "diddy-nav-bench: no start and goal found on " << maps[m].yaml.string() << "\n";
            return 1;
        }
        run.scenario = *scenario;
        ObstacleTrialSettings trial;
        trial.host = options.host;
        trial.folder = options.output / "run";
        trial.map = fs::absolute(maps[m].yaml);
        trial.scenario = run.scenario;
        trial.seed = run.seed;
        const auto run_started = std::chrono::steady_clock::now();
        try {
            run.result = run_obstacle_trial(trial);
        } catch (const std::exception& error) {
            run.error = error.what();
            ++failed_reports;
        }
        const bool missed = !run.result.within_margin || run.result.truth.contact_count > 0;
        if (missed) {
            const std::string name = run.map + (with_box ? "-box-" : "-") + std::to_string(run.seed) + ".toml";
            fs::copy_file(trial.folder / "run.toml", options.output / "missed" / name, fs::copy_options::overwrite_existing);
        }
        std::cerr << "[" << index + 1 << "/" << plan.size() << "] " << run.map << (with_box ? " + box" : "") << " seed "
                  << run.seed << ": "
                  << (!run.error.empty()              ? "NO REPORT: " + run.error
                      : run.result.within_margin      ? std::string("arrived")
                                                      : "not arrived (exit " + std::to_string(run.result.exit_code) + ")")
                  << ", " << run.result.truth.contact_count << " contacts, "
                  << fixed(run.result.truth.length_m / run.scenario.shortest_grid_m, 2) << " x shortest, "
                  << fixed(std::chrono::duration<double>(std::chrono::steady_clock::now() - run_started).count(), 1)
                  << " s\n";
        runs.push_back(std::move(run));
    }

    // Figures per map and kind, then over all runs.
    std::map<std::pair<std::string, bool>, Group> groups;
    Group all;
    for (const Run& run : runs) {
        for (Group* group : {&groups[{run.map, run.with_box}], &all}) {
            ++group->runs;
            group->no_report += run.error.empty() ? 0 : 1;
            group->collided += run.result.truth.contact_count > 0 ? 1 : 0;
            group->contacts += run.result.truth.contact_count;
            group->backed_off += run.result.back_offs > 0 ? 1 : 0;
            group->back_offs += run.result.back_offs;
            if (run.result.within_margin) {
                ++group->within;
                group->ratios.push_back(run.result.truth.length_m / run.scenario.shortest_grid_m);
                group->any_angle.push_back(run.result.truth.length_m / run.scenario.shortest_any_angle_m);
            }
        }
    }
    nlohmann::json report = {{"runs_per_map", options.runs},
                             {"first_seed", options.first_seed},
                             {"footprint", {kDiddyBorg.length, kDiddyBorg.width}},
                             {"runs", nlohmann::json::array()},
                             {"groups", nlohmann::json::array()}};
    for (const Run& run : runs) report["runs"].push_back(run_json(run));
    std::string table =
        "| map | unknown box | runs | runs with a collision | contacts | runs that backed off | back-offs | within the margin "
        "| taken / shortest grid route p50 | p95 | max | taken / any-angle p50 | max |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
    const auto row = [&](const std::string& name, const std::string& box, const Group& group) {
        const auto ratio = [&](double p, const std::vector<double>& values) {
            return values.empty() ? std::string("-") : fixed(percentile(values, p), 2);
        };
        table += "| " + name + " | " + box + " | " + std::to_string(group.runs) + " | " + std::to_string(group.collided) +
                 " | " + std::to_string(group.contacts) + " | " + std::to_string(group.backed_off) + " | " +
                 std::to_string(group.back_offs) + " | " + std::to_string(group.within) + " (" +
                 fixed(100.0 * group.within / group.runs, 0) + " %) | " + ratio(50, group.ratios) + " | " + ratio(95, group.ratios) +
                 " | " + ratio(100, group.ratios) + " | " + ratio(50, group.any_angle) + " | " + ratio(100, group.any_angle) + " |\n";
        report["groups"].push_back({{"map", name},
                                    {"unknown_box", box},
                                    {"runs", group.runs},
                                    {"collided", group.collided},
                                    {"contacts", group.contacts},
                                    {"backed_off", group.backed_off},
                                    {"back_offs", group.back_offs},
                                    {"within_margin", group.within},
                                    {"no_report", group.no_report},
                                    {"to_shortest_p50", group.ratios.empty() ? 0.0 : percentile(group.ratios, 50)},
                                    {"to_shortest_p95", group.ratios.empty() ? 0.0 : percentile(group.ratios, 95)},
                                    {"to_shortest_max", group.ratios.empty() ? 0.0 : percentile(group.ratios, 100)},
                                    {"to_any_angle_p50", group.any_angle.empty() ? 0.0 : percentile(group.any_angle, 50)},
                                    {"to_any_angle_max", group.any_angle.empty() ? 0.0 : percentile(group.any_angle, 100)}});
    };
    for (const bool box : {false, true})
        for (const MapData& m : maps)
            if (groups.count({m.name, box})) row(m.name, box ? "one" : "none", groups[{m.name, box}]);
    row("all", "", all);
    std::string missed_text;
    for (const Run& run : runs) {
        if (run.result.within_margin && run.result.truth.contact_count == 0) continue;
        missed_text += "- " + run.map + (run.with_box ? " + box" : "") + ", seed " + std::to_string(run.seed) + ": " +
                       std::to_string(run.result.truth.contact_count) + " contacts" +
                       (run.result.within_margin ? "" : "; not within the margin: " +
                                                            (run.error.empty() ? run.result.reason : run.error)) +
                       "\n";
    }
    report["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::ofstream(options.output / "obstacles.json") << report.dump(2) << "\n";
    std::ofstream(options.output / "obstacles.md") << table << (missed_text.empty() ? "" : "\n" + missed_text);

    for (const MapData& m : maps) {
        std::vector<PictureRun> pictured;
        for (const Run& run : runs) {
            if (run.map != m.name) continue;
            pictured.push_back({});
            PictureRun& p = pictured.back();
            for (const TruthPoint& point : run.result.truth.points) p.route.push_back(point);
            p.contacts = run.result.truth.contacts;
            p.box = run.scenario.box;
            p.goal = run.scenario.goal;
            p.arrived = run.result.within_margin;
        }
        write_route_picture(m.grid, pictured, options.output / (m.name + ".png"));
    }
    std::cout << table << (missed_text.empty() ? "" : "\n" + missed_text) << "\ntook "
              << fixed(report["seconds"].get<double>(), 0) << " s; wrote " << (options.output / "obstacles.json").string()
              << ", obstacles.md and a PNG per map there\n";
    return failed_reports == 0 ? 0 : 1;
}

}  // namespace diddy::navigation
