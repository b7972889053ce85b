#pragma once
// When the true robot steps, and with which power: the simulator's time policy, free of the bus.
//
//   wall_clock  sim time off: a step per timer tick, stamped with the wall clock the caller passes.
//   sim_time    sim time on, rate > 0: a step per timer tick, stamped with sim time.
//   lockstep    sim time on, rate 0: after a step whose samples were published (every one due
//               but those a silent fault keeps back), wait for the engine power stamped with
//               their utime, then step at once; a wait that lasts the timeout steps with the
//               previous power. With a settle request (set_settle: the host can tell when
//               what a step set off in it is all handled), every step also waits for the
//               host to settle, so a step with no sample, or with one dropped, no longer races
//               the next; without one those steps do not wait.
//
// Outside lockstep the newest engine power is adopted whenever it arrives. Every step is
// handed to the publish callback, once per robot of the world (SimulatorSettings::robots), in
// their order; integration always uses the fixed step, never a clock.
//
// Several robots share the world's time: a lockstep step waits for the power of every robot
// whose samples were all published. They run into each other as into walls: a robot's step is
// refused when its footprint would overlap another's, where that one stands or where it is
// about to be, so that which robot steps first cannot matter (both of a head-on meeting stop).
//
// The motor board's deadman (deadman.hpp) runs on sim time in every mode: a step that begins
// deadman_ms after the last adopted power drives with power 0, until the next. In lockstep only
// the awaited power is adopted, so a late answer neither drives nor feeds the deadman, and a
// wait is no sim time: with no answer at all the robot drives on for deadman_ms of timed-out
// steps, then stops.

#include "deadman.hpp"
#include "latency_recorder.hpp"
#include "lockstep_gate.hpp"
#include "saved_state.hpp"
#include "simulated_robot.hpp"
#include "simulator_settings.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace diddy::simulator {

enum class TimeMode { wall_clock, sim_time, lockstep };

TimeMode time_mode(bool clock_simulated, double rate);
const char* to_string(TimeMode mode);

struct PowerOutcome {
    bool clamped = false;  // a side was outside -100..100
    bool adopted = false;  // the robot drives with it now (lockstep: it was the awaited one)
};

class Stepper {
public:
    using SteadyTime = std::chrono::steady_clock::time_point;
    using SteadyNow = std::function<SteadyTime()>;
    using Publish = std::function<void(const StepOutput&)>;
    // Asks to be told (on_settled(utime)) when the host has handled what the step stamped utime set off.
    using RequestSettle = std::function<void(int64_t utime)>;

    // In lockstep, at most this many steps without samples run in one call; poll() goes on.
    static constexpr int max_steps_per_call = 1000;

    Stepper(const SimulatorSettings& settings, TimeMode mode, Publish publish,
            SteadyNow steady_now = [] { return std::chrono::steady_clock::now(); });

    // Lockstep only, before start(): wait for the host to settle after every step.
    void set_settle(RequestSettle request) { request_settle_ = std::move(request); }

    // The first step, from on_start: the current state, or one step on after restore().
    void start(int64_t wall_utime = 0);
    // wall_clock and sim_time: the step timer fired.
    void tick(int64_t wall_utime = 0);
    // lockstep: the poll timer fired; ends a timed-out wait, or goes on with a long run of steps.
    void poll();
    // Robot 0's power (the robot with no name, when the world has no [[simulator.robots]]).
    PowerOutcome on_engine_power(int64_t utime, int left_percent, int right_percent) {
        return on_engine_power(0, utime, left_percent, right_percent);
    }
    PowerOutcome on_engine_power(std::size_t robot, int64_t utime, int left_percent, int right_percent);
    // lockstep: the host settled after the step stamped utime (set_settle).
    void on_settled(int64_t utime);

    TimeMode mode() const { return mode_; }
    bool waiting() const { return gate_.waiting(); }
    std::optional<int64_t> awaited_utime() const { return gate_.awaited_utime(); }
    bool awaiting_power() const { return gate_.awaiting_power(); }
    bool awaiting_power_of(std::size_t robot) const { return gate_.awaiting_power_of(robot); }
    int64_t sim_utime() const { return sim_utime_; }
    std::size_t robot_count() const { return robots_.size(); }
    const SimulatedRobot& robot(std::size_t index = 0) const { return robots_[index].robot; }
    const std::string& robot_name(std::size_t index) const { return robots_[index].name; }
    void set_world(std::shared_ptr<const map::OccupancyGrid> world) {
        for (auto& slot : robots_) slot.robot.set_world(world);
    }
    uint64_t clamped_powers() const { return clamped_powers_; }
    uint64_t lockstep_timeouts() const { return gate_.timeouts(); }
    uint64_t ignored_powers() const { return gate_.ignored_powers(); }
    LatencySummary latency(std::size_t robot = 0) const { return robots_[robot].latency.summary(); }
    uint64_t deadman_trips(std::size_t robot = 0) const { return robots_[robot].deadman.trips(); }
    bool deadman_tripped(std::size_t robot = 0) const { return robots_[robot].deadman.tripped(); }

    SavedState state() const;
    // Before start(): carry on from a reloaded simulator's state. Throws std::invalid_argument
    // when it holds other robots than this world's.
    void restore(const SavedState& state);

private:
    struct Slot {
        std::string name;
        SimulatedRobot robot;
        LatencyRecorder latency;
        Deadman deadman;
        // Of several robots: false once it missed a step's wait (its pathfinder stopped, say), so
        // that one silent robot does not slow the world to a step per lockstep_timeout_ms. It is
        // not waited for until its next power, which it then drives with; its deadman stops it
        // meanwhile. One robot alone is always waited for, as before.
        bool answering = true;
    };

    void adopt(Slot& slot, EnginePower power);
    void advance();
    // The robot that robot i's next step would run into, if any (robot_bodies of this step).
    const std::string* robot_in_way(std::size_t i, const std::vector<Pose>& proposed) const;
    void publish_current(int64_t wall_utime);
    void run_until_wait();

    SimulatorSettings settings_;
    TimeMode mode_;
    Publish publish_;
    SteadyNow steady_now_;
    RequestSettle request_settle_;
    std::vector<Slot> robots_;
    LockstepGate gate_;
    int64_t sim_utime_;
    uint64_t clamped_powers_ = 0;
    bool resumed_ = false;
};

}  // namespace diddy::simulator
