#include "stepper.hpp"

#include "fleet_from_config.hpp"

#include <algorithm>
#include <stdexcept>
#include <utility>

namespace diddy::simulator {

TimeMode time_mode(bool clock_simulated, double rate) {
    if (!clock_simulated) return TimeMode::wall_clock;
    return rate == 0.0 ? TimeMode::lockstep : TimeMode::sim_time;
}

const char* to_string(TimeMode mode) {
    switch (mode) {
        case TimeMode::wall_clock: return "wall clock";
        case TimeMode::sim_time: return "sim time";
        case TimeMode::lockstep: return "lockstep";
    }
    return "unknown";
}

Stepper::Stepper(const SimulatorSettings& settings, TimeMode mode, Publish publish, SteadyNow steady_now)
    : settings_(settings),
      mode_(mode),
      publish_(std::move(publish)),
      steady_now_(std::move(steady_now)),
      gate_(std::chrono::milliseconds(settings.lockstep_timeout_ms)),
      sim_utime_(settings.start_utime) {
    if (settings.robots.empty()) {
        robots_.push_back({"", SimulatedRobot(settings), LatencyRecorder(), Deadman(settings.deadman_us())});
    }
    for (const RobotStart& start : settings.robots) {
        robots_.push_back({start.name, SimulatedRobot(robot_settings(settings, start)), LatencyRecorder(),
                           Deadman(settings.deadman_us())});
    }
}

SavedState Stepper::state() const {
    SavedState state{robots_.front().robot.state(), sim_utime_, std::nullopt, {}};
    if (!robots_.front().name.empty()) {
        for (const Slot& slot : robots_) state.robots.push_back({slot.name, slot.robot.state()});
    }
    return state;
}

void Stepper::restore(const SavedState& state) {
    std::vector<std::string> saved_names, names;
    for (const auto& saved : state.robots) saved_names.push_back(saved.name);
    for (const Slot& slot : robots_) {
        if (!slot.name.empty()) names.push_back(slot.name);
    }
    if (saved_names != names) {
        auto listed = [](const std::vector<std::string>& list) {
            std::string text;
            for (const auto& name : list) text += (text.empty() ? "" : ", ") + name;
            return text.empty() ? std::string("the robot with no name") : text;
        };
        throw std::invalid_argument("the saved state is of " + listed(saved_names) + ", this world's robots are " +
                                    listed(names) + ": the [[simulator.robots]] tables changed; stop and start it "
                                    "instead of reloading it");
    }
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        Slot& slot = robots_[i];
        slot.robot.restore(state.robots.empty() ? state.robot : state.robots[i].robot);
        // When the last power came is not saved: a robot that drives counts from here.
        if (slot.robot.power() != EnginePower{}) slot.deadman.power_arrived(state.sim_utime);
    }
    sim_utime_ = state.sim_utime;
    resumed_ = true;  // that step was published already: the next one comes first
}

void Stepper::start(int64_t wall_utime) {
    if (resumed_) {
        resumed_ = false;
        advance();
    }
    publish_current(wall_utime);
    if (mode_ == TimeMode::lockstep && !gate_.waiting()) {
        run_until_wait();
    }
}

void Stepper::tick(int64_t wall_utime) {
    if (mode_ == TimeMode::lockstep) {
        return;
    }
    advance();
    publish_current(wall_utime);
}

void Stepper::poll() {
    if (mode_ != TimeMode::lockstep) {
        return;
    }
    if (gate_.waiting()) {
        std::vector<bool> late(robots_.size());
        for (std::size_t i = 0; i < robots_.size(); ++i) late[i] = gate_.awaiting_power_of(i);
        if (!gate_.expire(steady_now_())) return;
        if (robots_.size() > 1) {
            for (std::size_t i = 0; i < robots_.size(); ++i) {
                if (late[i]) robots_[i].answering = false;
            }
        }
    }
    run_until_wait();  // after a timeout: with the previous power
}

PowerOutcome Stepper::on_engine_power(std::size_t robot, int64_t utime, int left_percent, int right_percent) {
    Slot& slot = robots_.at(robot);
    const ClampedPower clamped = clamp_power(left_percent, right_percent);
    if (clamped.clamped) {
        ++clamped_powers_;
    }
    slot.latency.power_arrived(utime, steady_now_());
    if (mode_ != TimeMode::lockstep) {
        adopt(slot, clamped.power);
        return {clamped.clamped, true};
    }
    if (!slot.answering) {  // back: awaited again from the next step on
        slot.answering = true;
        adopt(slot, clamped.power);
        return {clamped.clamped, true};
    }
    if (!gate_.offer(robot, utime)) {
        return {clamped.clamped, false};
    }
    adopt(slot, clamped.power);
    run_until_wait();
    return {clamped.clamped, true};
}

void Stepper::on_settled(int64_t utime) {
    if (mode_ != TimeMode::lockstep || !gate_.waiting()) return;
    gate_.settled(utime);
    run_until_wait();
}

void Stepper::adopt(Slot& slot, EnginePower power) {
    slot.robot.set_power(power);
    slot.deadman.power_arrived(sim_utime_);  // it drives from the next step, which begins now
}

const std::string* Stepper::robot_in_way(std::size_t i, const std::vector<Pose>& proposed) const {
    auto pose_of = [](const Pose& pose) { return map::Pose{pose.x_m, pose.y_m, pose.bearing_deg}; };
    const map::Pose next = pose_of(proposed[i]);
    for (std::size_t j = 0; j < robots_.size(); ++j) {
        if (j == i) continue;
        if (map::footprints_overlap(settings_.footprint, next, pose_of(robots_[j].robot.pose())) ||
            map::footprints_overlap(settings_.footprint, next, pose_of(proposed[j]))) {
            return &robots_[j].name;
        }
    }
    return nullptr;
}

void Stepper::advance() {
    for (Slot& slot : robots_) {
        if (slot.deadman.expires(sim_utime_)) slot.robot.set_power({});
    }
    if (robots_.size() == 1) {
        robots_.front().robot.advance();
    } else {
        // Every robot's next pose first, then each step judged against all of them: the same
        // whatever the order.
        std::vector<Pose> proposed;
        proposed.reserve(robots_.size());
        for (const Slot& slot : robots_) proposed.push_back(slot.robot.proposed());
        std::vector<const std::string*> in_way(robots_.size());
        for (std::size_t i = 0; i < robots_.size(); ++i) in_way[i] = robot_in_way(i, proposed);
        for (std::size_t i = 0; i < robots_.size(); ++i) robots_[i].robot.advance(in_way[i]);
    }
    sim_utime_ += settings_.step_us();
}

void Stepper::publish_current(int64_t wall_utime) {
    const int64_t utime = mode_ == TimeMode::wall_clock ? wall_utime : sim_utime_;
    std::vector<bool> power_due(robots_.size(), false);
    for (std::size_t i = 0; i < robots_.size(); ++i) {
        Slot& slot = robots_[i];
        StepOutput output = slot.robot.observe(utime);
        output.robot = i;
        const SteadyTime published_at = steady_now_();
        publish_(output);
        if (output.has_samples()) slot.latency.sample_published(utime, published_at);
        // The pathfinder answers a step at once only when it has both sensors' samples of it;
        // with one dropped it answers when the next step's samples arrive, so waiting for a power
        // would only cost a timeout. The late answer is ignored: the trajectory stays the same.
        // A sensor a silent fault keeps quiet sends nothing to wait for: the others' samples are all.
        power_due[i] = output.has_samples() && output.has_all_samples() && slot.answering;
    }
    if (mode_ != TimeMode::lockstep) return;
    const bool any_power_due = std::find(power_due.begin(), power_due.end(), true) != power_due.end();
    const bool settle = static_cast<bool>(request_settle_);
    if (!any_power_due && !settle) return;
    gate_.await(utime, power_due, settle, steady_now_());
    if (settle) request_settle_(utime);  // may answer at once: on_settled() then comes as a task
}

void Stepper::run_until_wait() {
    for (int step = 0; step < max_steps_per_call && !gate_.waiting(); ++step) {
        advance();
        publish_current(0);
    }
}

}  // namespace diddy::simulator
