#pragma once
// A bus hop through diddy: bench_sender to bench_receiver, either two components in one
// host, or one component in each of two hosts (two processes on this machine), or both in
// one host with the receiver isolated (`isolated = true`: it runs in a child host, a
// diddy-child-host process of its own with its own LCM socket, that the host supervises).

#include "bench_setup.hpp"
#include "hop_samples.hpp"

namespace diddy::bench {

enum class HopLayout { OneHost, TwoHosts, Isolated };

// One round: options.warmup + options.messages_per_round() messages.
HopMeasurement measure_diddy_hop(const BenchPaths& paths, const BenchOptions& options, HopLayout layout, int port,
                                int round);

}  // namespace diddy::bench
