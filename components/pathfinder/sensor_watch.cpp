#include "sensor_watch.hpp"

namespace diddy::pathfinder {

namespace {

void note(InputFreshness& input, const std::string& sensor, int64_t utime) {
    if (!input.newest_utime || utime >= *input.newest_utime) {
        input.newest_utime = utime;
        input.sensor = sensor;
    }
}

}  // namespace

const char* input_name(Input input) { return input == Input::bearing ? "bearing" : "acceleration"; }

SensorWatch::Change SensorWatch::observe(const std::string& sensor, const Sample& sample, int64_t now_utime) {
    if (!started_utime_ || sample.utime < *started_utime_) {
        started_utime_ = sample.utime;
    }
    if (sample.bearing_deg) note(bearing_, sensor, sample.utime);
    if (sample.acceleration_x_mps2) note(acceleration_, sensor, sample.utime);
    // Fresh again only when the data is recent, not merely when a late message trickles in;
    // and a measurement never makes the robot stale by itself: that is the periodic check's.
    return stale_ ? settle(now_utime) : Change::none;
}

SensorWatch::Change SensorWatch::check(int64_t now_utime) { return settle(now_utime); }

SensorWatch::Change SensorWatch::settle(int64_t now_utime) {
    const bool silent = !silences(now_utime).empty();
    if (silent == stale_) {
        return Change::none;
    }
    stale_ = silent;
    return silent ? Change::became_stale : Change::became_fresh;
}

std::vector<Silence> SensorWatch::silences(int64_t now_utime) const {
    std::vector<Silence> silent;
    if (!started_utime_) {
        return silent;
    }
    for (const auto& [input, freshness] : {std::pair{Input::bearing, &bearing_}, std::pair{Input::acceleration, &acceleration_}}) {
        const int64_t since = freshness->newest_utime.value_or(*started_utime_);
        if (now_utime - since > stale_after_us_) {
            silent.push_back({input, freshness->sensor, now_utime - since});
        }
    }
    return silent;
}

void SensorWatch::restore(const State& state) {
    started_utime_ = state.started_utime;
    bearing_ = state.bearing;
    acceleration_ = state.acceleration;
}

}  // namespace diddy::pathfinder
