#pragma once
// A number with a fixed count of decimals, as the benchmarks' tables and progress lines
// print it ("0.97", "366").

#include <cstdio>
#include <string>

namespace diddy::bench {

inline std::string fixed(double value, int decimals = 1) {
    char text[64];
    std::snprintf(text, sizeof text, "%.*f", decimals, value);
    return text;
}

}  // namespace diddy::bench
