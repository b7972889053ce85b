// diddy-dbwriter: the one process that writes the SQLite whiteboard. It takes every
// measurement_t on DIDDY_MEASUREMENT, and every task_event_t on DIDDY_TASK_EVENT (the
// dispatcher's tasks), into the database with group commit, and after every commit announces
// on DIDDY_DB_COMMIT what is now readable, and in which whiteboard.
//
//   diddy-dbwriter [--database FILE] [--synchronous normal|full] [--batch N] [--pulse-ms MS]
//                  [--keep-rows N] [--keep-seconds S] [--lcm-url URL] [--log-level L]
//
// Its status (file, rows written, rate, loss, last commit) goes out on DIDDY_DBWRITER_STATUS
// at 1 Hz, so `diddy-ctl list` shows it. SIGINT/SIGTERM: commits what is queued, announces
// it, exits 0 and removes its lock file. A second writer on the same file, or a file it
// cannot write, is refused with one line and a non-zero exit.

#include "bus.hpp"
#include "command_line.hpp"
#include "commit_loop.hpp"
#include "ingest_queue.hpp"
#include "lcm_url.hpp"
#include "termination_signals.hpp"
#include "wall_clock.hpp"
#include "whiteboard_writer.hpp"
#include "writer_lock.hpp"
#include "writer_status.hpp"

#include <diddy/channels.hpp>
#include <diddy/robot_name.hpp>
#include <diddy/host_request_t.hpp>
#include <diddy/log_throttle.hpp>
#include <diddy/measurement_t.hpp>
#include <diddy/task_event_t.hpp>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace diddy;
using namespace diddy::dbwriter;

namespace {

// Waits for a termination signal (or SIGUSR1, the writer thread's failure) for up to 50 ms.
int wait_a_moment(const sigset_t& signals) {
    const timespec moment{0, 50'000'000};
    const int signal = sigtimedwait(&signals, nullptr, &moment);
    return signal > 0 ? signal : 0;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"diddy-dbwriter: writes every measurement on DIDDY_MEASUREMENT and every task event on "
                 "DIDDY_TASK_EVENT into the SQLite whiteboard and announces each commit on DIDDY_DB_COMMIT"};
    std::string database = "diddy-whiteboard.db", lcm_url, synchronous = "normal", log_level = "info";
    CommitLoopSettings settings;
    app.add_option("--database", database, "the whiteboard file, created when missing")->capture_default_str();
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    app.add_option("--synchronous", synchronous,
                   "SQLite synchronous: normal (a power cut may lose the last commits, never corrupts) "
                   "or full (every commit on disk before it is announced)")
        ->check(CLI::IsMember({"normal", "full"}))
        ->capture_default_str();
    app.add_option("--batch", settings.batch, "most measurements in one transaction")
        ->check(CLI::PositiveNumber)
        ->capture_default_str();
    app.add_option("--pulse-ms", settings.pulse_ms,
                   "commit every MS milliseconds (the thesis's pulse was 200) instead of as soon as the queue "
                   "is drained; 0 = as soon as drained")
        ->check(CLI::NonNegativeNumber)
        ->capture_default_str();
    app.add_option("--keep-rows", settings.keep_rows, "keep only the newest N measurements (0 = all)")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--keep-seconds", settings.keep_seconds,
                   "keep only the measurements of the last S seconds: of the wall clock, or of simulated time "
                   "for measurements stamped with it (0 = all)")
        ->check(CLI::Range(int64_t{0}, int64_t{10} * 365 * 24 * 3600));  // up to ten years
    app.add_option("--log-level", log_level, "trace, debug, info, warn, error")
        ->check(CLI::IsMember({"trace", "debug", "info", "warn", "error", "critical", "off"}))
        ->capture_default_str();
    if (auto exit_code = runtime::parse_command_line(app, argc, argv)) return *exit_code;

    spdlog::set_default_logger(spdlog::stderr_color_mt("dbwriter"));
    spdlog::set_pattern("%H:%M:%S.%e %^%-5l%$ [dbwriter] %v");
    spdlog::set_level(spdlog::level::from_str(log_level));
    // SIGINT and SIGTERM end the writer; SIGUSR1 is how the writer thread says it failed.
    const sigset_t signals = runtime::block_termination_signals(SIGUSR1);

    // Resolved as the file system does: two spellings of one file (a symlink, `..`) are one
    // whiteboard, with one lock.
    std::error_code unresolved;
    fs::path file = fs::weakly_canonical(fs::absolute(database), unresolved);
    if (unresolved) file = fs::absolute(database).lexically_normal();
    std::cout << "diddy-dbwriter: whiteboard " << file.string() << std::endl;

    std::unique_ptr<WriterLock> lock;
    std::unique_ptr<WhiteboardWriter> writer;
    std::unique_ptr<runtime::Bus> bus;
    try {
        lock = std::make_unique<WriterLock>(file);
        writer = std::make_unique<WhiteboardWriter>(file, synchronous == "full" ? Synchronous::full : Synchronous::normal);
        // Deep queues: a writer that falls behind for a moment must not lose measurements.
        bus = std::make_unique<runtime::Bus>(runtime::with_receive_buffer(lcm_url), 100000);
    } catch (const std::exception& error) {
        std::cerr << "diddy-dbwriter: " << error.what() << std::endl;
        return 1;
    }

    IngestQueue queue;
    std::unique_ptr<CommitLoop> loop;
    std::unique_ptr<WriterStatus> status;
    try {
        loop = std::make_unique<CommitLoop>(
            *writer, queue, settings,
            [&](const db_commit_t& commit) {
                if (bus->publish(channel::db_commit, commit) != 0) spdlog::warn("could not publish {}", channel::db_commit);
                status->after_commit();
            },
            bus->refusals(), [] { return runtime::wall_utime(); });
        status = std::make_unique<WriterStatus>(*bus, *loop, queue, *writer, settings);
    } catch (const std::exception& error) {
        std::cerr << "diddy-dbwriter: " << error.what() << std::endl;
        return 1;
    }
    std::string failure;
    std::thread writer_thread([&] {
        try {
            loop->run();
        } catch (const std::exception& error) {
            failure = error.what();
            kill(getpid(), SIGUSR1);
        }
    });
    // Every robot's: a named robot's sensor is stored as ROBOT/SENSOR (docs/whiteboard.md).
    const auto measurements = bus->subscribe_family<measurement_t>(
        channel::measurement, [&](const std::string& from, measurement_t measurement) {
            if (const auto robot = channel::robot_of(from, channel::measurement); robot && !robot->empty()) {
                measurement.sensor = *robot + "/" + measurement.sensor;
            }
            if (!queue.push(std::move(measurement))) {
                const uint64_t count = queue.dropped();
                if (worth_logging(count)) {
                    spdlog::warn("the writer is behind: dropped a measurement, queue full ({} dropped so far)", count);
                }
            }
        });
    // The dispatcher's: it sends each event again until a commit announces it stored, so a
    // dropped one is only late.
    const auto task_events = bus->subscribe<task_event_t>(channel::task_event, [&](const task_event_t& event) {
        if (!queue.push(event)) {
            const uint64_t count = queue.dropped_task_events();
            if (worth_logging(count)) {
                spdlog::warn("the writer is behind: dropped task event {} of task {}, queue full ({} dropped so far; "
                             "the dispatcher sends it again)",
                             event.event_id, event.task_id, count);
            }
        }
    });
    // `diddy-ctl list` asks every host; the writer answers with its status, from the main
    // thread within 50 ms: a flood of requests makes at most 20 statuses a second, and the
    // bus thread goes on taking measurements.
    std::atomic<bool> asked{false};
    const auto requests = bus->subscribe<host_request_t>(channel::host_request, [&](const host_request_t& request) {
        if (request.verb == "list" && request.host.empty()) asked = true;
    });
    bus->start();
    spdlog::info("writing {} (whiteboard {}, pid {}, synchronous {}, batch {}, {}); measurements from {} and task "
                 "events from {} on {}",
                 file.string(), writer->whiteboard_id(), getpid(), synchronous, settings.batch,
                 settings.pulse_ms > 0 ? "commit every " + std::to_string(settings.pulse_ms) + " ms"
                                       : std::string("commit when drained"),
                 channel::measurement, channel::task_event, bus->url());
    status->publish();

    int signal = 0;
    auto heartbeat = std::chrono::steady_clock::now();
    while ((signal = wait_a_moment(signals)) == 0) {
        const auto now = std::chrono::steady_clock::now();
        if (asked.exchange(false) || now - heartbeat >= std::chrono::seconds(1)) {
            heartbeat = now;
            status->publish();
        }
    }
    if (signal != SIGUSR1) spdlog::info("{}: committing what is queued", strsignal(signal));
    bus->unsubscribe(measurements);  // no measurement is being queued now, nor will be
    bus->unsubscribe(task_events);
    queue.close();
    writer_thread.join();
    status->publish(true);
    bus->unsubscribe(requests);
    bus->stop();
    if (!failure.empty()) {
        spdlog::error("{}", failure);
        return 1;
    }
    const CommitLoopTotals totals = loop->totals();
    const uint64_t malformed = bus->refusals().total();
    spdlog::info("committed {} measurements in {} transactions; lost {} (seq gaps), {} refused, {} dropped, "
                 "{} deleted by retention; last id {}; {} task events, the last {}",
                 totals.measurements, totals.transactions, totals.lost, malformed, queue.dropped(), totals.deleted,
                 writer->last_measurement_id(), totals.task_events, totals.last_task_event_id);
    return 0;
}
