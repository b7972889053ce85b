#pragma once
// extreme-values: valid encodings whose numbers are the ones code forgets. Strings and array
// counts stay as they were, so the message still decodes.

#include "packet_basics.hpp"

#include <cfloat>
#include <cmath>
#include <limits>

namespace bus_fuzzer {

class ExtremeValues : public test::wire::FieldVisitor<ExtremeValues> {
public:
    explicit ExtremeValues(Random& random) : random_(random) {}

    template <class Int>
    void integer(const char*, Int& value) {
        using limits = std::numeric_limits<Int>;
        if constexpr (sizeof(Int) == 8) {
            // The last two are utimes: the year 3000, and 2^62 us (146,000 years) from 1970.
            value = one_of<Int>(random_, {limits::max(), limits::min(), -1, 32503680000000000, Int{1} << 62});
        } else {
            value = one_of<Int>(random_, {limits::max(), limits::min(), -1});
        }
    }
    void flag(const char*, std::int8_t& value) { value = one_of<std::int8_t>(random_, {0, 1, -1}); }
    void real(const char*, double& value) {
        value = one_of<double>(random_, {std::numeric_limits<double>::quiet_NaN(), INFINITY, -INFINITY, 1e308, -1e308,
                                          DBL_MAX, DBL_MIN / 2});
    }

private:
    Random& random_;
};

}  // namespace bus_fuzzer
