#include "schema.hpp"

#include <ctime>

namespace diddy::whiteboard {

std::string timestamp_text(int64_t utime) {
    const std::time_t seconds = static_cast<std::time_t>(utime / 1000000);
    std::tm parts{};
    gmtime_r(&seconds, &parts);
    char text[32];
    std::strftime(text, sizeof text, "%Y-%m-%d %H:%M:%S", &parts);
    return text;
}

}  // namespace diddy::whiteboard
