// The pathfinder's status changes (and the host logs a line) when its problem is new, not
// each time a silence has grown by 10 ms.

#include "problem_report.hpp"
#include "sensor_problem.hpp"

#include <catch2/catch.hpp>

using namespace diddy::pathfinder;

namespace {

constexpr int64_t kStaleAfter = 500'000;

}  // namespace

TEST_CASE("problem report: a silent compass while driving is reported a few times, not every 10 ms", "[report]") {
    // The issue: 459 lines of "no bearing from 'magnetometer' for N ms" in 5 s, one per commit.
    ProblemReport report;
    int reports = 0;
    std::string last;
    for (int64_t silent = 510'000; silent <= 5'500'000; silent += 10'000) {
        const std::vector<Silence> silences = {{Input::bearing, "magnetometer", silent}};
        const std::string text = silence_problem(silences, kStaleAfter, {});
        if (const auto reported = report.update(silence_identity(silences, kStaleAfter, {}), text, silent)) {
            ++reports;
            last = *reported;
        }
    }
    CHECK(reports <= 4);  // at 0.5 s, then after 1, 2 and 4 s more
    CHECK_THAT(last, Catch::StartsWith("no bearing from 'magnetometer' for "));
    CHECK(last != "no bearing from 'magnetometer' for 510 ms (stale_after_ms = 500): robot stopped; the acceleration still comes");
}

TEST_CASE("problem report: a silence of an hour logs a dozen lines", "[report]") {
    ProblemReport report;
    int reports = 0;
    for (int64_t silent = 510'000; silent <= 3'600'000'000; silent += 50'000) {
        const std::vector<Silence> silences = {{Input::bearing, "magnetometer", silent}};
        if (report.update(silence_identity(silences, kStaleAfter, {}), silence_problem(silences, kStaleAfter, {}), silent)) {
            ++reports;
        }
    }
    CHECK(reports <= 13);
}

TEST_CASE("problem report: another problem is reported at once, and its end too", "[report]") {
    ProblemReport report;
    const std::vector<Silence> compass = {{Input::bearing, "magnetometer", 600'000}};
    const std::vector<Silence> both = {{Input::bearing, "magnetometer", 610'000},
                                       {Input::acceleration, "accelerometer", 510'000}};
    REQUIRE(report.update(silence_identity(compass, kStaleAfter, {}), silence_problem(compass, kStaleAfter, {}), 1'000'000));
    const auto second = report.update(silence_identity(both, kStaleAfter, {}), silence_problem(both, kStaleAfter, {}), 1'010'000);
    REQUIRE(second);
    CHECK_THAT(*second, Catch::StartsWith("no measurement for 510 ms"));
    const auto over = report.update("", "", 1'020'000);
    REQUIRE(over);
    CHECK(over->empty());
    CHECK_FALSE(report.update("", "", 1'030'000));  // nothing changed: nothing reported
}

TEST_CASE("problem report: a safety stop read again at another distance is the same problem", "[report]") {
    CHECK(problem_identity("stopped short: r2-range_front reads 0.132055 m ahead (safety_stop_m 0.15)") ==
          "stopped short: r#-range_front reads # m ahead (safety_stop_m #)");
    CHECK(problem_identity("at 3. and .5 and 12") == "at #. and .# and #");
    // The robot of the half-hour run: held against a wall, its range re-read at every step.
    ProblemReport report;
    int reports = 0;
    const char* readings[] = {"0.132055", "0.128968", "0.134971", "0.126053"};
    for (int64_t step = 0; step < 180'000; ++step) {
        const std::string text = std::string("stopped short: r2-range_front reads ") + readings[step % 4] +
                                 " m ahead (safety_stop_m 0.15)";
        if (report.update(problem_identity(text), text, step * 10'000)) ++reports;
    }
    CHECK(reports <= 13);  // half an hour: at once, then after 1, 2, 4, ... s
    // Another problem is still reported at once.
    CHECK(report.update(problem_identity("no route"), "no route", 1'800'000'001));
}
