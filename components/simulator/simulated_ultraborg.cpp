#include "simulated_ultraborg.hpp"

#include "random_streams.hpp"

#include <algorithm>

namespace diddy::simulator {

std::optional<double> first_echo_m(const ConeView& own, const std::vector<const ConeView*>& neighbours) {
    std::optional<double> first = own.nearest_m();
    for (const ConeView* neighbour : neighbours) {
        for (const ConeEcho& theirs : neighbour->echoes) {
            for (const ConeEcho& mine : own.echoes) {
                if (!(mine.cell == theirs.cell)) continue;
                const double heard = (theirs.distance_m + mine.distance_m) / 2.0;
                if (!first || heard < *first) first = heard;
            }
        }
    }
    return first;
}

SimulatedUltraBorg::SimulatedUltraBorg(const UltrasonicSettings& settings, int64_t step_us, uint64_t seed)
    : settings_(settings),
      schedule_{step_us, settings.cycle_ms * 1000, settings.firing, settings.modules.size()},
      noise_seed_(range_noise_seed(seed)) {
    std::sort(settings_.modules.begin(), settings_.modules.end(),
              [](const UltrasonicModule& a, const UltrasonicModule& b) { return a.socket < b.socket; });
}

std::vector<RangeEcho> SimulatedUltraBorg::fire(int64_t step_index, const Pose& robot,
                                                const map::OccupancyGrid& world, const RobotBodies* others) const {
    std::vector<const UltrasonicModule*> firing;
    for (std::size_t i = 0; i < settings_.modules.size(); ++i) {
        if (schedule_.fires(i, step_index)) firing.push_back(&settings_.modules[i]);
    }
    if (firing.empty()) return {};
    std::vector<ConeView> views;
    views.reserve(firing.size());
    for (const UltrasonicModule* module : firing) views.push_back(look(world, robot, *module, settings_.model, others));

    std::vector<RangeEcho> echoes;
    echoes.reserve(firing.size());
    for (std::size_t i = 0; i < firing.size(); ++i) {
        std::vector<const ConeView*> heard;
        if (settings_.firing == Firing::together) {
            for (std::size_t j = 0; j < views.size(); ++j) {
                if (j != i) heard.push_back(&views[j]);
            }
        }
        // One draw per socket and step, used or not.
        const uint64_t counter = static_cast<uint64_t>(step_index) * 4 + static_cast<uint64_t>(firing[i]->socket - 1);
        const double noise = settings_.model.noise_sd_m * standard_normal_at(noise_seed_, counter);
        echoes.push_back({firing[i]->socket, measured_echo_us(first_echo_m(views[i], heard), noise, settings_.model)});
    }
    return echoes;
}

}  // namespace diddy::simulator
