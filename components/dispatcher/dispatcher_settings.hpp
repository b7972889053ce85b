#pragma once
// The dispatcher's settings ([dispatcher] in docs/configuration.md).

#include <cstdint>

namespace diddy::dispatch {

struct DispatcherSettings {
    double speed_mps = 0.07;            // a robot's average speed along the lanes, holds and turns included: for costs
    int64_t loading_us = 5'000'000;     // standing at the pickup station
    int64_t unloading_us = 5'000'000;   // standing at the dropoff station
    int queue_depth = 2;                // a robot's current task and those behind it
    int64_t retry_us = 3'000'000;       // a robot idle this long short of its leg's station is sent again
    int64_t resend_us = 500'000;        // an event not yet stored is sent again this often
    int64_t tick_us = 200'000;          // how often it assigns and steps the tasks
    // The battery (DIDDY_BATTERY/NAME): below low_battery_volts a robot charges before its next
    // task, at the nearest free charger of the lanes, until charged_volts; charge_v_per_s is the
    // chargers' rate, for costs.
    double low_battery_volts = 11.0;
    double charged_volts = 11.8;
    double charge_v_per_s = 0.02;
};

}  // namespace diddy::dispatch
