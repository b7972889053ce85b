#pragma once
// What the whiteboard scenarios share: the measurement they write (the bench message with
// three loads, as an accelerometer's), a read-only look at a whiteboard file, and the
// kernel's UDP counters (the namespace is private: they count only this benchmark).

#include <diddy/measurement_t.hpp>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

namespace diddy::bench {

inline constexpr int kLoadsPerMeasurement = 3;
inline constexpr const char* kWhiteboardSensor = "bench";

// sensor "bench", `seq`, utime = CLOCK_MONOTONIC µs now (as the bench message), loads x, y, z.
diddy::measurement_t make_whiteboard_measurement(int64_t seq);

// Measurements per second of a feed.
struct IngestRate {
    int64_t measurements = 0;   // stored
    double seconds = 0;
    int64_t lost = 0;
    double per_second() const { return seconds > 0 ? static_cast<double>(measurements) / seconds : 0; }
};

// Read-only, the way the pathfinder opens it (a WAL reader never blocks the writer).
struct StoredRow {
    int64_t id, seq, utime;
};
int64_t newest_measurement_id(const std::filesystem::path& database);   // 0 when none (or no file yet)
int64_t distinct_seqs(const std::filesystem::path& database);           // in measurement, all sensors
std::vector<StoredRow> stored_rows(const std::filesystem::path& database);  // in id order

// /proc/net/snmp's Udp line.
struct UdpCounters {
    int64_t receive_buffer_errors = 0;  // RcvbufErrors: datagrams the kernel dropped, socket buffer full
    int64_t send_buffer_errors = 0;     // SndbufErrors
};
UdpCounters udp_counters();

}  // namespace diddy::bench
