#include "percentile.hpp"

#include <catch2/catch.hpp>

#include <vector>

using diddy::bench::percentile;

TEST_CASE("percentiles are nearest-rank: a measured value, never one between two") {
    std::vector<double> hundred;
    for (int i = 100; i >= 1; --i) hundred.push_back(i);  // unsorted on purpose
    CHECK(percentile(hundred, 50) == 50);
    CHECK(percentile(hundred, 99) == 99);
    CHECK(percentile(hundred, 99.5) == 100);  // rank ceil(99.5) = 100
    CHECK(percentile(hundred, 100) == 100);
    CHECK(percentile(hundred, 0) == 1);        // rank 0 clamps to the smallest
    CHECK(percentile(hundred, 1) == 1);
    CHECK(percentile(hundred, 1.5) == 2);
}

TEST_CASE("the median of an even count is the lower middle value, of an odd one the middle") {
    CHECK(percentile({4, 1, 3, 2}, 50) == 2);  // linear interpolation would say 2.5
    CHECK(percentile({5, 1, 3}, 50) == 3);
}

TEST_CASE("small samples: p95 and p99 of a few values are the largest") {
    const std::vector<double> twenty_runs = {0.3, 0.1, 0.2, 0.5, 0.4, 0.9, 0.8, 0.7, 0.6, 1.0,
                                             1.3, 1.1, 1.2, 1.5, 1.4, 1.9, 1.8, 1.7, 1.6, 2.0};
    CHECK(percentile(twenty_runs, 95) == 1.9);  // rank 19 of 20
    CHECK(percentile({7.0}, 99) == 7.0);
    CHECK(percentile({3.0, 9.0}, 99) == 9.0);
}

TEST_CASE("no values give 0, and the caller's values are left as they were") {
    CHECK(percentile({}, 50) == 0);
    const std::vector<double> values = {3, 1, 2};
    percentile(values, 50);
    CHECK(values == std::vector<double>{3, 1, 2});
}
