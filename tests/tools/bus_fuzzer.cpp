// bus-fuzzer: publishes hostile packets on the diddy bus, for end-to-end tests of everything
// that listens. The same --seed sends the same packets: each kind and channel draws from its
// own generator, seeded from (seed, kind, channel), so choosing fewer kinds or channels does
// not change the packets of the others.
//
//   bus-fuzzer --seed S --per-kind N [--channels A,B,...] [--kinds k1,k2] [--rate-hz R]
//              [--fifo PATH] [--lcm-url URL]
//
// Prints one line per kind and channel: packets sent, bytes, and a digest of the bytes
// (equal digests, equal packets), or why the kind has nothing for that channel's type.

#include "bus_contract.hpp"

#include <lcm/lcm.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <optional>
#include <thread>

using namespace bus_fuzzer;

namespace {

// FNV-1a over every byte sent, in order.
class Digest {
public:
    void add(const Bytes& bytes) {
        for (std::uint8_t byte : bytes) {
            value_ = (value_ ^ byte) * 0x100000001b3ULL;
        }
    }
    std::uint64_t value() const { return value_; }

private:
    std::uint64_t value_ = 0xcbf29ce484222325ULL;
};

// Spaces publishes evenly at --rate-hz (0: as fast as LCM takes them).
class Pacer {
public:
    explicit Pacer(double rate_hz) : rate_hz_(rate_hz), start_(std::chrono::steady_clock::now()) {}
    void wait_for_next() {
        if (rate_hz_ > 0) {
            std::this_thread::sleep_until(start_ + std::chrono::duration<double>(static_cast<double>(sent_) / rate_hz_));
        }
        ++sent_;
    }

private:
    double rate_hz_;
    std::chrono::steady_clock::time_point start_;
    std::uint64_t sent_ = 0;
};

struct Tally {
    std::uint64_t packets = 0;
    std::uint64_t bytes = 0;
    std::uint64_t failed = 0;    // lcm_publish refused them
    std::uint64_t withheld = 0;  // could have changed a real component: never sent
    Digest digest;
};

std::vector<std::string> split(const std::string& list) {
    std::vector<std::string> items;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        if (comma > start) {
            items.push_back(list.substr(start, comma - start));
        }
        start = comma + 1;
    }
    return items;
}

// The indexes in `names` of the comma-separated `option` (every name when it is empty), or
// nothing after saying which one is unknown. The index seeds the packets, not the order given.
std::optional<std::vector<std::size_t>> choose(const std::string& option, const std::vector<std::string>& names,
                                               const char* what) {
    std::vector<std::size_t> chosen;
    for (const std::string& wanted : split(option)) {
        const auto found = std::find(names.begin(), names.end(), wanted);
        if (found == names.end()) {
            std::fprintf(stderr, "bus-fuzzer: %s is not a %s\n", wanted.c_str(), what);
            return std::nullopt;
        }
        chosen.push_back(static_cast<std::size_t>(found - names.begin()));
    }
    if (option.empty()) {
        for (std::size_t i = 0; i < names.size(); ++i) {
            chosen.push_back(i);
        }
    }
    return chosen;
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"bus-fuzzer: publishes hostile packets on the diddy bus, repeatably"};
    std::uint64_t seed = 0;
    std::uint64_t per_kind = 0;
    std::string channels_option, kinds_option, lcm_url;
    double rate_hz = 2000;
    Settings settings;
    app.add_option("--seed", seed, "the seed: the same seed sends the same packets")->required();
    app.add_option("--per-kind", per_kind, "packets of each kind on each channel")->required();
    app.add_option("--channels", channels_option, "comma-separated channels (default: every channel of the contract)");
    app.add_option("--kinds", kinds_option, "comma-separated kinds (default: all)");
    app.add_option("--rate-hz", rate_hz, "packets per second, 0 = unpaced (default 2000)");
    app.add_option("--fifo", settings.fifo_path, "a FIFO for bad-names to offer as an install path");
    app.add_option("--lcm-url", lcm_url, "LCM URL (default: $LCM_DEFAULT_URL, else LCM's default)");
    CLI11_PARSE(app, argc, argv);

    std::vector<std::string> channel_names, kind_list;
    for (const ChannelContract& channel : bus_contract()) {
        channel_names.push_back(channel.channel);
    }
    for (const auto& kind : kind_names()) {
        kind_list.push_back(kind.second);
    }
    const auto channels = choose(channels_option, channel_names, "channel of the bus contract");
    const auto kinds = choose(kinds_option, kind_list, "kind");
    if (!channels || !kinds) {
        return 2;
    }

    lcm_t* lcm = lcm_create(lcm_url.empty() ? nullptr : lcm_url.c_str());
    if (lcm == nullptr) {
        std::fprintf(stderr, "bus-fuzzer: cannot open LCM at %s\n", lcm_url.empty() ? "$LCM_DEFAULT_URL" : lcm_url.c_str());
        return 1;
    }

    std::printf("bus-fuzzer: seed %llu, %llu per kind and channel, %g Hz\n", static_cast<unsigned long long>(seed),
                static_cast<unsigned long long>(per_kind), rate_hz);
    std::printf("%-17s %-22s %-20s %8s %10s  %s\n", "kind", "channel", "type", "packets", "bytes", "digest");
    Pacer pacer(rate_hz);
    std::uint64_t total_packets = 0;
    std::uint64_t total_failed = 0;
    for (const std::size_t kind_index : *kinds) {
        const auto& [kind, kind_name] = kind_names()[kind_index];
        for (const std::size_t channel_index : *channels) {
            const ChannelContract& channel = bus_contract()[channel_index];
            std::seed_seq seeds{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32),
                                static_cast<std::uint32_t>(kind_index), static_cast<std::uint32_t>(channel_index)};
            Random random(seeds);
            const bool to_hosts = std::string(channel.channel) == "DIDDY_HOST_REQUEST";
            Tally tally;
            std::string not_applicable;
            for (std::uint64_t i = 0; i < per_kind; ++i) {
                const Made made = channel.make(kind, random, settings);
                if (!made.not_applicable.empty()) {
                    not_applicable = made.not_applicable;
                    break;
                }
                if (to_hosts && !harmless(made.bytes, settings)) {
                    ++tally.withheld;
                    continue;
                }
                pacer.wait_for_next();
                if (lcm_publish(lcm, channel.channel, made.bytes.data(), static_cast<unsigned>(made.bytes.size())) != 0) {
                    ++tally.failed;
                    continue;
                }
                ++tally.packets;
                tally.bytes += made.bytes.size();
                tally.digest.add(made.bytes);
            }
            if (!not_applicable.empty()) {
                std::printf("%-17s %-22s %-20s %8s %10s  (%s)\n", kind_name.c_str(), channel.channel, channel.type, "-", "-",
                            not_applicable.c_str());
                continue;
            }
            std::printf("%-17s %-22s %-20s %8llu %10llu  %016llx", kind_name.c_str(), channel.channel, channel.type,
                        static_cast<unsigned long long>(tally.packets), static_cast<unsigned long long>(tally.bytes),
                        static_cast<unsigned long long>(tally.digest.value()));
            if (tally.failed > 0) {
                std::printf("  %llu failed to publish", static_cast<unsigned long long>(tally.failed));
            }
            if (tally.withheld > 0) {
                std::printf("  %llu withheld (could change a real component)", static_cast<unsigned long long>(tally.withheld));
            }
            std::printf("\n");
            total_packets += tally.packets;
            total_failed += tally.failed;
        }
    }
    std::printf("bus-fuzzer: %llu packets sent, %llu failed to publish\n", static_cast<unsigned long long>(total_packets),
                static_cast<unsigned long long>(total_failed));
    lcm_destroy(lcm);
    return total_failed == 0 ? 0 : 1;
}
