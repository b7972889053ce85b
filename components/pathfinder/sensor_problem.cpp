#include "sensor_problem.hpp"

namespace diddy::pathfinder {

namespace {

std::string milliseconds(int64_t microseconds) { return std::to_string(microseconds / 1000) + " ms"; }

std::string from(const Silence& silence) {
    return silence.sensor.empty() ? std::string(" (none has come yet)") : " from '" + silence.sensor + "'";
}

std::string whiteboard_verdict(const SourceFacts& source) {
    const std::string start = "diddy-dbwriter --database " + source.database;
    switch (source.writer.state) {
    case WriterState::alive:
        return "; diddy-dbwriter on " + source.database +
               " is running but has committed nothing new: the sensors (or what feeds them) are silent";
    case WriterState::stopped:
        return "; diddy-dbwriter on " + source.database + " has stopped (its last status said so, " +
               milliseconds(source.writer.unheard_us) + " ago): start it again (" + start + ")";
    case WriterState::gone:
        return "; no DIDDY_DB_COMMIT and no status from diddy-dbwriter on " + source.database + " for " +
               milliseconds(source.writer.unheard_us) + " (it sends one every second): is it running (" + start + ")?";
    case WriterState::never_heard:
        break;
    }
    return "; no DIDDY_DB_COMMIT and no status from a diddy-dbwriter on " + source.database + ": is it running (" +
           start + ")?";
}

}  // namespace

std::string silence_problem(const std::vector<Silence>& silent, int64_t stale_after_us, const SourceFacts& source) {
    if (silent.empty()) {
        return "";
    }
    const std::string limit = " (stale_after_ms = " + std::to_string(stale_after_us / 1000) + "): robot stopped";
    if (silent.size() == 1) {
        const Silence& only = silent.front();
        const char* other = only.input == Input::bearing ? "acceleration" : "bearing";
        return "no " + std::string(input_name(only.input)) + from(only) + " for " + milliseconds(only.silent_us) +
               limit + "; the " + other + " still comes";
    }
    int64_t shortest = silent.front().silent_us;
    std::string what;
    for (const Silence& silence : silent) {
        shortest = std::min(shortest, silence.silent_us);
        what += (what.empty() ? "" : ", ") + std::string(input_name(silence.input)) + from(silence);
    }
    return "no measurement for " + milliseconds(shortest) + " (" + what + ")" + limit +
           (source.whiteboard ? whiteboard_verdict(source) : "; nothing on DIDDY_MEASUREMENT: are the sensors running?");
}

}  // namespace diddy::pathfinder

namespace diddy::pathfinder {

std::string silence_identity(std::vector<Silence> silent, int64_t stale_after_us, SourceFacts source) {
    for (Silence& silence : silent) silence.silent_us = 0;
    source.writer.unheard_us = 0;
    return silence_problem(silent, stale_after_us, source);
}

}  // namespace diddy::pathfinder
