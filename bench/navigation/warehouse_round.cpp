#include "warehouse_round.hpp"

#include "pathfinder_config.hpp"
#include "settings_from_config.hpp"  // the simulator's
#include "ultrasonic_settings.hpp"

#include <diddy/config.hpp>

namespace diddy::navigation {
namespace {

Config config_of(const std::string& section, const std::string& text) { return Config(section, toml::parse(text)); }

}  // namespace

TrialSettings warehouse_round(const std::string& maps_dir, uint64_t seed, bool localise,
                              const std::string& pathfinder_lines) {
    const std::string map = "map = \"" + maps_dir + "/warehouse.yaml\"\n";
    const std::string start = "start_x = 2.10\nstart_y = 1.70\nstart_bearing_deg = 90.0\n";  // the road's west end
    TrialSettings trial;
    trial.simulator = simulator::settings_from_config(config_of(
        "simulator", "sensors = \"xloborg\"\nseed = " + std::to_string(seed) + "\n" + map + start));
    trial.simulator.ultrasonic.modules = simulator::diddyborg_ultrasonic_modules();
    trial.pathfinder = pathfinder::settings_from_config(
                           config_of("pathfinder", "estimator = \"fused\"\n" + map + start + "localise = " +
                                                       (localise ? "true" : "false") + "\n" + pathfinder_lines))
                           .logic;
    trial.route = {{9.65, 1.70}, {9.65, 5.80}, {3.35, 5.80}, {3.35, 1.70}, {9.65, 1.70}};
    trial.max_seconds = 1500.0;
    trial.trajectory_every = 0;
    return trial;
}

}  // namespace diddy::navigation
