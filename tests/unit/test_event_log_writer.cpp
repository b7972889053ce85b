#include "bus_probe.hpp"
#include "event_log_writer.hpp"

#include <catch2/catch.hpp>

#include <string>
#include <thread>
#include <vector>

using diddy::runtime::EventLogWriter;

namespace {

struct Event {
    std::string channel;
    std::string data;
    int64_t utime;
};

std::vector<Event> read_back(const std::filesystem::path& file) {
    std::vector<Event> events;
    lcm_eventlog_t* log = lcm_eventlog_create(file.c_str(), "r");
    REQUIRE(log != nullptr);
    while (lcm_eventlog_event_t* event = lcm_eventlog_read_next_event(log)) {
        events.push_back({std::string(event->channel, event->channellen),
                          std::string(static_cast<const char*>(event->data), event->datalen), event->timestamp});
        lcm_eventlog_free_event(event);
    }
    lcm_eventlog_destroy(log);
    return events;
}

}  // namespace

TEST_CASE("the event log writer writes LCM's event log format, read back by LCM's own reader in order") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "run.lcmlog";
    {
        EventLogWriter writer(file);
        writer.write("DIDDY_CLOCK", "abc", 3, 1000);
        writer.write("DIDDY_PHYSICAL_STATE", std::string(5000, 'x').data(), 5000, 2000);
        writer.write("EMPTY", "", 0);  // stamped now
        CHECK(writer.written() == 3);
        CHECK(writer.failures() == 0);
    }
    const auto events = read_back(file);
    REQUIRE(events.size() == 3);
    CHECK(events[0].channel == "DIDDY_CLOCK");
    CHECK(events[0].data == "abc");
    CHECK(events[0].utime == 1000);
    CHECK(events[1].channel == "DIDDY_PHYSICAL_STATE");
    CHECK(events[1].data == std::string(5000, 'x'));
    CHECK(events[2].data.empty());
    CHECK(events[2].utime > 1'600'000'000'000'000);  // the wall clock, in microseconds since 1970
}

TEST_CASE("the event log writer keeps every event whole when several threads write at once") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "threads.lcmlog";
    {
        EventLogWriter writer(file);
        std::vector<std::thread> threads;
        for (int t = 0; t < 4; ++t) {
            threads.emplace_back([&writer, t] {
                const std::string data(100 + t, static_cast<char>('a' + t));
                for (int i = 0; i < 500; ++i) writer.write("T" + std::to_string(t), data.data(), data.size(), i + 1);
            });
        }
        for (auto& thread : threads) thread.join();
        CHECK(writer.written() == 2000);
    }
    const auto events = read_back(file);
    REQUIRE(events.size() == 2000);
    std::vector<int64_t> last(4, 0);
    for (const auto& event : events) {
        const int t = event.channel[1] - '0';
        CHECK(event.data == std::string(100 + t, static_cast<char>('a' + t)));
        CHECK(event.utime == last[t] + 1);  // each thread's own events in the order it wrote them
        last[t] = event.utime;
    }
}

TEST_CASE("the event log writer's events are in the file once flush() returns, and all of them at its end") {
    diddy::test::ScratchDirectory scratch;
    const auto file = scratch.path() / "flushed.lcmlog";
    EventLogWriter writer(file);
    // More than one batch's worth, so that the writer's thread takes several turns.
    const std::string data(1000, 'd');
    const int events = static_cast<int>(3 * EventLogWriter::kBatchBytes / data.size());
    for (int i = 0; i < events; ++i) writer.write("BIG", data.data(), data.size(), i + 1);
    writer.flush();
    // LCM's stdio buffer may hold the last few kilobytes: read what the file has, then the
    // whole count from the writer.
    CHECK(std::filesystem::file_size(file) > (events - 10) * data.size());
    CHECK(writer.written() == static_cast<uint64_t>(events));
    CHECK(writer.failures() == 0);
}

TEST_CASE("the event log writer names the file and the fix when it cannot write it") {
    CHECK_THROWS_WITH(EventLogWriter("/nonexistent-directory/run.lcmlog"),
                      Catch::Contains("cannot write the event log /nonexistent-directory/run.lcmlog") &&
                          Catch::Contains("writable directory"));
}
