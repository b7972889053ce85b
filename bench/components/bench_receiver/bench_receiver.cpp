// bench_receiver: receives bench_sender's messages and records, for each, its seq, when it
// was sent and its one-way latency. At stop it writes them all to its output file;
// diddy-bench computes the percentiles and the losses from there, the same way for every
// scenario.
//
// Config (the section of its instance name):
//   channel = "BENCH_HOP"   where to listen
//   output  = ""            the file for "seq sent_us latency_us" lines (sent_us: the
//                           sender's CLOCK_MONOTONIC stamp); "" = record nothing
//                           (an instance that is only there to be reloaded)

#include "bench_message.hpp"
#include "report_file.hpp"

#include <diddy/register_component.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace {

class BenchReceiver final : public diddy::Component {
public:
    explicit BenchReceiver(diddy::Context& context)
        : Component(context),
          channel_(config().get<std::string>("channel", "BENCH_HOP")),
          output_(config().get<std::string>("output", "")) {
        if (!output_.empty()) {
            samples_.reserve(1 << 16);  // no reallocation inside the handler on a typical run
        }
    }

    diddy::Result on_start() override {
        context().subscribe<diddy::measurement_t>(channel_, [this](const diddy::measurement_t& message) {
            const int64_t latency = diddy::bench::one_way_latency_microseconds(message);
            if (!output_.empty()) {
                samples_.push_back({message.seq, message.utime, latency});
            }
        });
        return diddy::Result::success("receiving on " + channel_);
    }

    // Runs once no handler runs any more, so every sample is in.
    diddy::Result on_stop() override {
        if (output_.empty()) {
            return diddy::Result::success();
        }
        std::string text = "# " + context().name() + " on " + channel_ + ": seq sent_us one_way_latency_us\n";
        for (const auto& sample : samples_) {
            text += std::to_string(sample.seq) + ' ' + std::to_string(sample.sent_us) + ' ' +
                    std::to_string(sample.latency_us) + '\n';
        }
        if (!diddy::bench::write_report_file(output_, text)) {
            return diddy::Result::failure("cannot write " + output_);
        }
        return diddy::Result::success("wrote " + std::to_string(samples_.size()) + " samples to " + output_);
    }

private:
    struct Sample {
        int64_t seq, sent_us, latency_us;
    };
    const std::string channel_;
    const std::string output_;
    std::vector<Sample> samples_;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(BenchReceiver, "bench_receiver", "1.0.0")
