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
};

}  // namespace diddy::dispatch
