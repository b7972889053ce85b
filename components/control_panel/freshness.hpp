#pragma once
// When each source was last heard, and whether it has gone quiet: the page shows "no data
// since ..." rather than a frozen picture. A source that reports once a second (hosts,
// writers, the adaptation, drivers, the battery) is quiet only after three of its periods.

#include <chrono>
#include <cstdint>

#include <nlohmann/json.hpp>

namespace diddy::panel {

inline constexpr int64_t kStatusQuietMs = 3000;

struct Heard {
    int64_t at_ms = 0;  // wall clock; 0 = never

    // {"heard_ms", "age_ms", "quiet"}; heard_ms and age_ms null when never heard.
    nlohmann::json to_json(int64_t now_ms, int64_t quiet_after_ms) const {
        if (at_ms == 0) return {{"heard_ms", nullptr}, {"age_ms", nullptr}, {"quiet", true}};
        const int64_t age = now_ms - at_ms;
        return {{"heard_ms", at_ms}, {"age_ms", age}, {"quiet", age > quiet_after_ms}};
    }
};

}  // namespace diddy::panel
