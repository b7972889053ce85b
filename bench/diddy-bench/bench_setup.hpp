#pragma once
// What every scenario needs: the options of the run, where the binaries are, and a folder
// of its own for its config, its hosts' logs and its components' reports.

#include <toml++/toml.h>

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace diddy::bench {

// A scenario could not run (a host did not start, a request was refused, a file is missing).
class BenchError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct BenchOptions {
    int64_t messages = 10000;     // measured per hop, over all rounds
    int rounds = 5;               // the hops take turns this many times, so that a busy spell
                                  // of the machine falls on all of them, not on one
    int64_t warmup = 100;         // sent before each round's, not measured (first-message costs)
    double rate_hz = 1000;        // of every sender
    int reloads = 100;
    std::chrono::milliseconds pause_between_reloads{10};
    double idle_seconds = 10;     // the footprint's CPU window
    int lockstep_runs = 5;        // prototype runs in lockstep, each in a fresh host
    std::string estimator = "fused";  // the pathfinder's in the simulation loop's scenarios
    double latency_seconds = 20;  // the real-time loop's window
    int first_port = 7690;        // each scenario takes its own port from here on
    // The whiteboard scenarios:
    int64_t wb_measurements = 300000;  // written by raw SQLite and by the in-process feed
    std::vector<double> wb_rates = {5000, 10000, 20000, 40000, 80000, 120000, 160000};  // LCM ingest steps, per second
    double wb_step_seconds = 3;        // each step's publishing
    std::vector<double> wb_commit_rates = {100, 1000};  // commit latency, per second
    double wb_commit_seconds = 5;      // each rate's window
    // Self-adaptation:
    int adaptation_triggers = 200;     // fires (and as many clears) per check period
    int fallback_runs = 5;             // real-time sensor fallbacks, each in a fresh host
    // The Raspberry Pi's drivers on the fakes:
    double hw_io_seconds = 60;         // simulated control loop of hw_io
    int deadman_trials = 100;          // deadman reactions timed
    // Crash containment:
    int crashes = 50;                  // segfaults of the isolated crasher, each restarted

    int64_t messages_per_round() const { return (messages + rounds - 1) / rounds; }
};

struct BenchPaths {
    std::filesystem::path build;       // the build directory: bin/, components/, bench/components/
    std::filesystem::path work;        // build/bench/runs: one folder per scenario
    std::filesystem::path diddy_host() const { return build / "bin" / "diddy-host"; }
    std::filesystem::path bench_component(const std::string& name) const {
        return build / "bench" / "components" / (name + ".so");
    }
    std::filesystem::path component(const std::string& name) const { return build / "components" / (name + ".so"); }
    // The hardware drivers and the fakes: build/components/hw/, build/components/fakes/.
    std::filesystem::path hw_component(const std::string& name) const {
        return build / "components" / "hw" / (name + ".so");
    }
    std::filesystem::path fake_component(const std::string& name) const {
        return build / "components" / "fakes" / (name + ".so");
    }
};

// udpm on 239.255.76.67 with ttl=0, so no packet leaves the machine.
std::string lcm_url_for_port(int port);

// A scenario's folder, emptied at the start so that no report of an earlier run is read.
class Workspace {
public:
    Workspace(const BenchPaths& paths, const std::string& scenario);
    std::filesystem::path file(const std::string& name) const { return directory_ / name; }
    // Writes config.toml (a [host] table and one table per instance) and returns its path.
    std::filesystem::path write_config(const toml::table& config) const;

private:
    std::filesystem::path directory_;
};

// The whole of `file` ("" when it cannot be read): a log, a report.
std::string contents_of(const std::filesystem::path& file);

// Waits until `file` exists; throws BenchError after `timeout`.
void wait_for_file(const std::filesystem::path& file, std::chrono::milliseconds timeout, const std::string& what);

}  // namespace diddy::bench
