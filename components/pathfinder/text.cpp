#include "text.hpp"

#include <cstdio>

namespace diddy::pathfinder {

std::string number_text(double value) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.6g", value);
    return buffer;
}

}  // namespace diddy::pathfinder
