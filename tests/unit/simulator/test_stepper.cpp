#include "stepper.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <cstring>
#include <random>
#include <vector>

using namespace diddy::simulator;
using namespace std::chrono_literals;

namespace {

// A stepper with a hand-driven steady clock that records every step it publishes.
struct Harness {
    explicit Harness(const SimulatorSettings& settings = {}, TimeMode mode = TimeMode::lockstep)
        : stepper(
              settings, mode, [this](const StepOutput& step) { published.push_back(step); }, [this] { return now; }) {}

    const StepOutput& last() const { return published.back(); }
    // The robot's answer to the newest published samples.
    PowerOutcome answer(int left, int right) { return stepper.on_engine_power(last().utime, left, right); }

    std::chrono::steady_clock::time_point now{};
    std::vector<StepOutput> published;
    Stepper stepper;
};

// A stand-in for estimator + robot: turn left towards bearing 30, then drive, then brake.
EnginePower controller(const Pose& pose) {
    if (pose.y_m > 1.3) return {0, 0};
    if (pose.bearing_deg > 30.0) return {-100, 100};
    return {100, 100};
}

bool same_pose(const Pose& a, const Pose& b) { return std::memcmp(&a, &b, sizeof(Pose)) == 0; }

}  // namespace

TEST_CASE("lockstep publishes the first step from start and waits for the power with its utime") {
    Harness harness;
    harness.stepper.start();
    REQUIRE(harness.published.size() == 1);
    CHECK(harness.last().utime == 1000000);  // start_utime
    CHECK(harness.last().has_samples());
    CHECK(harness.stepper.waiting());
    CHECK(harness.stepper.awaited_utime() == 1000000);

    CHECK_FALSE(harness.stepper.on_engine_power(999999, 100, 100).adopted);   // late
    CHECK_FALSE(harness.stepper.on_engine_power(1010000, 100, 100).adopted);  // not a sample of ours yet
    CHECK(harness.published.size() == 1);
    CHECK(harness.stepper.ignored_powers() == 2);

    CHECK(harness.answer(100, 100).adopted);
    REQUIRE(harness.published.size() == 2);  // the next step at once
    CHECK(harness.last().utime == 1010000);
    CHECK(harness.last().pose.velocity_mps == Approx(0.0001));  // driven with the awaited power
    CHECK(harness.stepper.awaited_utime() == 1010000);
}

TEST_CASE("lockstep times out after lockstep_timeout_ms then steps with the previous power and counts") {
    Harness harness;
    harness.stepper.start();
    harness.answer(100, 100);
    REQUIRE(harness.published.size() == 2);

    harness.now += 50ms;
    harness.stepper.poll();
    harness.now += 49ms;
    harness.stepper.poll();
    CHECK(harness.published.size() == 2);  // still waiting at 99 ms
    CHECK(harness.stepper.lockstep_timeouts() == 0);

    harness.now += 1ms;
    harness.stepper.poll();
    REQUIRE(harness.published.size() == 3);
    CHECK(harness.stepper.lockstep_timeouts() == 1);
    CHECK(harness.last().utime == 1020000);
    CHECK(harness.last().pose.velocity_mps == Approx(0.0002));  // still (100, 100)

    // The answer to the timed-out step comes late: ignored, the trajectory does not change.
    CHECK_FALSE(harness.stepper.on_engine_power(1010000, 0, 0).adopted);
    CHECK(harness.stepper.robot().power() == EnginePower{100, 100});
    CHECK(harness.published.size() == 3);
}

TEST_CASE("lockstep does not wait at steps where no sample is due") {
    SimulatorSettings settings;
    settings.sensor_rate_hz = 50.0;  // every second 10 ms step
    Harness harness(settings);
    harness.stepper.start();
    harness.answer(100, 100);
    REQUIRE(harness.published.size() == 3);
    CHECK_FALSE(harness.published[1].sample_due);
    CHECK_FALSE(harness.published[1].has_samples());
    CHECK(harness.published[2].has_samples());
    CHECK(harness.stepper.awaited_utime() == 1020000);
}

TEST_CASE("lockstep waits only at steps that published both sensors' samples") {
    SimulatorSettings settings;
    settings.magnetometer.dropout = 0.6;
    settings.accelerometer.dropout = 0.6;
    settings.seed = 3;
    Harness harness(settings);
    harness.stepper.start();
    std::size_t longest_run = 1;
    for (int round = 0; round < 200; ++round) {
        const std::size_t before = harness.published.size();
        harness.answer(100, 100);
        const std::size_t run = harness.published.size() - before;
        longest_run = std::max(longest_run, run);
        for (std::size_t i = before; i + 1 < harness.published.size(); ++i) {
            REQUIRE(harness.published[i].sample_due);
            REQUIRE_FALSE(harness.published[i].has_all_samples());  // one or both dropped: went on
        }
        REQUIRE(harness.last().has_all_samples());
        REQUIRE(harness.stepper.awaited_utime() == harness.last().utime);
    }
    CHECK(longest_run > 1);
    CHECK(harness.stepper.lockstep_timeouts() == 0);
}

TEST_CASE("with a settle request lockstep waits after every step until the host settled and for the power") {
    SimulatorSettings settings;
    settings.magnetometer.dropout = 0.6;
    settings.accelerometer.dropout = 0.6;
    settings.seed = 3;
    Harness harness(settings);
    std::vector<int64_t> requests;  // the host would answer each later, as a task
    harness.stepper.set_settle([&](int64_t utime) { requests.push_back(utime); });
    harness.stepper.start();
    int dropped_steps = 0;
    for (int round = 0; round < 200; ++round) {
        REQUIRE(harness.published.size() == static_cast<std::size_t>(round) + 1);  // one step at a time
        REQUIRE(requests.back() == harness.last().utime);
        REQUIRE(harness.stepper.waiting());
        const bool power_due = harness.last().has_all_samples();
        if (power_due) {
            // The power alone does not end the wait: what else the step set off is still running.
            REQUIRE(harness.answer(100, 100).adopted);
            REQUIRE(harness.published.size() == static_cast<std::size_t>(round) + 1);
        } else {
            ++dropped_steps;
        }
        harness.stepper.on_settled(harness.last().utime - 10000);  // a late answer for the step before: ignored
        REQUIRE(harness.published.size() == static_cast<std::size_t>(round) + 1);
        harness.stepper.on_settled(harness.last().utime);
    }
    CHECK(dropped_steps > 20);  // steps with a dropped sample waited too
    CHECK(harness.stepper.lockstep_timeouts() == 0);
}

TEST_CASE("with a settle request a step whose power comes after the host settled waits for it") {
    Harness harness;
    std::vector<int64_t> requests;
    harness.stepper.set_settle([&](int64_t utime) { requests.push_back(utime); });
    harness.stepper.start();
    harness.stepper.on_settled(1000000);  // the robot runs in another process: the host is idle at once
    CHECK(harness.published.size() == 1);
    CHECK(harness.stepper.awaiting_power());
    CHECK(harness.answer(100, 100).adopted);
    REQUIRE(harness.published.size() == 2);

    // A host that never settles (a handler stuck) ends in the timeout, counted.
    harness.answer(100, 100);
    harness.now += 100ms;
    harness.stepper.poll();
    CHECK(harness.stepper.lockstep_timeouts() == 1);
    CHECK(harness.published.size() == 3);
}

TEST_CASE("sim time advances by step_ms per step from start_utime") {
    for (TimeMode mode : {TimeMode::lockstep, TimeMode::sim_time}) {
        INFO(to_string(mode));
        Harness harness({}, mode);
        harness.stepper.start();
        for (int step = 0; step < 300; ++step) {
            if (mode == TimeMode::lockstep) {
                harness.answer(100, 100);
            } else {
                harness.stepper.tick();
            }
        }
        REQUIRE(harness.published.size() == 301);
        for (std::size_t i = 0; i < harness.published.size(); ++i) {
            REQUIRE(harness.published[i].utime == 1000000 + static_cast<int64_t>(i) * 10000);
            REQUIRE(harness.published[i].step_index == static_cast<int64_t>(i));
        }
    }
}

TEST_CASE("the lockstep trajectory is deterministic whatever stray or late powers arrive") {
    auto run = [](bool with_strays) {
        Harness harness;
        std::mt19937_64 chaos(99);
        harness.stepper.start();
        while (harness.published.size() < 3000) {
            const Pose truth = harness.last().pose;  // what a perfect estimator would say
            if (with_strays) {
                const int64_t stale = harness.last().utime - 10000 * static_cast<int64_t>(1 + chaos() % 5);
                harness.stepper.on_engine_power(stale, static_cast<int>(chaos() % 201) - 100, 100);
                harness.now += std::chrono::milliseconds(chaos() % 90);  // slow, but within the timeout
                harness.stepper.poll();
            }
            const EnginePower power = controller(truth);
            harness.answer(power.left_percent, power.right_percent);
        }
        CHECK(harness.stepper.lockstep_timeouts() == 0);
        return harness.published;
    };
    const auto calm = run(false);
    const auto chaotic = run(true);
    REQUIRE(calm.size() == chaotic.size());
    for (std::size_t i = 0; i < calm.size(); ++i) {
        REQUIRE(calm[i].utime == chaotic[i].utime);
        REQUIRE(same_pose(calm[i].pose, chaotic[i].pose));
    }
    CHECK(calm.back().pose.y_m > 1.2);  // it really went somewhere
}

TEST_CASE("sim time and wall clock modes adopt the newest engine power whatever its utime") {
    Harness sim({}, TimeMode::sim_time);
    sim.stepper.start();
    CHECK(sim.stepper.on_engine_power(12345, 100, 100).adopted);
    sim.stepper.tick();
    CHECK(sim.last().utime == 1010000);
    CHECK(sim.last().pose.velocity_mps == Approx(0.0001));
    sim.stepper.poll();  // no lockstep: nothing happens
    CHECK(sim.published.size() == 2);

    Harness wall({}, TimeMode::wall_clock);
    wall.stepper.start(1700000000000000);
    CHECK(wall.last().utime == 1700000000000000);  // stamped with the wall clock it is given
    CHECK(wall.stepper.on_engine_power(42, 100, 100).adopted);
    wall.stepper.tick(1700000000012345);  // a late timer tick: the step is still 10 ms
    CHECK(wall.last().utime == 1700000000012345);
    CHECK(wall.last().pose.velocity_mps == Approx(0.0001));
}

TEST_CASE("the battery is due once a second of sim time and samples every round of 1000 over rate over step_ms") {
    SimulatorSettings settings;
    settings.sensor_rate_hz = 30.0;  // round(3.33) = every 3 steps
    CHECK(settings.steps_per_sample() == 3);
    CHECK(settings.steps_per_battery() == 100);
    Harness harness(settings, TimeMode::sim_time);
    harness.stepper.start();
    for (int step = 0; step < 250; ++step) {
        harness.stepper.tick();
    }
    for (const StepOutput& step : harness.published) {
        INFO("step " << step.step_index);
        REQUIRE(step.battery_due == (step.step_index % 100 == 0));
        REQUIRE(step.sample_due == (step.step_index % 3 == 0));
        REQUIRE(step.has_samples() == step.sample_due);
    }
}

TEST_CASE("latency runs from publishing a sample to the first power with its utime") {
    Harness harness;
    harness.stepper.start();
    harness.now += 1500us;
    harness.answer(100, 100);
    harness.now += 700us;
    harness.stepper.on_engine_power(1000000, 100, 100);  // a second answer to the same sample: not counted
    harness.answer(100, 100);
    const LatencySummary latency = harness.stepper.latency();
    CHECK(latency.count == 2);
    CHECK(latency.max_us == 1500);
    CHECK(latency.p50_us == 700);
}

TEST_CASE("clamped powers are counted and the robot drives with the clamped value") {
    Harness harness({}, TimeMode::sim_time);
    harness.stepper.start();
    const PowerOutcome outcome = harness.stepper.on_engine_power(0, 250, 300);
    CHECK(outcome.clamped);
    CHECK(harness.stepper.clamped_powers() == 1);
    CHECK(harness.stepper.robot().power() == EnginePower{100, 100});
    harness.stepper.tick();
    CHECK(harness.last().pose.velocity_mps == Approx(0.0001));  // the thesis's forward pattern
    CHECK_FALSE(harness.stepper.on_engine_power(0, 100, -100).clamped);
    CHECK(harness.stepper.clamped_powers() == 1);
}

TEST_CASE("a restored stepper publishes the step after the saved one") {
    Harness original;
    original.stepper.start();
    for (int step = 0; step < 40; ++step) {
        original.answer(step < 20 ? 100 : -100, 100);
    }
    Harness restored;
    restored.stepper.restore(saved_state_from_json(to_json(original.stepper.state())));
    restored.stepper.start();
    original.now += 100ms;  // the original times out and goes on with its power: what the restored one does
    original.stepper.poll();
    REQUIRE(restored.published.size() == 1);
    CHECK(restored.last().utime == original.last().utime);
    CHECK(restored.last().step_index == original.last().step_index);
    CHECK(same_pose(restored.last().pose, original.last().pose));
    CHECK(restored.stepper.awaited_utime() == original.last().utime);
}

TEST_CASE("lockstep runs at most max_steps_per_call steps without samples in one call and poll goes on") {
    SimulatorSettings settings;
    settings.sensor_rate_hz = 0.001;  // a sample every 100000 steps
    Harness harness(settings);
    harness.stepper.start();
    REQUIRE(harness.published.size() == 1);
    harness.answer(100, 100);
    CHECK(harness.published.size() == 1 + Stepper::max_steps_per_call);
    CHECK_FALSE(harness.stepper.waiting());
    harness.stepper.poll();
    CHECK(harness.published.size() == 1 + 2 * Stepper::max_steps_per_call);
}

TEST_CASE("the time mode follows sim time and the rate") {
    CHECK(time_mode(false, 0.0) == TimeMode::wall_clock);
    CHECK(time_mode(false, 1.0) == TimeMode::wall_clock);
    CHECK(time_mode(true, 0.0) == TimeMode::lockstep);
    CHECK(time_mode(true, 4.0) == TimeMode::sim_time);
}

TEST_CASE("without engine power for deadman_ms of sim time the motors go off, and a new power drives again") {
    const TimeMode mode = GENERATE(TimeMode::sim_time, TimeMode::wall_clock);
    Harness harness({}, mode);
    harness.stepper.start();
    harness.stepper.on_engine_power(harness.last().utime, 100, 100);
    // 25 steps of 10 ms begin within the 250 ms: they drive.
    for (int step = 0; step < 25; ++step) harness.stepper.tick();
    CHECK(harness.stepper.robot().power() == EnginePower{100, 100});
    CHECK(harness.stepper.deadman_trips() == 0);
    const double driven = harness.last().pose.velocity_mps;
    CHECK(driven == Approx(0.0025));
    // The step that begins 250 ms after the power: off, braking.
    harness.stepper.tick();
    CHECK(harness.stepper.robot().power() == EnginePower{0, 0});
    CHECK(harness.stepper.deadman_tripped());
    CHECK(harness.stepper.deadman_trips() == 1);
    CHECK(harness.last().pose.velocity_mps < driven);
    for (int step = 0; step < 100; ++step) harness.stepper.tick();
    CHECK(harness.last().pose.velocity_mps == 0.0);
    CHECK(harness.stepper.deadman_trips() == 1);  // one silence, one trip

    harness.stepper.on_engine_power(harness.last().utime, 100, 100);
    CHECK_FALSE(harness.stepper.deadman_tripped());
    harness.stepper.tick();
    CHECK(harness.last().pose.velocity_mps == Approx(0.0001));
}

TEST_CASE("powers that keep coming keep the deadman fed") {
    Harness harness({}, TimeMode::sim_time);
    harness.stepper.start();
    for (int step = 0; step < 200; ++step) {
        if (step % 20 == 0) harness.stepper.on_engine_power(harness.last().utime, 100, 100);  // every 200 ms
        harness.stepper.tick();
    }
    CHECK(harness.stepper.deadman_trips() == 0);
    CHECK(harness.last().pose.velocity_mps == Approx(0.02));
}

TEST_CASE("lockstep: a wait is no sim time; with no answer the timed-out steps drive deadman_ms, then stop") {
    Harness harness;
    harness.stepper.start();
    harness.answer(100, 100);  // adopted at the first step; the second step drives with it, then waits
    harness.now += 99ms;       // a wait short of the timeout: no step, so no sim time
    harness.stepper.poll();
    REQUIRE(harness.published.size() == 2);
    CHECK(harness.stepper.deadman_trips() == 0);
    // The robot component stopped: each wait times out and steps on with the previous power. The
    // steps that begin within 250 ms of the power drive: the one after it and 24 timed out.
    harness.now += 1ms;
    harness.stepper.poll();
    for (int timeout = 2; timeout <= 24; ++timeout) {
        harness.now += 100ms;
        harness.stepper.poll();
    }
    REQUIRE(harness.published.size() == 26);
    CHECK(harness.stepper.lockstep_timeouts() == 24);
    CHECK(harness.stepper.robot().power() == EnginePower{100, 100});
    CHECK(harness.stepper.deadman_trips() == 0);
    harness.now += 100ms;
    harness.stepper.poll();
    CHECK(harness.stepper.robot().power() == EnginePower{0, 0});
    CHECK(harness.stepper.deadman_trips() == 1);
    CHECK(harness.stepper.waiting());  // lockstep goes on as before: waiting for the next step's power

    CHECK(harness.answer(100, 100).adopted);  // the robot answers again: it drives
    CHECK_FALSE(harness.stepper.deadman_tripped());
    CHECK(harness.stepper.robot().power() == EnginePower{100, 100});
}

TEST_CASE("lockstep: a late answer, ignored, does not feed the deadman") {
    SimulatorSettings settings;
    settings.sensor_rate_hz = 0.001;  // no sample after the first: no wait, the steps run on
    Harness harness(settings);
    harness.stepper.start();
    const int64_t first = harness.last().utime;
    harness.stepper.on_engine_power(first, 100, 100);  // adopted: up to max_steps_per_call steps run
    REQUIRE(harness.published.size() == 1 + Stepper::max_steps_per_call);
    CHECK(harness.stepper.deadman_trips() == 1);  // the steps from 250 ms on went without power
    CHECK_FALSE(harness.stepper.on_engine_power(first, 100, 100).adopted);  // late: ignored
    CHECK(harness.stepper.deadman_tripped());
    CHECK(harness.stepper.robot().power() == EnginePower{0, 0});
}

TEST_CASE("a restored robot that drives stops deadman_ms after the restore without a power") {
    Harness original({}, TimeMode::sim_time);
    original.stepper.start();
    original.stepper.on_engine_power(original.last().utime, 100, 100);
    for (int step = 0; step < 10; ++step) original.stepper.tick();
    Harness restored({}, TimeMode::sim_time);
    restored.stepper.restore(saved_state_from_json(to_json(original.stepper.state())));
    restored.stepper.start();  // the step after the saved one, the first of 25 that drive
    for (int step = 0; step < 24; ++step) restored.stepper.tick();
    CHECK(restored.stepper.robot().power() == EnginePower{100, 100});
    restored.stepper.tick();
    CHECK(restored.stepper.robot().power() == EnginePower{0, 0});
    CHECK(restored.stepper.deadman_trips() == 1);
}
