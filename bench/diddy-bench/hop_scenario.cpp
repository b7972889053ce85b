#include "hop_scenario.hpp"

#include "host_control.hpp"
#include "host_process.hpp"

#include <memory>
#include <thread>

namespace diddy::bench {

HopMeasurement measure_diddy_hop(const BenchPaths& paths, const BenchOptions& options, HopLayout layout, int port,
                                int round) {
    const bool two_hosts = layout == HopLayout::TwoHosts;
    const bool isolated = layout == HopLayout::Isolated;
    const bool in_host_delivery = layout != HopLayout::OneHostLcm;
    const bool shared_thread = layout == HopLayout::OneHostShared;
    const char* folder = two_hosts          ? "hop_two_hosts"
                         : isolated         ? "hop_isolated"
                         : shared_thread    ? "hop_one_host_shared"
                         : in_host_delivery ? "hop_one_host"
                                            : "hop_one_host_lcm";
    const Workspace workspace(paths, std::string(folder) + "/round" + std::to_string(round));
    const std::string url = lcm_url_for_port(port);
    const int64_t total = options.warmup + options.messages_per_round();

    toml::table receiver{{"channel", "BENCH_HOP"}, {"output", workspace.file("receiver.txt").string()}};
    if (isolated) receiver.insert("isolated", true);  // the host takes it out before the component sees its table
    const auto config = workspace.write_config(toml::table{
        // Written out, not left to the defaults (wall clock: a thread per component unless shared).
        {"host", toml::table{{"in_host_delivery", in_host_delivery}, {"shared_thread", shared_thread}}},
        {"receiver", std::move(receiver)},
        {"sender", toml::table{{"channel", "BENCH_HOP"},
                               {"rate_hz", options.rate_hz},
                               {"count", total},
                               {"output", workspace.file("sender.txt").string()}}},
    });
    auto launch = [&](const std::string& name, std::vector<std::string> loads) {
        return std::make_unique<HostProcess>(HostLaunch{paths.diddy_host(), name, url, config, std::move(loads),
                                                        workspace.file(name + ".log")});
    };
    const std::string receiver_load = "receiver=" + paths.bench_component("bench_receiver").string();
    // The receiver is ACTIVE before the sender is installed, so that it hears seq 0 on.
    auto sending_host = launch("bench_a", two_hosts ? std::vector<std::string>{} : std::vector{receiver_load});
    auto receiving_host = two_hosts ? launch("bench_b", {receiver_load}) : nullptr;
    const std::string receiving_name = two_hosts ? "bench_b" : "bench_a";
    {
        HostControl control(url);
        control.wait_until_active(receiving_name, {"receiver"});
        if (two_hosts) control.wait_until_active("bench_a", {});
        control.request("bench_a", "install", "sender", paths.bench_component("bench_sender").string());
    }  // control's socket leaves the group: only the hosts hear the messages

    const auto sending_time = std::chrono::milliseconds(static_cast<int64_t>(1000.0 * total / options.rate_hz));
    wait_for_file(workspace.file("sender.txt"), sending_time + std::chrono::seconds(30), "the sender");
    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the last ones in flight
    // Stopping the hosts stops the receiver, which writes its samples in on_stop.
    if (receiving_host) receiving_host->terminate();
    sending_host->terminate();

    HopMeasurement measurement;
    measurement.sent = read_sent_count(workspace.file("sender.txt"));
    measurement.received = read_receiver_samples(workspace.file("receiver.txt"));
    return measurement;
}

}  // namespace diddy::bench
