// The fake bus: absent devices, planned failures, the record, the totals and the bus's time.
#include "fake_bus_access.hpp"

#include "fakes/fake_i2c_bus.hpp"

#include <catch2/catch.hpp>

#include <cerrno>
#include <memory>
#include <vector>

using namespace diddy::hw::fakes;
using namespace diddy::hw::fakes::testing;

namespace {

// Answers every read with 0xA5 and remembers what reached it and when.
class ProbeDevice final : public FakeI2cDevice {
public:
    int on_write(std::span<const uint8_t> bytes, int64_t now_us) override {
        writes.emplace_back(bytes.begin(), bytes.end());
        times_us.push_back(now_us);
        return 0;
    }
    int on_read(std::span<uint8_t> into, int64_t now_us) override {
        for (uint8_t& byte : into) byte = 0xA5;
        ++reads;
        times_us.push_back(now_us);
        return 0;
    }
    void advance(int64_t now_us) override { advanced_to_us.push_back(now_us); }

    std::vector<Bytes> writes;
    int reads = 0;
    std::vector<int64_t> times_us;
    std::vector<int64_t> advanced_to_us;
};

}  // namespace

TEST_CASE("a transaction to an address with no device fails with ENXIO and reaches no device") {
    FakeI2cBus bus;
    auto device = std::make_shared<ProbeDevice>();
    bus.attach(0x10, device);

    CHECK(bus.write(0x11, Bytes{1, 2}) == ENXIO);
    Bytes into{7, 7};
    CHECK(bus.read(0x11, into) == ENXIO);
    CHECK(into == Bytes{0, 0});
    CHECK(bus.write_read(0x11, Bytes{1}, into) == ENXIO);
    CHECK(device->writes.empty());
    CHECK(device->reads == 0);
}

TEST_CASE("the bus answers an absent device with the errno it was made with") {
    FakeI2cBus bus("fake:pi", EREMOTEIO);
    CHECK(bus.name() == "fake:pi");
    CHECK(bus.write(0x15, Bytes{0x99}) == EREMOTEIO);
}

TEST_CASE("attaching nullptr removes the device, which then stops answering") {
    FakeI2cBus bus;
    bus.attach(0x10, std::make_shared<ProbeDevice>());
    CHECK(bus.write(0x10, Bytes{1}) == 0);
    bus.attach(0x10, nullptr);
    CHECK(bus.write(0x10, Bytes{1}) == ENXIO);
}

TEST_CASE("fail_next fails exactly the next transactions, to any address, and they reach no device") {
    FakeI2cBus bus;
    auto device = std::make_shared<ProbeDevice>();
    bus.attach(0x10, device);

    bus.fail_next(2, EIO);
    Bytes into{9};
    CHECK(bus.write(0x10, Bytes{1}) == EIO);
    CHECK(bus.read(0x10, into) == EIO);
    CHECK(into == Bytes{0});
    CHECK(device->writes.empty());
    CHECK(device->reads == 0);

    CHECK(bus.read(0x10, into) == 0);
    CHECK(into == Bytes{0xA5});

    bus.fail_next(1, ETIMEDOUT);
    CHECK(bus.write(0x33, Bytes{1}) == ETIMEDOUT);  // a planned failure comes before the absent device
    CHECK(bus.write(0x33, Bytes{1}) == ENXIO);
}

TEST_CASE("the record holds each transaction with the bytes written, the answer and the error") {
    FakeI2cBus bus;
    bus.attach(0x10, std::make_shared<ProbeDevice>());

    CHECK(bus.write(0x10, Bytes{1}) == 0);
    CHECK(bus.transactions().empty());  // recording is off until asked for

    bus.record(true);
    CHECK(bus.write(0x10, Bytes{0x2A, 0x01}) == 0);
    Bytes two(2);
    CHECK(bus.write_read(0x10, Bytes{0x00}, two) == 0);
    CHECK(bus.read(0x44, two) == ENXIO);

    const auto log = bus.transactions();
    REQUIRE(log.size() == 3);
    CHECK(log[0].kind == Transaction::Kind::write);
    CHECK(log[0].address == 0x10);
    CHECK(log[0].written == Bytes{0x2A, 0x01});
    CHECK(log[0].read.empty());
    CHECK(log[0].error == 0);
    CHECK(log[1].kind == Transaction::Kind::write_read);
    CHECK(log[1].written == Bytes{0x00});
    CHECK(log[1].read == Bytes{0xA5, 0xA5});
    CHECK(log[2].kind == Transaction::Kind::read);
    CHECK(log[2].address == 0x44);
    CHECK(log[2].read.empty());
    CHECK(log[2].error == ENXIO);

    bus.clear_transactions();
    CHECK(bus.transactions().empty());
    bus.record(false);
    CHECK(bus.write(0x10, Bytes{1}) == 0);
    CHECK(bus.transactions().empty());
}

TEST_CASE("the totals count every transaction and its data bytes, recorded or not, failed or not") {
    FakeI2cBus bus;
    bus.attach(0x10, std::make_shared<ProbeDevice>());
    Bytes two(2), six(6);

    CHECK(bus.write(0x10, Bytes{1, 2, 3}) == 0);
    CHECK(bus.read(0x10, two) == 0);
    CHECK(bus.write_read(0x10, Bytes{4}, six) == 0);
    CHECK(bus.write(0x50, Bytes{5, 6}) == ENXIO);

    CHECK(bus.transaction_count() == 4);
    CHECK(bus.byte_count() == 3 + 2 + (1 + 6) + 2);
}

TEST_CASE("the bus's time never goes back, and each device advances to it and sees it in transactions") {
    FakeI2cBus bus;
    auto device = std::make_shared<ProbeDevice>();
    bus.attach(0x10, device);

    bus.set_time(5'000);
    CHECK(bus.time_us() == 5'000);
    bus.set_time(4'000);
    CHECK(bus.time_us() == 5'000);
    CHECK(device->advanced_to_us == std::vector<int64_t>{5'000, 5'000});

    CHECK(bus.write(0x10, Bytes{1}) == 0);
    CHECK(device->times_us == std::vector<int64_t>{5'000});
}

TEST_CASE("with_lock runs the action and leaves the bus usable") {
    FakeI2cBus bus;
    bool ran = false;
    bus.with_lock([&] { ran = true; });
    CHECK(ran);
    CHECK(bus.write(0x10, Bytes{1}) == ENXIO);
}
