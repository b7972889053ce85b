#include "hw_io_scenario.hpp"

#include "boards/thunderborg.hpp"
#include "boards/xloborg.hpp"
#include "fakes/fake_i2c_bus.hpp"
#include "fakes/fake_mag3110.hpp"
#include "fakes/fake_mma8452q.hpp"
#include "fakes/fake_thunderborg.hpp"
#include "motor_control/motor_driver.hpp"
#include "motor_control/thunderborg_extras.hpp"

#include <array>
#include <memory>

namespace diddy::bench {
namespace {

using hw::fakes::FakeI2cBus;
using hw::fakes::Transaction;

// The thesis's movement patterns, percent per side (left, right).
constexpr std::array<std::array<double, 2>, 4> kPatterns = {{{100, 100}, {-100, 100}, {0, 0}, {100, -100}}};
constexpr int64_t kPatternUs = 2'000'000;

// Bits on the wire of one transaction: START, address+ACK, 9 per data byte, STOP; a
// write_read adds a repeated START and the second address byte.
double bits_of(const Transaction& transaction) {
    double bits = 1 + 9 + 9.0 * static_cast<double>(transaction.written.size() + transaction.read.size()) + 1;
    if (transaction.kind == Transaction::Kind::write_read) bits += 1 + 9;
    return bits;
}

// What one phase of a step did on the bus, from its counters and its recorded transactions.
class PhaseCounter {
public:
    explicit PhaseCounter(FakeI2cBus& bus) : bus_(bus) {}

    template <typename Action>
    void measure(HwIoTraffic& traffic, Action&& action) {
        bus_.clear_transactions();
        const uint64_t transactions = bus_.transaction_count(), bytes = bus_.byte_count();
        action();
        transactions_ += bus_.transaction_count() - transactions;
        bytes_ += bus_.byte_count() - bytes;
        double bits = 0;
        for (const auto& transaction : bus_.transactions()) {
            bits += bits_of(transaction);
            if (transaction.kind == Transaction::Kind::write_read) ++write_reads_;
        }
        traffic.bits.push_back(bits);
    }

    void finish(HwIoTraffic& traffic, int64_t steps) const {
        traffic.transactions_per_step = static_cast<double>(transactions_) / static_cast<double>(steps);
        traffic.write_reads_per_step = static_cast<double>(write_reads_) / static_cast<double>(steps);
        traffic.bytes_per_step = static_cast<double>(bytes_) / static_cast<double>(steps);
    }

private:
    FakeI2cBus& bus_;
    uint64_t transactions_ = 0, bytes_ = 0, write_reads_ = 0;
};

}  // namespace

HwIoMeasurement measure_hw_io(const BenchOptions& options) {
    // One bus for both boards, as /dev/i2c-1 on the robot.
    FakeI2cBus bus("fake:bench");
    auto accel = std::make_shared<hw::fakes::FakeMma8452q>();
    auto mag = std::make_shared<hw::fakes::FakeMag3110>();
    auto thunderborg = std::make_shared<hw::fakes::FakeThunderBorg>();
    bus.attach(hw::fakes::FakeMma8452q::default_address, accel);
    bus.attach(hw::fakes::FakeMag3110::default_address, mag);
    bus.attach(hw::fakes::FakeThunderBorg::default_address, thunderborg);
    mag->set_field_ut({0.0, 13.5, -50.0});

    hw::Xloborg xloborg(bus, hw::XloborgSettings{});  // the driver's defaults: 100 Hz, 80 Hz
    hw::ThunderBorg board(bus, hw::fakes::FakeThunderBorg::default_address);
    hw::ThunderBorgExtras extras(board);
    const hw::MotorSettings settings;  // the driver's defaults: deadman 250 ms, ramp, refresh, checks
    hw::MotorDriver driver(board, extras, settings);
    if (auto failed = xloborg.setup()) throw BenchError("XLoBorg setup on the fakes: " + failed->text());
    if (auto failed = driver.start(0)) throw BenchError("ThunderBorg start on the fakes: " + failed->text());

    HwIoMeasurement measurement;
    measurement.seconds = options.hw_io_seconds;
    measurement.step_us = settings.control_period_us;
    measurement.steps = static_cast<int64_t>(options.hw_io_seconds * 1e6 / static_cast<double>(measurement.step_us));
    bus.record(true);
    PhaseCounter sensors(bus), motors(bus);
    for (int64_t step = 1; step <= measurement.steps; ++step) {
        const int64_t now = step * measurement.step_us;
        bus.set_time(now);
        sensors.measure(measurement.sensors, [&] {
            hw::XloborgSample sample;
            if (xloborg.read(sample)) ++measurement.io_errors;
        });
        const auto& pattern = kPatterns[static_cast<std::size_t>(now / kPatternUs) % kPatterns.size()];
        motors.measure(measurement.motors, [&] {
            driver.command(pattern[0], pattern[1], now);
            driver.tick(now);
        });
    }
    measurement.io_errors += driver.status().io_errors;
    sensors.finish(measurement.sensors, measurement.steps);
    motors.finish(measurement.motors, measurement.steps);
    return measurement;
}

}  // namespace diddy::bench
