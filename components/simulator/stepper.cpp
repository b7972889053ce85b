#include "stepper.hpp"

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
      robot_(settings),
      gate_(std::chrono::milliseconds(settings.lockstep_timeout_ms)),
      deadman_(settings.deadman_us()),
      sim_utime_(settings.start_utime) {}

void Stepper::restore(const SavedState& state) {
    robot_.restore(state.robot);
    sim_utime_ = state.sim_utime;
    // When the last power came is not saved: a robot that drives counts from here.
    if (robot_.power() != EnginePower{}) deadman_.power_arrived(sim_utime_);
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
    if (gate_.waiting() && !gate_.expire(steady_now_())) {
        return;
    }
    run_until_wait();  // after a timeout: with the previous power
}

PowerOutcome Stepper::on_engine_power(int64_t utime, int left_percent, int right_percent) {
    const ClampedPower clamped = clamp_power(left_percent, right_percent);
    if (clamped.clamped) {
        ++clamped_powers_;
    }
    latency_.power_arrived(utime, steady_now_());
    if (mode_ != TimeMode::lockstep) {
        adopt(clamped.power);
        return {clamped.clamped, true};
    }
    if (!gate_.offer(utime)) {
        return {clamped.clamped, false};
    }
    adopt(clamped.power);
    run_until_wait();
    return {clamped.clamped, true};
}

void Stepper::on_settled(int64_t utime) {
    if (mode_ != TimeMode::lockstep || !gate_.waiting()) return;
    gate_.settled(utime);
    run_until_wait();
}

void Stepper::adopt(EnginePower power) {
    robot_.set_power(power);
    deadman_.power_arrived(sim_utime_);  // it drives from the next step, which begins now
}

void Stepper::advance() {
    if (deadman_.expires(sim_utime_)) robot_.set_power({});
    robot_.advance();
    sim_utime_ += settings_.step_us();
}

void Stepper::publish_current(int64_t wall_utime) {
    const int64_t utime = mode_ == TimeMode::wall_clock ? wall_utime : sim_utime_;
    const StepOutput output = robot_.observe(utime);
    const SteadyTime published_at = steady_now_();
    publish_(output);
    if (output.has_samples()) latency_.sample_published(utime, published_at);
    if (mode_ != TimeMode::lockstep) return;
    // The pathfinder answers a step at once only when it has both sensors' samples of it;
    // with one dropped it answers when the next step's samples arrive, so waiting for a power
    // would only cost a timeout. The late answer is ignored: the trajectory stays the same.
    // A sensor a silent fault keeps quiet sends nothing to wait for: the others' samples are all.
    const bool power_due = output.has_samples() && output.has_all_samples();
    const bool settle = static_cast<bool>(request_settle_);
    if (!power_due && !settle) return;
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
