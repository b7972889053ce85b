#include "fault_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace diddy::simulator {
namespace {

std::string number_text(double value) {
    char text[32];
    std::snprintf(text, sizeof text, "%g", value);
    return text;
}

}  // namespace

const char* unit_of(const std::string& sensor) {
    if (sensor == accelerometer_name) return "m/s^2";
    if (sensor == battery_name) return "V";
    return "uT";  // every other sensor a fault may name is a magnetometer
}

const char* to_string(FaultKind kind) {
    switch (kind) {
        case FaultKind::silent: return "silent";
        case FaultKind::stuck: return "stuck";
        case FaultKind::bias: return "bias";
        case FaultKind::noise: return "noise";
        case FaultKind::recover: return "recover";
        case FaultKind::drain: return "drain";
    }
    return "unknown";
}

std::optional<FaultKind> fault_kind_from(const std::string& name) {
    for (FaultKind kind : {FaultKind::silent, FaultKind::stuck, FaultKind::bias, FaultKind::noise,
                           FaultKind::recover, FaultKind::drain}) {
        if (name == to_string(kind)) return kind;
    }
    return std::nullopt;
}

std::string describe(const Fault& fault) {
    const std::string unit = unit_of(fault.sensor);
    switch (fault.kind) {
        case FaultKind::silent: return fault.sensor + " goes silent";
        case FaultKind::stuck: return fault.sensor + " sticks at its last reading";
        case FaultKind::bias:
            return fault.sensor + " reads with a bias of [" + number_text(fault.bias.x()) + ", " +
                   number_text(fault.bias.y()) + ", " + number_text(fault.bias.z()) + "] " + unit;
        case FaultKind::noise: return fault.sensor + " reads with noise of " + number_text(fault.value) + " " + unit;
        case FaultKind::recover: return fault.sensor + " recovers";
        case FaultKind::drain:
            if (fault.value == 0.0) return fault.sensor + " holds its voltage";
            return fault.sensor + (fault.value > 0.0 ? " drains at " : " charges at ") +
                   number_text(std::abs(fault.value)) + " V/s";
    }
    return fault.sensor + " has an unknown fault";
}

FaultSchedule::FaultSchedule(std::vector<Fault> faults) : faults_(std::move(faults)) {
    std::stable_sort(faults_.begin(), faults_.end(), [](const Fault& a, const Fault& b) { return a.at_s < b.at_s; });
}

std::size_t FaultSchedule::count_by(double elapsed_s) const {
    const auto after =
        std::upper_bound(faults_.begin(), faults_.end(), elapsed_s, [](double t, const Fault& f) { return t < f.at_s; });
    return static_cast<std::size_t>(after - faults_.begin());
}

SensorCondition FaultSchedule::condition(const std::string& sensor, double elapsed_s) const {
    SensorCondition condition;
    for (std::size_t i = 0, due = count_by(elapsed_s); i < due; ++i) {
        const Fault& fault = faults_[i];
        if (fault.sensor != sensor) continue;
        switch (fault.kind) {
            case FaultKind::silent:
                condition.silent = true;
                condition.stuck = false;
                break;
            case FaultKind::stuck:
                condition.stuck = true;
                condition.silent = false;
                break;
            case FaultKind::bias: condition.bias = fault.bias; break;
            case FaultKind::noise: condition.noise_stddev = fault.value; break;
            case FaultKind::recover: condition = {}; break;
            case FaultKind::drain: break;  // the voltage's, see battery_volts()
        }
    }
    return condition;
}

double FaultSchedule::battery_volts(double elapsed_s, double start_volts, double drain_v_per_s) const {
    double volts = start_volts;
    double rate = drain_v_per_s;
    double since_s = 0.0;
    // Segment by segment, so a battery drained flat charges again from 0, not from below it.
    const auto run_until = [&](double until_s) {
        if (rate != 0.0) volts = std::max(0.0, volts - rate * (until_s - since_s));
        since_s = until_s;
    };
    for (std::size_t i = 0, due = count_by(elapsed_s); i < due; ++i) {
        const Fault& fault = faults_[i];
        if (fault.sensor != battery_name) continue;
        if (fault.kind == FaultKind::drain) {
            run_until(fault.at_s);
            rate = fault.value;
        } else if (fault.kind == FaultKind::recover) {
            run_until(fault.at_s);
            rate = drain_v_per_s;
        }
    }
    run_until(elapsed_s);
    return volts;
}

}  // namespace diddy::simulator
