#include "percentile.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace diddy::bench {

double percentile(std::vector<double> values, double percent) {
    if (values.empty()) return 0;
    const double rank = std::ceil(percent / 100.0 * static_cast<double>(values.size()));
    const std::size_t index = static_cast<std::size_t>(std::clamp(rank, 1.0, static_cast<double>(values.size()))) - 1;
    std::nth_element(values.begin(), values.begin() + static_cast<std::ptrdiff_t>(index), values.end());
    return values[index];
}

}  // namespace diddy::bench
