#include "fakes/fake_i2c_bus.hpp"

#include <algorithm>
#include <utility>

namespace diddy::hw::fakes {

FakeI2cBus::FakeI2cBus(std::string name, int absent_errno)
    : name_(std::move(name)), absent_errno_(absent_errno) {}

int FakeI2cBus::write(uint8_t address, std::span<const uint8_t> bytes) {
    std::lock_guard lock(mutex_);
    byte_count_ += bytes.size();
    Transaction transaction{Transaction::Kind::write, address, {bytes.begin(), bytes.end()}, {}, 0};
    transaction.error = reach(address, [&](FakeI2cDevice& device) { return device.on_write(bytes, now_us_); });
    return finish(std::move(transaction));
}

int FakeI2cBus::read(uint8_t address, std::span<uint8_t> into) {
    std::lock_guard lock(mutex_);
    byte_count_ += into.size();
    std::fill(into.begin(), into.end(), uint8_t{0});
    Transaction transaction{Transaction::Kind::read, address, {}, {}, 0};
    transaction.error = reach(address, [&](FakeI2cDevice& device) { return device.on_read(into, now_us_); });
    if (transaction.error == 0) {
        transaction.read.assign(into.begin(), into.end());
    } else {
        // A device that failed half-way must not leave half an answer behind.
        std::fill(into.begin(), into.end(), uint8_t{0});
    }
    return finish(std::move(transaction));
}

int FakeI2cBus::write_read(uint8_t address, std::span<const uint8_t> bytes, std::span<uint8_t> into) {
    std::lock_guard lock(mutex_);
    byte_count_ += bytes.size() + into.size();
    std::fill(into.begin(), into.end(), uint8_t{0});
    Transaction transaction{Transaction::Kind::write_read, address, {bytes.begin(), bytes.end()}, {}, 0};
    transaction.error = reach(address, [&](FakeI2cDevice& device) {
        return device.on_write_read(bytes, into, now_us_);
    });
    if (transaction.error == 0) {
        transaction.read.assign(into.begin(), into.end());
    } else {
        std::fill(into.begin(), into.end(), uint8_t{0});
    }
    return finish(std::move(transaction));
}

void FakeI2cBus::attach(uint8_t address, std::shared_ptr<FakeI2cDevice> device) {
    std::lock_guard lock(mutex_);
    if (device) {
        devices_[address] = std::move(device);
    } else {
        devices_.erase(address);
    }
}

void FakeI2cBus::set_time(int64_t now_us) {
    std::lock_guard lock(mutex_);
    now_us_ = std::max(now_us_, now_us);
    for (auto& [address, device] : devices_) device->advance(now_us_);
}

int64_t FakeI2cBus::time_us() const {
    std::lock_guard lock(mutex_);
    return now_us_;
}

void FakeI2cBus::with_lock(const std::function<void()>& action) const {
    std::lock_guard lock(mutex_);
    action();
}

void FakeI2cBus::fail_next(int count, int error) {
    std::lock_guard lock(mutex_);
    failures_left_ = std::max(count, 0);
    failure_errno_ = error;
}

void FakeI2cBus::record(bool on) {
    std::lock_guard lock(mutex_);
    recording_ = on;
}

std::vector<Transaction> FakeI2cBus::transactions() const {
    std::lock_guard lock(mutex_);
    return transactions_;
}

void FakeI2cBus::clear_transactions() {
    std::lock_guard lock(mutex_);
    transactions_.clear();
}

uint64_t FakeI2cBus::transaction_count() const {
    std::lock_guard lock(mutex_);
    return transaction_count_;
}

uint64_t FakeI2cBus::byte_count() const {
    std::lock_guard lock(mutex_);
    return byte_count_;
}

int FakeI2cBus::reach(uint8_t address, const std::function<int(FakeI2cDevice&)>& transfer) {
    if (failures_left_ > 0) {
        --failures_left_;
        return failure_errno_;
    }
    const auto found = devices_.find(address);
    if (found == devices_.end()) return absent_errno_;
    return transfer(*found->second);
}

int FakeI2cBus::finish(Transaction transaction) {
    ++transaction_count_;
    const int error = transaction.error;
    if (recording_) transactions_.push_back(std::move(transaction));
    return error;
}

}  // namespace diddy::hw::fakes
