#pragma once
// An I2C bus in memory with fake devices at their addresses. Thread-safe: a fake world's
// thread and several drivers' threads share one bus, as on the robot they share /dev/i2c-1;
// each transaction holds the bus's lock, as the kernel serialises transactions on one adapter.
//
// Time is the bus's: set_time() moves it on (never back) and lets every device advance, and
// each transaction reaches its device with the bus's current time.
//
// For tests it records every transaction (record(true)), and it can fail transactions on
// purpose (fail_next) as a bus with a loose wire does.
//
// A fake device belongs to one bus and is only ever called with that bus's lock held: what the
// fake world tells a device (the field it senses, a brownout) or reads from it (a motor's
// output) goes through with_lock() while drivers on other threads use the bus.

#include "i2c/i2c_bus.hpp"
#include "fakes/fake_i2c_device.hpp"

#include <cerrno>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace diddy::hw::fakes {

struct Transaction {
    enum class Kind { write, read, write_read };
    Kind kind;
    uint8_t address;
    std::vector<uint8_t> written;  // write, write_read
    std::vector<uint8_t> read;     // read, write_read: what the device answered
    int error;                     // 0 or the errno the transaction returned
};

class FakeI2cBus final : public I2cBus {
public:
    explicit FakeI2cBus(std::string name = "fake:bus", int absent_errno = ENXIO);

    const std::string& name() const override { return name_; }
    int write(uint8_t address, std::span<const uint8_t> bytes) override;
    // A failed read leaves `into` all zeros.
    int read(uint8_t address, std::span<uint8_t> into) override;
    int write_read(uint8_t address, std::span<const uint8_t> bytes, std::span<uint8_t> into) override;

    // A device at address (replacing any there); nullptr removes it (it stops answering).
    void attach(uint8_t address, std::shared_ptr<FakeI2cDevice> device);
    // An earlier time than the bus's is ignored; the devices advance to the bus's time.
    void set_time(int64_t now_us);
    int64_t time_us() const;

    // Runs `action` holding the bus's lock, as one more transaction would: how another thread
    // touches a device of this bus safely. `action` must not call the bus itself.
    void with_lock(const std::function<void()>& action) const;

    // The next `count` transactions, to any address, fail with `error` and reach no device.
    void fail_next(int count, int error = EIO);

    void record(bool on);
    std::vector<Transaction> transactions() const;  // since the last clear
    void clear_transactions();
    // Totals since construction, recorded or not, failed or not: what a benchmark counts.
    uint64_t transaction_count() const;
    uint64_t byte_count() const;  // data bytes asked to be written and read, without the address bytes

private:
    // The error fail_next() planned, or absent_errno when no device is at `address`, or what
    // `transfer` to the device returns.
    int reach(uint8_t address, const std::function<int(FakeI2cDevice&)>& transfer);
    int finish(Transaction transaction);

    const std::string name_;
    const int absent_errno_;
    mutable std::mutex mutex_;
    std::map<uint8_t, std::shared_ptr<FakeI2cDevice>> devices_;
    int64_t now_us_ = 0;
    int failures_left_ = 0;
    int failure_errno_ = EIO;
    bool recording_ = false;
    std::vector<Transaction> transactions_;
    uint64_t transaction_count_ = 0;
    uint64_t byte_count_ = 0;
};

}  // namespace diddy::hw::fakes
