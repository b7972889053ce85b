#pragma once
// The battery beside the fault schedule: the motors drain it and the chargers charge it. What
// the robot publishes is the fault schedule's closed-form voltage (a function of time alone)
// plus an offset this model integrates step by step, since what the robot did (how hard it
// drove, where it stood) is no function of time. Without motor drain and chargers the offset
// stays 0, and the battery is what it was before, bit for bit.

#include "engine_power.hpp"

#include <string>
#include <utility>
#include <vector>

namespace diddy::simulator {

// A place of kind "charger" of the lane drawing ([simulator] lanes).
struct Charger {
    std::string name;
    double x_m = 0.0;
    double y_m = 0.0;
};

// What drains and charges the battery step by step ([simulator] keys, docs/configuration.md).
struct BatteryLoad {
    double motor_drain_v_per_s = 0.0;  // at full power on both sides, scaled by the mean |power|
    std::vector<Charger> chargers;     // none: no robot charges
    double charge_v_per_s = 0.02;      // within charger_reach_m of a charger
    double charger_reach_m = 0.25;     // of the robot's centre: a plate, not a plug
    double full_volts = 12.0;          // a charger charges no further

    // Nothing but the fault schedule changes the battery.
    bool none() const { return motor_drain_v_per_s == 0.0 && chargers.empty(); }
    // The charger within reach of (x_m, y_m), if any.
    const Charger* charger_at(double x_m, double y_m) const;
};

class BatteryModel {
public:
    explicit BatteryModel(BatteryLoad load) : load_(std::move(load)) {}

    // One step of step_s, driven with `power` by a robot whose centre is at (x_m, y_m), after
    // which the closed form reads closed_volts: the drain never takes the voltage below 0, and
    // a charger never above full_volts (a battery above it already is left as it is).
    void step(EnginePower power, double x_m, double y_m, double closed_volts, double step_s);

    double volts(double closed_volts) const { return closed_volts + offset_volts_; }
    // What a reload hands across.
    double offset_volts() const { return offset_volts_; }
    void restore(double offset_volts) { offset_volts_ = offset_volts; }

private:
    BatteryLoad load_;
    double offset_volts_ = 0.0;
};

}  // namespace diddy::simulator
