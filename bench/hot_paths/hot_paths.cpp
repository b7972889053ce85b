// hot-paths: ns per operation of the three hot paths issue 24 names, median of several rounds.
//
//   begin/end        one WorkInFlight token begun and ended, on one thread (every delivery does it)
//   begin/end x2     the same on two threads at once, against one WorkInFlight (a publisher's
//                    thread and a component's, as in a host)
//   queued message   what a host does per delivered message: copies the bytes, takes a token,
//                    posts the task to a component's executor, which runs it on its thread;
//                    measured from the first post to the last handler's end
//   failed send      a publish whose wire copy LCM refuses (a channel name too long for LCM),
//                    counted and (throttled) logged on the wire sender's thread
//
// Run it in a private network (udpm refuses the long name before any datagram is sent; memq
// would not refuse it):  tests/e2e/in_private_network.sh build/bin/hot-paths [scale]
//
// It compiles against the code before issue 24 (Token a shared_ptr the task captures) and
// after (a move-only Token the executor holds beside the message; core/host/queued_message.hpp),
// so one source measures both.

#include "bus.hpp"
#include "executor.hpp"
#include "percentile.hpp"
#if __has_include("queued_message.hpp")
#include "queued_message.hpp"  // after issue 24 only
#endif
#include "work_in_flight.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using diddy::host::Executor;
using diddy::runtime::Bus;
using diddy::runtime::WorkInFlight;
using Clock = std::chrono::steady_clock;

namespace {

double ns_per(Clock::duration took, long operations) {
    return std::chrono::duration<double, std::nano>(took).count() / static_cast<double>(operations);
}

template <class Round>
double median_of(int rounds, Round round) {
    std::vector<double> each;
    for (int i = 0; i < rounds; ++i) each.push_back(round());
    return diddy::bench::percentile(each, 50);
}

double begin_end(long operations) {
    WorkInFlight work;
    const auto start = Clock::now();
    for (long i = 0; i < operations; ++i) {
        auto token = work.begin();
        (void)token;
    }
    return ns_per(Clock::now() - start, operations);
}

double begin_end_two_threads(long operations) {
    WorkInFlight work;
    // One token stays for the round, so the count never reaches 0: the path of a busy host.
    auto held = work.begin();
    std::promise<void> go;
    std::shared_future<void> started = go.get_future().share();
    auto each = [&] {
        started.wait();
        for (long i = 0; i < operations; ++i) {
            auto token = work.begin();
            (void)token;
        }
    };
    std::thread other(each);
    const auto start = Clock::now();
    go.set_value();
    each();
    other.join();
    return ns_per(Clock::now() - start, 2 * operations);
}

// As ComponentInstance::subscribe_raw queues a message. Before: the bytes in a shared_ptr of
// their own, the token (a shared_ptr) in the task. After: the bytes in one allocation with a
// header that shares the subscription's channel, handler and byte count, queued beside the
// token with no task of its own.
#if __has_include("queued_message.hpp")
using Subscription = std::shared_ptr<const diddy::host::QueuedMessage::Subscription>;
Subscription subscription_for(const std::shared_ptr<std::function<void(std::size_t)>>& handler, const std::string& from,
                              const std::shared_ptr<std::atomic<std::size_t>>& queued) {
    return std::make_shared<const diddy::host::QueuedMessage::Subscription>(diddy::host::QueuedMessage::Subscription{
        from, [handler](const diddy::RawMessage& message) { (*handler)(message.size); }, queued});
}
void post_message(Executor& executor, WorkInFlight& work, const Subscription& subscription, const char* data,
                  std::size_t size) {
    executor.post(diddy::host::QueuedMessage::copy(subscription, data, size), work.begin());
}
#else
struct Subscription {
    std::shared_ptr<std::function<void(std::size_t)>> handler;
    std::string from;
    std::shared_ptr<std::atomic<std::size_t>> queued;
};
Subscription subscription_for(const std::shared_ptr<std::function<void(std::size_t)>>& handler, const std::string& from,
                              const std::shared_ptr<std::atomic<std::size_t>>& queued) {
    return {handler, from, queued};
}
void post_message(Executor& executor, WorkInFlight& work, const Subscription& subscription, const char* data,
                  std::size_t size) {
    const auto& queued = subscription.queued;
    queued->fetch_add(size, std::memory_order_relaxed);
    auto bytes = std::shared_ptr<std::string>(new std::string(data, size), [queued](std::string* copy) {
        queued->fetch_sub(copy->size(), std::memory_order_relaxed);
        delete copy;
    });
    executor.post([handler = subscription.handler, bytes, from = subscription.from, token = work.begin()] {
        (*handler)(bytes->size());
    });
}
#endif

double queued_messages(long messages) {
    WorkInFlight work;
    Executor executor(static_cast<std::size_t>(messages) + 1);
    executor.start();
    std::promise<void> all_run;
    long run = 0;
    auto handler = std::make_shared<std::function<void(std::size_t)>>([&](std::size_t) {
        if (++run == messages) all_run.set_value();
    });
    auto queued = std::make_shared<std::atomic<std::size_t>>(0);
    const std::string from = "SENSOR_MAGNETOMETER";  // longer than a short string: allocated
    const Subscription subscription = subscription_for(handler, from, queued);
    const std::string payload(64, 'x');  // about a sensor sample's size
    auto done = all_run.get_future();
    const auto start = Clock::now();
    for (long i = 0; i < messages; ++i) post_message(executor, work, subscription, payload.data(), payload.size());
    done.wait();
    const auto took = Clock::now() - start;
    executor.stop();
    return ns_per(took, messages);
}

double failed_sends(long messages) {
    Bus bus("udpm://239.255.76.67:7698?ttl=0");
    bus.set_in_host_delivery(true);
    const std::string too_long(LCM_MAX_CHANNEL_NAME_LENGTH + 1, 'C');
    const std::string payload(64, 'x');
    const auto start = Clock::now();
    for (long i = 0; i < messages; ++i) bus.publish(too_long, payload.data(), payload.size());
    while (bus.wire_failures() < static_cast<uint64_t>(messages)) std::this_thread::yield();
    return ns_per(Clock::now() - start, messages);
}

}  // namespace

int main(int argc, char** argv) {
    const long scale = argc > 1 ? std::atol(argv[1]) : 1;  // hot-paths [scale]: more operations per round
    const int rounds = 7;
    std::setvbuf(stdout, nullptr, _IOLBF, 0);
    spdlog::set_level(spdlog::level::off);  // the failed sends' warnings
    // LCM says "channel name too long" on stderr for every failed send.
    if (std::freopen("/dev/null", "w", stderr) == nullptr) return 1;
    std::printf("| hot path | ns per operation (median of %d rounds) |\n|---|---|\n", rounds);
    std::printf("| token begin/end, one thread | %.1f |\n", median_of(rounds, [&] { return begin_end(2'000'000 * scale); }));
    std::printf("| token begin/end, two threads | %.1f |\n",
                median_of(rounds, [&] { return begin_end_two_threads(1'000'000 * scale); }));
    std::printf("| queued message (copy, token, post, run) | %.1f |\n",
                median_of(rounds, [&] { return queued_messages(200'000 * scale); }));
    std::printf("| failed wire send (publish to counted) | %.1f |\n",
                median_of(rounds, [&] { return failed_sends(20'000 * scale); }));
    return 0;
}
