#include "raw_lcm_hop.hpp"

#include "bench_message.hpp"
#include "bench_setup.hpp"

#include <lcm/lcm.h>

#include <atomic>
#include <chrono>
#include <memory>
#include <string>
#include <thread>

namespace diddy::bench {

namespace {

const char* const kChannel = "BENCH_RAW";

struct LcmDeleter {
    void operator()(lcm_t* lcm) const { lcm_destroy(lcm); }
};
using LcmHandle = std::unique_ptr<lcm_t, LcmDeleter>;

LcmHandle open_lcm(const std::string& url) {
    LcmHandle lcm(lcm_create(url.c_str()));
    if (!lcm) {
        throw BenchError("cannot open LCM at " + url + "; is there a multicast route? (bench/run.sh makes one)");
    }
    return lcm;
}

void on_message(const lcm_recv_buf_t* buffer, const char* /*channel*/, void* samples) {
    diddy::measurement_t message{};
    if (message.decode(buffer->data, 0, static_cast<int>(buffer->data_size)) < 0) {
        return;
    }
    const int64_t latency = one_way_latency_microseconds(message);
    static_cast<std::vector<HopSample>*>(samples)->push_back({message.seq, message.utime, latency});
}

}  // namespace

HopMeasurement measure_raw_lcm_hop(const std::string& lcm_url, int64_t count, double rate_hz) {
    HopMeasurement measurement;
    measurement.received.reserve(static_cast<std::size_t>(count));
    LcmHandle subscriber = open_lcm(lcm_url);
    LcmHandle publisher = open_lcm(lcm_url);
    lcm_subscribe(subscriber.get(), kChannel, &on_message, &measurement.received);

    std::atomic<bool> receiving{true};
    std::thread receive_thread([&] {
        while (receiving.load()) {
            lcm_handle_timeout(subscriber.get(), 100);
        }
    });

    // Paced like a diddy timer (Executor::every): keep the phase, skip ticks after a stall.
    const auto period = std::chrono::microseconds(static_cast<int64_t>(1e6 / rate_hz));
    auto next = std::chrono::steady_clock::now() + period;
    std::string buffer;
    for (int64_t seq = 0; seq < count; ++seq) {
        std::this_thread::sleep_until(next);
        const auto now = std::chrono::steady_clock::now();
        next += period;
        if (next < now) next = now + period;

        const diddy::measurement_t message = make_bench_message(seq);
        buffer.resize(static_cast<std::size_t>(message.getEncodedSize()));
        message.encode(buffer.data(), 0, static_cast<int>(buffer.size()));
        lcm_publish(publisher.get(), kChannel, buffer.data(), static_cast<unsigned>(buffer.size()));
    }
    measurement.sent = count;

    std::this_thread::sleep_for(std::chrono::milliseconds(300));  // the last ones in flight
    receiving = false;
    receive_thread.join();
    return measurement;
}

}  // namespace diddy::bench
