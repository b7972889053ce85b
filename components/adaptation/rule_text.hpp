#pragma once
// The small language of conditions and actions, one string each (thesis 3.4: adaptation
// concerns written apart from the modules they change):
//
//   conditions                                   actions
//   DIDDY_BATTERY.volts < 10.8                   mode degraded
//   DIDDY_MEASUREMENT[magnetometer].bearing > 5  start mag_b            stop magnetometer@sim
//   DIDDY_RAW_MAG[sim_mag] silent 300 ms         reload robot           uninstall mag_b
//   DIDDY_CLOCK silent 2 s                       install mag_c=build/components/magnetometer.so@sim
//   magnetometer@sim is FAILED                   cancel_route           limit_power 50
//   * is FAILED       pathfinder is not ACTIVE   log any text           start {instance}@{host}
//
// Only the syntax is checked here (ParseError says what was expected where); whether a
// channel or field exists is for channel_catalog.hpp. Comparisons: < <= > >= == !=.
// Durations: a number and ms or s. States: component_status_t's, in any case
// (diddy/component_states.hpp).

#include "rules.hpp"

#include <stdexcept>
#include <string>

namespace diddy::adaptation {

class ParseError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

Condition parse_condition(const std::string& text);
Action parse_action(const std::string& text);
InstanceRef parse_instance(const std::string& text);  // "name" or "name@host"

}  // namespace diddy::adaptation
