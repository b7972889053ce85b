#pragma once
// What diddy-ctl's recorders (field_recorder.hpp, measurement_recorder.hpp) keep of the one
// sensor they record while a turn or a drive lasts: its values in the order they came, and
// when the last came, from which they tell a sensor gone silent. It takes no lock of its own:
// the recorder's mutex, which its bus handler holds, guards it.

#include <chrono>
#include <cstddef>
#include <vector>

namespace diddy::ctl {

template <typename Value>
class RecordedValues {
public:
    // Forgets the values kept so far; silence is counted from now.
    void restart() {
        values_.clear();
        last_arrival_ = std::chrono::steady_clock::now();
    }

    void add(const Value& value) {
        if (values_.size() >= kMaxValues) values_.erase(values_.begin(), values_.begin() + kMaxValues / 2);
        values_.push_back(value);
        last_arrival_ = std::chrono::steady_clock::now();
    }

    const std::vector<Value>& values() const { return values_; }
    // When the last value came (steady clock), or restart() was called after it.
    std::chrono::steady_clock::time_point last_arrival() const { return last_arrival_; }

private:
    // A sensor at 100 Hz for an hour: beyond that the oldest half goes (a calibration's turn or
    // drive takes minutes at most), so that a recorder left running cannot grow without bound.
    static constexpr std::size_t kMaxValues = 360'000;

    std::vector<Value> values_;
    std::chrono::steady_clock::time_point last_arrival_;
};

}  // namespace diddy::ctl
