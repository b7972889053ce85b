// The pathfinder's whiteboard source against real whiteboards written by diddy-dbwriter's
// own WhiteboardWriter: only its own whiteboard's commits, a cursor that moves only over
// rows that are there, and a reload that skips no row and reads none twice.

#include "whiteboard_source.hpp"
#include "whiteboard_writer.hpp"

#include <diddy/measurement_t.hpp>

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <string>

using namespace diddy::pathfinder;
namespace fs = std::filesystem;

namespace {

struct Scratch {
    fs::path path = fs::temp_directory_path() / ("diddy-wb-source-" + std::to_string(std::random_device{}()));
    Scratch() { fs::create_directories(path); }
    ~Scratch() { fs::remove_all(path); }
};

// A whiteboard and its writer; write() commits `count` measurements and returns the commit
// diddy-dbwriter would announce.
struct Board {
    fs::path file;
    diddy::dbwriter::WhiteboardWriter writer;
    int64_t seq = 0;

    explicit Board(fs::path at) : file(std::move(at)), writer(file, diddy::dbwriter::Synchronous::normal) {}

    Commit write(int count, const std::string& sensor = "magnetometer") {
        writer.begin();
        int64_t last = 0;
        for (int i = 0; i < count; ++i) {
            diddy::measurement_t measurement{};
            measurement.utime = 1'000'000 + ++seq * 10'000;
            measurement.sensor = sensor;
            measurement.seq = seq;
            measurement.loads = {{"bearing", static_cast<double>(seq)}};
            measurement.n_loads = 1;
            last = writer.insert(measurement);
        }
        writer.commit();
        return {last, count, writer.whiteboard_id(), file.string()};
    }
};

std::vector<int64_t> seqs(const CommitOutcome& outcome) {
    std::vector<int64_t> read;
    for (const auto& reading : outcome.readings) read.push_back(reading.seq);
    return read;
}

}  // namespace

TEST_CASE("whiteboard: a fresh source starts at the first commit it sees and reads each row once", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    board.write(5);  // an earlier run's rows
    WhiteboardSource source(board.file);
    const CommitOutcome first = source.on_commit(board.write(2));
    CHECK(first.kind == CommitOutcome::Kind::read);
    CHECK(first.started);
    CHECK(seqs(first) == std::vector<int64_t>{6, 7});
    const CommitOutcome second = source.on_commit(board.write(3));
    CHECK_FALSE(second.started);
    CHECK(seqs(second) == std::vector<int64_t>{8, 9, 10});
    CHECK(seqs(source.on_commit({10, 3, board.writer.whiteboard_id(), board.file.string()})).empty());  // again
    CHECK(source.cursor()->last_read_id == 10);
}

TEST_CASE("whiteboard: another whiteboard's commits are ignored, with the reason", "[whiteboard]") {
    Scratch scratch;
    Board mine(scratch.path / "run.db");
    Board other(scratch.path / "replay.db");
    WhiteboardSource source(mine.file);
    const CommitOutcome foreign = source.on_commit(other.write(4));
    CHECK(foreign.kind == CommitOutcome::Kind::other_whiteboard);
    CHECK(foreign.readings.empty());
    CHECK_THAT(foreign.message, Catch::Contains("announces whiteboard " + other.writer.whiteboard_id()) &&
                                    Catch::Contains("replay.db") && Catch::Contains("not this pathfinder's"));
    CHECK_FALSE(source.cursor().has_value());
    CHECK(seqs(source.on_commit(mine.write(2))) == std::vector<int64_t>{1, 2});
    // The other writer's next commit does not move the cursor.
    source.on_commit(other.write(50));
    CHECK(source.cursor()->last_read_id == 2);
    CHECK(seqs(source.on_commit(mine.write(1))) == std::vector<int64_t>{3});
}

TEST_CASE("whiteboard: a commit that announces rows the file does not hold is counted, not waited for", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    WhiteboardSource source(board.file);
    source.on_commit(board.write(3));
    const CommitOutcome forged = source.on_commit({INT64_MAX, 1, board.writer.whiteboard_id(), board.file.string()});
    CHECK(forged.kind == CommitOutcome::Kind::read);
    CHECK_THAT(forged.implausible, Catch::Contains("announced measurement id 9223372036854775807") &&
                                       Catch::Contains("holds only up to 3"));
    CHECK(source.cursor()->last_read_id == 3);  // not 2^63-1: the next real rows are read
    CHECK(seqs(source.on_commit(board.write(2))) == std::vector<int64_t>{4, 5});
}

TEST_CASE("whiteboard: a forged first commit cannot make a fresh source read the file's whole past", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    board.write(20'000);  // earlier runs
    WhiteboardSource source(board.file);
    const CommitOutcome forged =
        source.on_commit({INT64_MAX, INT32_MAX, board.writer.whiteboard_id(), board.file.string()});
    CHECK(static_cast<int64_t>(forged.readings.size()) == WhiteboardSource::kMaxFirstBacklog);
}

TEST_CASE("whiteboard: a reload hands the cursor over: no row skipped, none read twice", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    std::vector<int64_t> read;
    auto keep = [&](const CommitOutcome& outcome) {
        for (auto seq : seqs(outcome)) read.push_back(seq);
    };
    WhiteboardSource before(board.file);
    keep(before.on_commit(board.write(3)));
    keep(before.on_commit(board.write(2)));
    const WhiteboardCursor saved = *before.cursor();
    board.write(4);  // committed while the pathfinder reloads: nobody hears these commits
    WhiteboardSource after(board.file);
    after.restore(saved);
    const CommitOutcome resumed = after.on_commit(board.write(1));
    CHECK(resumed.started);
    keep(resumed);
    std::vector<int64_t> every(10);
    for (int64_t i = 0; i < 10; ++i) every[static_cast<std::size_t>(i)] = i + 1;
    CHECK(read == every);
}

TEST_CASE("whiteboard: a saved cursor of another whiteboard is not used", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    board.write(7);
    WhiteboardSource source(board.file);
    source.restore({"0000000000000000", 2});
    CHECK(seqs(source.on_commit(board.write(1))) == std::vector<int64_t>{8});  // a fresh start, not from row 3
}

TEST_CASE("whiteboard: a file made anew on the same path is followed from its own first commit", "[whiteboard]") {
    Scratch scratch;
    const fs::path file = scratch.path / "run.db";
    WhiteboardSource source(file);
    {
        Board old_run(file);
        source.on_commit(old_run.write(5));
    }
    fs::remove(file);
    Board new_run(file);
    const CommitOutcome outcome = source.on_commit(new_run.write(2));
    CHECK(outcome.kind == CommitOutcome::Kind::read);
    CHECK(seqs(outcome) == std::vector<int64_t>{1, 2});
}

TEST_CASE("whiteboard: no file yet is unreadable, and says what to start", "[whiteboard]") {
    Scratch scratch;
    WhiteboardSource source(scratch.path / "run.db");
    const CommitOutcome outcome = source.on_commit({5, 1, "abc", (scratch.path / "run.db").string()});
    CHECK(outcome.kind == CommitOutcome::Kind::unreadable);
    CHECK_THAT(outcome.message, Catch::Contains("is diddy-dbwriter running with --database"));
}

TEST_CASE("whiteboard: a copy of this whiteboard written elsewhere is another whiteboard", "[whiteboard]") {
    Scratch scratch;
    Board mine(scratch.path / "run.db");
    WhiteboardSource source(mine.file);
    CHECK(seqs(source.on_commit(mine.write(2))) == std::vector<int64_t>{1, 2});
    // A replay of a copy: the same id in the file, but another path.
    const Commit copy{50, 48, mine.writer.whiteboard_id(), (scratch.path / "replay-copy.db").string()};
    const CommitOutcome outcome = source.on_commit(copy);
    CHECK(outcome.kind == CommitOutcome::Kind::other_whiteboard);
    CHECK_THAT(outcome.message, Catch::Contains("replay-copy.db"));
    CHECK(source.cursor()->last_read_id == 2);
}

TEST_CASE("whiteboard: commits announcing another id for this file look at it at most once a second",
          "[whiteboard]") {
    Scratch scratch;
    const fs::path file = scratch.path / "run.db";
    const auto start = std::chrono::steady_clock::now();
    WhiteboardSource source(file);
    auto old_run = std::make_unique<Board>(file);
    source.on_commit(old_run->write(3), start);
    const Commit forged{1, 1, "not-this-file", file.string()};
    CHECK(source.on_commit(forged, start).kind == CommitOutcome::Kind::other_whiteboard);  // looked: not it
    old_run.reset();
    fs::remove(file);
    Board new_run(file);
    // Within the second the file is not looked at again, even for the real new writer...
    CHECK(source.on_commit(new_run.write(2), start + std::chrono::milliseconds(500)).kind ==
          CommitOutcome::Kind::other_whiteboard);
    // ...after it, it is, and the new file is read from its first row.
    const CommitOutcome later = source.on_commit(new_run.write(1), start + std::chrono::milliseconds(1100));
    CHECK(later.kind == CommitOutcome::Kind::read);
    CHECK(seqs(later) == std::vector<int64_t>{1, 2, 3});
}

TEST_CASE("whiteboard: a long backlog is read a bounded part per commit, and none of it is lost", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    WhiteboardSource source(board.file);
    source.on_commit(board.write(1));
    const WhiteboardCursor saved = *source.cursor();
    board.write(static_cast<int>(WhiteboardSource::kMaxRowsPerRead) + 500);  // while the pathfinder reloads
    WhiteboardSource after(board.file);
    after.restore(saved);
    const CommitOutcome first = after.on_commit(board.write(1));
    CHECK(static_cast<int64_t>(first.readings.size()) == WhiteboardSource::kMaxRowsPerRead);
    CHECK(first.implausible.empty());  // more to read is not a forged commit
    const CommitOutcome second = after.on_commit(board.write(1));
    CHECK(second.readings.size() == 502);
    CHECK(second.readings.back().seq == board.seq);
}

TEST_CASE("whiteboard: a commit naming the file in another spelling is this whiteboard's", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    fs::create_directory_symlink(scratch.path, scratch.path / "link");
    WhiteboardSource by_link(scratch.path / "link" / "run.db");  // the writer names the file itself
    CHECK(seqs(by_link.on_commit(board.write(1))) == std::vector<int64_t>{1});
    WhiteboardSource by_dots(scratch.path / "sub" / ".." / "run.db");  // a spelling the same by name
    Commit commit = board.write(1);
    commit.database = (scratch.path / "." / "run.db").string();
    CHECK(seqs(by_dots.on_commit(commit)) == std::vector<int64_t>{2});
}

TEST_CASE("whiteboard: a writer's status is this whiteboard's by file, however spelled, and by id", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "run.db");
    fs::create_directory_symlink(scratch.path, scratch.path / "link");
    WhiteboardSource source(scratch.path / "link" / "run.db");
    CHECK(source.is_this_whiteboard(board.file.string(), board.writer.whiteboard_id()));  // not read yet: by file
    CHECK_FALSE(source.is_this_whiteboard((scratch.path / "other.db").string(), board.writer.whiteboard_id()));
    source.on_commit(board.write(1));
    CHECK(source.is_this_whiteboard(board.file.string(), board.writer.whiteboard_id()));
    CHECK_FALSE(source.is_this_whiteboard(board.file.string(), "0000000000000000"));
}

TEST_CASE("whiteboard: a fleet's whiteboard gives each robot's source its own rows, by their own names", "[whiteboard]") {
    Scratch scratch;
    Board board(scratch.path / "fleet.db");
    WhiteboardSource first(board.file, "r1");
    WhiteboardSource unnamed(board.file);
    std::vector<Reading> mine, bare;
    for (const std::string sensor : {"r1/magnetometer", "r2/magnetometer", "magnetometer"}) {
        const Commit commit = board.write(1, sensor);  // seqs 1, 2, 3: one row each
        for (auto& reading : first.on_commit(commit).readings) mine.push_back(reading);
        for (auto& reading : unnamed.on_commit(commit).readings) bare.push_back(reading);
    }
    REQUIRE(mine.size() == 1);
    CHECK(mine[0].sensor == "magnetometer");
    CHECK(mine[0].seq == 1);
    REQUIRE(bare.size() == 1);
    CHECK(bare[0].seq == 3);
}
