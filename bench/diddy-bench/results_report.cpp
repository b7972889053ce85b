#include "results_report.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace diddy::bench {

namespace {

std::string fixed(double value, int decimals = 1) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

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
    if (!results.raw_lcm && !results.one_host && !results.two_hosts) return;
    out << "### Bus hop, one way (µs)\n\n"
        << "Publish call to handler entry, `measurement_t` stamped with CLOCK_MONOTONIC, "
        << results.options.messages << " messages measured per hop at " << fixed(results.options.rate_hz, 0)
        << " Hz, in " << results.options.rounds << " rounds in which the three hops take turns (each round "
        << results.options.warmup << " unmeasured first). Ratios are against the raw LCM hop of this run.\n\n"
        << "| hop | measured | lost | p50 | p99 | max | p50 vs raw | p99 vs raw |\n"
        << "|---|---:|---:|---:|---:|---:|---:|---:|\n";
    hop_row(out, "raw LCM: two `lcm_t`, no host (baseline)", results.raw_lcm, results.raw_lcm);
    hop_row(out, "two components in one host", results.one_host, results.raw_lcm);
    hop_row(out, "two hosts (two processes)", results.two_hosts, results.raw_lcm);
    out << "\n";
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

void lockstep_section(std::ostream& out, const BenchResults& results) {
    if (results.lockstep.empty()) return;
    out << "### The prototype run in lockstep\n\n"
        << "A fresh diddy-host per run with the loop (magnetometer, accelerometer, pathfinder, robot, simulator; "
        << "sim time on, [simulator] rate = 0, " << kStepMs << " ms steps), the robot sent from (1, 1) facing 90 to "
        << "(2.5, 3.5) by a GOTO on DIDDY_COMMAND. Wall: GOTO sent to the physical state that shows the route over "
        << "(no destination, STOPPED, velocity ~0), as `diddy-ctl goto --wait` sees it, diddy-bench's socket on the "
        << "bus throughout; sim: that state's utime minus the first one's after the GOTO. Distances at arrival, from "
        << "(2.5, 3.5); the loop's latency is the simulator's, in lockstep.\n\n"
        << "| run | wall (s) | sim (s) | speed-up | sim steps per wall s | true distance (m) | estimate distance (m) | "
        << "lockstep timeouts | loop p50 / p99 (µs) |\n"
        << "|---:|---:|---:|---:|---:|---:|---:|---:|---:|\n";
    std::vector<double> speed_ups;
    for (std::size_t run = 0; run < results.lockstep.size(); ++run) {
        const LockstepRun& r = results.lockstep[run];
        speed_ups.push_back(r.speed_up());
        out << "| " << run + 1 << " | " << fixed(r.wall_s, 3) << " | " << fixed(r.sim_s, 2) << " | "
            << fixed(r.speed_up()) << "× | " << fixed(r.steps_per_wall_second(), 0) << " | "
            << (r.truth_distance_m < 0 ? "unknown" : fixed(r.truth_distance_m, 3)) << " | "
            << fixed(r.estimate_distance_m, 3) << " | " << r.loop.lockstep_timeouts << " | " << fixed(r.loop.p50_us, 0)
            << " / " << fixed(r.loop.p99_us, 0) << " |\n";
    }
    const double median = percentile(speed_ups, 50);
    const auto [slowest, fastest] = std::minmax_element(speed_ups.begin(), speed_ups.end());
    out << "\nSpeed-up over " << speed_ups.size() << " runs: median **" << fixed(median) << "×** (min "
        << fixed(*slowest) << "×, max " << fixed(*fastest)
        << "×); goal: at least 50×, " << goal(median >= 50.0) << ".\n\n";
}

void loop_latency_section(std::ostream& out, const BenchResults& results) {
    if (!results.loop_latency) return;
    const LoopLatencyMeasurement& latency = *results.loop_latency;
    const LoopLatencyReport& loop = latency.loop;
    out << "### Sensor-to-actuator latency at 100 Hz, in real time (µs)\n\n"
        << "The same loop with sim time on and [simulator] rate = 1.0 (a " << kStepMs
        << " ms step of wall time, both sensors sampled every step), the robot driving to (2.5, 3.5): from the "
        << "simulator publishing a step's raw samples to the first engine power carrying their utime, through "
        << kLoopHops << " bus hops (raw sample → magnetometer / accelerometer → pathfinder → robot → simulator). "
        << "The simulator measures from its start to its stop; diddy-bench is off the bus for the "
        << fixed(latency.window_s, 1) << " s after the GOTO was taken.\n\n"
        << "| path | samples | p50 | p99 | max |\n|---|---:|---:|---:|---:|\n"
        << "| the loop (the simulator's report) | " << loop.count << " | " << fixed(loop.p50_us) << " | "
        << fixed(loop.p99_us) << " | " << fixed(loop.max_us) << " |\n";
    if (results.raw_lcm) {
        const HopSummary& raw = *results.raw_lcm;
        out << "| raw LCM hop, this run's baseline (" << fixed(results.options.rate_hz, 0) << " Hz) | "
            << raw.measured << " | " << fixed(raw.p50_us) << " | " << fixed(raw.p99_us) << " | " << fixed(raw.max_us)
            << " |\n"
            << "| " << kLoopHops << " × the raw hop (a sum, for scale) | | " << fixed(kLoopHops * raw.p50_us) << " | "
            << fixed(kLoopHops * raw.p99_us) << " | |\n";
    }
    out << "\nLoop p50 vs " << kLoopHops << " × raw hop p50: "
        << (results.raw_lcm ? ratio(loop.p50_us, kLoopHops * results.raw_lcm->p50_us) : "n/a (run `raw` too)")
        << ". Goal: p99 under 1 ms, " << goal(loop.count > 0 && loop.p99_us < 1000.0)
        << ". Lockstep timeouts " << loop.lockstep_timeouts << ", clamped powers " << loop.clamped_powers
        << "; robot still driving at the end of the window: " << (latency.driving_at_end ? "yes" : "**no**")
        << ".\n\n";
}

}  // namespace

std::string render_markdown(const BenchResults& results) {
    std::ostringstream out;
    out << "## diddy benchmark, " << results.started_at << "\n\n"
        << "On this machine, in a private network namespace (udpm, ttl=0, over lo). "
        << "Load average before: " << results.load_before << "; after: " << results.load_after << ".\n\n";
    hop_section(out, results);
    reload_section(out, results);
    footprint_section(out, results);
    lockstep_section(out, results);
    loop_latency_section(out, results);
    for (const auto& [scenario, why] : results.failed) {
        out << "**" << scenario << " could not run:** " << why << "\n\n";
    }
    return out.str();
}

}  // namespace diddy::bench
