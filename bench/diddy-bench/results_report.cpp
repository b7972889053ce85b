#include "results_report.hpp"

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

}  // namespace

std::string render_markdown(const BenchResults& results) {
    std::ostringstream out;
    out << "## diddy benchmark, " << results.started_at << "\n\n"
        << "On this machine, in a private network namespace (udpm, ttl=0, over lo). "
        << "Load average before: " << results.load_before << "; after: " << results.load_after << ".\n\n";
    hop_section(out, results);
    reload_section(out, results);
    footprint_section(out, results);
    for (const auto& [scenario, why] : results.failed) {
        out << "**" << scenario << " could not run:** " << why << "\n\n";
    }
    return out.str();
}

}  // namespace diddy::bench
