#pragma once
// When the pathfinder's status (diddy-ctl list) changes. The host logs every change of a
// component's problem, and a silence's problem holds its length ("no bearing from
// 'magnetometer' for 612 ms"), which grows at every message: reported at each, it logged a
// line every 10 ms. So a new problem (another identity: another input silent, another verdict
// on the writer, another problem altogether) is reported at once, and the same one with its
// length grown only after first_refresh_us, then after twice that, four times, ...: a silence
// of a minute logs 7 lines, one of an hour 13.

#include <cstdint>
#include <optional>
#include <string>

namespace diddy::pathfinder {

// The identity of a problem whose text holds a reading ("stopped short: r1-range_front reads
// 0.13 m ahead"): the text with each number in it as '#', so the same stop, read again at
// another distance, is the same problem. A robot held against a wall re-read its range 15,000
// times in half an hour, and the host logged each.
std::string problem_identity(const std::string& text);

class ProblemReport {
public:
    explicit ProblemReport(int64_t first_refresh_us = 1'000'000) : first_refresh_us_(first_refresh_us) {}

    // The problem now ("" for none) and its identity (the text without its lengths);
    // now_utime: the pathfinder's clock. Returns the text to report, or nothing to leave the
    // status as it is.
    std::optional<std::string> update(const std::string& identity, const std::string& text, int64_t now_utime);
    const std::string& reported() const { return reported_; }

private:
    int64_t first_refresh_us_;
    std::string identity_;
    std::string reported_;
    int64_t reported_utime_ = 0;
    int64_t refresh_us_ = 0;  // how long after reported_utime_ the length is refreshed
};

}  // namespace diddy::pathfinder
