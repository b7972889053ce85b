#pragma once
// The one percentile of the benchmarks' figures (p50, p99, max, medians).
//
// Nearest rank: the value at rank ceil(p / 100 * n) of the n values sorted, clamped to 1..n.
// So p = 0 is the smallest value, p = 100 the largest, p = 50 of an even count the lower of
// the two middle values; every figure is a value that was measured, never interpolated
// between two. The same definition as the simulator's latency report and bench/panel's.

#include <vector>

namespace diddy::bench {

// percent: 0 to 100 (p99 is 99). 0 for no values, so a report shows a zero where nothing
// was measured; a caller that must tell the two apart checks for none first.
double percentile(std::vector<double> values, double percent);

}  // namespace diddy::bench
