// bench_sender: publishes the benchmark message (bench_message.hpp) at a steady rate,
// seq 0, 1, 2, ..., so that a receiver can measure one-way latency and count losses.
//
// Config (the section of its instance name):
//   channel = "BENCH_HOP"   where to publish
//   rate_hz = 1000          messages per second
//   count   = 0             stop publishing after this many; 0 = until stopped
//   output  = ""            file that gets "sent N" once count is reached, and again at
//                           stop; diddy-bench waits for it to know the run is over

#include "bench_message.hpp"
#include "report_file.hpp"

#include <diddy/register_component.hpp>

#include <chrono>
#include <stdexcept>
#include <string>

namespace {

class BenchSender final : public diddy::Component {
public:
    explicit BenchSender(diddy::Context& context)
        : Component(context),
          channel_(config().get<std::string>("channel", "BENCH_HOP")),
          rate_hz_(config().get<double>("rate_hz", 1000.0)),
          count_(config().get<int64_t>("count", 0)),
          output_(config().get<std::string>("output", "")) {
        if (rate_hz_ <= 0.0 || rate_hz_ > 1e6) {
            throw std::invalid_argument("rate_hz must be in (0, 1e6], got " + std::to_string(rate_hz_));
        }
    }

    diddy::Result on_start() override {
        const auto period = std::chrono::microseconds(static_cast<int64_t>(1e6 / rate_hz_));
        context().every(period, [this] { tick(); });
        return diddy::Result::success("sending on " + channel_ + " at " + std::to_string(rate_hz_) + " Hz");
    }

    diddy::Result on_stop() override {
        report();
        return diddy::Result::success();
    }

private:
    void tick() {
        if (count_ > 0 && sent_ >= count_) {
            return;
        }
        context().publish(channel_, diddy::bench::make_bench_message(sent_));
        ++sent_;
        if (sent_ == count_) {
            report();
        }
    }

    void report() {
        if (!output_.empty() && !diddy::bench::write_report_file(output_, "sent " + std::to_string(sent_) + "\n")) {
            log().error("cannot write {}", output_);
        }
    }

    const std::string channel_;
    const double rate_hz_;
    const int64_t count_;
    const std::string output_;
    int64_t sent_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(BenchSender, "bench_sender", "1.0.0")
