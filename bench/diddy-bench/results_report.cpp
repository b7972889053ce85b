#include "results_report.hpp"

#include "fixed_text.hpp"
#include "percentile.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace diddy::bench {

namespace {

std::string ratio(double value, double baseline) {
    return baseline > 0 ? fixed(value / baseline, 2) + "×" : "n/a";
}

std::string goal(bool met) { return met ? "met" : "**missed**"; }

void hop_row(std::ostream& out, const std::string& hop, const std::optional<HopSummary>& summary,
             const std::optional<HopSummary>& raw) {
    if (!summary) return;
    out << "| " << hop << " | " << summary->measured << " | " << summary->lost << " of " << summary->sent << " | "
        << fixed(summary->p50_us) << " | " << fixed(summary->p99_us) << " | " << fixed(summary->max_us) << " | "
        << (raw ? ratio(summary->p50_us, raw->p50_us) : "n/a") << " | "
        << (raw ? ratio(summary->p99_us, raw->p99_us) : "n/a") << " |\n";
}

void hop_section(std::ostream& out, const BenchResults& results) {
    if (!results.raw_lcm && !results.one_host && !results.one_host_lcm && !results.one_host_shared &&
        !results.two_hosts && !results.isolated_hop) {
        return;
    }
    out << "### Bus hop, one way (µs)\n\n"
        << "Publish call to handler entry, `measurement_t` stamped with CLOCK_MONOTONIC, "
        << results.options.messages << " messages measured per hop at " << fixed(results.options.rate_hz, 0)
        << " Hz, in " << results.options.rounds << " rounds in which the hops take turns (each round "
        << results.options.warmup << " unmeasured first). Ratios are against the raw LCM hop of this run.\n\n"
        << "| hop | measured | lost | p50 | p99 | max | p50 vs raw | p99 vs raw |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    hop_row(out, "raw LCM: two `lcm_t`, no host (baseline)", results.raw_lcm, results.raw_lcm);
    hop_row(out, "two components in one host (in-host delivery on, the default)", results.one_host, results.raw_lcm);
    hop_row(out, "two components in one host, in-host delivery off (out on LCM and back)", results.one_host_lcm,
            results.raw_lcm);
    hop_row(out, "two components in one host on one shared thread (`[host] shared_thread = true`; the default "
                 "with sim time on)", results.one_host_shared, results.raw_lcm);
    hop_row(out, "two hosts (two processes)", results.two_hosts, results.raw_lcm);
    hop_row(out, "receiver isolated in a child host", results.isolated_hop, results.raw_lcm);
    out << "\n";
    if (results.one_host) {
        const HopSummary& on = *results.one_host;
        out << "In-host delivery: the sender's publish hands the message to the receiver's queue in the same process "
               "(and sends it once on LCM for any other); off (`[host] in_host_delivery = false`, nothing else "
               "changed) it goes out on LCM and back. Goal: the in-host hop's p50 at most ¼ of the raw hop's and "
               "under 10 µs: ";
        if (results.raw_lcm) {
            out << "p50 " << fixed(on.p50_us) << " µs, " << ratio(on.p50_us, results.raw_lcm->p50_us)
                << " of raw's " << fixed(results.raw_lcm->p50_us) << " µs, "
                << goal(on.measured > 0 && on.p50_us <= results.raw_lcm->p50_us / 4 && on.p50_us < 10.0);
        } else {
            out << "n/a (run `raw` too)";
        }
        if (results.one_host_lcm) {
            out << "; on against off: p50 " << ratio(on.p50_us, results.one_host_lcm->p50_us) << ", p99 "
                << ratio(on.p99_us, results.one_host_lcm->p99_us);
        }
        out << ".\n\n";
    }
    if (results.isolated_hop) {
        out << "Isolated: both components in one host, the receiver with `isolated = true`, so it runs in a "
               "diddy-child-host process of its own (with its own LCM socket) that the host supervises";
        if (results.one_host) {
            out << "; against the one-host hop: p50 " << ratio(results.isolated_hop->p50_us, results.one_host->p50_us)
                << ", p99 " << ratio(results.isolated_hop->p99_us, results.one_host->p99_us);
        }
        if (results.two_hosts) {
            out << "; against two hosts: p50 " << ratio(results.isolated_hop->p50_us, results.two_hosts->p50_us)
                << ", p99 " << ratio(results.isolated_hop->p99_us, results.two_hosts->p99_us);
        }
        out << ".\n\n";
    }
}

void reload_section(std::ostream& out, const BenchResults& results) {
    if (!results.reload) return;
    const ReloadMeasurement& reload = *results.reload;
    const HopSummary witness = summarize({reload.witness}, 0);
    const HopSummary during = summarize({witness_during_reloads(reload, true)}, 0);
    const HopSummary outside = summarize({witness_during_reloads(reload, false)}, 0);
    out << "### Reload (stop, unload, load, start) under traffic\n\n"
        << reload.round_trip_ms.size() << " reloads of a receiver, " << results.options.pause_between_reloads.count()
        << " ms apart, while a sender in the same host publishes at " << fixed(results.options.rate_hz, 0)
        << " Hz to a second receiver, the witness, on the same channel.\n\n"
        << "| reload (ms) | median | p99 | max |\n|---|---:|---:|---:|\n"
        << "| `reload` request round trip on DIDDY_HOST_REQUEST | " << fixed(percentile(reload.round_trip_ms, 50), 2)
        << " | " << fixed(percentile(reload.round_trip_ms, 99), 2) << " | "
        << fixed(percentile(reload.round_trip_ms, 100), 2) << " |\n"
        << "| the host's own figure (\"in X ms\" in its reply) | " << fixed(percentile(reload.host_ms, 50), 2) << " | "
        << fixed(percentile(reload.host_ms, 99), 2) << " | " << fixed(percentile(reload.host_ms, 100), 2) << " |\n\n"
        << "Witness: sent " << witness.sent << ", received " << witness.received << ", **lost " << witness.lost
        << "** (goal: none, " << goal(witness.lost == 0) << ").\n\n"
        << "| witness latency (µs) | messages | p50 | p99 | max |\n|---|---:|---:|---:|---:|\n"
        << "| sent while the reloads ran | " << during.received << " | " << fixed(during.p50_us) << " | "
        << fixed(during.p99_us) << " | " << fixed(during.max_us) << " |\n"
        << "| sent before or after them | " << outside.received << " | " << fixed(outside.p50_us) << " | "
        << fixed(outside.p99_us) << " | " << fixed(outside.max_us) << " |\n\n";
    if (reload.not_unmapped > 0) {
        out << "**" << reload.not_unmapped << " reloads left the old library mapped** (see the host log).\n\n";
    }
}

void footprint_section(std::ostream& out, const BenchResults& results) {
    if (results.footprint.empty()) return;
    out << "### Footprint of an idle host\n\n"
        << "VmRSS from /proc/PID/status at the end of a " << fixed(results.options.idle_seconds, 0)
        << " s idle window; CPU over that window, as utime+stime from /proc/PID/stat (10 ms ticks) and from "
        << "the process's CPU clock (ns).\n\n"
        << "| host | RSS (MiB) | peak RSS (MiB) | threads | CPU, stat (% of a core) | CPU, clock (%) | "
        << "goal: < 30 MB, < 1 % |\n"
        << "|---|---:|---:|---:|---:|---:|---|\n";
    for (const auto& host : results.footprint) {
        const double rss_mib = static_cast<double>(host.memory.rss_kib) / 1024.0;
        const bool has_goal = host.components == kIdleComponents;
        out << "| " << host.description << " | " << fixed(rss_mib) << " | "
            << fixed(static_cast<double>(host.memory.peak_kib) / 1024.0) << " | " << host.memory.threads << " | "
            << fixed(host.cpu_percent_stat, 2) << " | " << fixed(host.cpu_percent_clock, 3) << " | "
            << (has_goal ? goal(host.memory.rss_kib * 1024 < 30'000'000 && host.cpu_percent_stat < 1.0) : "")
            << " |\n";
    }
    out << "\n";
}

// The goal of a lockstep variant's median speed-up (issues 13 and 24); none for in-host
// delivery off or a thread per component, which are run only to compare.
std::optional<double> lockstep_goal(const LoopVariant& variant) {
    if (!variant.in_host_delivery || !variant.shared_thread) return std::nullopt;
    return variant.whiteboard ? 60.0 : 200.0;
}

constexpr double kBatchGoal = 1000.0;  // sim_batch's median speed-up (issue 24)

std::string threads_text(bool shared_thread) { return shared_thread ? "one shared" : "one per component"; }

// Whether any of the lockstep or batch series has a run to show.
template <typename Series>
bool any_runs(const std::vector<Series>& all) {
    return std::any_of(all.begin(), all.end(), [](const Series& series) { return !series.runs.empty(); });
}

// A lockstep or a batch series' speed-ups, run by run.
template <typename Series>
std::vector<double> speed_ups_of(const Series& series) {
    std::vector<double> speed_ups;
    for (const auto& run : series.runs) speed_ups.push_back(run.speed_up());
    return speed_ups;
}

// A lockstep speed-up as a fraction of the limit's median in the same run; "" without the limit.
std::string of_limit(const BenchResults& results, double speed_up) {
    if (!results.limit || results.limit->runs.empty()) return "";
    const double limit = results.limit->median_speed_up();
    return limit > 0 ? fixed(100.0 * speed_up / limit, 2) + " %" : "";
}

void limit_section(std::ostream& out, const BenchResults& results) {
    if (!results.limit || results.limit->runs.empty()) return;
    const LimitMeasurement& limit = *results.limit;
    out << "### The limit: the prototype run in one thread, no bus (sim_limit)\n\n"
        << "The same step's work with the same components' logic (simulator_logic's Stepper and sensors, the "
        << "magnetometer's and accelerometer's conversions, pathfinder_logic, the robot's power mapping) called "
        << "in one thread in a fixed order per " << kStepMs << " ms step, the messages (the lcmtypes) handed on "
        << "by value: no LCM, no host, no threads, no sleeping (bench/limit/limit_loop.hpp). "
        << "config/prototype-run.toml's values, [pathfinder] source = \"direct\"; the GOTO taken before the "
        << "first step. Wall: the whole loop, first step to the state that shows the route over; speed-up: the "
        << "robot time stepped over it. Per step: each step's cost, two clock reads around it. One untimed "
        << "warm-up run first; the runs take turns with the lockstep scenarios'.\n\n"
        << "| run | wall (ms) | sim (s) | steps | speed-up | steps per wall s | step p50 / p99 (µs) | "
        << "true distance (m) | estimate distance (m) |\n"
        << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (std::size_t run = 0; run < limit.runs.size(); ++run) {
        const LimitRunFigures& r = limit.runs[run];
        out << "| " << run + 1 << " | " << fixed(r.wall_s * 1000.0, 1) << " | " << fixed(r.sim_s, 2) << " | "
            << r.steps << " | " << fixed(r.speed_up, 0) << "× | " << fixed(r.steps_per_second, 0) << " | "
            << fixed(r.step_p50_us, 2) << " / " << fixed(r.step_p99_us, 2) << " | " << fixed(r.truth_distance_m, 3)
            << " | " << fixed(r.estimate_distance_m, 3) << " |\n";
    }
    out << "\n| runs | speed-up median | steps per wall s, median | step p50 / p99, all runs (µs) |\n"
        << "|---:|---:|---:|---:|\n"
        << "| " << limit.runs.size() << " | **" << fixed(limit.median_speed_up(), 0) << "×** | "
        << fixed(limit.median_steps_per_second(), 0) << " | " << fixed(limit.step_percentile_us(50), 2) << " / "
        << fixed(limit.step_percentile_us(99), 2) << " |\n\n";
}

void lockstep_section(std::ostream& out, const BenchResults& results) {
    if (!any_runs(results.lockstep)) return;
    out << "### The prototype run in lockstep\n\n"
        << "A fresh diddy-host per run with the loop (magnetometer, accelerometer, pathfinder, robot, simulator; "
        << "sim time on, [simulator] rate = 0, " << kStepMs << " ms steps), the robot sent from (1, 1) facing 90 to "
        << "(2.5, 3.5) by a GOTO on DIDDY_COMMAND. Wall: GOTO sent to the physical state that shows the route over "
        << "(no destination, STOPPED, velocity ~0), as `diddy-ctl goto --wait` sees it, diddy-bench's socket on the "
        << "bus throughout; sim: that state's utime minus the first one's after the GOTO. Distances at arrival, from "
        << "(2.5, 3.5); the loop's latency is the simulator's, in lockstep. Direct: [pathfinder] source = "
        << "\"direct\"; whiteboard: source = \"whiteboard\", with a diddy-dbwriter on a fresh file in the run's "
        << "folder, started before the host. In-host delivery off: `[host] in_host_delivery = false`, nothing else "
        << "changed. Threads: one shared (`[host] shared_thread = true`, the default with sim time on: the host's "
        << "components' executors take turns on one thread) or one per component (`shared_thread = false`, the path "
        << "before it), nothing else changed. The variants take turns run by run.\n\n"
        << "| variant | run | wall (s) | sim (s) | speed-up | sim steps per wall s | true distance (m) | "
        << "estimate distance (m) | lockstep timeouts | loop p50 / p99 (µs) |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& series : results.lockstep) {
        for (std::size_t run = 0; run < series.runs.size(); ++run) {
            const LockstepRun& r = series.runs[run];
            out << "| " << series.variant.describe() << " | " << run + 1 << " | " << fixed(r.wall_s, 3) << " | "
                << fixed(r.sim_s, 2) << " | " << fixed(r.speed_up()) << "× | " << fixed(r.steps_per_wall_second(), 0)
                << " | " << (r.truth_distance_m < 0 ? "unknown" : fixed(r.truth_distance_m, 3)) << " | "
                << fixed(r.estimate_distance_m, 3) << " | " << r.loop.lockstep_timeouts << " | "
                << fixed(r.loop.p50_us, 0) << " / " << fixed(r.loop.p99_us, 0) << " |\n";
        }
    }
    auto median_of = [&](const LoopVariant& variant) -> std::optional<double> {
        for (const auto& series : results.lockstep) {
            if (series.variant.whiteboard == variant.whiteboard &&
                series.variant.in_host_delivery == variant.in_host_delivery &&
                series.variant.shared_thread == variant.shared_thread && !series.runs.empty()) {
                return percentile(speed_ups_of(series), 50);
            }
        }
        return std::nullopt;
    };
    out << "\n| pathfinder source | in-host delivery | threads | runs | speed-up median | min - max | "
        << "of the limit (medians) | on vs off (medians) | shared vs own thread (medians) | lockstep timeouts per run | "
        << "goal |\n"
        << "|---|---|---|---:|---:|---:|---:|---:|---:|---|---|\n";
    int64_t writer_gaps = 0;
    bool any_writer = false;
    for (const auto& series : results.lockstep) {
        if (series.runs.empty()) continue;
        const std::vector<double> speed_ups = speed_ups_of(series);
        const double median = percentile(speed_ups, 50);
        const auto [slowest, fastest] = std::minmax_element(speed_ups.begin(), speed_ups.end());
        // In-host delivery on against off with the same threads; one shared thread against one
        // per component with the same delivery: each row against its comparison, if it ran.
        LoopVariant off_variant = series.variant, own_variant = series.variant;
        off_variant.in_host_delivery = false;
        own_variant.shared_thread = false;
        const auto off = series.variant.in_host_delivery ? median_of(off_variant) : std::nullopt;
        const auto own = series.variant.shared_thread ? median_of(own_variant) : std::nullopt;
        std::string timeouts;
        for (const auto& run : series.runs) {
            timeouts += (timeouts.empty() ? "" : ", ") + std::to_string(run.loop.lockstep_timeouts);
            if (run.writer) {
                any_writer = true;
                writer_gaps += run.writer->seq_gaps;
            }
        }
        const auto wanted = lockstep_goal(series.variant);
        out << "| " << (series.variant.whiteboard ? "whiteboard, through diddy-dbwriter" : "direct") << " | "
            << (series.variant.in_host_delivery ? "on" : "off") << " | " << threads_text(series.variant.shared_thread)
            << " | " << series.runs.size() << " | **" << fixed(median) << "×** | " << fixed(*slowest) << "× - "
            << fixed(*fastest) << "× | " << of_limit(results, median) << " | " << (off ? ratio(median, *off) : "")
            << " | " << (own ? ratio(median, *own) : "") << " | " << timeouts << " | "
            << (wanted ? "at least " + fixed(*wanted, 0) + "×: " + goal(median >= *wanted) : "none (the comparison)")
            << " |\n";
    }
    out << "\n";
    if (any_writer) {
        out << "The whiteboard runs' dbwriters lost " << writer_gaps << " measurements in all (seq gaps).\n\n";
    }
}

void batch_section(std::ostream& out, const BenchResults& results) {
    if (!any_runs(results.batch)) return;
    out << "### The prototype run as a batch run\n\n"
        << "`diddy-host --config CONFIG --batch LOG` per run, as `scripts/run-prototype.sh --batch` runs it: the "
        << "lockstep scenarios' loop config in direct mode with `[batch] goto = [2.5, 3.5]`, `within_s = 120`. The "
        << "host sends the GOTO itself, keeps every message in its process (memq://: nothing on LCM, no benchmark "
        << "socket anywhere), writes them to an LCM event log in the run's folder and exits when the route is over, "
        << "printing `diddy-ctl goto --wait`'s report. Route wall and sim: that report's line \"arrived at ... in S "
        << "s of robot time (W s wall)\" (the host's figures, the wall to 1 ms); speed-up: sim over route wall. "
        << "Process wall: diddy-bench's clock from starting diddy-host to its exit (loading the components, the "
        << "route, stopping them). Threads: one shared (the default with sim time on), or one per component "
        << "(`--own-threads`, the path before it), the same config. The runs take turns with the lockstep "
        << "scenarios'.\n\n"
        << "| threads | run | route wall (s) | process wall (s) | sim (s) | speed-up | lockstep timeouts |\n"
        << "|---|---:|---:|---:|---:|---:|---:|\n";
    std::optional<double> own_median;
    for (const auto& series : results.batch) {
        if (!series.shared_thread && !series.runs.empty()) own_median = percentile(speed_ups_of(series), 50);
        for (std::size_t run = 0; run < series.runs.size(); ++run) {
            const BatchRun& r = series.runs[run];
            out << "| " << threads_text(series.shared_thread) << " | " << run + 1 << " | " << fixed(r.route_wall_s, 3)
                << " | " << fixed(r.process_wall_s, 3) << " | " << fixed(r.sim_s, 2) << " | " << fixed(r.speed_up(), 0)
                << "× | " << r.loop.lockstep_timeouts << " |\n";
        }
    }
    out << "\n| threads | runs | speed-up median | min - max | of the limit (medians) | shared vs own thread "
        << "(medians) | process wall median (s) | goal |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---|\n";
    for (const auto& series : results.batch) {
        if (series.runs.empty()) continue;
        const std::vector<double> speed_ups = speed_ups_of(series);
        std::vector<double> process_walls;
        for (const auto& run : series.runs) process_walls.push_back(run.process_wall_s);
        const double median = percentile(speed_ups, 50);
        const auto [slowest, fastest] = std::minmax_element(speed_ups.begin(), speed_ups.end());
        out << "| " << threads_text(series.shared_thread) << " | " << series.runs.size() << " | **" << fixed(median, 0)
            << "×** | " << fixed(*slowest, 0) << "× - " << fixed(*fastest, 0) << "× | " << of_limit(results, median)
            << " | " << (series.shared_thread && own_median ? ratio(median, *own_median) : "") << " | "
            << fixed(percentile(process_walls, 50), 3) << " | "
            << (series.shared_thread ? "at least " + fixed(kBatchGoal, 0) + "×: " + goal(median >= kBatchGoal)
                                     : "none (the comparison)")
            << " |\n";
    }
    out << "\n";
}

void loop_latency_section(std::ostream& out, const BenchResults& results) {
    if (!results.loop_latency && !results.loop_latency_own && !results.loop_latency_lcm) return;
    const auto& on = results.loop_latency;
    const auto& own = results.loop_latency_own;
    const auto& off = results.loop_latency_lcm;
    out << "### Sensor-to-actuator latency at 100 Hz, in real time (µs)\n\n"
        << "The same loop with sim time on and [simulator] rate = 1.0 (a " << kStepMs
        << " ms step of wall time, both sensors sampled every step), the robot driving to (2.5, 3.5): from the "
        << "simulator publishing a step's raw samples to the first engine power carrying their utime, through "
        << kLoopHops << " bus hops (raw sample → magnetometer / accelerometer → pathfinder → robot → simulator). "
        << "The simulator measures from its start to its stop; diddy-bench is off the bus for the window after the "
        << "GOTO was taken. Run up to three times back to back, the same window, each in a fresh host: in-host "
        << "delivery on and one shared thread (the defaults with sim time on), then `[host] shared_thread = false` "
        << "(a thread per component, the path before it), then `[host] in_host_delivery = false` (one shared "
        << "thread), each with nothing else changed.\n\n"
        << "| path | window (s) | samples | p50 | p99 | max | lockstep timeouts | clamped powers | "
        << "robot driving at the end |\n|---|---:|---:|---:|---:|---:|---:|---:|---|\n";
    auto row = [&](const std::string& what, const std::optional<LoopLatencyMeasurement>& m) {
        if (!m) return;
        out << "| " << what << " | " << fixed(m->window_s, 1) << " | " << m->loop.count << " | "
            << fixed(m->loop.p50_us) << " | " << fixed(m->loop.p99_us) << " | " << fixed(m->loop.max_us) << " | "
            << m->loop.lockstep_timeouts << " | " << m->loop.clamped_powers << " | "
            << (m->driving_at_end ? "yes" : "**no**") << " |\n";
    };
    row("the loop, in-host delivery on, one shared thread (the simulator's report)", on);
    row("the loop, in-host delivery on, a thread per component", own);
    row("the loop, in-host delivery off (every hop through LCM), one shared thread", off);
    if (results.raw_lcm) {
        const HopSummary& raw = *results.raw_lcm;
        out << "| raw LCM hop, this run's baseline (" << fixed(results.options.rate_hz, 0) << " Hz) | | "
            << raw.measured << " | " << fixed(raw.p50_us) << " | " << fixed(raw.p99_us) << " | " << fixed(raw.max_us)
            << " | | | |\n"
            << "| " << kLoopHops << " × the raw hop (a sum, for scale) | | | " << fixed(kLoopHops * raw.p50_us)
            << " | " << fixed(kLoopHops * raw.p99_us) << " | | | | |\n";
    }
    out << "\n";
    auto against_raw = [&](const LoopLatencyMeasurement& m) {
        return results.raw_lcm ? ratio(m.loop.p50_us, kLoopHops * results.raw_lcm->p50_us)
                               : std::string("n/a (run `raw` too)");
    };
    if (on) {
        out << "Goal: p99 under 500 µs with in-host delivery on and one shared thread, "
            << goal(on->loop.count > 0 && on->loop.p99_us < 500.0) << " (p99 " << fixed(on->loop.p99_us) << " µs)";
        if (own) {
            out << "; shared against own threads: p50 " << ratio(on->loop.p50_us, own->loop.p50_us) << " ("
                << fixed(on->loop.p50_us) << " against " << fixed(own->loop.p50_us) << " µs), p99 "
                << ratio(on->loop.p99_us, own->loop.p99_us) << " (" << fixed(on->loop.p99_us) << " against "
                << fixed(own->loop.p99_us) << " µs)";
        }
        if (off) {
            out << "; on against off: p50 " << ratio(on->loop.p50_us, off->loop.p50_us) << ", p99 "
                << ratio(on->loop.p99_us, off->loop.p99_us);
        }
        out << ". ";
    }
    out << "Loop p50 vs " << kLoopHops << " × raw hop p50:";
    if (on) out << " in-host delivery on " << against_raw(*on);
    if (own) out << (on ? "," : "") << " on with a thread per component " << against_raw(*own);
    if (off) out << (on || own ? "," : "") << " off " << against_raw(*off);
    out << ".\n\n";
}

std::string count_text(int64_t value) {
    std::string digits = std::to_string(value), text;
    for (std::size_t i = 0; i < digits.size(); ++i) {
        if (i > 0 && (digits.size() - i) % 3 == 0 && digits[i - 1] != '-') text += ',';
        text += digits[i];
    }
    return text;
}

// The highest LCM step sustained (nothing lost, the writer kept pace), if any.
const LcmIngestStep* highest_sustained(const std::vector<LcmIngestStep>& steps) {
    const LcmIngestStep* best = nullptr;
    for (const auto& step : steps) {
        if (step.sustained() && (!best || step.rate_hz > best->rate_hz)) best = &step;
    }
    return best;
}

void ingest_section(std::ostream& out, const BenchResults& results) {
    if (!results.raw_sqlite && !results.in_process_ingest && results.lcm_ingest.empty()) return;
    const double raw = results.raw_sqlite ? results.raw_sqlite->per_second() : 0;
    auto vs_raw = [&](double rate) { return results.raw_sqlite ? ratio(rate, raw) : std::string("n/a"); };
    out << "### Whiteboard ingest (measurements per second)\n\n"
        << "Each measurement is a `measurement` row and " << kLoadsPerMeasurement
        << " `dataLoad` rows (the whiteboard's schema), WAL, synchronous NORMAL, a fresh file each time. Raw SQLite is "
        << "the limit: prepared inserts only, " << count_text(kRawTransaction) << " measurements per transaction, rows "
        << "made before the clock starts. In-process: diddy-dbwriter's logic (diddy_dbwriter_logic) fed by a thread "
        << "that decodes measurement_t bytes and pushes them into the IngestQueue as fast as it can, the CommitLoop "
        << "writing them with its default settings; timed to the last commit. Over LCM: a real diddy-dbwriter, "
        << "diddy-bench publishing on DIDDY_MEASUREMENT at the rate of each step; lost = published minus distinct "
        << "seqs in the file.\n\n"
        << "| feed | measurements | s | measurements/s | vs raw SQLite | lost |\n|---|---:|---:|---:|---:|---:|\n";
    if (results.raw_sqlite) {
        const IngestRate& r = *results.raw_sqlite;
        out << "| raw SQLite, in diddy-bench (the limit) | " << count_text(r.measurements) << " | " << fixed(r.seconds, 2)
            << " | " << count_text(std::llround(r.per_second())) << " | 1.00× | " << r.lost << " |\n";
    }
    if (results.in_process_ingest) {
        const InProcessIngest& in = *results.in_process_ingest;
        out << "| diddy-dbwriter's logic in-process (batch " << in.batch << ", " << count_text(in.transactions)
            << " transactions; feed done in " << fixed(in.feed_seconds, 2) << " s) | "
            << count_text(in.rate.measurements) << " | " << fixed(in.rate.seconds, 2) << " | "
            << count_text(std::llround(in.rate.per_second())) << " | " << vs_raw(in.rate.per_second()) << " | "
            << in.rate.lost << " |\n";
    }
    const LcmIngestStep* best = highest_sustained(results.lcm_ingest);
    if (!results.lcm_ingest.empty()) {
        out << "| diddy-dbwriter over LCM, the highest step sustained (zero loss, kept pace) | "
            << (best ? count_text(best->stored) : "none") << " | " << (best ? fixed(best->publish_seconds, 2) : "")
            << " | " << (best ? count_text(std::llround(best->achieved_hz())) : "none sustained") << " | "
            << (best ? vs_raw(best->achieved_hz()) : "") << " | " << (best ? "0" : "") << " |\n";
    }
    out << "\n";
    if (!results.lcm_ingest.empty()) {
        out << "Over LCM, step by step (" << fixed(results.options.wb_step_seconds, 1)
            << " s of publishing each, a fresh dbwriter and file each). Kernel drops: RcvbufErrors of "
            << "/proc/net/snmp during the step (the namespace is the benchmark's own); writer gaps: seqs the "
            << "dbwriter never saw, of which its queue dropped (queue full: the writer behind); backlog: published "
            << "minus rows readable at the last publish, and drain: the time until all were; written: stored over "
            << "publishing plus draining; CPU: the dbwriter's, both threads, to the end of the drain wait. Sustained: "
            << "zero loss and drained within " << fixed(kPaceSlackSeconds * 1000, 0) << " ms (the writer kept pace; "
            << "its queues did not grow).\n\n"
            << "| asked (/s) | published | achieved (/s) | stored | lost | kernel drops | writer gaps / queue drops | "
            << "backlog at last publish | drain (ms) | written (/s) | dbwriter CPU (% of a core) | transactions | "
            << "sustained |\n"
            << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|\n";
        for (const auto& step : results.lcm_ingest) {
            out << "| " << count_text(std::llround(step.rate_hz)) << " | " << count_text(step.published)
                << (step.publish_failures ? " (" + count_text(step.publish_failures) + " failed)" : "") << " | "
                << count_text(std::llround(step.achieved_hz())) << " | " << count_text(step.stored) << " | "
                << (step.lost() == 0 ? "0" : "**" + count_text(step.lost()) + "**") << " | " << step.kernel_drops
                << " | " << step.writer.seq_gaps << " / " << step.writer.dropped << " | "
                << count_text(step.backlog_at_end) << " | " << fixed(step.drain_seconds * 1000, 0) << " | "
                << count_text(std::llround(step.written_hz())) << " | " << fixed(step.writer_cpu_percent, 0) << " | "
                << count_text(step.writer.transactions) << " | " << (step.sustained() ? "yes" : "**no**") << " |\n";
        }
        out << "\n";
    }
    std::vector<std::string> verdicts;
    if (results.in_process_ingest && results.raw_sqlite) {
        const double rate = results.in_process_ingest->rate.per_second();
        verdicts.push_back("in-process " + ratio(rate, raw) + " of raw, " + goal(rate >= raw / 2));
    }
    if (!results.lcm_ingest.empty() && results.raw_sqlite) {
        const double rate = best ? best->achieved_hz() : 0;
        verdicts.push_back("over LCM " + ratio(rate, raw) + " of raw at the highest sustained step, " +
                           goal(rate >= raw / 2));
        const LcmIngestStep* lossless = nullptr;
        for (const auto& step : results.lcm_ingest) {
            if (step.lost() == 0 && step.publish_failures == 0 && (!lossless || step.rate_hz > lossless->rate_hz)) {
                lossless = &step;
            }
        }
        verdicts.push_back("the highest step with zero loss " +
                           (lossless ? count_text(std::llround(lossless->rate_hz)) + "/s" : std::string("none")));
        bool writer_behind = false;
        for (const auto& step : results.lcm_ingest) writer_behind = writer_behind || step.writer.dropped > 0;
        verdicts.push_back(std::string("the dbwriter's queue ") +
                           (writer_behind ? "**dropped measurements** at some step" : "never dropped one"));
    }
    if (!verdicts.empty()) {
        out << "Goal: at least half of raw SQLite's rate with zero loss: ";
        for (std::size_t i = 0; i < verdicts.size(); ++i) out << (i ? "; " : "") << verdicts[i];
        out << ".\n\n";
    }
}

void commit_latency_section(std::ostream& out, const BenchResults& results) {
    if (results.commit_latency.empty()) return;
    out << "### Commit latency (µs)\n\n"
        << "From publishing a measurement (stamped with CLOCK_MONOTONIC) to diddy-bench receiving the "
        << "DIDDY_DB_COMMIT whose last_measurement_id covers its row: one hop to diddy-dbwriter, its transaction, one "
        << "hop back. " << fixed(results.options.wb_commit_seconds, 0) << " s per rate, a fresh dbwriter and file "
        << "each, the first " << kCommitWarmup << " not measured.\n\n"
        << "| rate (Hz) | published | stored | commits | measured | p50 | p99 | max |\n"
        << "|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const auto& c : results.commit_latency) {
        out << "| " << fixed(c.rate_hz, 0) << " | " << c.published << " | " << c.stored << " | " << c.commits << " | "
            << c.measured << (c.uncovered ? " (" + std::to_string(c.uncovered) + " rows no commit covered)" : "")
            << " | " << fixed(c.p50_us) << " | " << fixed(c.p99_us) << " | " << fixed(c.max_us) << " |\n";
    }
    out << "\n";
}

// The whiteboard step's floor: each part's p50 and p99, and what they add up to against the
// lockstep whiteboard step of the same run.
void whiteboard_step_section(std::ostream& out, const BenchResults& results) {
    if (!results.whiteboard_step) return;
    const WhiteboardStep& w = *results.whiteboard_step;
    const double steps = static_cast<double>(w.steps);
    out << "### The whiteboard step, part by part (µs)\n\n"
        << w.steps << " steps of two measurements (three loads each), the first " << kWbStepWarmup
        << " not measured, paced as lockstep paces them: the next step's are published as soon as the previous "
        << "step's DIDDY_DB_COMMIT has been read. Over LCM a real diddy-dbwriter (its defaults) on a fresh file; "
        << "in-process the writer's own logic on files of its own. It wrote " << w.writer.committed
        << " measurements in " << w.writer.transactions << " transactions (" << fixed(w.writer.transactions / steps, 2)
        << " a step), announced " << w.commits << " commits; " << w.timeouts << " steps timed out (100 ms); "
        << "in-process, " << fixed(w.handoff_transactions / steps, 2) << " transactions a step. The read ran on the "
        << "live file, which grew to " << w.file_rows << " measurements.\n\n"
        << "| part | how | measured | p50 | p99 | mean |\n|---|---|---:|---:|---:|---:|\n";
    auto row = [&](const std::string& part, const std::string& how, const PartFigures& f) {
        out << "| " << part << " | " << how << " | " << f.measured << " | " << fixed(f.p50_us) << " | "
            << fixed(f.p99_us) << " | " << fixed(f.mean_us) << " |\n";
    };
    auto inferred = [&](const std::string& part, const std::string& how, double p50) {
        out << "| " << part << " | " << how << " | | " << fixed(p50) << " | | |\n";
    };
    if (results.raw_lcm) {
        out << "| raw LCM hop, the baseline | `raw`, this run, 1 kHz | " << results.raw_lcm->measured << " | "
            << fixed(results.raw_lcm->p50_us) << " | " << fixed(results.raw_lcm->p99_us) << " | |\n";
    }
    row("(b) publish → the DB_COMMIT covering both arrives", "over LCM: hop in, the writer, hop back", w.round_trip);
    row("of (b), the steps one transaction took", "both measurements in one transaction", w.one_commit);
    row("of (b), the steps split in two", "the first measurement committed alone, then the second", w.split);
    row("the writer without the bus", "in-process: push of two → the CommitLoop's announce (its thread woken, the "
        "transaction)", w.handoff);
    row("(c) the transaction alone", "WhiteboardWriter, one thread: BEGIN, 2 measurements + 6 loads, 2 sensor_loss, "
        "COMMIT", w.transaction);
    row("of (c), the COMMIT", "the WAL write, synchronous NORMAL", w.commit);
    row("(d) the pathfinder's read", "WhiteboardSource::on_commit after each commit, live file", w.read);
    row("(d) on the finished file", "the same reads again once the writer has stopped: SQLite's page cache kept",
        w.finished_read);
    row("of that, the query", "WhiteboardReader::read_between alone, the finished file", w.query);
    row("(b) + (d), per step", "publish → read done, as the stepping thread sees it", w.step);
    // The hops from the steps the writer took in one transaction, as the in-process hand-off's all are.
    const double hops = w.one_commit.p50_us - w.handoff.p50_us;
    const double wake = w.handoff.p50_us - w.transaction.p50_us;
    const double own_wake = w.step.p50_us - w.round_trip.p50_us - w.read.p50_us;
    // A commit in between makes a reader's connection drop its page cache and read the pages anew.
    const double fresh_pages = w.read.p50_us - w.finished_read.p50_us;
    inferred("(a) + the hop back: two LCM hops", "p50 of (b) in one transaction − the writer without the bus" +
             (results.raw_lcm ? "; 2 × raw: " + fixed(2 * results.raw_lcm->p50_us) : std::string()), hops);
    const double split_share = w.round_trip.measured > 0 ? static_cast<double>(w.split.measured) / w.round_trip.measured : 0;
    const double split_cost = split_share * (w.split.p50_us - w.one_commit.p50_us);
    inferred("the split steps, spread over all", fixed(100 * split_share) + " % of the steps × (p50 split − p50 one)",
             split_cost);
    inferred("of (d), reading the pages anew after a commit", "p50 of (d) − (d) on the finished file", fresh_pages);
    inferred("the writer's thread woken", "p50 of the writer without the bus − (c)", wake);
    inferred("the reader's thread woken after the commit", "p50 of (b) + (d) − (b) − (d)", own_wake);
    // The lockstep step of the same run, direct and through the whiteboard.
    auto step_cost_us = [&](bool whiteboard) -> std::optional<double> {
        for (const auto& series : results.lockstep) {
            if (series.variant.whiteboard != whiteboard || !series.variant.in_host_delivery ||
                !series.variant.shared_thread || series.runs.empty()) {
                continue;
            }
            std::vector<double> costs;
            for (const auto& run : series.runs) {
                if (run.steps_per_wall_second() > 0) costs.push_back(1e6 / run.steps_per_wall_second());
            }
            return percentile(costs, 50);
        }
        return std::nullopt;
    };
    const auto whiteboard_step = step_cost_us(true), direct_step = step_cost_us(false);
    // A lockstep run's step is its wall time over its steps: a mean, so in that column.
    auto per_step = [&](const std::string& part, const std::string& how, double mean) {
        out << "| " << part << " | " << how << " | | | | " << fixed(mean) << " |\n";
    };
    if (whiteboard_step) {
        per_step("a lockstep step through the whiteboard", "`sim_lockstep_whiteboard`: wall / steps, median of the runs",
                 *whiteboard_step);
    }
    if (direct_step) per_step("a lockstep step, direct", "`sim_lockstep`: wall / steps, median of the runs", *direct_step);
    if (whiteboard_step && direct_step) {
        per_step("what the whiteboard adds to a step", "the two above's difference", *whiteboard_step - *direct_step);
    }
    const std::vector<std::pair<std::string, double>> parts = {
        {"the two LCM hops", hops}, {"the writer's thread woken", wake}, {"the transaction", w.transaction.p50_us},
        {"the pathfinder's read", w.read.p50_us}, {"the reader's thread woken", own_wake},
        {"the split steps", split_cost}};
    const auto largest = std::max_element(parts.begin(), parts.end(),
                                          [](const auto& a, const auto& b) { return a.second < b.second; });
    out << "\nThe largest part: **" << largest->first << "**, " << fixed(largest->second) << " µs of the "
        << fixed(w.step.p50_us) << " µs step (p50s). A run pays the mean: " << fixed(w.step.mean_us)
        << " µs a step here";
    if (whiteboard_step && direct_step) {
        out << ", against the " << fixed(*whiteboard_step - *direct_step) << " µs the whiteboard adds to a lockstep step";
    }
    out << ".\n\n";
}

void whiteboard_loop_section(std::ostream& out, const BenchResults& results) {
    if (!results.whiteboard_loop) return;
    const LoopLatencyReport& direct = results.whiteboard_loop->direct.loop;
    const LoopLatencyReport& board = results.whiteboard_loop->whiteboard.loop;
    const auto& writer = results.whiteboard_loop->whiteboard.writer;
    out << "### Whiteboard mode vs direct mode: sensor-to-actuator latency at 100 Hz, in real time (µs)\n\n"
        << "The sim_latency loop run twice back to back, " << fixed(results.options.latency_seconds, 0)
        << " s each: [pathfinder] source = \"direct\" (DIDDY_MEASUREMENT), then source = \"whiteboard\" with a "
        << "diddy-dbwriter (its defaults: commit as soon as the queue is drained) on a fresh database in the run "
        << "folder; the pathfinder reads the new rows after each DIDDY_DB_COMMIT. From the simulator's report, "
        << "as in sim_latency.\n\n"
        << "| pathfinder source | samples | p50 | p99 | max | lockstep timeouts | robot driving at the end |\n"
        << "|---|---:|---:|---:|---:|---:|---|\n";
    auto row = [&](const std::string& name, const LoopLatencyMeasurement& m) {
        out << "| " << name << " | " << m.loop.count << " | " << fixed(m.loop.p50_us) << " | " << fixed(m.loop.p99_us)
            << " | " << fixed(m.loop.max_us) << " | " << m.loop.lockstep_timeouts << " | "
            << (m.driving_at_end ? "yes" : "**no**") << " |\n";
    };
    row("direct", results.whiteboard_loop->direct);
    row("whiteboard, through diddy-dbwriter", results.whiteboard_loop->whiteboard);
    out << "| whiteboard minus direct | | " << fixed(board.p50_us - direct.p50_us) << " | "
        << fixed(board.p99_us - direct.p99_us) << " | " << fixed(board.max_us - direct.max_us) << " | | |\n\n"
        << "Goal: whiteboard p99 under 2 ms end to end (the thesis's pulse alone was 200 ms), "
        << goal(board.count > 0 && board.p99_us < 2000.0) << ".";
    if (writer) {
        out << " The dbwriter committed " << count_text(writer->committed) << " measurements in "
            << count_text(writer->transactions) << " transactions, lost " << writer->seq_gaps << ".";
    }
    out << "\n\n";
}

}  // namespace

void adaptation_section(std::ostream& out, const BenchResults& results) {
    if (!results.adaptation) return;
    const AdaptationMeasurement& adaptation = *results.adaptation;
    const double baseline_p50 = percentile(adaptation.baseline_ms, 50);
    const double baseline_p99 = percentile(adaptation.baseline_ms, 99);
    out << "### Self-adaptation in real time\n\n"
        << "Reaction: the rule `DIDDY_BATTERY[bench].volts < 10`, held 20 ms, stops command_log; it clears at 12 V "
           "and starts it again. Fire: from the end of the hold to the host's reply arriving; clear: from the "
           "battery's publishing to the reply. "
        << results.options.adaptation_triggers << " of each per check period. Baseline: the benchmark's own "
        << adaptation.baseline_ms.size() << " stop/start requests to that host, request to reply (ms).\n\n"
        << "| | p50 | p99 | max | p50 vs baseline | p99 vs baseline |\n|---|---:|---:|---:|---:|---:|\n"
        << "| baseline: a host request's round trip | " << fixed(baseline_p50, 2) << " | " << fixed(baseline_p99, 2)
        << " | " << fixed(percentile(adaptation.baseline_ms, 100), 2) << " | 1.00× | 1.00× |\n";
    bool fire_goal_met = true;
    for (const auto& reaction : adaptation.reaction) {
        for (const auto& [what, values] : {std::pair<const char*, const std::vector<double>&>{"fire", reaction.fire_ms},
                                           {"clear", reaction.clear_ms}}) {
            const double p50 = percentile(values, 50), p99 = percentile(values, 99);
            if (std::string(what) == "fire" && reaction.check_period_ms == 10) fire_goal_met = p99 < 20.0;
            out << "| " << what << ", check_period_ms = " << reaction.check_period_ms << " | " << fixed(p50, 2) << " | "
                << fixed(p99, 2) << " | " << fixed(percentile(values, 100), 2) << " | " << ratio(p50, baseline_p50)
                << " | " << ratio(p99, baseline_p99) << " |\n";
        }
    }
    out << "\nGoal: p99 under 20 ms beyond the hold (default check period): " << goal(fire_goal_met) << ".\n\n";
    if (adaptation.fallback_ms.empty()) return;
    out << "Sensor fallback (sensor-fallback.toml, simulator in real time, sensor A silent at 2 s, 300 ms hold), "
        << adaptation.fallback_ms.size() << " runs: from sensor A's last raw sample to mag_b's first measurement, "
           "as they arrive (ms): ";
    for (std::size_t i = 0; i < adaptation.fallback_ms.size(); ++i) {
        out << (i ? ", " : "") << fixed(adaptation.fallback_ms[i], 1) << " (" << fixed(adaptation.fallback_sim_ms[i], 0)
            << " of sim time)";
    }
    out << "; median **" << fixed(percentile(adaptation.fallback_ms, 50), 1)
        << " ms**. Goal: under 400 ms in every run: " << goal(percentile(adaptation.fallback_ms, 100) < 400.0) << ".\n\n";
}

namespace {

void hw_io_row(std::ostream& out, const std::string& what, double transactions, double write_reads, double bytes,
               const std::vector<double>& bits, double step_us) {
    double mean_bits = 0;
    for (const double b : bits) mean_bits += b;
    if (!bits.empty()) mean_bits /= static_cast<double>(bits.size());
    const double max_bits = percentile(bits, 100);
    out << "| " << what << " | " << fixed(transactions, 2) << " (" << fixed(write_reads, 2) << ") | " << fixed(bytes, 2);
    for (const double clock : {100e3, 400e3}) {
        out << " | " << fixed(bus_time_us(mean_bits, clock), 0) << " / " << fixed(bus_time_us(percentile(bits, 99), clock), 0)
            << " / " << fixed(bus_time_us(max_bits, clock), 0);
    }
    out << " | " << fixed(100.0 * bus_time_us(mean_bits, 100e3) / step_us, 1) << " % / "
        << fixed(100.0 * bus_time_us(max_bits, 100e3) / step_us, 1) << " % | "
        << fixed(100.0 * bus_time_us(mean_bits, 400e3) / step_us, 1) << " % / "
        << fixed(100.0 * bus_time_us(max_bits, 400e3) / step_us, 1) << " % |\n";
}

}  // namespace

void hw_io_section(std::ostream& out, const BenchResults& results) {
    if (!results.hw_io) return;
    const HwIoMeasurement& io = *results.hw_io;
    const double step_us = static_cast<double>(io.step_us);
    std::vector<double> both(io.sensors.bits.size());
    for (std::size_t i = 0; i < both.size(); ++i) both[i] = io.sensors.bits[i] + io.motors.bits[i];
    out << "### I2C traffic per control step (Raspberry Pi drivers, on the fakes)\n\n"
        << fixed(io.seconds, 0) << " s of a " << fixed(1e6 / step_us, 0) << " Hz control loop in simulated time ("
        << io.steps << " steps of " << fixed(step_us / 1000.0, 0)
        << " ms), in-process: each step Xloborg::read (MMA8452Q at 100 Hz, MAG3110 at 80 Hz, the driver's defaults) "
           "and one engine power and one tick of the ThunderBorg's motor driver (default settings: ramp, 100 ms "
           "refresh, 1 s checks), the power FORWARD (100, 100), ROTATE_LEFT (-100, 100), BREAKING (0, 0), "
           "ROTATE_RIGHT (100, -100) in turn, 2 s each; all on one FakeI2cBus, counted by its counters. Bus time "
           "by the I2C framing: START and STOP 1 bit each, the address byte 9 bits with its ACK, 9 bits per data "
           "byte, a write_read a repeated START and a second address byte more. Bus time and share of the step: "
           "mean / p99 / max over the steps.\n\n"
        << "| per step | transactions (write_reads) | data bytes | µs at 100 kHz | µs at 400 kHz | share at 100 kHz | "
           "share at 400 kHz |\n|---|---:|---:|---:|---:|---:|---:|\n";
    hw_io_row(out, "XLoBorg: both chips", io.sensors.transactions_per_step, io.sensors.write_reads_per_step,
              io.sensors.bytes_per_step, io.sensors.bits, step_us);
    hw_io_row(out, "ThunderBorg: motor driver", io.motors.transactions_per_step, io.motors.write_reads_per_step,
              io.motors.bytes_per_step, io.motors.bits, step_us);
    hw_io_row(out, "both", io.sensors.transactions_per_step + io.motors.transactions_per_step,
              io.sensors.write_reads_per_step + io.motors.write_reads_per_step,
              io.sensors.bytes_per_step + io.motors.bytes_per_step, both, step_us);
    const double worst_share = bus_time_us(percentile(both, 100), 100e3) / step_us;
    const double mean_share = bus_time_us(percentile(both, 50), 100e3) / step_us;
    out << "\nIs 100 Hz control with both sensors feasible on the Pi's default 100 kHz bus? On the wire, "
        << (worst_share < 1.0 ? "yes" : "**no**") << ": the median step needs " << fixed(100.0 * mean_share, 1)
        << " % of the " << fixed(step_us / 1000.0, 0) << " ms step, the busiest (the motor driver's 1 s check) "
        << fixed(100.0 * worst_share, 1) << " %. Not included: the kernel's per-transaction overhead on the Pi (the ioctl, the controller's "
           "interrupt, clock stretching), which is not measured here; multiply the transactions per step by it "
           "to add it.";
    if (io.io_errors > 0) out << " **" << io.io_errors << " I/O errors on the fakes: the figures are suspect.**";
    out << "\n\n";
}

void deadman_section(std::ostream& out, const BenchResults& results) {
    if (!results.deadman) return;
    const DeadmanMeasurement& deadman = *results.deadman;
    const double goal_ms = 300.0;
    const double p50 = percentile(deadman.reaction_ms, 50), p99 = percentile(deadman.reaction_ms, 99),
                 max = percentile(deadman.reaction_ms, 100);
    out << "### Motor deadman, real processes\n\n"
        << "One diddy-host with fake_world and the thunderborg driver on \"fake:robot\" (deadman_ms = "
        << deadman.deadman_ms << ", control_period_ms = " << deadman.control_period_ms << "). "
        << deadman.reaction_ms.size()
        << " trials: engine power (100, 100) on DIDDY_ENGINE_POWER at 100 Hz for about 300 ms, until "
           "DIDDY_FAKE_MOTORS shows both motors running, then none; from the last publish to the arrival of the "
           "first DIDDY_FAKE_MOTORS (published every 10 ms) with both motors at 0, wall clock (ms).\n\n"
        << "| reaction (ms) | p50 | p99 | max |\n|---|---:|---:|---:|\n"
        << "| last engine power → motors off | " << fixed(p50, 1) << " | " << fixed(p99, 1) << " | " << fixed(max, 1)
        << " |\n\n"
        << "Goal: under " << fixed(goal_ms, 0) << " ms (the 250 ms deadman plus a control period and a fake-world step) in every trial: "
        << goal(!deadman.reaction_ms.empty() && max < goal_ms) << ". The board's own failsafe tripped "
        << deadman.failsafe_trips << " times during the trials (the driver refreshes it every 100 ms: 0 expected).\n\n";
}

double mib(int64_t kib) { return static_cast<double>(kib) / 1024.0; }

void memory_row(std::ostream& out, const std::string& what, int64_t rss_kib, int64_t pss_kib, int64_t private_kib,
                const std::string& threads) {
    out << "| " << what << " | " << fixed(mib(rss_kib), 2) << " | " << fixed(mib(pss_kib), 2) << " | "
        << fixed(mib(private_kib), 2) << " | " << threads << " |\n";
}

void memory_row(std::ostream& out, const std::string& what, const ProcessMemory& memory) {
    memory_row(out, what, memory.status.rss_kib, memory.shared.pss_kib, memory.shared.private_kib,
               std::to_string(memory.status.threads));
}

void isolation_section(std::ostream& out, const BenchResults& results) {
    if (!results.isolation) return;
    const IsolationMeasurement& isolation = *results.isolation;
    const double goal_ms = 500.0;
    std::vector<double> total, to_failed, delay, load, start, beyond_delay;
    for (const auto& crash : isolation.crashes) {
        total.push_back(crash.to_active_ms);
        if (!crash.split()) continue;
        to_failed.push_back(crash.to_failed_ms);
        delay.push_back(crash.delay_ms);
        load.push_back(crash.load_ms);
        start.push_back(crash.start_ms);
        beyond_delay.push_back(crash.to_active_ms - crash.delay_ms);
    }
    auto row = [&](const std::string& what, const std::vector<double>& values) {
        if (values.empty()) return;
        out << "| " << what << " | " << values.size() << " | " << fixed(percentile(values, 50), 1) << " | "
            << fixed(percentile(values, 99), 1) << " | " << fixed(percentile(values, 100), 1) << " |\n";
    };
    out << "### Crash containment: an isolated component's restart\n\n"
        << "One diddy-host with crasher.so (the tests' crash component) isolated: `[crasher] isolated = true`, "
        << "`[crasher.isolation] restart_limit = " << isolation.restart_limit
        << ", restart_delay_ms = " << isolation.restart_delay_ms << ", stable_after_ms = " << isolation.stable_after_ms
        << "`, so that every crash counts as the first of its row and waits only the " << isolation.restart_delay_ms
        << " ms delay (no doubling, no limit reached). " << isolation.crashes.size()
        << " crashes, each about 300 ms after the last ACTIVE: diddy-bench publishes a command_t with x = 1 on "
           "TEST_CRASH (the crasher writes through a null pointer: SIGSEGV in its child host) and waits for the "
           "host's DIDDY_HOST_STATUS to show crasher ACTIVE with a new child_pid. Crash to ACTIVE = that entry's "
           "since_utime (the host's wall clock) minus the publish time (diddy-bench's wall clock, same machine). "
           "The parts are the host's own since_utime stamps of the states in between (it publishes a status on "
           "every change); their medians need not add up to the total's.\n\n"
        << "| crash → ACTIVE again (ms) | crashes | median | p99 | max |\n|---|---:|---:|---:|---:|\n";
    row("**crash command published → ACTIVE in a new child host**", total);
    row("published → FAILED (the command's trip, the segfault, the host noticing its child's end)", to_failed);
    row("FAILED → restart begins, INSTALLED (restart_delay_ms = " + std::to_string(isolation.restart_delay_ms) +
            " and its timer)",
        delay);
    row("INSTALLED → RESOLVED (spawn diddy-child-host, dlopen in it, construct)", load);
    row("RESOLVED → ACTIVE (restore the saved state, on_start)", start);
    row("everything but the restart delay (total − FAILED → INSTALLED)", beyond_delay);
    const bool met = !total.empty() && percentile(total, 100) < goal_ms;
    out << "\nGoal: ACTIVE again within " << fixed(goal_ms, 0) << " ms of the crash, every time: " << goal(met)
        << " (p99 " << fixed(percentile(total, 99), 1) << " ms, max " << fixed(percentile(total, 100), 1)
        << " ms). For context only: Nav2's bond timeout, after which a lifecycle manager counts a node as gone, "
           "is 4 s. The host reported " << isolation.restarts_reported << " restarts";
    if (!isolation.last_failure.empty()) out << "; the last failure: \"" << isolation.last_failure << "\"";
    out << ".\n\n";

    const IsolationMemory& memory = isolation.memory;
    const int64_t growth_rss = memory.in_process.status.rss_kib - memory.empty_host.status.rss_kib;
    const int64_t growth_pss = memory.in_process.shared.pss_kib - memory.empty_host.shared.pss_kib;
    const int64_t growth_private = memory.in_process.shared.private_kib - memory.empty_host.shared.private_kib;
    out << "Memory (MiB), each process read a second after its last change: VmRSS and threads from /proc/PID/status; "
           "Pss (a page shared by n processes counts 1/n in each: the libraries the child shares with its host and "
           "any other process split fairly) and private (Private_Clean + Private_Dirty: what would go with the "
           "process) from /proc/PID/smaps_rollup. The in-process figures are of a second diddy-host, started once "
           "the first had ended, before and after installing the same crasher.so in it (not isolated).\n\n"
        << "| process | VmRSS | Pss | private | threads |\n|---|---:|---:|---:|---:|\n";
    memory_row(out, "crasher's child host (diddy-child-host, after " + std::to_string(isolation.crashes.size()) +
                        " restarts)",
               memory.child);
    memory_row(out, "the diddy-host supervising it (no other component)", memory.supervisor);
    memory_row(out, "a second diddy-host, no component", memory.empty_host);
    memory_row(out, "the same with crasher.so installed in-process, ACTIVE", memory.in_process);
    memory_row(out, "**growth from installing it in-process**", growth_rss, growth_pss, growth_private,
               std::to_string(memory.in_process.status.threads - memory.empty_host.status.threads));
    out << "\nIsolated, the crasher costs its child host: " << fixed(mib(memory.child.shared.pss_kib), 2)
        << " MiB Pss (" << fixed(mib(memory.child.shared.private_kib), 2) << " MiB private, "
        << fixed(mib(memory.child.status.rss_kib), 2) << " MiB VmRSS); in-process it adds "
        << fixed(mib(growth_rss), 2) << " MiB of VmRSS (" << fixed(mib(growth_pss), 2)
        << " MiB Pss) to its host.\n\n";
}

std::string render_markdown(const BenchResults& results) {
    std::ostringstream out;
    out << "## diddy benchmark, " << results.started_at << "\n\n"
        << "On this machine, in a private network namespace (udpm, ttl=0, over lo). "
        << "Load average before: " << results.load_before << "; after: " << results.load_after << ".\n\n";
    hop_section(out, results);
    reload_section(out, results);
    footprint_section(out, results);
    limit_section(out, results);
    lockstep_section(out, results);
    batch_section(out, results);
    loop_latency_section(out, results);
    ingest_section(out, results);
    commit_latency_section(out, results);
    whiteboard_step_section(out, results);
    whiteboard_loop_section(out, results);
    adaptation_section(out, results);
    hw_io_section(out, results);
    deadman_section(out, results);
    isolation_section(out, results);
    for (const auto& [scenario, why] : results.failed) {
        out << "**" << scenario << " could not run:** " << why << "\n\n";
    }
    return out.str();
}

}  // namespace diddy::bench
