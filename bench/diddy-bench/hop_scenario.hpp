#pragma once
// A bus hop through diddy: bench_sender to bench_receiver, either two components in one
// host, or one component in each of two hosts (two processes on this machine), or both in
// one host with the receiver isolated (`isolated = true`: it runs in a child host, a
// diddy-child-host process of its own with its own LCM socket, that the host supervises).
// One host comes twice: with in-host delivery (the default: the sender's publish hands the
// message to the receiver's queue at once) and with `[host] in_host_delivery = false`, where
// the hop goes out on LCM and back as between processes.

#include "bench_setup.hpp"
#include "hop_samples.hpp"

namespace diddy::bench {

enum class HopLayout {
    OneHost,     // both in one host, in-host delivery on
    OneHostLcm,  // the same, with [host] in_host_delivery = false
    OneHostShared,  // in-host delivery on, both on one shared thread ([host] shared_thread = true)
    TwoHosts,
    Isolated,
};

// One round: options.warmup + options.messages_per_round() messages.
HopMeasurement measure_diddy_hop(const BenchPaths& paths, const BenchOptions& options, HopLayout layout, int port,
                                int round);

}  // namespace diddy::bench
