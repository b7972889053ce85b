#pragma once
// A commit loop on a fresh whiteboard, its announcements collected and its wall clock set by
// hand: the dbwriter's tests of what CommitLoop writes and announces.

#include "commit_loop.hpp"
#include "temporary_directory.hpp"
#include "test_helpers.hpp"

#include <diddy/db_commit_t.hpp>
#include <diddy/refusals.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

constexpr int64_t kSecond = 1'000'000;
constexpr int64_t kStart = 1700000000LL * kSecond;  // 2023-11-14 22:13:20 UTC

struct CommitLoopFixture {
    TemporaryDirectory directory;
    std::filesystem::path file = directory.path / "whiteboard.db";
    diddy::dbwriter::WhiteboardWriter writer{file, diddy::dbwriter::Synchronous::normal};
    diddy::dbwriter::IngestQueue queue;
    std::vector<diddy::db_commit_t> announced;
    diddy::Refusals refusals;
    int64_t wall_now = kStart + 1000;  // the writer's wall clock, by hand

    diddy::dbwriter::CommitLoop make_loop(diddy::dbwriter::IngestQueue& from,
                                          diddy::dbwriter::CommitLoopSettings settings = {}) {
        return diddy::dbwriter::CommitLoop(
            writer, from, settings, [&](const diddy::db_commit_t& commit) { announced.push_back(commit); }, refusals,
            [&] { return wall_now; });
    }
    void run(diddy::dbwriter::CommitLoopSettings settings = {}) { make_loop(queue, settings).run(); }
    int64_t count(const std::string& sql) { return query_int(writer.handle(), sql); }
};
