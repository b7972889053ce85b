#include "wb_ingest_scenario.hpp"

#include "commit_loop.hpp"
#include "wall_clock.hpp"

#include <diddy/wire_check.hpp>
#include "ingest_queue.hpp"
#include "whiteboard_writer.hpp"

#include <chrono>
#include <string>
#include <thread>
#include <vector>

namespace diddy::bench {

InProcessIngest measure_in_process_ingest(const BenchPaths& paths, const BenchOptions& options) {
    const Workspace workspace(paths, "wb_ingest");
    const auto database = workspace.file("whiteboard.db");
    const int64_t count = options.wb_measurements;
    std::vector<std::string> encoded;
    encoded.reserve(static_cast<std::size_t>(count));
    for (int64_t seq = 0; seq < count; ++seq) {
        const diddy::measurement_t message = make_whiteboard_measurement(seq);
        std::string bytes(static_cast<std::size_t>(message.getEncodedSize()), '\0');
        message.encode(bytes.data(), 0, static_cast<int>(bytes.size()));
        encoded.push_back(std::move(bytes));
    }

    InProcessIngest result;
    {
        dbwriter::WhiteboardWriter writer(database, dbwriter::Synchronous::normal);
        dbwriter::IngestQueue queue(static_cast<std::size_t>(count));
        const dbwriter::CommitLoopSettings settings;
        result.batch = settings.batch;
        diddy::Refusals refusals;
        dbwriter::CommitLoop loop(
            writer, queue, settings, [&](const diddy::db_commit_t&) { ++result.commits_announced; }, refusals,
            [] { return runtime::wall_utime(); });
        int64_t refused = 0;
        const auto began = std::chrono::steady_clock::now();
        std::thread feed([&] {
            for (const auto& bytes : encoded) {  // what main.cpp's on_measurement does
                diddy::measurement_t measurement{};
                if (!diddy::wire::decode(bytes.data(), bytes.size(), measurement) ||
                    !queue.push(std::move(measurement))) {
                    ++refused;
                }
            }
            result.feed_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
            queue.close();
        });
        try {
            loop.run();
        } catch (...) {
            queue.close();
            feed.join();
            throw;
        }
        feed.join();
        result.rate.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
        result.transactions = static_cast<int64_t>(loop.totals().transactions);
    }
    result.rate.measurements = distinct_seqs(database);
    result.rate.lost = count - result.rate.measurements;  // refused pushes included
    return result;
}

}  // namespace diddy::bench
