// Whom the pathfinder blames when nothing new is committed to its whiteboard: diddy-dbwriter
// when it is gone, the sensors when it runs; and at start, no "no diddy-dbwriter" before a
// running one could have been heard.

#include "sensor_problem.hpp"
#include "writer_watch.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

namespace {

constexpr int64_t kStaleAfter = 500'000;
const std::vector<Silence> kAllSilent = {{Input::bearing, "magnetometer", 600'000},
                                         {Input::acceleration, "accelerometer", 600'000}};

std::string verdict(const WriterWatch& watch, int64_t wall_us) {
    return silence_problem(kAllSilent, kStaleAfter, {true, "/run/wb.db", watch.facts(wall_us)});
}

// A writer at work: a status a second, a commit of measurements every 10 ms, up to `until`.
void run_until(WriterWatch& watch, int64_t until) {
    for (int64_t wall = 0; wall <= until; wall += 10'000) {
        if (wall % 1'000'000 == 0) watch.on_status(false, wall);
        watch.on_commit(true, wall);
    }
}

}  // namespace

TEST_CASE("writer watch: a writer killed is said to be gone, not the sensors silent", "[writer]") {
    // The issue: dbwriter killed, and for 3 s the pathfinder blamed silent sensors.
    WriterWatch watch;
    run_until(watch, 5'500'000);  // killed right after its commit at 5.5 s
    for (int64_t wall = 6'000'000; wall <= 9'000'000; wall += 50'000) {  // stale from 6.0 s on
        CHECK(watch.facts(wall).state == WriterState::gone);
        CHECK_THAT(verdict(watch, wall), Catch::Contains("no DIDDY_DB_COMMIT and no status from diddy-dbwriter") &&
                                             !Catch::Contains("sensors (or what feeds them) are silent"));
    }
}

TEST_CASE("writer watch: a writer whose statuses go on while its commits stop blames the sensors", "[writer]") {
    WriterWatch watch;
    run_until(watch, 5'500'000);  // the sensors stop after 5.5 s; the writer runs on
    watch.on_status(false, 6'000'000);
    for (int64_t wall = 6'000'000; wall < 10'000'000; wall += 50'000) {
        if (wall % 1'000'000 == 0) watch.on_status(false, wall);
        CHECK(watch.facts(wall).state == WriterState::alive);
        CHECK_THAT(verdict(watch, wall), Catch::Contains("is running but has committed nothing new") &&
                                             Catch::Contains("'magnetometer'") && Catch::Contains("'accelerometer'"));
    }
    // Its statuses stop too: gone, once a running one would have been heard.
    CHECK(watch.facts(9'000'000 + WriterWatch::kGraceUs + 1).state == WriterState::gone);
}

TEST_CASE("writer watch: a writer that says it stops has stopped", "[writer]") {
    WriterWatch watch;
    run_until(watch, 2'000'000);
    watch.on_status(true, 2'050'000);
    CHECK(watch.facts(2'100'000).state == WriterState::stopped);
    CHECK_THAT(verdict(watch, 2'600'000), Catch::Contains("has stopped") && Catch::Contains("start it again"));
}

TEST_CASE("writer watch: at start nothing is said of the writer within the grace", "[writer]") {
    // The issue: every start warned "no diddy-dbwriter announced ..." and cleared it 3 ms later.
    WriterWatch watch;
    watch.clock_seen(0);  // sim time before its first tick: not a start
    watch.clock_seen(10'000'000);
    watch.clock_seen(11'000'000);
    const auto problem = [&](int64_t clock, int64_t wall) {
        return before_first_commit_problem(watch, clock, wall, "/run/wb.db", "DIDDY_DB_COMMIT");
    };
    CHECK(problem(10'000'000, 0).empty());
    CHECK(problem(10'000'000 + WriterWatch::kGraceUs, 0).empty());
    CHECK_THAT(problem(10'000'001 + WriterWatch::kGraceUs, 0),
               Catch::StartsWith("no diddy-dbwriter announced DIDDY_DB_COMMIT on this bus yet: start it "
                                 "(diddy-dbwriter --database /run/wb.db)"));
    watch.on_commit(true, 100'000);  // the first commit, within the grace: never said at all
    CHECK(problem(20'000'000, 200'000).empty());
}

TEST_CASE("writer watch: a writer that runs with no measurement is not said to be missing", "[writer]") {
    // The issue: both drivers FAILED, and the pathfinder said "no diddy-dbwriter" while the
    // writer was listed below it.
    WriterWatch watch;
    watch.clock_seen(1);
    for (int64_t wall = 0; wall <= 5'000'000; wall += 1'000'000) watch.on_status(false, wall);
    const std::string problem = before_first_commit_problem(watch, 5'000'000, 5'000'000, "/run/wb.db", "DIDDY_DB_COMMIT");
    CHECK_THAT(problem, Catch::StartsWith("diddy-dbwriter on /run/wb.db runs but has committed no measurement yet") &&
                            Catch::Contains("are the sensors running"));
}
