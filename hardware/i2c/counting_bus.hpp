#pragma once
// A bus that counts what passes through it to another: transactions and data bytes, for a
// driver's status and for the I/O cost per control step. Not thread-safe: one driver's.

#include "i2c/i2c_bus.hpp"

#include <cstdint>
#include <memory>

namespace diddy::hw {

class CountingBus final : public I2cBus {
public:
    explicit CountingBus(std::shared_ptr<I2cBus> bus) : bus_(std::move(bus)) {}

    const std::string& name() const override { return bus_->name(); }
    int write(uint8_t address, std::span<const uint8_t> bytes) override {
        count(bytes.size());
        return bus_->write(address, bytes);
    }
    int read(uint8_t address, std::span<uint8_t> into) override {
        count(into.size());
        return bus_->read(address, into);
    }
    int write_read(uint8_t address, std::span<const uint8_t> bytes, std::span<uint8_t> into) override {
        count(bytes.size() + into.size());
        return bus_->write_read(address, bytes, into);
    }

    uint64_t transactions() const { return transactions_; }
    uint64_t bytes() const { return bytes_; }

private:
    void count(std::size_t bytes) {
        ++transactions_;
        bytes_ += bytes;
    }

    std::shared_ptr<I2cBus> bus_;
    uint64_t transactions_ = 0;
    uint64_t bytes_ = 0;
};

}  // namespace diddy::hw
