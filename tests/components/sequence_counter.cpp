// A test component that checks it loses nothing: it hears the echo component's ticks on
// TEST_TICK (their `right` counts up by one, as int16_t) and every 100 ms publishes on
// TEST_COUNTED a command_t with x = ticks heard and y = ticks missed (gaps in the count).
// Beside a component that crashes, it shows the survivors lose no message.
// Config: report_channel = "TEST_COUNTED" (two counters on one bus report apart).

#include <diddy/command_t.hpp>
#include <diddy/engine_power_t.hpp>
#include <diddy/register_component.hpp>

#include <cstdint>
#include <optional>
#include <string>

namespace {

class SequenceCounter final : public diddy::Component {
public:
    explicit SequenceCounter(diddy::Context& context)
        : Component(context), report_channel_(config().get<std::string>("report_channel", "TEST_COUNTED")) {}

    diddy::Result on_start() override {
        context().subscribe<diddy::engine_power_t>("TEST_TICK", [this](const diddy::engine_power_t& tick) {
            const auto number = static_cast<uint16_t>(tick.right);
            if (last_) missed_ += static_cast<uint16_t>(number - *last_ - 1);
            last_ = number;
            ++heard_;
        });
        context().every_wall_clock(std::chrono::milliseconds(100), [this] {
            diddy::command_t counted{};
            counted.x = static_cast<double>(heard_);
            counted.y = static_cast<double>(missed_);
            context().publish(report_channel_, counted);
        });
        return diddy::Result::success();
    }

private:
    const std::string report_channel_;
    std::optional<uint16_t> last_;
    uint64_t heard_ = 0;
    uint64_t missed_ = 0;
};

}  // namespace

DIDDY_REGISTER_COMPONENT(SequenceCounter, "sequence_counter", "0.1")
