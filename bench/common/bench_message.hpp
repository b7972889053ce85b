#pragma once
// The one message every benchmark sends, diddy components and the raw LCM baseline alike,
// so that every hop carries the same bytes.
//
// measurement_t, because it has the seq field that reveals loss. Its utime holds
// microseconds of CLOCK_MONOTONIC (std::chrono::steady_clock), not wall time: that clock
// is the same in every process on the machine and never jumps, so a receiver subtracts
// the sender's stamp from its own and gets the one-way latency.

#include <diddy/measurement_t.hpp>

#include <chrono>
#include <cstdint>

namespace diddy::bench {

inline int64_t monotonic_microseconds() {
    using namespace std::chrono;
    return duration_cast<microseconds>(steady_clock::now().time_since_epoch()).count();
}

// Stamped now: build it right before publishing.
inline diddy::measurement_t make_bench_message(int64_t seq) {
    diddy::measurement_t message{};
    message.sensor = "bench";
    message.seq = seq;
    message.n_loads = 0;
    message.utime = monotonic_microseconds();
    return message;
}

// Call first thing in the handler, after decoding.
inline int64_t one_way_latency_microseconds(const diddy::measurement_t& message) {
    return monotonic_microseconds() - message.utime;
}

}  // namespace diddy::bench
