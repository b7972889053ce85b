#include "sim_limit_scenario.hpp"

#include "limit_loop.hpp"
#include "percentile.hpp"

#include <cmath>

namespace diddy::bench {

namespace {

double median_of(const std::vector<LimitRunFigures>& runs, double LimitRunFigures::*figure) {
    std::vector<double> values;
    for (const auto& run : runs) values.push_back(run.*figure);
    return values.empty() ? 0 : percentile(values, 50);
}

}  // namespace

double LimitMeasurement::step_percentile_us(double percent) const {
    return step_ns.empty() ? 0 : percentile(step_ns, percent) / 1000.0;
}
double LimitMeasurement::median_speed_up() const { return median_of(runs, &LimitRunFigures::speed_up); }
double LimitMeasurement::median_steps_per_second() const { return median_of(runs, &LimitRunFigures::steps_per_second); }

std::filesystem::path prototype_config() { return DIDDY_PROTOTYPE_CONFIG; }

void warm_up_limit(const std::filesystem::path& config) {
    limit::run_limit(limit::limit_settings_from_file(config));
}

void add_limit_run(LimitMeasurement& measurement, const std::filesystem::path& config) {
    const auto settings = limit::limit_settings_from_file(config);
    const limit::LimitRun run = limit::run_limit(settings, true);
    if (!run.arrived) {
        throw BenchError("the limit loop's robot did not arrive within " +
                         std::to_string(static_cast<int>(settings.max_sim_seconds)) + " s of robot time");
    }
    LimitRunFigures figures;
    figures.arrived = run.arrived;
    figures.wall_s = run.wall_s;
    figures.sim_s = run.sim_s;
    figures.steps = run.steps;
    figures.speed_up = run.speed_up();
    figures.steps_per_second = run.steps_per_second();
    figures.truth_distance_m = std::hypot(run.truth_x - settings.destination_x, run.truth_y - settings.destination_y);
    figures.estimate_distance_m =
        std::hypot(run.estimate_x - settings.destination_x, run.estimate_y - settings.destination_y);
    figures.step_p50_us = percentile(run.step_ns, 50) / 1000.0;
    figures.step_p99_us = percentile(run.step_ns, 99) / 1000.0;
    measurement.runs.push_back(figures);
    measurement.step_ns.insert(measurement.step_ns.end(), run.step_ns.begin(), run.step_ns.end());
}

}  // namespace diddy::bench
