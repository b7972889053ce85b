#include "wb_step_scenario.hpp"

#include "bench_message.hpp"
#include "bus.hpp"
#include "commit_loop.hpp"
#include "ingest_queue.hpp"
#include "percentile.hpp"
#include "wall_clock.hpp"
#include "whiteboard_bench.hpp"
#include "whiteboard_reader.hpp"
#include "whiteboard_source.hpp"
#include "whiteboard_writer.hpp"

#include <diddy/channels.hpp>
#include <diddy/db_commit_t.hpp>

#include <array>
#include <chrono>
#include <condition_variable>
#include <mutex>
#include <numeric>
#include <optional>
#include <string>
#include <thread>

namespace diddy::bench {

namespace {

// A lockstep step's two measurements, as the loop's sensors send them: one a sensor each.
constexpr std::array<const char*, 2> kStepSensors = {"bench_magnetometer", "bench_accelerometer"};
constexpr auto kCommitTimeout = std::chrono::milliseconds(100);  // the simulator's lockstep timeout
// In-process nothing is lost: a commit that takes long (a checkpoint's fsync on a busy disk) is
// waited for and measured, and only one that never comes ends the scenario.
constexpr auto kInProcessTimeout = std::chrono::seconds(10);

diddy::measurement_t step_measurement(int64_t step, std::size_t sensor) {
    diddy::measurement_t message = make_whiteboard_measurement(step);
    message.sensor = kStepSensors[sensor];
    return message;
}

std::string encoded_bytes(const diddy::measurement_t& message) {
    std::string bytes(static_cast<std::size_t>(message.getEncodedSize()), '\0');
    message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
    return bytes;
}

double microseconds_between(std::chrono::steady_clock::time_point from, std::chrono::steady_clock::time_point to) {
    return std::chrono::duration<double, std::micro>(to - from).count();
}

// The newest commit seen, and when it came: what the stepping thread waits on.
class CommitWatch {
public:
    void arrived(int64_t last_id, int64_t n_measurements, std::string whiteboard_id, std::string database) {
        const auto now = std::chrono::steady_clock::now();
        {
            std::lock_guard lock(mutex_);
            latest_ = {last_id, static_cast<int32_t>(n_measurements), std::move(whiteboard_id), std::move(database)};
            arrived_ = now;
            ++count_;
        }
        changed_.notify_one();
    }
    // The first commit covering `id`, or none within `timeout`.
    std::optional<std::pair<pathfinder::Commit, std::chrono::steady_clock::time_point>> covering(
        int64_t id, std::chrono::milliseconds timeout) {
        std::unique_lock lock(mutex_);
        if (!changed_.wait_for(lock, timeout, [&] { return latest_.last_measurement_id >= id; })) {
            return std::nullopt;
        }
        return std::pair{latest_, arrived_};
    }
    int64_t count() const {
        std::lock_guard lock(mutex_);
        return count_;
    }

private:
    mutable std::mutex mutex_;
    std::condition_variable changed_;
    pathfinder::Commit latest_;
    std::chrono::steady_clock::time_point arrived_;
    int64_t count_ = 0;
};

// (b) and (d): a real diddy-dbwriter over LCM, the pathfinder's read after each commit.
void measure_over_lcm(const Workspace& workspace, const BenchPaths& paths, int port, WhiteboardStep& result) {
    const std::string url = lcm_url_for_port(port);
    const auto database = workspace.file("whiteboard.db");
    DbwriterProcess writer(paths, database, url, workspace.file("dbwriter.log"));
    pathfinder::WhiteboardSource source(database);
    CommitWatch watch;
    std::vector<double> round_trips, reads, steps, one_commit, split;
    {
        runtime::Bus bus(url);
        bus.subscribe<diddy::db_commit_t>(diddy::channel::db_commit, [&](const diddy::db_commit_t& commit) {
            watch.arrived(commit.last_measurement_id, commit.n_measurements, commit.whiteboard_id, commit.database);
        });
        bus.start();
        std::this_thread::sleep_for(std::chrono::milliseconds(200));  // subscribed on both sides
        int64_t covered = newest_measurement_id(database);           // a fresh file: 0
        for (int64_t step = 0; step < kWbSteps; ++step) {
            const int64_t commits_before = watch.count();
            const auto published = std::chrono::steady_clock::now();
            for (std::size_t sensor = 0; sensor < kStepSensors.size(); ++sensor) {
                const std::string bytes = encoded_bytes(step_measurement(step, sensor));
                bus.publish(diddy::channel::measurement, bytes.data(), bytes.size());
            }
            const auto commit = watch.covering(covered + static_cast<int64_t>(kStepSensors.size()), kCommitTimeout);
            if (!commit) {
                ++result.timeouts;
                covered = newest_measurement_id(database);  // go on from what is there
                continue;
            }
            covered = commit->first.last_measurement_id;
            const auto read_began = std::chrono::steady_clock::now();
            const pathfinder::CommitOutcome outcome = source.on_commit(commit->first, read_began);
            const auto read_ended = std::chrono::steady_clock::now();
            if (outcome.kind != pathfinder::CommitOutcome::Kind::read) {
                throw BenchError("wb_step: the pathfinder's reader could not read " + database.string() + ": " +
                                 outcome.message);
            }
            if (step < kWbStepWarmup) continue;
            round_trips.push_back(microseconds_between(published, commit->second));
            // Did the writer commit the step's first measurement alone, before the second was queued?
            (watch.count() - commits_before > 1 ? split : one_commit).push_back(round_trips.back());
            reads.push_back(microseconds_between(read_began, read_ended));
            steps.push_back(microseconds_between(published, read_ended));
        }
        result.commits = watch.count();
        bus.stop();
    }
    result.writer = writer.stop();
    result.steps = kWbSteps;
    result.file_rows = newest_measurement_id(database);
    result.round_trip = part_figures(round_trips);
    result.one_commit = part_figures(one_commit);
    result.split = part_figures(split);
    result.read = part_figures(reads);
    result.step = part_figures(steps);

    // The same read step by step over the finished file, which no commit changes any more (so
    // SQLite keeps its page cache between reads): the pathfinder's, then the query alone.
    const auto per_step = static_cast<int64_t>(kStepSensors.size());
    const std::string whiteboard_id = whiteboard::WhiteboardReader(database).whiteboard_id();
    pathfinder::WhiteboardSource finished(database);
    std::vector<double> finished_reads;
    for (int64_t step = 0; step < result.file_rows / per_step; ++step) {
        const pathfinder::Commit commit{(step + 1) * per_step, static_cast<int32_t>(per_step), whiteboard_id,
                                        database.string()};
        const auto began = std::chrono::steady_clock::now();
        const auto outcome = finished.on_commit(commit, began);
        if (step >= kWbStepWarmup) finished_reads.push_back(microseconds_between(began, std::chrono::steady_clock::now()));
        if (outcome.readings.size() != kStepSensors.size()) throw BenchError("wb_step: the reader read a step short");
    }
    result.finished_read = part_figures(finished_reads);
    whiteboard::WhiteboardReader reader(database);
    std::vector<double> queries;
    for (int64_t step = kWbStepWarmup; step < result.file_rows / per_step; ++step) {
        const auto began = std::chrono::steady_clock::now();
        const auto rows = reader.read_between(step * per_step, (step + 1) * per_step,
                                              pathfinder::WhiteboardSource::kMaxRowsPerRead);
        queries.push_back(microseconds_between(began, std::chrono::steady_clock::now()));
        if (rows.size() != kStepSensors.size()) throw BenchError("wb_step: the query read a step short");
    }
    result.query = part_figures(queries);
}

// In-process: the writer's hand-off (IngestQueue to the CommitLoop's thread) and its
// transaction, then announced back to this thread, without the bus.
void measure_handoff(const Workspace& workspace, WhiteboardStep& result) {
    dbwriter::WhiteboardWriter writer(workspace.file("handoff.db"), dbwriter::Synchronous::normal);
    dbwriter::IngestQueue queue;
    diddy::Refusals refusals;
    CommitWatch watch;
    dbwriter::CommitLoop loop(
        writer, queue, dbwriter::CommitLoopSettings{},
        [&](const diddy::db_commit_t& commit) {
            watch.arrived(commit.last_measurement_id, commit.n_measurements, commit.whiteboard_id, commit.database);
        },
        refusals, [] { return runtime::wall_utime(); });
    std::exception_ptr failure;
    std::thread writing([&] {
        try {
            loop.run();
        } catch (...) {
            failure = std::current_exception();
        }
    });
    std::vector<double> handoffs;
    int64_t covered = 0;
    for (int64_t step = 0; step < kWbSteps; ++step) {
        const auto pushed = std::chrono::steady_clock::now();
        for (std::size_t sensor = 0; sensor < kStepSensors.size(); ++sensor) queue.push(step_measurement(step, sensor));
        const auto commit = watch.covering(covered + static_cast<int64_t>(kStepSensors.size()), kInProcessTimeout);
        if (!commit) {
            queue.close();
            writing.join();  // then `failure` is safe to read
            if (failure) std::rethrow_exception(failure);
            throw BenchError("wb_step: the in-process CommitLoop announced no commit within 10 s");
        }
        covered = commit->first.last_measurement_id;
        if (step >= kWbStepWarmup) handoffs.push_back(microseconds_between(pushed, commit->second));
    }
    queue.close();
    writing.join();
    if (failure) std::rethrow_exception(failure);
    result.handoff = part_figures(handoffs);
    result.handoff_transactions = static_cast<int64_t>(loop.totals().transactions);
}

// (c): what commit_transaction and write() ask of the WhiteboardWriter for one step, on one thread.
void measure_transaction(const Workspace& workspace, WhiteboardStep& result) {
    dbwriter::WhiteboardWriter writer(workspace.file("transaction.db"), dbwriter::Synchronous::normal);
    std::vector<double> transactions, commits;
    for (int64_t step = 0; step < kWbSteps; ++step) {
        std::array<diddy::measurement_t, kStepSensors.size()> measurements;
        for (std::size_t sensor = 0; sensor < kStepSensors.size(); ++sensor) {
            measurements[sensor] = step_measurement(step, sensor);
        }
        const auto began = std::chrono::steady_clock::now();
        writer.begin();
        for (const auto& measurement : measurements) writer.insert(measurement);
        for (const auto& measurement : measurements) writer.save_loss(measurement.sensor, {step, step + 1, 0, 0});
        const auto committing = std::chrono::steady_clock::now();
        writer.commit();
        const auto ended = std::chrono::steady_clock::now();
        // As the CommitLoop does after announcing: SQLite's threshold, the queue empty.
        if (writer.wal_pages() >= 1000) writer.checkpoint();
        if (step < kWbStepWarmup) continue;
        transactions.push_back(microseconds_between(began, ended));
        commits.push_back(microseconds_between(committing, ended));
    }
    result.transaction = part_figures(transactions);
    result.commit = part_figures(commits);
}

}  // namespace

PartFigures part_figures(const std::vector<double>& samples_us) {
    const double total = std::accumulate(samples_us.begin(), samples_us.end(), 0.0);
    return {static_cast<int64_t>(samples_us.size()), percentile(samples_us, 50), percentile(samples_us, 99),
            samples_us.empty() ? 0.0 : total / static_cast<double>(samples_us.size())};
}

WhiteboardStep measure_whiteboard_step(const BenchPaths& paths, int port) {
    const Workspace workspace(paths, "wb_step");
    WhiteboardStep result;
    measure_over_lcm(workspace, paths, port, result);
    measure_handoff(workspace, result);
    measure_transaction(workspace, result);
    return result;
}

}  // namespace diddy::bench
