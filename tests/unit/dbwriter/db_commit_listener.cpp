// db-commit-listener: prints every db_commit_t on DIDDY_DB_COMMIT, one line each, flushed
// at once, so that a test knows the last commit announced before it killed the writer.
//
//   db-commit-listener [--output FILE]      (SIGINT/SIGTERM ends it)
//
// Line: "last_measurement_id n_measurements lost_total utime"

#include "bus.hpp"
#include "termination_signals.hpp"

#include <diddy/channels.hpp>
#include <diddy/db_commit_t.hpp>

#include <CLI/CLI.hpp>

#include <csignal>
#include <cstdio>
#include <iostream>

using namespace diddy;

int main(int argc, char** argv) {
    CLI::App app{"db-commit-listener: prints every db_commit_t as a line"};
    std::string output_path, lcm_url;
    app.add_option("--output", output_path, "append to FILE instead of standard output");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL)");
    CLI11_PARSE(app, argc, argv);

    FILE* out = stdout;
    if (!output_path.empty() && (out = std::fopen(output_path.c_str(), "a")) == nullptr) {
        std::cerr << "db-commit-listener: cannot write " << output_path << "\n";
        return 1;
    }
    const sigset_t signals = diddy::runtime::block_termination_signals();

    std::unique_ptr<runtime::Bus> bus;
    try {
        bus = std::make_unique<runtime::Bus>(lcm_url);
    } catch (const runtime::BusError& error) {
        std::cerr << "db-commit-listener: " << error.what() << "\n";
        return 1;
    }
    bus->subscribe(channel::db_commit, [&](const std::string&, const void* data, std::size_t size) {
        db_commit_t commit{};
        if (commit.decode(data, 0, static_cast<int>(size)) < 0) return;
        std::fprintf(out, "%lld %d %lld %lld\n", static_cast<long long>(commit.last_measurement_id),
                     commit.n_measurements, static_cast<long long>(commit.lost_total),
                     static_cast<long long>(commit.utime));
        std::fflush(out);
    });
    bus->start();
    diddy::runtime::wait_for_termination(signals);
    bus->stop();
    if (out != stdout) std::fclose(out);
    return 0;
}
